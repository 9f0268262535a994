#pragma once

// The uncertainty budget of the measured datum holes (GUM, docs/UNCERTAINTY.md): every input of
// HoleInBase with its standard uncertainty, propagated with the model's Jacobian into the
// covariance of all measured holes together. Calibration inputs are common to all holes (their
// contributions fill the off-diagonal blocks); robot, laser and detector inputs are per hole.

#include "core/basedetect/base_detection.h"
#include "core/common/result.h"
#include "core/common/text.h"
#include "core/model/measurement_model.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace drillcal {

// ISO 9283 pose repeatability RP = mean + 3 std of the distances to the barycentre; for an
// isotropic Gaussian scatter with per-axis sigma that is (2 sqrt(2/pi) + 3 sqrt(3 - 8/pi)) sigma.
inline constexpr double kRpPerSigma = 3.616;

// What the cell declares about its robot (datasheet or acceptance test), per move.
struct RobotUncertainty {
  double repeatability_mm = 0;       // ISO 9283 RP, mm
  double orientation_sigma_deg = 0;  // 1-sigma orientation scatter about each base axis, deg
  // Absolute accuracy (a laser-tracker survey of the robot; 0 = not declared). Both vary slowly
  // over the workspace, so they are common to the holes of one part: the absolute orientation
  // error (1 sigma per base axis, deg), which the measuring lever (TCP to the hole in view) turns
  // into a position error of the measured hole; and the change of the absolute position error with
  // position (1 sigma per component of its gradient, mm per m): a field over the part
  // (CommonFieldContribution) seen at every capture's TCP and where the drill lands; the frame
  // takes up its rigid part, the program holes keep the rest.
  double abs_orientation_sigma_deg = 0;
  double abs_gradient_mm_per_m = 0;
  double PositionSigmaMm() const { return repeatability_mm / kRpPerSigma; }
};

// The nominal data's own uncertainty: the datum holes' position tolerance (+/-, taken as 2 sigma
// per axis, independent from hole to hole): the measured hole is where it was drilled, not where
// the CAD says, and the fit sees that as per-hole noise.
struct NominalUncertainty {
  double datum_hole_tolerance_mm = 0;
};

// One capture of a hole: what the head reported and how well the detector and laser did.
struct BudgetCapture {
  HoleObservation observation;
  double pixel_sigma_px = 0;  // detector: standard uncertainty of each centre coordinate, px
  double laser_sigma_mm = 0;  // the (averaged) laser reading of this capture, mm
};

// One measured hole: its first capture and any further captures of it from independent approach
// moves (repeats_per_hole > 1). The measured hole is the mean of HoleInBase over all its K
// captures. Per capture independent (random, reduced by the mean: variance / K): the detector,
// the laser reading, the robot's position and orientation repeatability. Common to the captures
// (systematic, not reduced): every calibration input, the robot's absolute accuracy and the datum
// hole's tolerance (the hole is where it was drilled, however often it is looked at).
struct BudgetHole {
  std::string id;
  HoleObservation observation;
  double pixel_sigma_px = 0;  // detector: standard uncertainty of each centre coordinate, px
  double laser_sigma_mm = 0;  // the (averaged) laser reading of this capture, mm
  std::vector<BudgetCapture> repeats;  // the further captures (empty: measured once)
  int Captures() const { return 1 + static_cast<int>(repeats.size()); }
};

// Names of the budget inputs (one spelling in the GUI, CLI, sessions and docs).
namespace budget_input {
inline constexpr const char* kDetector = DRILLCAL_TEXT("hole centre in the image (detector fit)");
inline constexpr const char* kLaserReading = DRILLCAL_TEXT("laser reading at the hole");
inline constexpr const char* kRobotPosition =
    DRILLCAL_TEXT("robot position repeatability at the hole");
inline constexpr const char* kRobotOrientation =
    DRILLCAL_TEXT("robot orientation repeatability at the hole");
inline constexpr const char* kPixelScale = DRILLCAL_TEXT("pixel scale (plate scale)");
inline constexpr const char* kSpindle = DRILLCAL_TEXT("spindle offset (position calibration)");
inline constexpr const char* kCameraRotation =
    DRILLCAL_TEXT("camera rotation (direction calibration)");
inline constexpr const char* kBeamAngle = DRILLCAL_TEXT("laser beam angle (laser calibration)");
inline constexpr const char* kLaserZero = DRILLCAL_TEXT("laser zero s_z0");
inline constexpr const char* kRobotAbsOrientation =
    DRILLCAL_TEXT("robot absolute orientation error over the measuring lever");
inline constexpr const char* kRobotAbsGradient =
    DRILLCAL_TEXT("robot absolute position error over the part (its non-rigid part)");
inline constexpr const char* kDatumTolerance =
    DRILLCAL_TEXT("datum hole position tolerance (nominal data)");
}  // namespace budget_input

// d HoleInBase / d input for one hole (3 x 1 per scalar input), by central differences with
// steps scaled to each input (truncation error below 1e-9 of the value; tests check it against
// closed-form partials). Robot pose columns are exact: position -> I, orientation about the base
// axes at the TCP -> -[R p_tool]x.
struct HoleJacobian {
  Eigen::Matrix<double, 3, 2> pixel;                             // per px
  Eigen::Vector3d laser = Eigen::Vector3d::Zero();               // per mm of reading
  Eigen::Matrix3d robot_position = Eigen::Matrix3d::Identity();  // per mm
  Eigen::Matrix3d robot_orientation = Eigen::Matrix3d::Zero();   // per rad
  Eigen::Vector3d px_per_mm = Eigen::Vector3d::Zero();           // per px/mm
  Eigen::Matrix<double, 3, 2> spindle;                           // per mm (visual x, y)
  Eigen::Vector3d camera_rotation = Eigen::Vector3d::Zero();     // per deg
  Eigen::Vector3d beam_angle = Eigen::Vector3d::Zero();          // per deg
  Eigen::Vector3d laser_zero = Eigen::Vector3d::Zero();          // per mm
};
HoleJacobian HoleInBaseJacobian(const HoleObservation& obs, const HeadCalibration& cal);

// The covariance of the measured holes (in `holes` order) as one part per budget input; inputs
// with zero uncertainty are left out. Error when a value is negative or not finite, or no hole.
Result<HoleCovariance> PropagateHoleBudget(const std::vector<BudgetHole>& holes,
                                           const HeadCalibration& cal,
                                           const RobotUncertainty& robot,
                                           const NominalUncertainty& nominal = {});

}  // namespace drillcal
