#pragma once
// Outcome of decoding a device reply from the bytes received so far (pure, no Qt): either "need
// more bytes" or a final Result together with the number of bytes the reply occupied.

#include "core/common/result.h"

#include <cstddef>
#include <optional>
#include <utility>

namespace drillcal::devices {

// Either "need more bytes" or the decoded reply (value or error) and its length in bytes.
template <typename T>
struct Decoded {
  std::optional<Result<T>> result;  // empty: the reply is incomplete, wait for more bytes
  size_t consumed = 0;              // bytes of the reply, valid when result is set

  // The reply is incomplete.
  static Decoded More() { return Decoded{}; }
  // The reply is complete (value or error) and occupied `consumed` bytes.
  static Decoded Done(Result<T> r, size_t consumed) { return Decoded{std::move(r), consumed}; }
  // The reply is malformed; the stream cannot be trusted any more.
  static Decoded Fail(Error e, size_t consumed) {
    return Decoded{Result<T>(std::move(e)), consumed};
  }

  bool complete() const { return result.has_value(); }
};

}  // namespace drillcal::devices
