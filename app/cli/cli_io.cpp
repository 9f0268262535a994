#include "app/cli/cli_io.h"

#include "app/cli/command.h"

#include <iostream>

namespace drillcal::cli {

void PrintError(const std::string& message) { std::cerr << "drillcal-cli: " << message << "\n"; }

int ExitCodeFor(const Error& error) {
  // The one map from an error to the exit code (README: 1 refused, 2 bad input, 3 a device).
  if (error.code == ErrorCode::kRefused) return kExitFailure;
  if (IsDeviceError(error)) return kExitDevice;
  return kExitBadInput;
}

int ReportError(const Error& error) {
  PrintError(error.message);
  return ExitCodeFor(error);
}

void PrintJson(const nlohmann::json& j) { std::cout << j.dump(2) << "\n"; }

}  // namespace drillcal::cli
