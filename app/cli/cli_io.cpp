#include "app/cli/cli_io.h"

#include <iostream>

#include "app/cli/command.h"

namespace drillcal::cli {

void PrintError(const std::string& message) { std::cerr << "drillcal-cli: " << message << "\n"; }

int ReportError(const Error& error) {
  PrintError(error.message);
  switch (error.code) {
    case ErrorCode::kDevice:
    case ErrorCode::kTimeout: return kExitDevice;
    case ErrorCode::kRefused: return kExitFailure;
    default: return kExitBadInput;
  }
}

void PrintJson(const nlohmann::json& j) { std::cout << j.dump(2) << "\n"; }

}  // namespace drillcal::cli
