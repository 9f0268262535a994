#pragma once
// Helpers shared by the devices tests.

#include <cstdint>
#include <string>
#include <string_view>

namespace drillcal::devices::test {

// Bytes from hex text with optional spaces: Hex("00 0D") == std::string("\x00\x0D", 2).
inline std::string Hex(std::string_view hex) {
  std::string out;
  int hi = -1;
  for (char c : hex) {
    int v = -1;
    if (c >= '0' && c <= '9') v = c - '0';
    if (c >= 'a' && c <= 'f') v = c - 'a' + 10;
    if (c >= 'A' && c <= 'F') v = c - 'A' + 10;
    if (v < 0) continue;
    if (hi < 0) {
      hi = v;
    } else {
      out.push_back(static_cast<char>(hi << 4 | v));
      hi = -1;
    }
  }
  return out;
}

}  // namespace drillcal::devices::test
