#pragma once

// One attempt at a step on a cell, as a front end that asks the operator runs it (the GUI's
// worker): whether the step's motions still need the operator's confirmation ("confirm the rest of
// this step" answered on the virtual cell), whether the operator declined one (then the step's
// refusal says the robot made no further motion), and where the robot was when the step started,
// so that after a stop the operator is told how far the robot is from there and can have it driven
// back (audited). No Qt: tests drive it with a CellIo of the virtual cell.
#include "core/common/result.h"
#include "core/geometry/pose.h"
#include "core/session/session_types.h"
#include "core/workflow/cell_io.h"

#include <optional>
#include <string>

namespace drillcal::workflow {

class OpenSession;

// Where the robot is after a step stopped, against where the step started.
struct RobotAwayFromStart {
  XyzAbc step_start;
  XyzAbc now;
  double distance_mm = 0;   // translation from the start
  double rotation_deg = 0;  // rotation from the start
};

class StepAttempt {
 public:
  // A robot within this of the step's start pose is "where it started" (no question to return).
  static constexpr double kAtStartMm = 0.05;
  static constexpr double kAtStartDeg = 0.01;

  // A new attempt at `step`: nothing confirmed or declined yet, the start pose read through `io`
  // (none when the read fails: then AwayFromStart and ReturnToStart have nothing to say).
  void Begin(session::Step step, CellIo& io);
  // No attempt (the session closed).
  void Clear();

  session::Step step() const { return step_; }
  const std::optional<XyzAbc>& start_pose() const { return start_; }
  bool declined() const { return declined_; }

  // Whether the next motion or manual action is put to the operator: always on a real cell; on the
  // virtual cell not when every motion is confirmed (`auto_confirm`) or the rest of this step was.
  bool MustAsk(bool virtual_cell, bool auto_confirm) const;
  // The operator's answer to one motion (`answered` false: no answer, the step stops); returns
  // whether the robot may move. "The rest of the step" counts on the virtual cell only.
  bool Answer(bool answered, bool move, bool rest_of_step, bool virtual_cell);
  // The operator declined a manual action.
  void Decline() { declined_ = true; }

  // What the operator reads of a failed step: a refusal after a declined motion says that the robot
  // made no further motion (the page adds which of its buttons repeats the step: core does not
  // know the screen's labels).
  std::string FailureMessage(const Error& error) const;

  // Where the robot is (read through `io`) against the step's start; nullopt when there is no start
  // pose, the read fails, or the robot is within kAtStartMm / kAtStartDeg of it.
  std::optional<RobotAwayFromStart> AwayFromStart(CellIo& io) const;
  // Drives the robot back to the step's start pose through `io` (its motion confirmed as any
  // other); audited in `session` when one is open. Refused when there is no start pose.
  Status ReturnToStart(CellIo& io, OpenSession* session);

 private:
  session::Step step_ = session::Step::kPositionCalibration;
  std::optional<XyzAbc> start_;
  bool rest_confirmed_ = false;
  bool declined_ = false;
};

// The step as the operator names it in sentences ("laser calibration and zero" for the laser step:
// the operator runs calibration and zero as one step).
std::string OperatorStepName(session::Step step);

}  // namespace drillcal::workflow
