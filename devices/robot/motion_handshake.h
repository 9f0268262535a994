#pragma once
// The motion handshake between drillcal and the KRL helper program resources/krl/drillcal_move.src
// (pure, no Qt). While it waits, the helper copies its clock (a $TIMER that keeps running while
// the program is stopped, in 0.1 s) to DRILLCAL_BEAT every 0.1 s: its heartbeat. drillcal writes
// the target, the path velocity and a deadline (a clock value), then increments
// the request counter; the helper acknowledges the request it takes (DRILLCAL_ACK), drops it when
// its deadline has passed, checks step, orientation change and workspace box, moves (LIN) and
// writes the error code, then sets the done counter equal to the request counter. A request
// drillcal gave up on is withdrawn (DRILLCAL_CANCEL = its number): never taken later, and a motion
// it interrupted is aborted when the program resumes. The simulator implements the same
// handshake (devices/sim/krl_motion_simulator.*).

#include "core/common/result.h"
#include "core/geometry/pose.h"

#include <string>

namespace drillcal::devices {

// Global variables declared in drillcal_move.dat.
inline constexpr const char* kMoveTargetVar = "DRILLCAL_TARGET";  // E6POS, X..C written by drillcal
inline constexpr const char* kMoveVelocityVar = "DRILLCAL_VEL";   // REAL, path velocity in m/s
inline constexpr const char* kMoveRequestVar = "DRILLCAL_REQ";    // INT, incremented by drillcal
inline constexpr const char* kMoveDoneVar = "DRILLCAL_DONE";  // INT, = DRILLCAL_REQ when finished
inline constexpr const char* kMoveErrorVar = "DRILLCAL_ERR";  // INT, 0 = arrived, see MoveErrorCode
inline constexpr const char* kMoveBeatVar =
    "DRILLCAL_BEAT";  // INT, the helper's clock (0.1 s), copied every 0.1 s while it waits
inline constexpr const char* kMoveDeadlineVar =
    "DRILLCAL_DEADLINE";  // INT, the request is taken only while the helper's clock <= this
inline constexpr const char* kMoveAckVar = "DRILLCAL_ACK";  // INT, the request the helper took
inline constexpr const char* kMoveCancelVar =
    "DRILLCAL_CANCEL";  // INT, a request drillcal withdrew (never run, a running one aborted)
inline constexpr const char* kPoseVar = "$POS_ACT";  // E6POS, current TCP pose
// The helper's beat period, ms (WAIT SEC 0.1 in its idle loop).
inline constexpr int kMoveBeatPeriodMs = 100;
// True for the handshake's own variables (only drillcal's motion path may write them).
bool IsHandshakeVariable(const std::string& name);

// Error codes the helper program writes to DRILLCAL_ERR.
enum class MoveErrorCode : int {
  kNone = 0,           // the robot arrived at the target
  kTooFar = 1,         // the target is farther from the current position than the program allows
  kBadVelocity = 2,    // the velocity is not positive or above the program's limit
  kOutsideLimits = 3,  // the target is outside the program's workspace limits
  kExpired = 4,        // the request's deadline had passed when the program saw it: dropped
  kOrientation = 5,    // the orientation change of the step is larger than the program allows
  kBoxNotSet = 6,      // the integrator has not set the workspace box in drillcal_move.src
  kCancelled = 7,      // drillcal withdrew the request while it ran: the motion was aborted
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
  // Largest change of A, B or C of one step (deg); larger is refused (error 5).
  double max_orientation_step_deg = 30.0;
  // Workspace box of the target X, Y, Z (mm, in the program's $BASE); outside is refused (error
  // 3). Shipped unset: the program refuses every motion (error 6) until the integrator sets it.
  bool box_set = false;
  double min_mm[3] = {0.0, 0.0, 0.0};
  double max_mm[3] = {0.0, 0.0, 0.0};
};

// What the helper program would answer for a move from `current` to `target` at `velocity_m_s`
// (the deadline is checked separately: the helper drops an expired request before this).
MoveErrorCode CheckMove(const XyzAbc& current, const XyzAbc& target, double velocity_m_s,
                        const MoveLimits& limits);

// The controller state that decides whether drillcal may move the robot or write to it, as read
// from KUKA system variables through KUKAVARPROXY.
struct ControllerState {
  std::string mode;           // $MODE_OP: "#T1", "#T2", "#AUT", "#EX"
  int override_pct = -1;      // $OV_PRO, 0..100
  bool drives_ready = false;  // $PERI_RDY: drives on, safety circuit closed
  std::string program_state;  // $PRO_STATE1 (robot interpreter): "#P_ACTIVE", "#P_STOP", ...
  bool stop_message = false;  // $STOPMESS: a stop message is active
};

// What the operator is told a mode means ("T1: manual reduced speed (250 mm/s): hold the enabling
// switch and press Start on the pendant").
std::string DescribeOperatingMode(const std::string& mode);
// One line for the status strip: "T1 (hold enabling switch) - override 100 % - helper running".
std::string DescribeControllerState(const ControllerState& state);

// Rules for motions and robot writes.
struct PreconditionOptions {
  bool allow_write_in_automatic = false;  // robot writes in AUT/EXT (motions are allowed there)
};
// Ok when the robot may move now; else which condition fails and what to do (kRefused).
Status CheckMotionPreconditions(const ControllerState& state, const std::string& where);
// Ok when BASE_DATA may be written now (no motion runs, not in AUT/EXT unless allowed).
Status CheckWritePreconditions(const ControllerState& state, const PreconditionOptions& options,
                               const std::string& where);

}  // namespace drillcal::devices
