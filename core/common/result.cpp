#include "core/common/result.h"

namespace drillcal {

const char* ErrorSourceName(ErrorSource source) {
  switch (source) {
    case ErrorSource::kNone:
      return "";
    case ErrorSource::kRobot:
      return "robot";
    case ErrorSource::kCamera:
      return "camera";
    case ErrorSource::kLaser:
      return "laser";
  }
  return "";
}

bool IsDeviceError(const Error& error) {
  switch (error.code) {
    case ErrorCode::kDevice:
    case ErrorCode::kTimeout:
      return true;
    // A device's reply that is not its protocol, or a device that cannot do what was asked.
    case ErrorCode::kParse:
    case ErrorCode::kUnsupported:
    case ErrorCode::kNotFound:
    case ErrorCode::kInternal:
      return error.source != ErrorSource::kNone;
    // Bad input, computed results, files and refusals are never a device's failure.
    case ErrorCode::kInvalidArgument:
    case ErrorCode::kIo:
    case ErrorCode::kDegenerateGeometry:
    case ErrorCode::kCorrupt:
    case ErrorCode::kRefused:
      return false;
  }
  return false;
}

const char* ErrorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return "invalid_argument";
    case ErrorCode::kParse:
      return "parse";
    case ErrorCode::kIo:
      return "io";
    case ErrorCode::kDegenerateGeometry:
      return "degenerate_geometry";
    case ErrorCode::kNotFound:
      return "not_found";
    case ErrorCode::kDevice:
      return "device";
    case ErrorCode::kTimeout:
      return "timeout";
    case ErrorCode::kUnsupported:
      return "unsupported";
    case ErrorCode::kCorrupt:
      return "corrupt";
    case ErrorCode::kRefused:
      return "refused";
    case ErrorCode::kInternal:
      return "internal";
  }
  return "unknown";
}

}  // namespace drillcal
