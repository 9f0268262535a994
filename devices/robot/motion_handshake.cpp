#include "devices/robot/motion_handshake.h"

#include <cmath>
#include <limits>

namespace drillcal::devices {

std::string MoveErrorMeaning(int code) {
  switch (static_cast<MoveErrorCode>(code)) {
    case MoveErrorCode::kNone:
      return "the robot arrived at the target";
    case MoveErrorCode::kTooFar:
      return "the robot program refused the target because it is farther from the current position "
             "than its step limit "
             "(error 1); move the robot closer by hand or check the target";
    case MoveErrorCode::kBadVelocity:
      return "the robot program refused the velocity (error 2); choose a velocity within the limit "
             "set in drillcal_move.src";
    case MoveErrorCode::kOutsideLimits:
      return "the robot program refused the target because it is outside its workspace limits "
             "(error 3); check the target";
  }
  return "the robot program reported error " + std::to_string(code) + " (see drillcal_move.src)";
}

int NextMoveRequest(int current) {
  if (current < 0 || current >= std::numeric_limits<int>::max() - 1) return 1;
  return current + 1;
}

MoveErrorCode CheckMove(const XyzAbc& current, const XyzAbc& target, double velocity_m_s,
                        const MoveLimits& limits) {
  if (!(velocity_m_s > 0.0) || velocity_m_s > limits.max_velocity_m_s)
    return MoveErrorCode::kBadVelocity;
  const double d = std::sqrt((target.x - current.x) * (target.x - current.x) +
                             (target.y - current.y) * (target.y - current.y) +
                             (target.z - current.z) * (target.z - current.z));
  if (!(d <= limits.max_step_mm)) return MoveErrorCode::kTooFar;
  const double t[3] = {target.x, target.y, target.z};
  for (int k = 0; k < 3; ++k) {
    if (!(t[k] >= limits.min_mm[k] && t[k] <= limits.max_mm[k]))
      return MoveErrorCode::kOutsideLimits;
  }
  return MoveErrorCode::kNone;
}

}  // namespace drillcal::devices
