// core/physcell against truth that is not drillcal's: OpenCV's projectPoints for the camera, plain
// geometry for the laser ray, the robot's error field and the rendered holes.
#include "core/geometry/rotation.h"
#include "core/physcell/physical_cell.h"

#include <catch2/catch.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <random>

using namespace drillcal;
using namespace drillcal::physcell;
using Catch::Matchers::WithinAbs;

namespace {

PinholeCamera DistortedCamera() {
  PinholeCamera c;
  c.fx = 12527.5;
  c.fy = 12510.0;
  c.cx = 801.3;
  c.cy = 597.8;
  c.k1 = -0.45;
  c.k2 = 0.8;
  c.k3 = -2.0;
  c.p1 = 1.5e-4;
  c.p2 = -1.0e-4;
  c.tau_x_deg = 0.3;
  c.tau_y_deg = -0.2;
  return c;
}

// A small cell: a plate at 300 mm below a straight-down camera, one datum part far away.
PhysicalCellConfig SmallCell() {
  PhysicalCellConfig c;
  c.head.camera.fx = c.head.camera.fy = 50.0 * 250.0;
  c.head.camera.cx = 799.5;
  c.head.camera.cy = 599.5;
  c.head.camera_centre_mm = {0, 0, 45.0 - 250.0};
  c.head.laser_emitter_mm = {10, 0, -200};
  c.head.laser_beam = Eigen::Vector3d(0, 0, 1);
  c.head.laser_reference_mm = 400.0;
  c.head.laser_noise_mm = 0;
  c.robot.repeatability_mm = 0;
  c.robot.orientation_deg = 0;
  c.plate.base_from_plate = {1000, 0, 500, 0, 180, 0};
  c.plate.holes = {{"P1", {0, 0}, 1.5}, {"P2", {-10, 0}, 1.5}};
  c.plate.spindle_hole_mm = {60, 0};  // out of the camera's view at the test poses
  c.part.datum_holes = {
      {"D1", {0, 0, 0}, {0, 0, 1}}, {"D2", {600, 0, 0}, {0, 0, 1}}, {"D3", {0, 400, 0}, {0, 0, 1}}};
  c.part.program_holes = {{300, 200, 0}};
  c.imaging.noise_grey = 0;
  c.imaging.blur_sigma_px = 0;
  c.imaging.gradient = 0;
  c.imaging.vignetting = 0;
  c.plate_rotation_in_view_deg = 0;
  c.camera_mount_deg = 0;
  c.teach_lift_mm = 45.0;
  return c;
}

}  // namespace

TEST_CASE("the pinhole camera projects as OpenCV's projectPoints (distortion, tilted sensor)") {
  const PinholeCamera c = DistortedCamera();
  const cv::Matx33d k(c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
  // OpenCV's order: k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4 tau_x tau_y (radians).
  std::vector<double> dist = {c.k1,
                              c.k2,
                              c.p1,
                              c.p2,
                              c.k3,
                              0,
                              0,
                              0,
                              0,
                              0,
                              0,
                              0,
                              DegToRad(c.tau_x_deg),
                              DegToRad(c.tau_y_deg)};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<cv::Point3d> pts;
  for (int i = 0; i < 200; ++i) pts.emplace_back(20 * u(rng), 15 * u(rng), 250 + 40 * u(rng));
  std::vector<cv::Point2d> cv_px;
  cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, dist, cv_px);
  double worst = 0, corner_shift = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto px = c.Project({pts[i].x, pts[i].y, pts[i].z});
    REQUIRE(px);
    worst = std::max(worst, std::hypot(px->x() - cv_px[i].x, px->y() - cv_px[i].y));
  }
  CHECK(worst < 1e-6);
  // The lens is a real one: a few pixels of distortion towards the image corner.
  PinholeCamera ideal = c;
  ideal.k1 = ideal.k2 = ideal.k3 = ideal.p1 = ideal.p2 = ideal.tau_x_deg = ideal.tau_y_deg = 0;
  const Eigen::Vector3d corner(800.0 / c.fx * 250, 600.0 / c.fy * 250, 250);
  corner_shift = (*c.Project(corner) - *ideal.Project(corner)).norm();
  CHECK(corner_shift > 2.0);
  CHECK(corner_shift < 20.0);
}

TEST_CASE("the pinhole camera's Ray inverts Project") {
  const PinholeCamera c = DistortedCamera();
  for (double u : {0.0, 400.0, 801.3, 1599.0}) {
    for (double v : {0.0, 597.8, 1199.0}) {
      const Eigen::Vector3d r = c.Ray({u, v});
      CHECK_THAT(r.norm(), WithinAbs(1.0, 1e-12));
      const auto back = c.Project(300.0 * r);
      REQUIRE(back);
      CHECK((*back - Eigen::Vector2d(u, v)).norm() < 1e-8);
    }
  }
  CHECK_FALSE(c.Project({1, 1, -5}));  // behind the lens
}

TEST_CASE("the robot's absolute-accuracy error is bounded and smooth, zero when not set") {
  PhysicalCellConfig cfg = SmallCell();
  cfg.robot.abs_position_mm = 0.5;
  cfg.robot.abs_orientation_deg = 0.02;
  cfg.robot.abs_wavelength_mm = 2500;
  const PhysicalCell cell(cfg);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2500, 2500);
  double largest = 0, steepest = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), 0.4 * u(rng));
    const Eigen::Vector3d e = cell.AbsPositionError(p);
    largest = std::max(largest, e.norm());
    CHECK(RadToDeg(cell.AbsRotationError(p).norm()) <= 0.02 + 1e-12);
    const Eigen::Vector3d step(1.0, -0.5, 0.7);  // 1.3 mm
    steepest = std::max(steepest, (cell.AbsPositionError(p + step) - e).norm() / step.norm());
  }
  CHECK(largest <= 0.5 + 1e-12);
  CHECK(largest > 0.15);  // it is there
  // Plane waves of wavelength >= 0.7 * 2500 mm: the gradient stays below 2 pi A / (0.7 lambda).
  CHECK(steepest < 2 * kPi * 0.5 / (0.7 * 2500));
  const PhysicalCell exact(SmallCell());
  CHECK(exact.AbsPositionError({1234, -567, 890}).norm() == 0.0);
  CHECK(exact.DrillPoint({1, 2, 3}) == Eigen::Vector3d(1, 2, 3));
}

TEST_CASE("the physical cell's teach puts the physical cutter in the spindle hole") {
  PhysicalCellConfig cfg = SmallCell();
  cfg.robot.abs_position_mm = 0.5;
  cfg.robot.abs_orientation_deg = 0.02;
  const PhysicalCell cell(cfg);
  // The taught pose lowered by the lift along its tool axis, where the robot physically goes.
  Rigid3 taught = RigidFromXyzAbc(cell.TaughtPlatePose());
  taught.translation() += 45.0 * taught.linear().col(2);
  const Rigid3 phys = cell.PhysicalFromCommanded(XyzAbcFromRigid(taught));
  const Rigid3 plate = RigidFromXyzAbc(cfg.plate.base_from_plate);
  const Eigen::Vector3d hole = plate * Eigen::Vector3d(60, 0, 0);
  CHECK((phys.translation() - hole).norm() < 1e-6);
  // The reported pose is not the physical one: it absorbs the robot's error at the plate.
  CHECK((taught.translation() - hole).norm() > 1e-3);
}

TEST_CASE("the laser reads the beam length to the surface minus its reference") {
  PhysicalCellConfig cfg = SmallCell();
  PhysicalCell cell(cfg);
  // Tool straight down over the plate (tool +Z = base -Z), 245 mm above the surface: the
  // emitter 200 mm behind the TCP along the beam, so the beam is 445 mm long to the surface.
  const XyzAbc pose{1000, 0, 500 + 245, 0, 180, 0};
  REQUIRE(cell.MoveTo(pose));
  auto r = cell.ReadLaserMm();
  REQUIRE(r);
  CHECK_THAT(*r, WithinAbs(445.0 - 400.0, 1e-9));
  // A gauge block of 20 mm under the beam shortens it by 20 mm.
  cell.PlaceGauge(20.0);
  auto g = cell.ReadLaserMm();
  REQUIRE(g);
  CHECK_THAT(*g, WithinAbs(*r - 20.0, 1e-9));
  // Out of range and no surface are errors a technician can act on.
  REQUIRE(cell.MoveTo({1000, 0, 500 + 700, 0, 180, 0}));
  auto far = cell.ReadLaserMm();
  REQUIRE_FALSE(far);
  CHECK(far.error().message.find("out of the measuring range") != std::string::npos);
  REQUIRE(cell.MoveTo({1000, 0, 500 + 245, 0, 0, 0}));  // looking up
  auto none = cell.ReadLaserMm();
  REQUIRE_FALSE(none);
  CHECK(none.error().message.find("no surface") != std::string::npos);
}

TEST_CASE("a rendered hole's dark centroid lies where the camera projects its centre") {
  PhysicalCellConfig cfg = SmallCell();
  cfg.head.camera.k1 = -0.45;
  cfg.head.camera.k2 = 0.8;
  PhysicalCell cell(cfg);
  const XyzAbc pose{1000, 0, 500 + 45, 0, 180, 0};  // TCP 45 mm above the plate's P1
  REQUIRE(cell.MoveTo(pose));
  auto img = cell.GrabImage();
  REQUIRE(img);
  REQUIRE(img->type() == CV_8UC1);
  // Where the camera sees the plate's P1: the physical camera pose, the plate point.
  const Rigid3 base_from_camera =
      cell.PhysicalPose() * MakeRigid(cfg.head.tool_from_camera, cfg.head.camera_centre_mm);
  const Rigid3 plate = RigidFromXyzAbc(cfg.plate.base_from_plate);
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, std::pair{-10.0, 0.0}}) {
    const auto px =
        cfg.head.camera.Project(base_from_camera.inverse() * (plate * Eigen::Vector3d(x, y, 0)));
    REQUIRE(px);
    // The centroid of darkness in a window around it (OpenCV moments, not drillcal's detector).
    const int r = 60;
    const cv::Rect box(static_cast<int>(px->x()) - r, static_cast<int>(px->y()) - r, 2 * r, 2 * r);
    REQUIRE((box & cv::Rect(0, 0, img->cols, img->rows)) == box);
    cv::Mat dark;
    (*img)(box).convertTo(dark, CV_64F, -1.0, 185.0);
    const cv::Moments m = cv::moments(dark);
    const Eigen::Vector2d c(box.x + m.m10 / m.m00, box.y + m.m01 / m.m00);
    CHECK((c - *px).norm() < 0.05);
    // Its area is the hole's: pi (0.75 mm)^2 at 50 px/mm, in grey levels of 150.
    CHECK_THAT(m.m00 / 150.0, WithinAbs(kPi * 37.5 * 37.5, 0.02 * kPi * 37.5 * 37.5));
  }
}

TEST_CASE("the part's holes are placed, warm and toleranced as configured") {
  PhysicalCellConfig cfg = SmallCell();
  cfg.part.delta_t_k = 10.0;
  cfg.part.alpha_per_k = 23.1e-6;
  const PhysicalCell cold_exact(SmallCell());
  const PhysicalCell warm(cfg);
  const auto a = cold_exact.TrueProgramHolesInBase()[0], b = warm.TrueProgramHolesInBase()[0];
  // (300, 200) mm from the part's origin grows by 231 ppm.
  CHECK_THAT((b - a).norm(), WithinAbs(std::hypot(300.0, 200.0) * 231e-6, 1e-9));
  cfg.part.delta_t_k = 0;
  cfg.part.tolerance_mm = 0.05;
  const PhysicalCell made(cfg);
  const auto d0 = cold_exact.TrueDatumHolesInBase(), d1 = made.TrueDatumHolesInBase();
  double worst = 0;
  for (size_t i = 0; i < d0.size(); ++i) worst = std::max(worst, (d1[i] - d0[i]).norm());
  CHECK(worst > 1e-4);
  CHECK(worst < 0.2);
}

TEST_CASE("the physical cell refuses a configuration it cannot be") {
  PhysicalCellConfig cfg = SmallCell();
  cfg.head.laser_beam = {0, 0, 2};
  CHECK_FALSE(cfg.Validate());
  cfg = SmallCell();
  cfg.head.camera.k1 = std::nan("");
  CHECK_FALSE(cfg.Validate());
  cfg = SmallCell();
  cfg.part.datum_holes.pop_back();
  CHECK_FALSE(cfg.Validate());
  CHECK(SmallCell().Validate());
}
