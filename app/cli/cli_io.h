#pragma once

#include "core/common/result.h"

#include <nlohmann/json.hpp>

#include <string>

namespace drillcal::cli {

// Prints one line "drillcal-cli: <message>" on stderr.
void PrintError(const std::string& message);

// Prints an Error as one stderr line and returns the exit code for its category.
int ReportError(const Error& error);

// Prints a JSON value on stdout (2-space indent, full double precision).
void PrintJson(const nlohmann::json& j);

}  // namespace drillcal::cli
