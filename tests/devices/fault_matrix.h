#pragma once
// The fault matrix every device client is run through (docs/DEVICES.md, section 9): one case per
// fault the simulators inject, with what the call under it must return.

#include "core/common/result.h"
#include "devices/sim/fault_injector.h"
#include "tests/devices/test_util.h"

#include <QtGlobal>
#include <catch2/catch.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace drillcal::devices::test {

// One fault and the outcome it must have: the call succeeds (ok), or fails with `code`.
struct FaultCase {
  const char* name;
  sim::FaultPlan plan;
  bool ok;
  ErrorCode code;
};

// What differs between the protocols: which reply a fault hits and how slow is slow.
struct FaultTimings {
  // Replies sent normally before a dropped, garbled, slow or silent one (1: a call's second
  // reply); the delays and the error reply always hit the first.
  int skip = 0;
  // Replies delayed by the short delay (a call with two replies: 2).
  int short_delay_count = 1;
  // The long delay: longer than the client's timeout.
  int long_delay_ms = 3000;
  // A reply sent in chunks of `bytes` every `interval_ms`: fast enough, and too slow, for the
  // timeout.
  struct Chunks {
    std::size_t bytes = 1;
    int interval_ms = 1;
  };
  Chunks in_time, too_slow;
};

// The eight cases, in this order: short delay (ok), long delay (timeout), drop mid-reply (device),
// garbage (parse), error reply (device), slow partial in time (ok), slow partial too slow
// (timeout), silence (timeout). Each fault is injected once.
inline std::vector<FaultCase> FaultMatrix(const FaultTimings& t) {
  using sim::FaultKind;
  const int s = t.skip;
  return {
      {"short delay", {FaultKind::kDelay, 0, t.short_delay_count, 50}, true, ErrorCode::kInternal},
      {"long delay", {FaultKind::kDelay, 0, 1, t.long_delay_ms}, false, ErrorCode::kTimeout},
      {"drop mid-reply", {FaultKind::kDropMidReply, s, 1}, false, ErrorCode::kDevice},
      {"garbage", {FaultKind::kGarbage, s, 1}, false, ErrorCode::kParse},
      {"error reply", {FaultKind::kErrorReply, 0, 1}, false, ErrorCode::kDevice},
      {"slow partial, in time",
       {FaultKind::kSlowPartial, s, 1, 0, t.in_time.bytes, t.in_time.interval_ms},
       true,
       ErrorCode::kInternal},
      {"slow partial, too slow",
       {FaultKind::kSlowPartial, s, 1, 0, t.too_slow.bytes, t.too_slow.interval_ms},
       false,
       ErrorCode::kTimeout},
      {"silence", {FaultKind::kSilence, s, 1}, false, ErrorCode::kTimeout},
  };
}

// The checks every case makes of the call made under its fault: it returned within `timeout_ms`
// plus kTimeoutSlackMs, succeeded exactly when the case says, and a failure has the case's code and
// a message that starts with the device's name.
template <typename T>
void CheckFaultOutcome(const FaultCase& c, const Result<T>& r, qint64 elapsed_ms, int timeout_ms,
                       const std::string& device) {
  CHECK(elapsed_ms <= timeout_ms + kTimeoutSlackMs);
  CHECK(r.ok() == c.ok);
  if (!c.ok && !r.ok()) {
    CHECK(r.error().code == c.code);
    CHECK(r.error().message.find(device) == 0);
  }
}

}  // namespace drillcal::devices::test
