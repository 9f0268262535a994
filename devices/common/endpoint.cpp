#include "devices/common/endpoint.h"

#include <charconv>

namespace drillcal::devices {

std::string HostPort::ToString() const {
  const bool v6 = host.find(':') != std::string::npos;
  return (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

Result<HostPort> ParseHostPort(std::string_view text, uint16_t default_port) {
  const std::string shown(text);
  auto bad = [&](const std::string& why) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "'" + shown + "' is not a device address: " + why +
                         " (expected HOST:PORT, e.g. 192.168.1.10:7000)");
  };
  if (text.empty()) return bad("it is empty");
  HostPort out;
  std::string_view port_text;
  if (text.front() == '[') {
    const size_t close = text.find(']');
    if (close == std::string_view::npos) return bad("the IPv6 address has no closing ']'");
    out.host = std::string(text.substr(1, close - 1));
    const std::string_view rest = text.substr(close + 1);
    if (!rest.empty()) {
      if (rest.front() != ':') return bad("expected ':' after ']'");
      port_text = rest.substr(1);
      if (port_text.empty()) return bad("the port is missing after ':'");
    }
  } else {
    const size_t colon = text.rfind(':');
    if (colon != std::string_view::npos && text.find(':') != colon) {
      return bad("an IPv6 address must be written in brackets, e.g. [::1]:7000");
    }
    if (colon == std::string_view::npos) {
      out.host = std::string(text);
    } else {
      out.host = std::string(text.substr(0, colon));
      port_text = text.substr(colon + 1);
      if (port_text.empty()) return bad("the port is missing after ':'");
    }
  }
  if (out.host.empty()) return bad("the host is missing");
  for (char c : out.host) {
    // '[' and ']' only delimit an IPv6 address: a host holding one ("[[x]:1") would not read back
    // from its own "host:port" form.
    if (c <= ' ' || c == '/' || c == '@' || c == '[' || c == ']' ||
        static_cast<unsigned char>(c) >= 0x7f)
      return bad("the host contains '" + std::string(1, c) + "'");
  }
  if (port_text.empty()) {
    if (default_port == 0) return bad("the port is missing");
    out.port = default_port;
    return out;
  }
  unsigned value = 0;
  const auto [ptr, ec] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), value);
  if (ec != std::errc() || ptr != port_text.data() + port_text.size() || value == 0 ||
      value > 65535) {
    return bad("the port must be a number from 1 to 65535");
  }
  out.port = static_cast<uint16_t>(value);
  return out;
}

}  // namespace drillcal::devices
