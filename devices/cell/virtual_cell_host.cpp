#include "devices/cell/virtual_cell_host.h"

#include "devices/laser/laser_sensor.h"
#include "devices/robot/krl_value.h"

#include <cmath>

namespace drillcal::devices {

VirtualCellHost::VirtualCellHost(drillcal::sim::VirtualCellConfig config,
                                 sim::DeviceSimulatorOptions options, QObject* parent)
    : QObject(parent), cell_(std::make_unique<drillcal::sim::VirtualCell>(std::move(config))) {
  options.motion.initial_pose = cell_->ReportedPose();
  sims_ = std::make_unique<sim::DeviceSimulators>(options, this);
  drillcal::sim::VirtualCell* cell = cell_.get();
  sims_->motion().SetMotionModel([cell](const XyzAbc&, const XyzAbc& target) {
    sim::KrlMotionSimulator::Outcome out;
    const Status s = cell->MoveTo(target);
    // drillcal_move.src error 3: target outside the workspace.
    out.error_code = s.ok() ? 0 : 3;
    out.reached = cell->ReportedPose();
    return out;
  });
  sims_->laser().SetReadingProvider([cell](int sensor_id) {
    const drillcal::sim::SimLaserReading r = cell->ReadLaser();
    switch (r.status) {
      case drillcal::sim::SimLaserReading::Status::kOk:
        return LaserReading::Ok(r.mm, sensor_id);
      case drillcal::sim::SimLaserReading::Status::kOutOfRange:
        return LaserReading::OutOfRange(true, sensor_id);
      case drillcal::sim::SimLaserReading::Status::kNoSurface:
        break;
    }
    return LaserReading::OutOfRange(true,
                                    sensor_id);  // no surface: the sensor sees nothing within range
  });
  sims_->insight().SetImageProvider([cell]() -> cv::Mat {
    auto img = cell->GrabImage();
    return img ? *img : cv::Mat();
  });
  sims_->kuka().SetVariable(kSimGaugeVariable, "-1.0");
  // As on a commissioned controller, BASE_DATA[1] (the virtual cell's base index) holds the nominal
  // base the part's programs were taught in.
  sims_->kuka().SetVariable("BASE_DATA[1]", FormatKrlFrame(cell_->config().nominal_base, "FRAME"));
  sims_->kuka().AddWriteHook([cell](const std::string& name, const std::string& stored) {
    if (name != kSimGaugeVariable) return;
    char* end = nullptr;
    const double v = std::strtod(stored.c_str(), &end);
    if (end == stored.c_str() || !std::isfinite(v) || v < 0) {
      cell->PlaceGauge(std::nullopt);
    } else {
      cell->PlaceGauge(v);
    }
  });
}

VirtualCellHost::~VirtualCellHost() { Stop(); }

Result<sim::SimulatorPorts> VirtualCellHost::Start(const sim::SimulatorPorts& requested) {
  return sims_->Start(requested);
}

void VirtualCellHost::Stop() {
  if (sims_) sims_->Stop();
}

}  // namespace drillcal::devices
