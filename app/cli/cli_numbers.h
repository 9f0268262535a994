#pragma once
// Validators of numeric command-line options with plain messages (CLI11 prefixes the option name):
// "--kuka-port: 'abc' is not a number", "--sensor: '2.5' is not a whole number",
// "--kuka-port: 70000 is outside 0..65535". Every numeric option of drillcal-cli uses one, so a
// typo is never reported as "not in range" or "could not convert".

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>

namespace drillcal::cli {

namespace detail {

inline std::string ShortNumber(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// "" when `text` is a finite number (whole, if `whole`) in [lo, hi]; else the problem.
inline std::string CheckNumber(const std::string& text, double lo, double hi, bool whole,
                               const std::string& unit) {
  const std::string kind = whole ? "a whole number" : "a number";
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  const bool blank = text.find_first_not_of(" \t") == std::string::npos;
  if (blank || end == begin || *end != '\0' || !std::isfinite(v) || errno == ERANGE) {
    return "'" + text + "' is not " + kind;
  }
  if (whole && v != std::floor(v)) return "'" + text + "' is not a whole number";
  const std::string u = unit.empty() ? "" : " " + unit;
  if (v < lo || v > hi) {
    if (std::isinf(hi)) return text + " is below " + ShortNumber(lo) + u;
    if (std::isinf(lo)) return text + " is above " + ShortNumber(hi) + u;
    return text + " is outside " + ShortNumber(lo) + ".." + ShortNumber(hi) + u;
  }
  return "";
}

}  // namespace detail

// The option's value must be a finite number in [lo, hi] (`unit` is named in the message).
inline CLI::Validator NumberIn(double lo, double hi, const std::string& unit = "") {
  return CLI::Validator(
      [=](std::string& text) { return detail::CheckNumber(text, lo, hi, false, unit); },
      "NUMBER " + detail::ShortNumber(lo) + ".." + detail::ShortNumber(hi), "NumberIn");
}

// The option's value must be a whole number in [lo, hi].
inline CLI::Validator WholeNumberIn(double lo, double hi, const std::string& unit = "") {
  return CLI::Validator(
      [=](std::string& text) { return detail::CheckNumber(text, lo, hi, true, unit); },
      "INTEGER " + detail::ShortNumber(lo) + ".." + detail::ShortNumber(hi), "WholeNumberIn");
}

// Any finite number / any whole number that fits an int (the command checks the range itself).
inline CLI::Validator AnyNumber() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return CLI::Validator(
      [=](std::string& text) { return detail::CheckNumber(text, -kInf, kInf, false, ""); },
      "NUMBER", "AnyNumber");
}
inline CLI::Validator AnyWholeNumber() {
  return CLI::Validator(
      [](std::string& text) {
        return detail::CheckNumber(text, std::numeric_limits<int>::min(),
                                   std::numeric_limits<int>::max(), true, "");
      },
      "INTEGER", "AnyWholeNumber");
}

// A non-negative number (sigmas, limits).
inline CLI::Validator NonNegative(const std::string& unit = "") {
  return NumberIn(0, std::numeric_limits<double>::infinity(), unit);
}

}  // namespace drillcal::cli
