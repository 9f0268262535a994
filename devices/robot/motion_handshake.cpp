#include "devices/robot/motion_handshake.h"

#include "core/common/format.h"
#include "core/common/text.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace drillcal::devices {

std::string MoveErrorMeaning(int code) {
  switch (static_cast<MoveErrorCode>(code)) {
    case MoveErrorCode::kNone:
      return DRILLCAL_TEXT("the robot arrived at the target");
    case MoveErrorCode::kTooFar:
      return DRILLCAL_TEXT(
          "the robot program refused the target because it is farther from the current position "
          "than its step limit "
          "(error 1); move the robot closer by hand or check the target");
    case MoveErrorCode::kBadVelocity:
      return DRILLCAL_TEXT(
          "the robot program refused the velocity (error 2); choose a velocity within the limit "
          "set in drillcal_move.src");
    case MoveErrorCode::kOutsideLimits:
      return DRILLCAL_TEXT(
          "the robot program refused the target because it is outside its workspace limits "
          "(error 3); check the target");
    case MoveErrorCode::kExpired:
      return DRILLCAL_TEXT(
          "the robot program dropped the request because its deadline had passed (error 4): "
          "it was given up on by drillcal and is never run; repeat the step");
    case MoveErrorCode::kOrientation:
      return DRILLCAL_TEXT(
          "the robot program refused the target because its orientation change is larger than "
          "the program's limit ORI_MAX (error 5); check the target");
    case MoveErrorCode::kBoxNotSet:
      return DRILLCAL_TEXT(
          "the robot program refuses every motion until the workspace box X_MIN..Z_MAX is set "
          "in drillcal_move.src (error 6); see docs/COMMISSIONING.md");
    case MoveErrorCode::kCancelled:
      return DRILLCAL_TEXT(
          "the motion was aborted because drillcal withdrew the request (error 7); the robot "
          "stopped on its way, check where it is");
  }
  return Format(DRILLCAL_TEXT("the robot program reported error %d (see drillcal_move.src)"), code);
}

bool IsHandshakeVariable(const std::string& name) {
  std::string upper;
  for (char c : name) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const char* v : {kMoveTargetVar, kMoveVelocityVar, kMoveRequestVar, kMoveDoneVar,
                        kMoveErrorVar, kMoveBeatVar, kMoveDeadlineVar, kMoveAckVar, kMoveCancelVar})
    if (upper == v) return true;
  return false;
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
  // As the KRL program: the A, B, C of the step's relative frame (current^-1 * target).
  const Rigid3 rel = RigidFromXyzAbc(current).inverse() * RigidFromXyzAbc(target);
  const XyzAbc r = XyzAbcFromRigid(rel);
  const double ori = std::max({std::abs(r.a), std::abs(r.b), std::abs(r.c)});
  if (!(ori <= limits.max_orientation_step_deg)) return MoveErrorCode::kOrientation;
  if (!limits.box_set) return MoveErrorCode::kBoxNotSet;
  const double t[3] = {target.x, target.y, target.z};
  for (int k = 0; k < 3; ++k) {
    if (!(t[k] >= limits.min_mm[k] && t[k] <= limits.max_mm[k]))
      return MoveErrorCode::kOutsideLimits;
  }
  return MoveErrorCode::kNone;
}

namespace {
std::string ModeName(const std::string& mode) {
  if (mode == "#T1") return "T1";
  if (mode == "#T2") return "T2";
  if (mode == "#AUT") return "AUT";
  if (mode == "#EX") return "EXT";
  return mode.empty() ? std::string("unknown mode") : mode;
}
}  // namespace

std::string DescribeOperatingMode(const std::string& mode) {
  if (mode == "#T1")
    return DRILLCAL_TEXT(
        "T1: manual reduced speed (at most 250 mm/s): hold the enabling switch and press Start "
        "on the pendant for every motion");
  if (mode == "#T2")
    return DRILLCAL_TEXT(
        "T2: manual at programmed speed: hold the enabling switch and press Start; only for "
        "trained staff, keep clear");
  if (mode == "#AUT")
    return DRILLCAL_TEXT(
        "AUT: automatic from the pendant: the robot moves without the enabling switch; the "
        "cell must be closed");
  if (mode == "#EX")
    return DRILLCAL_TEXT(
        "EXT: automatic from the cell PLC (CELL.SRC): the robot moves without the enabling "
        "switch; the cell must be closed");
  return Format(DRILLCAL_TEXT("unknown operating mode '%s'"), mode.c_str());
}

std::string DescribeControllerState(const ControllerState& s) {
  std::string out = ModeName(s.mode);
  if (s.mode == "#T1" || s.mode == "#T2") out += DRILLCAL_TEXT(" (hold enabling switch)");
  out += s.override_pct >= 0 ? Format(DRILLCAL_TEXT(" - override %d %%"), s.override_pct)
                             : std::string(DRILLCAL_TEXT(" - override ?"));
  out += s.drives_ready ? DRILLCAL_TEXT(" - drives ready") : DRILLCAL_TEXT(" - drives OFF");
  out += s.program_state == "#P_ACTIVE" ? DRILLCAL_TEXT(" - program running")
                                        : DRILLCAL_TEXT(" - program not running");
  if (s.stop_message) out += DRILLCAL_TEXT(" - STOP message");
  return out;
}

Status CheckMotionPreconditions(const ControllerState& s, const std::string& where) {
  auto no = [&](const std::string& why) {
    return Status(
        MakeError(ErrorCode::kRefused, where + DRILLCAL_TEXT(": the robot cannot move: ") + why));
  };
  if (s.mode != "#T1" && s.mode != "#T2" && s.mode != "#AUT" && s.mode != "#EX")
    return no(Format(DRILLCAL_TEXT("its operating mode $MODE_OP reads '%s'; select T1 on the "
                                   "pendant's mode selector"),
                     s.mode.c_str()));
  if (!s.drives_ready)
    return no(
        DRILLCAL_TEXT("the drives are off ($PERI_RDY FALSE): close the safety circuit, "
                      "acknowledge the messages and switch the drives on"));
  if (s.stop_message)
    return no(
        DRILLCAL_TEXT("a stop message is active ($STOPMESS): read the controller's message "
                      "window, remove the cause and acknowledge it"));
  if (s.override_pct <= 0)
    return no(Format(DRILLCAL_TEXT("the program override $OV_PRO is %d %%: raise it on the "
                                   "pendant (T1: 10 to 100 %%)"),
                     s.override_pct));
  // In T1/T2 the selected program runs only while Start is held: stopped (#P_STOP) is its state
  // until the operator presses Start for the motion. In AUT/EXT it must be running.
  const bool manual = s.mode == "#T1" || s.mode == "#T2";
  const bool selected = s.program_state == "#P_ACTIVE" || s.program_state == "#P_STOP";
  if (!(manual ? selected : s.program_state == "#P_ACTIVE"))
    return no(Format(manual ? DRILLCAL_TEXT("the helper program DRILLCAL_MOVE is not selected "
                                            "($PRO_STATE1 %s): select it and start it (")
                            : DRILLCAL_TEXT("the helper program DRILLCAL_MOVE is not running "
                                            "($PRO_STATE1 %s): select it and start it ("),
                     s.program_state.empty() ? "unknown" : s.program_state.c_str()) +
              DescribeOperatingMode(s.mode) + ")");
  return Ok{};
}

Status CheckWritePreconditions(const ControllerState& s, const PreconditionOptions& o,
                               const std::string& where) {
  if ((s.mode == "#AUT" || s.mode == "#EX") && !o.allow_write_in_automatic)
    return MakeError(ErrorCode::kRefused,
                     where + Format(DRILLCAL_TEXT(": not written: the controller is in %s "
                                                  "(automatic); a base is only written in T1 or "
                                                  "T2, with the program stopped (or allow it in "
                                                  "the cell configuration)"),
                                    ModeName(s.mode).c_str()));
  if (s.mode.empty())
    return MakeError(ErrorCode::kRefused,
                     where + DRILLCAL_TEXT(": not written: the controller's operating mode could "
                                           "not be read"));
  return Ok{};
}

}  // namespace drillcal::devices
