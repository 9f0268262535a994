#pragma once

// printf-style formatting into a std::string (messages and report lines of the core).
#include <cstdio>
#include <string>

namespace drillcal {

// Formats `args` with the printf format `fmt`; the result is never truncated.
template <typename... Args>
std::string Format(const char* fmt, Args... args) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof(buf), fmt, args...);
  if (n < 0) return std::string(fmt);
  if (static_cast<std::size_t>(n) < sizeof(buf))
    return std::string(buf, static_cast<std::size_t>(n));
  std::string out(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(out.data(), out.size(), fmt, args...);
  out.resize(static_cast<std::size_t>(n));
  return out;
}

}  // namespace drillcal
