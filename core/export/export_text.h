#pragma once

// Text helpers shared by the export formats (core/export internal).

#include "core/common/result.h"
#include "core/export/frame_export.h"

#include <optional>
#include <string>
#include <vector>

namespace drillcal::robot_export::text {

// Lines without their end-of-line characters ("\n" or "\r\n").
std::vector<std::string> SplitLines(const std::string& text);

// Without leading and trailing blanks.
std::string Trim(const std::string& s);

// ASCII upper case.
std::string Upper(std::string s);

// Shortest text that reads back to the same double (locale independent).
std::string ShortestDouble(double v);

// A run of decimal digits (as a regex's (\d+) matched it) as an int; nullopt beyond INT_MAX
// (std::stoi would throw std::out_of_range).
std::optional<int> ParseIndex(const std::string& digits);

// "line N: <message>" parse error.
Error LineError(int line, const std::string& message);

// Which frame the robot receives, as recorded in the exports ("corrected_base" / "correction").
inline const char* ExportedFrameName(const ExportRequest& r) {
  return r.nominal_base ? "corrected_base" : "correction";
}

// One-line header comment text common to the formats.
std::string Banner(const char* system);

}  // namespace drillcal::robot_export::text
