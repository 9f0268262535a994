#pragma once

#include "core/common/result.h"
#include "core/geometry/pose.h"
#include "core/physcell/pinhole_camera.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace drillcal::physcell {

// An independent, imperfect virtual cell (issue 13, item 5; docs/UNCERTAINTY.md, "The independent
// cell"). Everything here is physical: where the camera's optical centre, its axes, the laser
// emitter and its beam really are on the head, where the plate and part holes really are, how the
// robot really moves. It is written without the solver's measurement model (no pixel scale, no
// spindle offset, no beam angle, no s_z0): the truth is scored by where a drill would land.
//
// Frames: robot base; tool = the robot's TCP frame (pressure-foot tip on the spindle axis, +Z along
// the spindle towards the work); camera as PinholeCamera; plate (z along its normal, into the
// plate); workpiece (the part's CAD frame, at 20 degC).

// The measuring head, in the tool frame (mm).
struct PhysicalHead {
  PinholeCamera camera;
  Eigen::Vector3d camera_centre_mm{0, 0, -205};  // optical centre
  Eigen::Matrix3d tool_from_camera = Eigen::Matrix3d::Identity();
  Eigen::Vector3d laser_emitter_mm{0, 0, -200};  // where the beam leaves the sensor
  Eigen::Vector3d laser_beam{0, 0, 1};           // beam direction (unit)
  double laser_reference_mm = 300.0;             // beam length at which the sensor reads 0
  double laser_range_mm = 145.0;                 // +/- around the reference
  double laser_scale = 1.0;                      // reading per mm of beam length (linearity error)
  double laser_noise_mm = 0.005;                 // 1 sigma per reading
};

// The robot: repeatability (ISO 9283) and a smooth absolute-accuracy error over the workspace: the
// pose the controller reports is the commanded one; the flange lands elsewhere by a position
// error dp(p) and a turn dr(p) (about the TCP) that vary smoothly with the TCP position p (a sum
// of plane waves of about `abs_wavelength_mm`, bounded by the amplitudes).
struct PhysicalRobot {
  double repeatability_mm = 0.02;     // RP; per-axis scatter RP / 3.616
  double orientation_deg = 0.002;     // 1 sigma turn per move
  double abs_position_mm = 0.0;       // |dp| <= this anywhere
  double abs_orientation_deg = 0.0;   // |dr| <= this anywhere
  double abs_wavelength_mm = 2500.0;  // spatial scale of the error field
};

struct PlateHoleTruth {
  std::string id;
  Eigen::Vector2d nominal_mm = Eigen::Vector2d::Zero();  // plate frame, drawing
  double diameter_mm = 1.5;
};

struct PhysicalPlate {
  XyzAbc base_from_plate{1450.0, -420.0, 780.0, 0.0, 180.0, 0.0};
  std::vector<PlateHoleTruth> holes;               // camera holes
  Eigen::Vector2d spindle_hole_mm{-109.0, 185.0};  // drawing
  double spindle_hole_diameter_mm = 6.0;
  double tolerance_mm = 0.0;  // position tolerance (+/-, = 2 sigma per axis) of every hole
  double extent_mm = 80.0;    // the plate reaches this far beyond its holes (laser target)
};

struct PartHoleTruth {
  std::string id;
  Eigen::Vector3d nominal_mm = Eigen::Vector3d::Zero();  // workpiece frame, CAD at 20 degC
  Eigen::Vector3d normal{0, 0, 1};                       // into the part
};

// A smooth bending of a long part (a wing skin metres long): its surface (taken as the neutral
// surface of a thin skin, so lengths along it are kept) bent onto a circular arc along the part's
// x axis. The ends of a chord of `length_mm` centred at x = `centre_x_mm` stand `sag_mm` off the
// straight line through its middle, towards `direction_deg` (about workpiece x, from +z towards
// +y: 0 = a bow along the normal, 90 = in the part's plane); sections across x stay straight and
// turn with the arc. 0 = a rigid part.
struct PartBending {
  double sag_mm = 0.0;
  double length_mm = 3000.0;
  double direction_deg = 0.0;
  double centre_x_mm = 0.0;
};

struct PhysicalPart {
  XyzAbc nominal_base{1650.0, 250.0, 520.0, 0.0, 180.0, 0.0};        // where the program assumes it
  XyzAbc installation_error{12.0, -5.0, -12.0, -0.3, -0.05, -0.01};  // actual = nominal * error
  std::vector<PartHoleTruth> datum_holes;
  std::vector<Eigen::Vector3d> program_holes;  // workpiece frame, CAD
  double datum_hole_diameter_mm = 1.5;
  double tolerance_mm = 0.0;     // datum hole position tolerance (+/-, = 2 sigma per axis)
  double delta_t_k = 0.0;        // part temperature above 20 degC
  double alpha_per_k = 23.1e-6;  // thermal expansion (aluminium)
  PartBending bending;           // how the part really lies bent (workpiece frame)
};

struct PhysicalImaging {
  double background_grey = 185, hole_grey = 35;
  double noise_grey = 2.0;
  double blur_sigma_px = 1.0;
  double gradient = 0.10;  // light falls by this fraction across the image
  double gradient_direction_deg = 35;
  double vignetting = 0.05;
};

struct PhysicalCellConfig {
  PhysicalHead head;
  PhysicalRobot robot;
  PhysicalPlate plate;
  PhysicalPart part;
  PhysicalImaging imaging;
  // Teaching the plate pose: the operator jogs the cutter into the spindle hole with the plate at
  // this rotation in the camera's view, then lifts it by `teach_lift_mm` along the tool axis; the
  // cutter sits in the hole within `teach_sigma_mm` (1 sigma per in-plane axis).
  double plate_rotation_in_view_deg = 30.0;
  double camera_mount_deg = 90.0;  // the camera's nominal turn about the spindle (for the teach)
  double teach_lift_mm = 45.0;
  double teach_sigma_mm = 0.0;
  uint64_t seed = 1;
  Status Validate() const;
};

// The cell. Thread-safe. Device-like errors are Errors with a technician's sentence.
class PhysicalCell {
 public:
  explicit PhysicalCell(PhysicalCellConfig config);
  const PhysicalCellConfig& config() const { return config_; }

  // $POS_ACT: the commanded pose of the last move (the controller reports its own kinematics).
  XyzAbc ReportedPose() const;
  Status MoveTo(const XyzAbc& base_from_tool);
  Result<cv::Mat> GrabImage();
  Result<double> ReadLaserMm();
  void PlaceGauge(std::optional<double> height_mm);

  // The plate pose as an operator teaches it (with the robot's absolute-accuracy error at the
  // plate and the teach error): the reported pose with the cutter in the spindle hole, lifted.
  XyzAbc TaughtPlatePose() const { return taught_plate_pose_; }

  // --- Truth, for scoring only ---
  // Where the TCP physically is when the controller is commanded to `commanded` (no scatter).
  Rigid3 PhysicalFromCommanded(const XyzAbc& commanded) const;
  // The physical flange pose after the last move (with scatter).
  Rigid3 PhysicalPose() const;
  // True hole centres (robot base) of the datum and program holes: the part placed, warm, with its
  // datum holes off their CAD positions by the part's tolerance.
  std::vector<Eigen::Vector3d> TrueDatumHolesInBase() const;
  std::vector<Eigen::Vector3d> TrueProgramHolesInBase() const;
  // Where a drill lands when the robot is commanded to put the TCP at `commanded_tcp` (robot base):
  // the commanded point moved by the absolute-accuracy error there.
  Eigen::Vector3d DrillPoint(const Eigen::Vector3d& commanded_tcp) const;
  // The absolute-accuracy error at a TCP position: translation (mm) and rotation vector (rad).
  Eigen::Vector3d AbsPositionError(const Eigen::Vector3d& p) const;
  Eigen::Vector3d AbsRotationError(const Eigen::Vector3d& p) const;
  // The plate holes as made (plate frame), spindle hole last with id "S".
  const std::vector<PlateHoleTruth>& PlateHolesAsMade() const { return plate_as_made_; }

 private:
  struct Circle {
    Eigen::Vector3d centre, normal;  // robot base
    double radius_mm;
  };
  struct Wave {
    Eigen::Vector3d k;  // rad/mm
    double phase, amplitude;
  };
  std::vector<Circle> Circles() const;
  Rigid3 ActualPartFromWorkpiece() const;
  static double Field(const std::vector<Wave>& w, const Eigen::Vector3d& p);
  // A point of the straight part (workpiece frame) where the bent part has it, and the turn of
  // its neighbourhood (for the surface normal).
  Eigen::Vector3d Bent(const Eigen::Vector3d& p) const;
  Eigen::Matrix3d BentTurn(const Eigen::Vector3d& p) const;

  PhysicalCellConfig config_;
  std::vector<PlateHoleTruth> plate_as_made_;
  std::vector<Eigen::Vector3d> datum_as_made_;  // workpiece frame, warm, bent, with tolerance
  std::vector<Eigen::Vector3d> datum_normal_;   // their surface normals (workpiece, bent)
  std::vector<Wave> abs_pos_[3], abs_rot_[3];
  XyzAbc taught_plate_pose_;
  mutable std::mutex mu_;
  XyzAbc reported_;
  Rigid3 physical_ = Rigid3::Identity();
  std::optional<double> gauge_mm_;
  std::mt19937_64 rng_;
  uint64_t frames_ = 0;
};

}  // namespace drillcal::physcell
