#pragma once

// Helpers shared by the procedure steps (not part of the public API).
#include "core/workflow/procedure.h"

#include <string>
#include <vector>

namespace drillcal::workflow::detail {

// Grabs one frame at the current pose and runs the hole detector on it.
Result<Capture> CaptureHere(CellIo& io, const HoleDetectorOptions& detector);

// Mean of n laser readings (each must succeed).
Result<double> ReadLaserAveraged(CellIo& io, int n);

// The robot as the cell declares it: the uncertainty budget's robot inputs.
inline RobotUncertainty DeclaredRobot(const CellConfig& cfg) {
  return {cfg.RobotRepeatabilityMm(), cfg.robot_orientation_deg, cfg.robot_abs_orientation_deg,
          cfg.robot_abs_gradient_mm_per_m};
}

// The robot's turn at the zero pose moves the surface under the laser spot along the beam by the
// lever from the TCP to the spot (the spot lies in the camera's view, so about |spindle offset|
// from the TCP) times the angle: sigma_orientation * lever (mm).
double LaserZeroTiltSigmaMm(const CellConfig& cfg, double lever_mm);

// The laser zero's standard uncertainty in the budget: the mean of the zero readings, the robot's
// position error along the approach axis at the zero pose (s_p / sin theta_z) and its turn there
// (LaserZeroTiltSigmaMm with `lever_mm`).
double LaserZeroSigmaMm(const CellConfig& cfg, const LaserZeroSummary& zero, double beam_angle_deg,
                        double lever_mm);

// Moves and prefixes a failure with what the move was for.
Status Move(CellIo& io, const XyzAbc& target, const std::string& why);

// Where a move between measuring places goes through (base_from_tool, mm/deg): up from `from`
// along its tool axis to the clearance height, the via poses (`via`, in order), above `to` at the
// clearance height (orientation changes happen up there), then down to `to`. The clearance height
// is measured from the higher of the two ends, so the move across is level (the lower end's lift
// is longer). A move that stays
// near (under `local_mm` and 1 deg) or runs along the tool axis goes straight: [to].
std::vector<XyzAbc> ClearancePath(const XyzAbc& from, const XyzAbc& to, const CellConfig& cfg,
                                  const std::vector<XyzAbc>& via, double local_mm = 30.0);

// Moves along ClearancePath from the current pose; each leg is a motion of its own with `why`.
Status MoveViaClearance(CellIo& io, const CellConfig& cfg, const XyzAbc& to, const std::string& why,
                        const std::vector<XyzAbc>& via = {});

}  // namespace drillcal::workflow::detail
