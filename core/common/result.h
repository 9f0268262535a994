#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <variant>

namespace drillcal {

// Category of an expected failure; the message says what happened and what to do.
enum class ErrorCode {
  kInvalidArgument,     // an option or input value is out of its documented domain
  kParse,               // a file or a device reply could not be parsed
  kIo,                  // a file could not be read or written
  kDegenerateGeometry,  // holes collinear, coincident, too few, ...
  kNotFound,            // an expected item (hole, id, variable) is missing
  kDevice,              // a device answered with an error
  kTimeout,             // a device did not answer in time
  kUnsupported,         // a feature or version this build does not handle
  kCorrupt,             // a stored file is damaged
  kRefused,             // a plausibility or safety gate refused the request
  kInternal,            // should not happen; reported instead of crashing
};

// Short machine-readable name of an error code ("degenerate_geometry").
const char* ErrorCodeName(ErrorCode code);

// The device an error came from (kNone: not from a device). The device strip marks that device,
// the CLI exits 3 for it; set where a device's reply or silence is turned into an Error.
enum class ErrorSource { kNone, kRobot, kCamera, kLaser };

// "robot", "camera", "laser" ("" for kNone).
const char* ErrorSourceName(ErrorSource source);

// An expected failure as a value: a code and one sentence a technician can act on.
struct Error {
  ErrorCode code = ErrorCode::kInternal;
  std::string message;
  ErrorSource source = ErrorSource::kNone;
};

// `error` marked as coming from `source` (an existing mark is kept: the innermost knows best).
inline Error FromDevice(Error error, ErrorSource source) {
  if (error.source == ErrorSource::kNone) error.source = source;
  return error;
}

// True when the error is a device's failure (it did not answer, refused the connection, answered
// with an error or with bytes that are not its protocol); false for bad input, a refusal by a gate
// or the operator, and everything computed. One rule for the device strip and the CLI's exit 3.
bool IsDeviceError(const Error& error);

// Either a value or an Error (a small std::expected for C++20).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : data_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return data_.index() == 0; }
  explicit operator bool() const { return ok(); }

  const T& value() const& { return std::get<0>(data_); }
  T& value() & { return std::get<0>(data_); }
  T&& value() && { return std::get<0>(std::move(data_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const Error& error() const { return std::get<1>(data_); }

 private:
  std::variant<T, Error> data_;
};

// Result of an operation that yields nothing but can fail.
struct Ok {};
using Status = Result<Ok>;

// Builds an Error value.
inline Error MakeError(ErrorCode code, std::string message) {
  return Error{code, std::move(message)};
}

}  // namespace drillcal

// Programmer errors: abort with file:line (never used for bad input).
#define DRILLCAL_CHECK(cond)                                                        \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                 \
    }                                                                               \
  } while (0)
