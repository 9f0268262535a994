// drillcal-cli: headless front end of drillcal (solve, reproduce-paper, detect, devices, sessions).
#include "app/cli/cli_io.h"
#include "app/cli/command.h"
#include "drillcal/version.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

namespace {

// "session resolve": the sub-commands CLI11 had selected when parsing stopped.
std::string CommandPath(const CLI::App& app) {
  std::string path;
  const CLI::App* at = &app;
  while (!at->get_subcommands().empty()) {
    at = at->get_subcommands().front();
    path += (path.empty() ? "" : " ") + at->get_name();
  }
  return path;
}

// CLI11's message on one line.
std::string OneLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "drillcal-cli: vision-based base detection for robot drilling cells (headless tools)"};
  app.set_version_flag("--version", std::string("drillcal-cli ") + drillcal::kVersion);
  app.require_subcommand(0, 1);
  int exit_code = drillcal::cli::kExitOk;
  drillcal::cli::SetupRegisteredCommands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print on stdout and exit 0 (CLI11's exit code for them is 0).
    if (e.get_exit_code() == 0) return app.exit(e);
    // A usage error is bad input: one stderr line naming the problem (exit 2).
    const std::string path = CommandPath(app);
    drillcal::cli::PrintError((path.empty() ? "" : path + ": ") + OneLine(e.what()) +
                              " (see drillcal-cli " + (path.empty() ? "" : path + " ") + "--help)");
    return drillcal::cli::kExitBadInput;
  }
  if (app.get_subcommands().empty()) {
    // No command: the help goes to stderr (stdout stays clean for scripts), exit 2.
    std::cerr << "drillcal-cli: no command given\n\n" << app.help();
    return drillcal::cli::kExitBadInput;
  }
  return exit_code;
}
