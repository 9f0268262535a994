#pragma once

// robot_export::FrameWriter on a KUKA controller: BASE_DATA[n] and BASE_NAME[n,] through
// KUKAVARPROXY, each written and read back by KukaRobot (blocking; call from the robot's thread).
#include "core/export/frame_writer.h"
#include "devices/robot/kuka_robot.h"

namespace drillcal::devices {

class KukaFrameWriter : public robot_export::FrameWriter {
 public:
  explicit KukaFrameWriter(KukaRobot& robot, int timeout_ms = 3000)
      : robot_(robot), timeout_ms_(timeout_ms) {}
  std::string Describe() const override { return robot_.label(); }
  // Writes BASE_DATA[index] (read back and compared by the robot client), then BASE_NAME[index,]
  // when `name` is not empty; returns the frame read back.
  Result<XyzAbc> WriteBase(int index, const XyzAbc& base, const std::string& name) override;
  // Reads BASE_DATA[index] (a KRL FRAME) as the controller holds it.
  Result<XyzAbc> ReadBase(int index) override;

 private:
  KukaRobot& robot_;
  int timeout_ms_;
};

}  // namespace drillcal::devices
