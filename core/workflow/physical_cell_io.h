#pragma once

#include "core/physcell/physical_cell.h"
#include "core/sim/virtual_cell_config.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/cell_io.h"

namespace drillcal::workflow {

// CellIo straight on an independent physical cell (core/physcell) in the same process: for the
// Monte-Carlo bench and the end-to-end tests that must not share the solver's equations.
class PhysicalCellIo : public CellIo {
 public:
  explicit PhysicalCellIo(physcell::PhysicalCell& cell) : cell_(cell) {}
  Result<XyzAbc> ReadPose() override { return cell_.ReportedPose(); }
  Status MoveTo(const XyzAbc& target, const std::string&) override { return cell_.MoveTo(target); }
  Result<cv::Mat> GrabImage() override { return cell_.GrabImage(); }
  Result<double> ReadLaserMm() override { return cell_.ReadLaserMm(); }
  Status AskOperator(const OperatorRequest& request) override;

 private:
  physcell::PhysicalCell& cell_;
};

// The imperfections of a real cell that the scene (the nominal cell) does not have. All zero: a
// perfect pinhole head on a perfect robot, parts made to drawing.
struct PhysicalEffects {
  double k1 = 0, k2 = 0, k3 = 0, p1 = 0, p2 = 0;  // lens distortion (normalised coordinates)
  double sensor_tilt_x_deg = 0, sensor_tilt_y_deg = 0;
  double optical_axis_tilt_deg = 0;      // the optical axis against the spindle axis
  double optical_axis_tilt_dir_deg = 0;  // the tilt's direction in the head plane
  double plate_tolerance_mm = 0;         // +/- per hole (2 sigma per axis)
  double part_tolerance_mm = 0;          // +/- per datum hole (2 sigma per axis)
  double delta_t_k = 0;                  // part temperature above 20 degC
  double alpha_per_k = 23.1e-6;          // aluminium
  double abs_position_mm = 0;            // robot absolute accuracy, bound of |dp|
  double abs_orientation_deg = 0;        // bound of the turn
  double abs_wavelength_mm = 2500;
  double teach_sigma_mm = 0;      // the plate pose's teach error, 1 sigma per axis
  double laser_scale = 1.0;       // reading per mm of beam length
  physcell::PartBending bending;  // the part bent along its length (none: rigid)
};

// The scene's head, plate, part and robot described physically (where the optical centre, the
// camera's axes, the laser emitter and its beam are in the tool frame), plus `effects`. The scene
// needs a perspective lens (camera_standoff_mm > 0) and a +Z approach axis.
Result<physcell::PhysicalCellConfig> PhysicalCellConfigFromScene(
    const sim::VirtualCellConfig& scene, const PhysicalEffects& effects);

// What the software knows of a cell built from `scene`: the nominal plate, part and head, the
// declared robot, and the taught plate pose (from the cell: an operator teaches it on the real
// robot). The virtual cell's configuration is this with its own taught pose.
CellConfig CellConfigForScene(const sim::VirtualCellConfig& scene, const XyzAbc& taught_plate_pose);

// What a technician declares in the cell file about these effects, as a real cell knows them: the
// part's temperature (measured on the part) with its material's expansion coefficient, and the
// drawing's datum hole tolerance. The lens, the robot's absolute accuracy and the teach error are
// not declared (docs/UNCERTAINTY.md, "The independent cell", says what drillcal does about each).
void DeclareEffects(const PhysicalEffects& effects, CellConfig* config);

// A laser-tracker survey of the cell's robot, as an integrator makes one at commissioning: the
// absolute orientation error and the gradient of the absolute position error, each as the rms of
// its components over a grid (n per axis) spanning the plate pose and the part's holes plus
// `margin_mm`. Written into the configuration's robot_abs_* budget inputs.
void DeclareAbsoluteAccuracySurvey(const physcell::PhysicalCell& cell, CellConfig* config,
                                   double margin_mm = 300.0, int n = 6);

}  // namespace drillcal::workflow
