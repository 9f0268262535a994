#pragma once
// Network and serial endpoints of devices, parsed from command-line / settings text.

#include "core/common/result.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace drillcal::devices {

// A TCP endpoint: host name or IPv4/IPv6 address and port.
struct HostPort {
  std::string host;
  uint16_t port = 0;
  // "host:port" ("[::1]:7000" for IPv6 addresses).
  std::string ToString() const;
};

// Parses "HOST:PORT", "[IPv6]:PORT", or "HOST" when default_port > 0; the port must be 1..65535.
Result<HostPort> ParseHostPort(std::string_view text, uint16_t default_port = 0);

// A serial port and its line settings (8 data bits, no parity, 1 stop bit).
struct SerialPortSettings {
  std::string port_name;  // "/dev/ttyUSB0", "COM3"
  int baud = 9600;        // bit/s
};

}  // namespace drillcal::devices
