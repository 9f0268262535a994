#pragma once

#include "core/common/result.h"
#include "core/geometry/pose.h"

#include <Eigen/Core>

#include <optional>
#include <string>

namespace drillcal {

// Which axis of the robot's tool frame points along the spindle towards the workpiece. KUKA's
// default tool direction ($TOOL_DIRECTION) is #X; many drilling cells define the TCP with +Z.
enum class ToolApproachAxis { kZ, kX };

// "z" / "x", and back.
const char* ToolApproachAxisName(ToolApproachAxis a);
std::optional<ToolApproachAxis> ParseToolApproachAxis(const std::string& name);

// Rotation tool_from_head. The head frame has +Z along the approach axis; for kX its axes are
// (x, y, z)_head = (y, z, x)_tool (a cyclic, right-handed permutation); for kZ it is the tool
// frame.
Eigen::Matrix3d ToolFromHeadRotation(ToolApproachAxis a);

// Standard uncertainties (1 sigma) of a calibrated head's parameters; the same for every hole
// measured with it, so they correlate the holes (docs/UNCERTAINTY.md). Zero = not known.
struct HeadUncertainty {
  double px_per_mm = 0;   // pixel scale, px/mm
  double spindle_mm = 0;  // spindle_in_visual_mm, per visual axis (isotropic in the plane), mm
  double camera_rotation_deg = 0;   // theta
  double laser_beam_angle_deg = 0;  // theta_z
  double laser_zero_mm = 0;         // s_z0, reading units (mm)
  // The part of laser_zero_mm that is the robot's turn at the zero pose times the lever from the
  // TCP to the laser spot (mm; 0 in calibrations stored before 2026-12-24, whose s_z0 sigma has no
  // such term: a head check adds it for them).
  double laser_zero_tilt_mm = 0;
  double laser_reading_mm = 0;  // one laser reading (its noise)
  // True when any value is set (a calibration stored before the budget existed has none).
  bool Known() const;
};

// Calibrated parameters of the measuring head (see docs/MODEL.md for every frame and sign).
// Tool frame: the robot's TCP (pressure-foot tip on the spindle axis). Head frame: the tool frame
// turned so that +Z points along the spindle towards the workpiece. Visual frame: origin on the
// camera's optical axis (image centre), x/y as image columns/rows, in mm at the working standoff.
struct HeadCalibration {
  ToolApproachAxis approach_axis = ToolApproachAxis::kZ;  // tool axis along the spindle
  double px_per_mm = 50.0;                                // pixel scale at the safety height
  Eigen::Vector2d image_centre_px{799.5, 599.5};          // visual-frame origin, px
  Eigen::Vector2d spindle_in_visual_mm{0, 0};  // spindle axis in visual coordinates (eq. 1)
  double camera_mount_deg = 90.0;              // nominal visual-frame rotation about head +Z
  double camera_rotation_deg = 0.0;            // calibrated correction theta
  double laser_beam_angle_deg = 90.0;          // theta_z, beam vs pressure-foot plane
  double laser_reading_sign = -1.0;            // d(reading)/d(surface approach) sign, from the fit
  double laser_zero_mm = 0.0;                  // s_z0: reading at the safety height
  double safety_height_mm = 0.0;               // TCP-to-surface distance at s_z0, along tool +Z
  double camera_standoff_mm = 0.0;             // optical centre to surface at the safety height;
                                               // > 0 corrects the scale for depth, 0 = telecentric
  HeadUncertainty uncertainty;                 // of the values above, from the calibration steps
  // Checks the fields (finite, positive scale, beam angle in (0, 90]).
  Status Validate() const;
};

// A raw observation of one hole: what the camera, laser and robot report.
struct HoleObservation {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // hole centre, px (OpenCV convention)
  double laser_mm = 0;                              // laser reading, mm
  XyzAbc base_from_tool;                            // robot TCP pose at capture, mm/deg
};

// Surface distance along the approach axis (head +Z) from the TCP implied by a laser reading (mm).
double SurfaceDepthMm(double laser_mm, const HeadCalibration& cal);

// Hole centre in head coordinates (mm) from its pixel position and the laser reading.
Eigen::Vector3d HoleInHead(const Eigen::Vector2d& pixel, double laser_mm,
                           const HeadCalibration& cal);

// Hole centre in tool coordinates (mm): ToolFromHeadRotation * HoleInHead(...).
Eigen::Vector3d HoleInTool(const Eigen::Vector2d& pixel, double laser_mm,
                           const HeadCalibration& cal);

// Hole centre in robot base coordinates (mm): base_from_tool * HoleInTool(...).
Eigen::Vector3d HoleInBase(const HoleObservation& obs, const HeadCalibration& cal);

// The inverse (for synthetic data and the virtual cell): pixel and laser reading the head reports
// for a hole at p_in_base on a surface perpendicular to the approach axis, with the robot at
// base_from_tool.
struct PredictedObservation {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double laser_mm = 0;
};
PredictedObservation PredictObservation(const Eigen::Vector3d& p_in_base,
                                        const Rigid3& base_from_tool, const HeadCalibration& cal);

// Rotation of visual vectors into the head XY plane: Rz(camera_mount_deg + camera_rotation_deg).
Eigen::Matrix2d HeadFromVisualRotation(const HeadCalibration& cal);

// A robot move expressed in the head frame of the first pose (mm).
Eigen::Vector3d MoveInHead(const XyzAbc& before, const XyzAbc& after, ToolApproachAxis axis);
// The head's turn between two poses: rotation vector (deg, head axes of the first pose) of
// head_before_from_head_after.
Eigen::Vector3d TurnInHeadDeg(const XyzAbc& before, const XyzAbc& after, ToolApproachAxis axis);

}  // namespace drillcal
