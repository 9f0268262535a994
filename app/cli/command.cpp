#include "app/cli/command.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace drillcal::cli {
namespace {
std::vector<std::pair<int, CommandSetup>>& Registry() {
  static std::vector<std::pair<int, CommandSetup>> registry;
  return registry;
}
}  // namespace

bool RegisterCommand(int order, CommandSetup setup) {
  Registry().emplace_back(order, setup);
  return true;
}

void SetupRegisteredCommands(CLI::App& app, int& exit_code) {
  auto& reg = Registry();
  std::stable_sort(reg.begin(), reg.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [order, setup] : reg) setup(app, exit_code);
}

}  // namespace drillcal::cli
