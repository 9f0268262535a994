#include "core/model/measurement_model.h"

#include <catch2/catch.hpp>

#include <random>

using namespace drillcal;

namespace {
HeadCalibration PaperLike() {
  HeadCalibration c;
  c.px_per_mm = 50.11;
  c.image_centre_px = {799.5, 599.5};
  c.spindle_in_visual_mm = {-186.58, 106.18};
  c.camera_mount_deg = 90;
  c.camera_rotation_deg = 0.3;
  c.laser_beam_angle_deg = 74.0546;
  c.laser_reading_sign = -1;
  c.laser_zero_mm = -34.8;
  c.safety_height_mm = 45;
  return c;
}
}  // namespace

TEST_CASE("Model sign conventions on hand-checked cases") {
  HeadCalibration c = PaperLike();
  c.camera_rotation_deg = 0;
  c.spindle_in_visual_mm = {0, 0};
  // At s = s_z0 the surface is at the safety height; the image centre is on the spindle axis.
  CHECK((HoleInTool(c.image_centre_px, c.laser_zero_mm, c) - Eigen::Vector3d(0, 0, 45)).norm() <
        1e-12);
  // A hole 1 mm to the image right is 1 mm along tool +Y (visual X = tool +Y, paper 2.2).
  const Eigen::Vector3d right =
      HoleInTool(c.image_centre_px + Eigen::Vector2d(50.11, 0), c.laser_zero_mm, c);
  CHECK((right - Eigen::Vector3d(0, 1, 45)).norm() < 1e-12);
  // A hole 1 mm to the image bottom is 1 mm along tool -X (visual Y = tool -X).
  const Eigen::Vector3d down =
      HoleInTool(c.image_centre_px + Eigen::Vector2d(0, 50.11), c.laser_zero_mm, c);
  CHECK((down - Eigen::Vector3d(-1, 0, 45)).norm() < 1e-12);
  // Table 6: a 10 mm gauge (surface 10 mm closer) lowers the reading by 10.4 mm.
  const double closer = SurfaceDepthMm(c.laser_zero_mm - 10.4, c);
  CHECK(closer == Approx(45.0 - 10.4 * std::sin(DegToRad(74.0546))).margin(1e-12));
  CHECK(closer == Approx(35.0).margin(1e-4));
}

TEST_CASE("Model round trip: predict what the head reports, recover the hole (random cells)") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 5000; ++i) {
    HeadCalibration c;
    c.px_per_mm = 40 + 20 * (u(rng) + 1);
    c.image_centre_px = {800 + 5 * u(rng), 600 + 5 * u(rng)};
    c.spindle_in_visual_mm = {200 * u(rng), 200 * u(rng)};
    c.camera_mount_deg = 180 * u(rng);
    c.camera_rotation_deg = 3 * u(rng);
    c.laser_beam_angle_deg = 60 + 30 * (u(rng) + 1) / 2;
    c.laser_reading_sign = u(rng) > 0 ? 1 : -1;
    c.laser_zero_mm = -35 + 5 * u(rng);
    c.safety_height_mm = 45 + 5 * u(rng);
    c.camera_standoff_mm = (i % 2) ? 0.0 : 250 + 50 * u(rng);
    c.approach_axis = (i % 3 == 0) ? ToolApproachAxis::kX : ToolApproachAxis::kZ;
    REQUIRE(c.Validate().ok());
    const XyzAbc pose{1000 * u(rng), 1000 * u(rng), 1000 * u(rng),
                      180 * u(rng),  89 * u(rng),   180 * u(rng)};
    const Rigid3 base_from_tool = RigidFromXyzAbc(pose);
    // A hole near the spindle axis at about the safety height.
    const Eigen::Vector3d p_head(5 * u(rng), 5 * u(rng), c.safety_height_mm + 3 * u(rng));
    const Eigen::Vector3d p_base =
        base_from_tool * (ToolFromHeadRotation(c.approach_axis) * p_head);
    const PredictedObservation obs = PredictObservation(p_base, base_from_tool, c);
    const Eigen::Vector3d back = HoleInBase({obs.pixel, obs.laser_mm, pose}, c);
    CHECK((back - p_base).norm() < 1e-8);
  }
}

TEST_CASE("Model: KUKA's tool direction #X puts the spindle along tool +X") {
  HeadCalibration c = PaperLike();
  c.approach_axis = ToolApproachAxis::kX;
  c.camera_rotation_deg = 0;
  c.spindle_in_visual_mm = {0, 0};
  CHECK((HoleInTool(c.image_centre_px, c.laser_zero_mm, c) - Eigen::Vector3d(45, 0, 0)).norm() <
        1e-12);
  // Image right = head +Y (mount 90) = tool +Z for the #X head.
  const Eigen::Vector3d right =
      HoleInTool(c.image_centre_px + Eigen::Vector2d(50.11, 0), c.laser_zero_mm, c);
  CHECK((right - Eigen::Vector3d(45, 0, 1)).norm() < 1e-12);
  CHECK(ToolFromHeadRotation(ToolApproachAxis::kX).determinant() == Approx(1.0));
  // A robot move along tool +Z is a move along head +Y for the #X head.
  const Eigen::Vector3d d =
      MoveInHead({0, 0, 0, 0, 0, 0}, {0, 0, 5, 0, 0, 0}, ToolApproachAxis::kX);
  CHECK((d - Eigen::Vector3d(0, 5, 0)).norm() < 1e-12);
}

TEST_CASE("Model: perspective scale correction changes the lateral position with depth") {
  HeadCalibration c = PaperLike();
  c.spindle_in_visual_mm = {0, 0};
  c.camera_rotation_deg = 0;
  c.camera_standoff_mm = 200;
  const Eigen::Vector2d px =
      c.image_centre_px + Eigen::Vector2d(50.11 * 2, 0);  // 2 mm at the safety height
  const double reading_2mm_further =
      c.laser_zero_mm - 2.0 / (c.laser_reading_sign * std::sin(DegToRad(c.laser_beam_angle_deg)));
  const Eigen::Vector3d p = HoleInTool(px, reading_2mm_further, c);
  CHECK(p.z() == Approx(47.0).margin(1e-9));
  CHECK(p.y() == Approx(2.0 * 202.0 / 200.0).margin(1e-9));
}

TEST_CASE("Head calibration validation") {
  HeadCalibration c = PaperLike();
  CHECK(c.Validate().ok());
  c.px_per_mm = 0;
  CHECK_FALSE(c.Validate().ok());
  c = PaperLike();
  c.laser_beam_angle_deg = 95;
  CHECK_FALSE(c.Validate().ok());
  c = PaperLike();
  c.laser_reading_sign = 0.5;
  CHECK_FALSE(c.Validate().ok());
  c = PaperLike();
  c.spindle_in_visual_mm.x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(c.Validate().ok());
}
