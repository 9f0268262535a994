#include "core/workflow/step_attempt.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/workflow/open_session.h"

namespace drillcal::workflow {

std::string OperatorStepName(session::Step step) {
  if (step == session::Step::kLaserCalibration) return "laser calibration and zero";
  return session::InfoOf(step).title;
}

void StepAttempt::Begin(session::Step step, CellIo& io) {
  Clear();
  step_ = step;
  if (auto pose = io.ReadPose()) start_ = *pose;
}

void StepAttempt::Clear() {
  start_.reset();
  rest_confirmed_ = false;
  declined_ = false;
}

bool StepAttempt::MustAsk(bool virtual_cell, bool auto_confirm) const {
  return !(virtual_cell && (auto_confirm || rest_confirmed_));
}

bool StepAttempt::Answer(bool answered, bool move, bool rest_of_step, bool virtual_cell) {
  if (!answered || !move) {
    declined_ = true;
    return false;
  }
  if (rest_of_step && virtual_cell) rest_confirmed_ = true;
  return true;
}

std::string StepAttempt::FailureMessage(const Error& error) const {
  if (!declined_ || error.code != ErrorCode::kRefused ||
      error.message.find("no further motion") != std::string::npos)
    return error.message;
  return Format(DRILLCAL_TEXT("The step was cancelled: %s. The robot made no further motion."),
                error.message.c_str());
}

std::optional<RobotAwayFromStart> StepAttempt::AwayFromStart(CellIo& io) const {
  if (!start_) return std::nullopt;
  auto now = io.ReadPose();
  if (!now) return std::nullopt;
  const FrameDifference d = CompareFrames(RigidFromXyzAbc(*start_), RigidFromXyzAbc(*now));
  if (d.translation_mm < kAtStartMm && d.rotation_deg < kAtStartDeg) return std::nullopt;
  return RobotAwayFromStart{*start_, *now, d.translation_mm, d.rotation_deg};
}

Status StepAttempt::ReturnToStart(CellIo& io, OpenSession* session) {
  if (!start_)
    return MakeError(
        ErrorCode::kRefused,
        "No step has started in this session, so there is no start pose to return to.");
  rest_confirmed_ = false;
  declined_ = false;
  const std::string name = OperatorStepName(step_);
  if (auto s = io.MoveTo(*start_, "back to where the " + name + " started"); !s) {
    Error e = s.error();  // its code and device kept
    e.message = "The robot did not return to the step's start pose: " + e.message;
    return e;
  }
  if (session != nullptr)
    (void)session->writer().Audit(
        session->who(), step_,
        "robot returned to the start pose of the " + name + " after it stopped");
  return Ok{};
}

}  // namespace drillcal::workflow
