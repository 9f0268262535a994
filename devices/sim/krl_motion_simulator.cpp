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
  server_->SetReadOnly(kPoseVar);
  SetPose(pose_);
  model_ = [](const XyzAbc&, const XyzAbc& target) { return Outcome{target, 0}; };
  server_->AddWriteHook([this](const std::string& name, const std::string&) {
    if (name == kMoveRequestVar) OnRequestWritten();
  });
}

void KrlMotionSimulator::SetPose(const XyzAbc& pose) {
  pose_ = pose;
  server_->SetVariable(kPoseVar, FormatPosAct(pose_));
}

void KrlMotionSimulator::SetRunning(bool running) {
  running_ = running;
  if (running_) OnRequestWritten();
}

void KrlMotionSimulator::OnRequestWritten() {
  if (moving_ || !running_) return;
  const int req = ParseInt(server_->Variable(kMoveRequestVar));
  const int done = ParseInt(server_->Variable(kMoveDoneVar));
  if (req == done) return;
  server_->SetVariable(kMoveErrorVar, "0");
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
  emit motionStarted(*target);
  const double dist = std::sqrt((target->x - pose_.x) * (target->x - pose_.x) +
                                (target->y - pose_.y) * (target->y - pose_.y) +
                                (target->z - pose_.z) * (target->z - pose_.z));
  const int ms =
      options_.motion_time_ms + static_cast<int>(std::lround(dist * options_.time_per_mm_ms));
  QTimer::singleShot(std::max(0, ms), this, [this, req, outcome] { Finish(req, outcome); });
}

void KrlMotionSimulator::Finish(int request, const Outcome& outcome) {
  if (outcome.error_code == 0) SetPose(outcome.reached);
  server_->SetVariable(kMoveErrorVar, std::to_string(outcome.error_code));
  server_->SetVariable(kMoveDoneVar, std::to_string(request));
  moving_ = false;
  ++completed_;
  emit motionFinished(outcome.reached, outcome.error_code);
  // A request written while moving is picked up now (the KRL loop checks again).
  OnRequestWritten();
}

}  // namespace drillcal::devices::sim
