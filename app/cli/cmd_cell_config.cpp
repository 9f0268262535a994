// drillcal-cli cell-config check FILE: reads a real cell's configuration file as the GUI does
// (strictly, docs/CELL_CONFIG.md) without any device, and lists every problem with its line.
#include "app/cli/command.h"
#include "core/workflow/cell_config_file.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

namespace drillcal::cli {
namespace {

int RunCheck(const std::string& file) {
  const workflow::CellConfigFileReport r = workflow::CheckCellConfigFile(file);
  if (!r.ok()) {
    for (const auto& line : r.Lines()) std::cerr << line << "\n";
    return kExitBadInput;
  }
  const workflow::CellConfig& c = r.loaded->config;
  std::printf("%s: OK (%zu datum holes, %zu program holes, base %d, limits from %s)\n",
              file.c_str(), c.datum_holes.size(), c.program_holes.size(), c.base_index,
              r.loaded->limits_from_file ? "file" : "settings");
  return kExitOk;
}

void Setup(CLI::App& app, int& exit_code) {
  CLI::App* cc = app.add_subcommand(
      "cell-config", "Check a real cell's configuration file offline (docs/CELL_CONFIG.md)");
  cc->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  CLI::App* check = cc->add_subcommand(
      "check",
      "Read FILE as the GUI does: exit 0 and one line 'FILE: OK (...)', or every problem on "
      "stderr as 'FILE:LINE: path: message' and exit 2");
  check->add_option("FILE", *file, "cell configuration file (JSON)")->required();
  check->callback([file, &exit_code] { exit_code = RunCheck(*file); });
}

const bool kRegistered = RegisterCommand(45, &Setup);

}  // namespace
}  // namespace drillcal::cli
