#include "devices/robot/robot.h"

#include "devices/robot/krl_value.h"

#include <QRandomGenerator>

#include <cmath>
#include <cstdio>

namespace drillcal::devices {
namespace {

double Distance(const XyzAbc& a, const XyzAbc& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

bool SameTargets(const std::vector<XyzAbc>& a, const std::vector<XyzAbc>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].ToArray() != b[i].ToArray()) return false;
  }
  return true;
}

}  // namespace

double MotionProposal::LargestStepMm() const {
  double largest = 0;
  XyzAbc from = start;
  for (const auto& t : targets) {
    largest = std::max(largest, Distance(from, t));
    from = t;
  }
  return largest;
}

std::string MotionProposal::Describe() const {
  char head[160];
  std::snprintf(head, sizeof(head), "%zu target(s) at %.1f mm/s, largest step %.1f mm, from %s",
                targets.size(), velocity_mm_s, LargestStepMm(), FormatXyzAbc(start, 2).c_str());
  std::string out = head;
  for (size_t i = 0; i < targets.size(); ++i)
    out += "\n  " + std::to_string(i + 1) + ": " + FormatXyzAbc(targets[i], 2);
  return out;
}

MotionApproval MotionApproval::ConfirmedByOperator(const MotionProposal& proposal) {
  MotionApproval a;
  a.id_ = proposal.id;
  a.targets_ = proposal.targets;
  a.velocity_mm_s_ = proposal.velocity_mm_s;
  return a;
}

Robot::Robot(MotionGateOptions gate, QObject* parent) : QObject(parent), gate_(gate) {
  // Ids differ between Robot objects and runs, so an approval never matches another robot's
  // proposal.
  next_id_ = (QRandomGenerator::global()->generate64() & 0xffffffff00000000ull) | 1;
}

Pending<std::string> Robot::CheckReadyToMove(int) {
  return Pending<std::string>::Ready(std::string());
}

Error Robot::Refused(const std::string& why) const {
  return MakeError(ErrorCode::kRefused, label() + ": motion refused: " + why + ".");
}

Pending<MotionProposal> Robot::ProposeMotion(std::vector<XyzAbc> targets, double velocity_mm_s,
                                             int timeout_ms) {
  outstanding_.reset();
  if (targets.empty())
    return Pending<MotionProposal>::Ready(
        MakeError(ErrorCode::kInvalidArgument, "a motion needs at least one target"));
  for (size_t i = 0; i < targets.size(); ++i) {
    Status st = ValidateFrame(targets[i], "motion target " + std::to_string(i + 1));
    if (!st.ok()) return Pending<MotionProposal>::Ready(st.error());
  }
  if (!(velocity_mm_s > 0.0) || velocity_mm_s > gate_.max_velocity_mm_s) {
    return Pending<MotionProposal>::Ready(MakeError(
        ErrorCode::kInvalidArgument, "the motion velocity " + std::to_string(velocity_mm_s) +
                                         " mm/s is outside (0, " +
                                         std::to_string(gate_.max_velocity_mm_s) + "] mm/s"));
  }
  const uint64_t id = next_id_++;
  return ReadPose(timeout_ms)
      .Map(this,
           [this, id, targets = std::move(targets),
            velocity_mm_s](const XyzAbc& start) -> Result<MotionProposal> {
             MotionProposal p;
             p.id = id;
             p.targets = targets;
             p.start = start;
             p.velocity_mm_s = velocity_mm_s;
             outstanding_ = Outstanding{p, 0, QDeadlineTimer(gate_.approval_validity_ms)};
             return p;
           });
}

Pending<XyzAbc> Robot::MoveApproved(const MotionApproval& approval, size_t step, int timeout_ms) {
  if (moving_) return Pending<XyzAbc>::Ready(Refused("another motion is still running"));
  if (!outstanding_ || outstanding_->proposal.id != approval.id_ || approval.id_ == 0) {
    return Pending<XyzAbc>::Ready(
        Refused("the confirmation does not belong to the motion shown last; show the motion again "
                "and confirm it"));
  }
  Outstanding& o = *outstanding_;
  if (!SameTargets(o.proposal.targets, approval.targets_) ||
      o.proposal.velocity_mm_s != approval.velocity_mm_s_) {
    return Pending<XyzAbc>::Ready(
        Refused("the confirmed targets differ from the ones shown; show the motion again"));
  }
  if (o.expiry.hasExpired()) {
    outstanding_.reset();
    return Pending<XyzAbc>::Ready(
        Refused("the confirmation has expired; show the motion again and confirm it"));
  }
  if (step != o.next_step || step >= o.proposal.targets.size()) {
    return Pending<XyzAbc>::Ready(
        Refused("step " + std::to_string(step + 1) +
                " is not the next step of the confirmed motion (next is " +
                std::to_string(o.next_step + 1) + " of " +
                std::to_string(o.proposal.targets.size()) + ")"));
  }
  const XyzAbc expected_start = step == 0 ? o.proposal.start : o.proposal.targets[step - 1];
  const XyzAbc target = o.proposal.targets[step];
  const double velocity = o.proposal.velocity_mm_s;
  const uint64_t id = o.proposal.id;
  moving_ = true;
  Promise<XyzAbc> done;
  ReadPose(timeout_ms)
      .Then(this, [this, done, expected_start, target, velocity, id, step,
                   timeout_ms](const Result<XyzAbc>& now) {
        auto fail = [this, done](const Error& e) {
          moving_ = false;
          outstanding_.reset();
          done.Resolve(e);
        };
        if (!now.ok()) return fail(now.error());
        if (!outstanding_ || outstanding_->proposal.id != id)
          return fail(Refused("the motion was cancelled"));
        const double moved = Distance(*now, expected_start);
        if (moved > gate_.pose_tolerance_mm) {
          char buf[64];
          std::snprintf(buf, sizeof(buf), "%.1f", moved);
          return fail(Refused(std::string("the robot is ") + buf +
                              " mm away from where this step starts (it was moved since the target "
                              "was shown); show the motion "
                              "again and confirm it"));
        }
        ExecuteMotion(target, velocity, timeout_ms)
            .Then(this, [this, done, id, step](const Result<XyzAbc>& reached) {
              moving_ = false;
              if (!reached.ok() || !outstanding_ || outstanding_->proposal.id != id) {
                outstanding_.reset();
              } else if (++outstanding_->next_step >= outstanding_->proposal.targets.size()) {
                outstanding_.reset();
              }
              (void)step;
              done.Resolve(reached);
            });
      });
  return done.pending();
}

}  // namespace drillcal::devices
