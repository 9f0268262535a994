#pragma once
// The motion handshake between drillcal and the KRL helper program resources/krl/drillcal_move.src
// (pure, no Qt). drillcal writes the target and the path velocity, then increments the request
// counter; the program moves (LIN) and writes the error code, then sets the done counter equal to
// the request counter. The KUKAVARPROXY simulator implements the same handshake.

#include "core/geometry/pose.h"

#include <string>

namespace drillcal::devices {

// Global variables declared in drillcal_move.dat.
inline constexpr const char* kMoveTargetVar = "DRILLCAL_TARGET";  // E6POS, X..C written by drillcal
inline constexpr const char* kMoveVelocityVar = "DRILLCAL_VEL";   // REAL, path velocity in m/s
inline constexpr const char* kMoveRequestVar = "DRILLCAL_REQ";    // INT, incremented by drillcal
inline constexpr const char* kMoveDoneVar = "DRILLCAL_DONE";  // INT, = DRILLCAL_REQ when finished
inline constexpr const char* kMoveErrorVar = "DRILLCAL_ERR";  // INT, 0 = arrived, see MoveErrorCode
inline constexpr const char* kPoseVar = "$POS_ACT";           // E6POS, current TCP pose

// Error codes the helper program writes to DRILLCAL_ERR.
enum class MoveErrorCode : int {
  kNone = 0,           // the robot arrived at the target
  kTooFar = 1,         // the target is farther from the current position than the program allows
  kBadVelocity = 2,    // the velocity is not positive or above the program's limit
  kOutsideLimits = 3,  // the target is outside the program's workspace limits
};

// Sentence for a DRILLCAL_ERR value, with what the technician should check.
std::string MoveErrorMeaning(int code);

// The request counter after `current` (wraps to 1 before INT overflow; never 0).
int NextMoveRequest(int current);

// Limits the helper program enforces (defaults are those shipped in drillcal_move.src).
struct MoveLimits {
  double max_velocity_m_s = 0.25;  // DRILLCAL_VEL above this is refused (error 2)
  double max_step_mm =
      500.0;  // targets farther than this from the current TCP are refused (error 1)
  // Workspace box of the target X, Y, Z (mm, in the program's $BASE); outside is refused (error 3).
  double min_mm[3] = {-5000.0, -5000.0, -5000.0};
  double max_mm[3] = {5000.0, 5000.0, 5000.0};
};

// What the helper program would answer for a move from `current` to `target` at `velocity_m_s`.
MoveErrorCode CheckMove(const XyzAbc& current, const XyzAbc& target, double velocity_m_s,
                        const MoveLimits& limits);

}  // namespace drillcal::devices
