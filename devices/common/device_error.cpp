#include "devices/common/device_error.h"

#include <cstdio>

namespace drillcal::devices {

Error DeviceError(ErrorCode code, const std::string& device, const std::string& what_happened,
                  const std::string& what_to_check) {
  std::string message = device + ": " + what_happened;
  if (!what_to_check.empty()) message += "; " + what_to_check;
  if (!message.empty() && message.back() != '.') message += ".";
  return MakeError(code, message);
}

std::string PrintableBytes(const std::string& bytes, size_t max_chars) {
  std::string out;
  for (unsigned char c : bytes) {
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
    if (c == '\r') {
      out += "\\r";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02X", c);
      out += buf;
    }
  }
  return out;
}

}  // namespace drillcal::devices
