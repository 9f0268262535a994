#include "devices/laser/laser_sensor.h"

namespace drillcal::devices {

const char* LaserStatusName(LaserStatus status) {
  switch (status) {
    case LaserStatus::kOk:
      return "ok";
    case LaserStatus::kOutOfRange:
      return "out of range";
    case LaserStatus::kError:
      return "error";
  }
  return "unknown";
}

LaserReading LaserReading::Ok(double mm, int sensor_id) {
  LaserReading r;
  r.status = LaserStatus::kOk;
  r.distance_mm = mm;
  r.sensor_id = sensor_id;
  return r;
}

LaserReading LaserReading::OutOfRange(bool above, int sensor_id) {
  LaserReading r;
  r.status = LaserStatus::kOutOfRange;
  r.above_range = above;
  r.sensor_id = sensor_id;
  r.detail =
      above ? "the surface is beyond the far end of the measuring range; move the sensor closer"
            : "the surface is nearer than the measuring range; move the sensor away";
  return r;
}

LaserReading LaserReading::Failure(std::string detail, int sensor_id) {
  LaserReading r;
  r.status = LaserStatus::kError;
  r.sensor_id = sensor_id;
  r.detail = std::move(detail);
  return r;
}

Result<double> RequireDistance(const LaserReading& reading, const std::string& label) {
  if (reading.status == LaserStatus::kOk && std::isfinite(reading.distance_mm))
    return reading.distance_mm;
  return MakeError(ErrorCode::kDevice, label + " (sensor " + std::to_string(reading.sensor_id) +
                                           "): " + std::string(LaserStatusName(reading.status)) +
                                           ": " + reading.detail + ".");
}

}  // namespace drillcal::devices
