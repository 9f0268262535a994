#include "devices/sim/krl_motion_simulator.h"

#include "devices/robot/krl_value.h"

#include <charconv>
#include <cmath>

namespace drillcal::devices::sim {
namespace {

int ParseInt(const std::optional<std::string>& text) {
  if (!text) return 0;
  auto v = ParseKrlReal(*text);
  return v.ok() ? static_cast<int>(std::lround(*v)) : 0;
}

}  // namespace

std::string FormatPosAct(const XyzAbc& p, int s, int t) {
  std::string out = FormatKrlFrame(p, "E6POS");
  out.pop_back();
  out += ", S " + std::to_string(s) + ", T " + std::to_string(t) +
         ", E1 0.0, E2 0.0, E3 0.0, E4 0.0, E5 0.0, E6 0.0}";
  return KukaVarProxyServer::NormaliseValue(out);
}

KrlMotionSimulator::KrlMotionSimulator(KukaVarProxyServer* server, Options options, QObject* parent)
    : QObject(parent), server_(server), options_(options), pose_(options.initial_pose) {
  DRILLCAL_CHECK(server_ != nullptr);
  // Initial values as in drillcal_move.dat.
  server_->SetVariable(kMoveTargetVar,
                       "{E6POS: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0, S 0, T 0, E1 0.0, E2 "
                       "0.0, E3 0.0, E4 0.0, E5 0.0, E6 0.0}");
  server_->SetVariable(kMoveVelocityVar, "0.0500000007");
  server_->SetVariable(kMoveRequestVar, "0");
  server_->SetVariable(kMoveDoneVar, "0");
  server_->SetVariable(kMoveErrorVar, "0");
  server_->SetVariable(kMoveBeatVar, "0");
  server_->SetVariable(kMoveDeadlineVar, "0");
  server_->SetVariable(kMoveAckVar, "0");
  server_->SetVariable(kMoveCancelVar, "0");
  server_->SetVariable("$PRO_STATE1", "#P_ACTIVE");
  // The controller state drillcal checks before it moves the robot or writes to it, formatted as
  // a KRC prints it (enums with '#', BOOL as TRUE/FALSE): T1 with Start held, drives on, 100 %.
  // Tests change them with SetVariable ($OV_PRO is writable, as on a KRC).
  server_->SetVariable("$MODE_OP", "#T1");
  server_->SetVariable("$OV_PRO", "100");
  server_->SetVariable("$PERI_RDY", "TRUE");
  server_->SetVariable("$STOPMESS", "FALSE");
  for (const char* v : {kPoseVar, "$PRO_STATE1", "$MODE_OP", "$PERI_RDY", "$STOPMESS"})
    server_->SetReadOnly(v);
  SetPose(pose_);
  model_ = [](const XyzAbc&, const XyzAbc& target) { return Outcome{target, 0}; };
  server_->AddWriteHook([this](const std::string& name, const std::string&) {
    if (name == kMoveRequestVar) OnRequestWritten();
    if (name == kMoveCancelVar) OnCancelWritten();
  });
  clock_.start();
  beat_.setInterval(kMoveBeatPeriodMs);
  connect(&beat_, &QTimer::timeout, this, &KrlMotionSimulator::Beat);
  beat_.start();
}

MoveLimits KrlMotionSimulator::CommissionedLimits(double half_mm) {
  MoveLimits l;
  l.box_set = true;
  for (int k = 0; k < 3; ++k) {
    l.min_mm[k] = -half_mm;
    l.max_mm[k] = half_mm;
  }
  return l;
}

int KrlMotionSimulator::Clock() const { return static_cast<int>(clock_.elapsed() / 100); }

void KrlMotionSimulator::Beat() {
  // The helper's idle loop: WAIT SEC 0.1, DRILLCAL_BEAT = $TIMER / 100 (not while it moves or is
  // stopped).
  if (!running_ || moving_) return;
  server_->SetVariable(kMoveBeatVar, std::to_string(Clock()));
}

void KrlMotionSimulator::SetPose(const XyzAbc& pose) {
  pose_ = pose;
  server_->SetVariable(kPoseVar, FormatPosAct(pose_));
}

void KrlMotionSimulator::SetRunning(bool running) {
  running_ = running;
  server_->SetVariable("$PRO_STATE1", running_ ? "#P_ACTIVE" : "#P_STOP");
  if (!running_) return;
  if (moving_) {
    // Start pressed again: a motion drillcal withdrew meanwhile is abandoned (INTERRUPT 3).
    if (ParseInt(server_->Variable(kMoveCancelVar)) == moving_request_) {
      OnCancelWritten();
    } else if (motion_due_) {
      Finish(moving_request_, moving_outcome_);
    }
    return;
  }
  OnRequestWritten();
}

void KrlMotionSimulator::OnCancelWritten() {
  if (!moving_ || !running_) return;  // a stopped program sees the interrupt when it resumes
  if (ParseInt(server_->Variable(kMoveCancelVar)) != moving_request_) return;
  // BRAKE on the path: the robot stays where it is (here: where the motion started).
  Finish(moving_request_, Outcome{pose_, static_cast<int>(MoveErrorCode::kCancelled)});
}

void KrlMotionSimulator::OnRequestWritten() {
  if (moving_ || !running_) return;
  const int req = ParseInt(server_->Variable(kMoveRequestVar));
  const int done = ParseInt(server_->Variable(kMoveDoneVar));
  if (req == done) return;
  server_->SetVariable(kMoveAckVar, std::to_string(req));
  server_->SetVariable(kMoveErrorVar, "0");
  // A request drillcal withdrew, or one whose deadline passed (it waited while the program was
  // stopped), is dropped: never run later.
  if (ParseInt(server_->Variable(kMoveCancelVar)) == req ||
      ParseInt(server_->Variable(kMoveDeadlineVar)) < Clock()) {
    Finish(req, Outcome{pose_, static_cast<int>(MoveErrorCode::kExpired)});
    return;
  }
  auto target = ParseKrlFrame(server_->Variable(kMoveTargetVar).value_or(""));
  auto vel = ParseKrlReal(server_->Variable(kMoveVelocityVar).value_or(""));
  Outcome outcome{pose_, 0};
  if (!target.ok() || !vel.ok()) {
    outcome.error_code = static_cast<int>(MoveErrorCode::kOutsideLimits);
  } else {
    const MoveErrorCode check = CheckMove(pose_, *target, *vel, options_.limits);
    if (check != MoveErrorCode::kNone) {
      outcome.error_code = static_cast<int>(check);
    } else {
      outcome = model_(pose_, *target);
    }
  }
  if (outcome.error_code != 0) {
    Finish(req, outcome);
    return;
  }
  moving_ = true;
  motion_due_ = false;
  moving_request_ = req;
  moving_outcome_ = outcome;
  emit motionStarted(*target);
  const double dist = std::sqrt((target->x - pose_.x) * (target->x - pose_.x) +
                                (target->y - pose_.y) * (target->y - pose_.y) +
                                (target->z - pose_.z) * (target->z - pose_.z));
  const int ms =
      options_.motion_time_ms + static_cast<int>(std::lround(dist * options_.time_per_mm_ms));
  QTimer::singleShot(std::max(0, ms), this, [this, req] {
    if (!moving_ || moving_request_ != req) return;  // aborted meanwhile
    if (!running_) {  // halted: the motion ends when the program is started again
      motion_due_ = true;
      return;
    }
    Finish(req, moving_outcome_);
  });
}

void KrlMotionSimulator::Finish(int request, const Outcome& outcome) {
  if (outcome.error_code == 0) SetPose(outcome.reached);
  motion_due_ = false;
  moving_request_ = 0;
  server_->SetVariable(kMoveErrorVar, std::to_string(outcome.error_code));
  server_->SetVariable(kMoveDoneVar, std::to_string(request));
  moving_ = false;
  ++completed_;
  emit motionFinished(outcome.reached, outcome.error_code);
  // A request written while moving is picked up now (the KRL loop checks again).
  OnRequestWritten();
}

}  // namespace drillcal::devices::sim
