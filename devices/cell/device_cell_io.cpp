#include "devices/cell/device_cell_io.h"

#include "core/common/text.h"

#include <algorithm>
#include <cmath>

namespace drillcal::devices {

DeviceCellIo::DeviceCellIo(Robot& robot, Camera& camera, LaserSensor& laser, ConfirmMotion confirm,
                           OperatorHandler op, DeviceCellIoOptions options)
    : robot_(robot),
      camera_(camera),
      laser_(laser),
      confirm_(std::move(confirm)),
      operator_(std::move(op)),
      options_(options) {}

// Every error of a device call is marked with its device (the strip marks it, the CLI exits 3).
Result<XyzAbc> DeviceCellIo::ReadPose() {
  auto pose = robot_.ReadPose(options_.robot_timeout_ms).Wait();
  if (!pose) return FromDevice(pose.error(), ErrorSource::kRobot);
  return pose;
}

std::vector<XyzAbc> DeviceCellIo::SplitMove(const XyzAbc& from, const XyzAbc& to,
                                            double max_step_mm, double max_step_deg) {
  const Eigen::Vector3d a(from.x, from.y, from.z), b(to.x, to.y, to.z);
  // As many steps as the longer of translation and rotation needs: a large wrist swing is split
  // too (the KRL helper refuses more than ORI_MAX per step).
  const double angle = RotationAngleDeg(RotationFromKukaAbc({to.a, to.b, to.c}) *
                                        RotationFromKukaAbc({from.a, from.b, from.c}).transpose());
  const int by_angle =
      max_step_deg > 0 ? static_cast<int>(std::ceil(angle / max_step_deg - 1e-9)) : 1;
  const int n = std::max({1, static_cast<int>(std::ceil((b - a).norm() / max_step_mm)), by_angle});
  std::vector<XyzAbc> out;
  for (int i = 1; i < n; ++i) {
    const double f = static_cast<double>(i) / n;
    const Eigen::Vector3d p = a + f * (b - a);
    // Orientation: interpolate along the shortest rotation from `from` to `to`.
    const Eigen::Matrix3d ra = RotationFromKukaAbc({from.a, from.b, from.c});
    const Eigen::Matrix3d rb = RotationFromKukaAbc({to.a, to.b, to.c});
    const Eigen::Matrix3d r =
        RotationFromRotationVector(f * RotationVectorFromRotation(rb * ra.transpose())) * ra;
    const Abc abc = KukaAbcFromRotation(r);
    out.push_back(XyzAbc{p.x(), p.y(), p.z(), abc.a_deg, abc.b_deg, abc.c_deg});
  }
  out.push_back(to);
  return out;
}

Status DeviceCellIo::MoveTo(const XyzAbc& target, const std::string& why) {
  auto start = ReadPose();
  if (!start) return start.error();
  // Already there (within the robot's resolution): no motion, so nothing to confirm.
  const FrameDifference d = CompareFrames(RigidFromXyzAbc(*start), RigidFromXyzAbc(target));
  if (d.translation_mm < options_.already_there_mm && d.rotation_deg < options_.already_there_deg)
    return Ok{};
  // Nothing is shown to the operator while the controller could not carry it out.
  auto ready = robot_.CheckReadyToMove(options_.robot_timeout_ms).Wait();
  if (!ready) return FromDevice(ready.error(), ErrorSource::kRobot);
  const std::vector<XyzAbc> steps =
      SplitMove(*start, target, options_.max_step_mm, options_.max_step_deg);
  auto proposal =
      robot_.ProposeMotion(steps, options_.velocity_mm_s, options_.robot_timeout_ms).Wait();
  if (!proposal) return FromDevice(proposal.error(), ErrorSource::kRobot);
  if (!confirm_ || !confirm_(*proposal, why)) {
    robot_.CancelProposal();
    return MakeError(ErrorCode::kRefused,
                     DRILLCAL_TEXT("the operator did not confirm the motion"));  // named by caller
  }
  const MotionApproval approval = MotionApproval::ConfirmedByOperator(*proposal);
  for (size_t i = 0; i < steps.size(); ++i) {
    auto reached = robot_.MoveApproved(approval, i, options_.motion_timeout_ms).Wait();
    if (!reached) return FromDevice(reached.error(), ErrorSource::kRobot);
  }
  return Ok{};
}

Result<cv::Mat> DeviceCellIo::GrabImage() {
  auto f = camera_.Grab(options_.camera_timeout_ms).Wait();
  if (!f) return FromDevice(f.error(), ErrorSource::kCamera);
  return f->image;
}

Result<double> DeviceCellIo::ReadLaserMm() {
  auto r = laser_.Read(options_.laser_timeout_ms).Wait();
  if (!r) return FromDevice(r.error(), ErrorSource::kLaser);
  auto mm = RequireDistance(*r, laser_.label());
  if (!mm) return FromDevice(mm.error(), ErrorSource::kLaser);
  return mm;
}

Status DeviceCellIo::AskOperator(const workflow::OperatorRequest& request) {
  if (!operator_)
    return MakeError(ErrorCode::kRefused, "nobody is there to do this: " + request.instruction);
  return operator_(request);
}

}  // namespace drillcal::devices
