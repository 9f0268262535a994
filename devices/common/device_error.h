#pragma once
// One-line device error messages: which device, what happened, what to check.

#include "core/common/result.h"

#include <string>

namespace drillcal::devices {

// "<device>: <what happened>; <what to check>." as an Error with the given code.
Error DeviceError(ErrorCode code, const std::string& device, const std::string& what_happened,
                  const std::string& what_to_check);

// Printable form of received bytes for messages: ASCII kept, others as \xNN, cut to `max_chars`.
std::string PrintableBytes(const std::string& bytes, size_t max_chars = 40);

}  // namespace drillcal::devices
