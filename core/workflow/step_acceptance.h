#pragma once

#include "core/basedetect/acceptance.h"
#include "core/calibration/calibration.h"
#include "core/vision/plate_recognition.h"

namespace drillcal::workflow {

// Green/amber/red of each calibration step, with plain-language reasons (limits in the .cpp, each
// commented with where it comes from).
Acceptance AcceptPosition(const PlateIdentification& id, const PlateScaleSummary& scale,
                          const PositionCalibrationSummary& pos, size_t plate_holes);
Acceptance AcceptDirection(const DirectionCalibrationSummary& s, bool sighting_used);
Acceptance AcceptLaser(const LaserCalibrationSummary& s);
Acceptance AcceptLaserZero(const LaserZeroSummary& s);

}  // namespace drillcal::workflow
