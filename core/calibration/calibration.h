#pragma once

#include "core/calibration/plate.h"
#include "core/common/result.h"
#include "core/geometry/pose.h"

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

namespace drillcal {

// Detected hole centres of one image, by plate hole id, in pixels (OpenCV convention).
using PixelHoles = std::map<std::string, Eigen::Vector2d>;

// ---------------------------------------------------------------------------------------------
// Plate scale (px/mm) from one plate image.
struct PlateScaleOptions {
  PlateDefinition plate;
  bool all_pairs =
      true;  // true: every hole pair; false: only pairs with the first hole (the paper)
  Status Validate() const;
};
struct PairResidual {
  std::string id_a, id_b;
  double nominal_mm = 0, measured_px = 0, residual_px = 0;  // residual = measured - scale * nominal
};
struct PlateScaleSummary {
  double px_per_mm = 0;        // least-squares scale over the pairs
  double sigma_px_per_mm = 0;  // standard uncertainty (from the pair residual spread)
  std::vector<PairResidual> pairs;
  double rms_px = 0;
  std::string message;
};
// Least squares s = sum(d_px * D_mm) / sum(D_mm^2) over hole pairs.
Result<PlateScaleSummary> CalibratePlateScale(const PixelHoles& holes,
                                              const PlateScaleOptions& options);

// ---------------------------------------------------------------------------------------------
// Visual coordinates: x_v = (u - cu) / s, y_v = (v - cv) / s, mm, origin at the image centre
// (paper Table 2). Pixel -> visual and back.
Eigen::Vector2d VisualFromPixel(const Eigen::Vector2d& px, const Eigen::Vector2d& centre_px,
                                double px_per_mm);
Eigen::Vector2d PixelFromVisual(const Eigen::Vector2d& v_mm, const Eigen::Vector2d& centre_px,
                                double px_per_mm);

// Position calibration: spindle centre hole in visual coordinates (equation 1, generalised).
struct PositionCalibrationOptions {
  PlateDefinition plate;
  Eigen::Vector2d image_centre_px{799.5, 599.5};  // origin of the visual frame, px
  double px_per_mm = 0;                           // > 0: scale from the plate-scale step
  Status Validate() const;
};
struct PositionCalibrationSummary {
  Eigen::Vector2d spindle_in_visual_mm = Eigen::Vector2d::Zero();  // least-squares (all holes)
  Eigen::Vector2d equation1_mm =
      Eigen::Vector2d::Zero();    // the paper's equation 1 (P1, P4, P2 only)
  double sigma_spindle_mm = 0;    // 1-sigma radial uncertainty of the spindle position
  double plate_rotation_deg = 0;  // rotation of the plate frame in the visual frame
  std::map<std::string, Eigen::Vector2d> hole_residuals_mm;  // fitted - measured, visual mm
  double rms_mm = 0;
  std::string message;
};
// Fits the plate frame to the visual hole positions (2D rotation + translation, known scale) and
// maps the spindle hole into the visual frame. Needs >= 2 identified holes.
Result<PositionCalibrationSummary> CalibratePosition(const PixelHoles& holes,
                                                     const PositionCalibrationOptions& options);

// ---------------------------------------------------------------------------------------------
// Direction calibration: rotation theta of the visual frame about head +Z (the approach axis,
// right-hand rule; equal to the paper's "positive clockwise" angle seen in the image).
// Mount: head_from_visual = Rz(mount + theta); see core/model/measurement_model.h.
struct DirectionMove {
  Eigen::Vector2d move_in_tool_mm =
      Eigen::Vector2d::Zero();  // robot move in the head XY plane, mm (MoveInHead)
  // The head's turn over the move as the robot reports it: rotation vector (deg) of
  // head_before_from_head_after, in head axes. A turn about head Z of 0.01 deg moves a hole
  // 215 mm from the spindle axis by 0.04 mm: it is part of the move the image sees.
  Eigen::Vector3d turn_in_head_deg = Eigen::Vector3d::Zero();
  PixelHoles before, after;  // hole centres, px
};
struct DirectionCalibrationOptions {
  double px_per_mm = 0;            // pixel scale at the plate (> 0)
  double camera_mount_deg = 90.0;  // nominal rotation of the visual frame in the tool XY plane;
                                   // 90: visual X = tool +Y, visual Y = tool -X (paper 2.2)
  // Where the holes are relative to the spindle axis, for moves that turn the head: the image
  // centre (px), the spindle in visual coordinates (position calibration, mm) and the plate
  // surface's depth along head +Z (the safety height, mm). Unused when no move turns.
  Eigen::Vector2d image_centre_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d spindle_in_visual_mm = Eigen::Vector2d::Zero();
  double surface_depth_mm = 0;
  // The robot's declared scatter per pose (0: not known): its position sigma per axis (ISO 9283
  // RP / 3.616, mm) and its turn about the TCP per axis (deg). Every hole of one move shares that
  // move's error (two poses: before and after), so the angle's uncertainty cannot fall below what
  // this scatter gives per move. The turn's effect is taken at each hole's own place relative to
  // the TCP and along its residual's direction (a turn about head Z moves a hole 215 mm from the
  // spindle axis sideways, a tilt moves it by the safety height): for the long sighting move that
  // is sqrt((s^2 + 2 h^2) / (2 (s^2 + h^2))) ~ 0.72 of a lever-length bound, which over-stated the
  // rotation's sigma by 20-30 % in the Monte-Carlo runs. Sessions stored before
  // robot_orientation_sigma_deg existed carry the turn inside robot_sigma_mm (as a lever bound).
  double robot_sigma_mm = 0;
  double robot_orientation_sigma_deg = 0;
  Status Validate() const;
};
struct DirectionResidual {
  int move_index = 0;
  std::string id;
  Eigen::Vector2d measured_mm = Eigen::Vector2d::Zero();  // hole displacement, visual mm
  Eigen::Vector2d residual_mm = Eigen::Vector2d::Zero();  // measured - predicted
  double length_error_mm = 0;                             // |measured| - |move|
};
struct DirectionCalibrationSummary {
  double camera_rotation_deg = 0;  // theta
  double sigma_rotation_deg = 0;
  double scale_ratio = 1;  // |measured displacement| / |robot move| (pixel-scale check)
  std::vector<DirectionResidual> residuals;
  double rms_mm = 0, max_length_error_mm = 0;
  // The components of sigma_rotation_deg's variance per perpendicular residual (mm): within a
  // move (detection, per hole) and between moves (robot, shared by a move's holes).
  double sigma_within_mm = 0, sigma_move_mm = 0;
  // What the robot's declared scatter alone gives for sigma_rotation_deg (0: none given): the
  // floor the camera rotation cannot beat with these moves.
  double sigma_rotation_robot_deg = 0;
  std::string message;
};
// Least squares over every hole of every move.
Result<DirectionCalibrationSummary> CalibrateDirection(const std::vector<DirectionMove>& moves,
                                                       const DirectionCalibrationOptions& options);
// Robot move expressed in the tool frame of the first pose: R_before^T * (t_after - t_before).
Eigen::Vector3d MoveInTool(const XyzAbc& before, const XyzAbc& after);

// ---------------------------------------------------------------------------------------------
// Laser beam angle from gauge heights (equation 2 generalised to a least-squares slope).
struct LaserCalibrationOptions {
  double min_abs_slope =
      1.0;  // |reading/height| below 1 is physically impossible (beam steeper than normal)
  Status Validate() const;
};
struct LaserCalibrationSummary {
  double slope = 0;         // reading change per mm of gauge height (paper: -1.04)
  double intercept_mm = 0;  // reading at gauge height 0
  double beam_angle_deg =
      0;  // theta_z = asin(1/|slope|), angle between beam and pressure-foot plane
  double sigma_beam_angle_deg = 0;
  double reading_sign = -1;  // sign of d(reading)/d(height): -1 reading falls as the surface nears
  std::vector<double> residuals_mm;
  double rms_mm = 0;
  std::string message;
};
Result<LaserCalibrationSummary> CalibrateLaser(const std::vector<double>& gauge_heights_mm,
                                               const std::vector<double>& readings_mm,
                                               const LaserCalibrationOptions& options = {});

// Laser zero s_z0: the reading with the pressure-foot tip at the programmed safety height.
struct LaserZeroSummary {
  double s_z0_mm = 0;        // mean of the readings
  double sigma_mm = 0;       // standard deviation of one reading
  double sigma_mean_mm = 0;  // standard uncertainty of the mean
  int count = 0;
  double safety_height_mm = 0;  // TCP-to-surface distance at which it was taken
};
Result<LaserZeroSummary> ZeroLaser(const std::vector<double>& readings_mm, double safety_height_mm);

}  // namespace drillcal
