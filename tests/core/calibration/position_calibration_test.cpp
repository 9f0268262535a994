#include "core/calibration/calibration.h"
#include "core/geometry/rotation.h"

#include <catch2/catch.hpp>

#include <random>

using namespace drillcal;

namespace {
PixelHoles View(const PlateDefinition& plate, double s, double rot_deg,
                const Eigen::Vector2d& plate_origin_visual, const Eigen::Vector2d& centre,
                double noise_px, std::mt19937_64& rng, Eigen::Vector2d* spindle) {
  std::normal_distribution<double> g(0, 1);
  const double a = DegToRad(rot_deg);
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  PixelHoles out;
  for (const auto& h : plate.holes) {
    out[h.id] = PixelFromVisual(plate_origin_visual + r * h.p_mm, centre, s) +
                noise_px * Eigen::Vector2d(g(rng), g(rng));
  }
  *spindle = plate_origin_visual + r * plate.spindle_hole_mm;
  return out;
}
}  // namespace

TEST_CASE(
    "Position calibration recovers the spindle hole in visual coordinates, equation 1 agrees") {
  std::mt19937_64 rng(3);
  PositionCalibrationOptions o;
  o.plate = PaperFiveHolePlate();
  o.px_per_mm = 50.11;
  o.image_centre_px = {799.5, 599.5};
  for (double rot : {0.0, 29.8, -60.0, 170.0}) {
    Eigen::Vector2d truth;
    const PixelHoles px =
        View(o.plate, 50.11, rot, {1.45, -0.11}, o.image_centre_px, 0.0, rng, &truth);
    auto s = CalibratePosition(px, o);
    REQUIRE(s.ok());
    CHECK((s->spindle_in_visual_mm - truth).norm() < 1e-9);
    CHECK((s->equation1_mm - truth).norm() < 1e-9);
    CHECK(WrapDeg180(s->plate_rotation_deg - rot) == Approx(0).margin(1e-9));
  }
}

TEST_CASE(
    "Position calibration: the stated spindle uncertainty matches the scatter (rotation lever "
    "arm)") {
  std::mt19937_64 rng(4);
  PositionCalibrationOptions o;
  o.plate = PaperFiveHolePlate();
  o.px_per_mm = 50.0;
  const int trials = 4000;
  double ss = 0, sig = 0, eq1ss = 0;
  for (int i = 0; i < trials; ++i) {
    Eigen::Vector2d truth;
    const PixelHoles px =
        View(o.plate, 50.0, 30.0, {0.5, 0.2}, o.image_centre_px, 0.1, rng, &truth);
    auto s = CalibratePosition(px, o);
    REQUIRE(s.ok());
    ss += (s->spindle_in_visual_mm - truth).squaredNorm();
    eq1ss += (s->equation1_mm - truth).squaredNorm();
    sig += s->sigma_spindle_mm;
  }
  const double rms = std::sqrt(ss / trials);
  INFO("radial rms " << rms << " mean stated " << sig / trials << " equation-1 rms "
                     << std::sqrt(eq1ss / trials));
  CHECK(sig / trials / rms == Approx(1.0).epsilon(0.15));
  // Using all five holes beats equation 1's three.
  CHECK(rms < std::sqrt(eq1ss / trials));
}

TEST_CASE("Position calibration: bad input") {
  PositionCalibrationOptions o;
  o.plate = PaperFiveHolePlate();
  CHECK(CalibratePosition({{"P1", {0, 0}}, {"P2", {1, 1}}}, o).error().code ==
        ErrorCode::kInvalidArgument);  // no scale
  o.px_per_mm = 50;
  CHECK(CalibratePosition({{"P1", {0, 0}}}, o).error().code == ErrorCode::kNotFound);
  CHECK(CalibratePosition({{"X", {0, 0}}, {"Y", {1, 1}}}, o).error().code == ErrorCode::kNotFound);
  auto two = CalibratePosition({{"P1", {800, 600}}, {"P5", {1300, 600}}}, o);
  REQUIRE(two.ok());
  CHECK(two->message.find("from 2 holes") != std::string::npos);
  CHECK(two->sigma_spindle_mm ==
        Approx(0).margin(1e-9));  // the only redundancy (their distance) fits exactly
}
