// drillcal-cli: headless front end of drillcal (solve, reproduce-paper, detect, devices, sessions).
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli/command.h"
#include "drillcal/version.h"

int main(int argc, char** argv) {
  CLI::App app{"drillcal-cli: vision-based base detection for robot drilling cells (headless tools)"};
  app.set_version_flag("--version", std::string("drillcal-cli ") + drillcal::kVersion);
  app.require_subcommand(0, 1);
  int exit_code = drillcal::cli::kExitOk;
  drillcal::cli::SetupRegisteredCommands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // CLI11 returns 0 for --help/--version; usage errors are bad input (exit 2).
    return code == 0 ? 0 : drillcal::cli::kExitBadInput;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
    return drillcal::cli::kExitBadInput;
  }
  return exit_code;
}
