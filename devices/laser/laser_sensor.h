#pragma once
// The laser displacement sensor interface: one distance in mm with a status.

#include "devices/common/pending.h"

#include <QObject>

#include <cmath>
#include <string>

namespace drillcal::devices {

// Status of one laser reading.
enum class LaserStatus {
  kOk,          // distance_mm is a measured distance
  kOutOfRange,  // the surface is outside the measuring range (above_range tells which side)
  kError,       // the sensor reports an error or an invalid value (no light, alarm, ...)
};

// Name of a status ("out of range").
const char* LaserStatusName(LaserStatus status);

// One reading of one sensor head.
struct LaserReading {
  LaserStatus status = LaserStatus::kError;
  double distance_mm = std::nan("");  // only for kOk (mm, as configured on the amplifier)
  bool above_range = false;           // kOutOfRange: true if beyond the far end of the range
  int sensor_id = 1;                  // amplifier ID (DL-EN1/DL-RS1A IDs start at 01)
  std::string detail;                 // sentence for the operator when status != kOk

  // A valid reading.
  static LaserReading Ok(double mm, int sensor_id = 1);
  // A reading outside the measuring range.
  static LaserReading OutOfRange(bool above, int sensor_id = 1);
  // A sensor error with a sentence saying what to check.
  static LaserReading Failure(std::string detail, int sensor_id = 1);
};

// A laser displacement sensor. Communication failures are Error values (the call failed); a
// reading the sensor flags as out of range or erroneous is a LaserReading with that status.
class LaserSensor : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;
  ~LaserSensor() override = default;

  // Reads the current distance of the configured sensor head; timeout_ms -1 uses the default.
  virtual Pending<LaserReading> Read(int timeout_ms = -1) = 0;

  // Human label of the sensor ("Keyence DL-EN1 192.168.0.5:64000").
  virtual std::string label() const = 0;
};

// Turns a non-ok reading into an Error saying which sensor, what happened and what to check
// (for callers that need a distance); an ok reading yields its distance in mm.
Result<double> RequireDistance(const LaserReading& reading, const std::string& label);

}  // namespace drillcal::devices
