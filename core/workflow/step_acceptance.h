#pragma once

#include "core/basedetect/acceptance.h"
#include "core/calibration/calibration.h"
#include "core/vision/plate_recognition.h"

#include <optional>
#include <string>

namespace drillcal::workflow {

// The limits of the direction and laser-zero gates. With the robot's ISO 9283 repeatability RP
// declared they follow from it (docs/UNCERTAINTY.md "Gates"); without one they are the paper's
// fixed values (0.06 mm displacement error; 0.01 / 0.05 mm zero scatter).
struct StepGates {
  // |length of a hole's image displacement - length of the robot move|, mm.
  double direction_amber_mm = 0;  // 0: no amber level (the paper has only one limit)
  double direction_red_mm = 0.06;
  // The laser zero's scatter: one reading's standard deviation, mm.
  double zero_amber_mm = 0.01, zero_red_mm = 0.05;
  std::string basis;  // where the limits come from, for the reasons
};
// The robot's per-axis scatter at a point `lever_mm` from the TCP: its position sigma
// (RP / 3.616) with its turn (1-sigma `orientation_deg` per axis) over the lever, mm.
double RobotSigmaAtLeverMm(double rp_mm, double orientation_deg, double lever_mm);

// `orientation_deg`: the robot's declared 1-sigma orientation scatter per axis; `lever_mm`: how far
// the plate holes seen in the direction step are from the TCP (the head's turn moves them by
// angle x lever). `moves`: the direction step's robot moves (one family-wise test: the limits grow
// with it). `laser_samples`: readings averaged per datum-hole laser measurement.
StepGates GatesFor(std::optional<double> declared_rp_mm, double orientation_deg, double lever_mm,
                   int moves, int laser_samples);

// Green/amber/red of each calibration step, with plain-language reasons (limits in the .cpp, each
// commented with where it comes from).
Acceptance AcceptPosition(const PlateIdentification& id, const PlateScaleSummary& scale,
                          const PositionCalibrationSummary& pos, size_t plate_holes);
Acceptance AcceptDirection(const DirectionCalibrationSummary& s, bool sighting_used,
                           const StepGates& gates = {});
Acceptance AcceptLaser(const LaserCalibrationSummary& s);
Acceptance AcceptLaserZero(const LaserZeroSummary& s, const StepGates& gates = {});

}  // namespace drillcal::workflow
