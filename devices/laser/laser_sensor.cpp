#include "devices/laser/laser_sensor.h"

#include "core/common/format.h"
#include "core/common/text.h"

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
      above ? DRILLCAL_TEXT(
                  "the surface is beyond the far end of the measuring range; move the "
                  "sensor closer")
            : DRILLCAL_TEXT("the surface is nearer than the measuring range; move the sensor away");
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
  const std::string status =
      reading.status == LaserStatus::kOutOfRange
          ? Format(DRILLCAL_TEXT(" (sensor %d): out of range: "), reading.sensor_id)
      : reading.status == LaserStatus::kError
          ? Format(DRILLCAL_TEXT(" (sensor %d): error: "), reading.sensor_id)
          : Format(" (sensor %d): %s: ", reading.sensor_id, LaserStatusName(reading.status));
  return MakeError(ErrorCode::kDevice, label + status + reading.detail + ".");
}

}  // namespace drillcal::devices
