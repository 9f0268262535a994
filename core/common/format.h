#pragma once

// printf-style formatting into a std::string (messages and report lines of the core).
#include <cctype>
#include <cstdio>
#include <string>

namespace drillcal {

// Drops the sign of numbers that print as zero ("-0.00" -> "0.00"): a tiny negative value rounded
// to the printed decimals is zero to the reader. A '-' after a letter or digit ("P1-0") is kept.
inline std::string WithoutNegativeZeros(std::string s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '-' || (i > 0 && std::isalnum(static_cast<unsigned char>(s[i - 1])))) continue;
    std::size_t j = i + 1;
    bool digit = false, zero = true;
    while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) {
      if (std::isdigit(static_cast<unsigned char>(s[j]))) {
        digit = true;
        zero = zero && s[j] == '0';
      }
      ++j;
    }
    const bool exponent = j < s.size() && (s[j] == 'e' || s[j] == 'E');
    if (digit && zero && !exponent) s.erase(i, 1);
  }
  return s;
}

// Formats `args` with the printf format `fmt`; the result is never truncated and shows no
// negative zeros.
template <typename... Args>
std::string Format(const char* fmt, Args... args) {
  char buf[512];
  const int n = std::snprintf(buf, sizeof(buf), fmt, args...);
  if (n < 0) return std::string(fmt);
  if (static_cast<std::size_t>(n) < sizeof(buf))
    return WithoutNegativeZeros(std::string(buf, static_cast<std::size_t>(n)));
  std::string out(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(out.data(), out.size(), fmt, args...);
  out.resize(static_cast<std::size_t>(n));
  return WithoutNegativeZeros(std::move(out));
}

}  // namespace drillcal
