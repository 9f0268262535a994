#pragma once

// workflow::CellIo on the device layer: the robot, camera and laser clients, called blocking from
// the thread they live in (CLI, tests, the GUI's worker thread). Every motion is first proposed to
// the operator (the `confirm` callback sees the targets and must say yes) and long moves are split
// into steps the KRL helper program accepts.
#include "core/workflow/cell_io.h"
#include "devices/camera/camera.h"
#include "devices/laser/laser_sensor.h"
#include "devices/robot/robot.h"

#include <functional>
#include <string>

namespace drillcal::devices {

struct DeviceCellIoOptions {
  double velocity_mm_s = 100.0;    // path velocity of every motion
  double max_step_mm = 400.0;      // longer moves are split into straight steps of at most this
  double max_step_deg = 25.0;      // and into steps that turn at most this (the helper: ORI_MAX 30)
  int robot_timeout_ms = 3000;     // pose reads and proposals
  int motion_timeout_ms = 120000;  // one motion step
  int camera_timeout_ms = 5000;    // one frame
  int laser_timeout_ms = 1500;     // one reading
  double already_there_mm =
      0.01;  // a target this close (and within already_there_deg) is no motion
  double already_there_deg = 0.001;
};

class DeviceCellIo : public workflow::CellIo {
 public:
  // Shown the proposal (targets, velocity, why); returns true when the operator confirms.
  using ConfirmMotion = std::function<bool(const MotionProposal& proposal, const std::string& why)>;
  // Carries out (or asks the operator to carry out) a manual action; an Error cancels the step.
  using OperatorHandler = std::function<Status(const workflow::OperatorRequest& request)>;

  DeviceCellIo(Robot& robot, Camera& camera, LaserSensor& laser, ConfirmMotion confirm,
               OperatorHandler op, DeviceCellIoOptions options = {});

  Result<XyzAbc> ReadPose() override;
  Status MoveTo(const XyzAbc& target, const std::string& why) override;
  Result<cv::Mat> GrabImage() override;
  Result<double> ReadLaserMm() override;
  Status AskOperator(const workflow::OperatorRequest& request) override;

  // Straight-line steps from `from` to `to`, none longer than `max_step_mm` and none turning more
  // than `max_step_deg` (0: no limit); the last is `to`.
  static std::vector<XyzAbc> SplitMove(const XyzAbc& from, const XyzAbc& to, double max_step_mm,
                                       double max_step_deg = 25.0);

 private:
  Robot& robot_;
  Camera& camera_;
  LaserSensor& laser_;
  ConfirmMotion confirm_;
  OperatorHandler operator_;
  DeviceCellIoOptions options_;
};

}  // namespace drillcal::devices
