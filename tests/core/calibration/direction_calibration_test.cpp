#include "core/calibration/calibration.h"
#include "core/geometry/rotation.h"

#include <catch2/catch.hpp>

#include <random>

using namespace drillcal;

namespace {
// Simulates a move of the robot by d_tool with the camera rotated by theta from its mount.
DirectionMove Simulate(const Eigen::Vector2d& d_tool, double theta_deg, double mount_deg, double s,
                       double noise_px, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  const double a = DegToRad(mount_deg + theta_deg);
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  DirectionMove m;
  m.move_in_tool_mm = d_tool;
  const Eigen::Vector2d dv = -(r.transpose() * d_tool);
  int k = 0;
  for (const Eigen::Vector2d base :
       {Eigen::Vector2d(947, 700), Eigen::Vector2d(470, 686), Eigen::Vector2d(959, 224)}) {
    const std::string id = "P" + std::to_string(++k);
    m.before[id] = base + noise_px * Eigen::Vector2d(g(rng), g(rng));
    m.after[id] = base + s * dv + noise_px * Eigen::Vector2d(g(rng), g(rng));
  }
  return m;
}
}  // namespace

TEST_CASE("Direction calibration recovers the camera rotation exactly from noise-free moves") {
  std::mt19937_64 rng(5);
  DirectionCalibrationOptions o;
  o.px_per_mm = 47.741;
  for (double theta : {-2.0, -0.3, 0.0, 0.66, 5.0}) {
    const std::vector<DirectionMove> moves = {Simulate({4.493, 0}, theta, 90, o.px_per_mm, 0, rng),
                                              Simulate({0, 11.5}, theta, 90, o.px_per_mm, 0, rng)};
    auto s = CalibrateDirection(moves, o);
    REQUIRE(s.ok());
    CHECK(s->camera_rotation_deg == Approx(theta).margin(1e-10));
    CHECK(s->scale_ratio == Approx(1.0).margin(1e-12));
    CHECK(s->rms_mm < 1e-10);
  }
}

TEST_CASE("Direction calibration: the paper's sign convention (move along -Y tool)") {
  // Paper 2.2: moving L along tool -Y puts the hole at (x0 + L cos(theta), y0 - L sin(theta)).
  const double theta = DegToRad(3.0), L = 10.0, s = 50.0;
  DirectionMove m;
  m.move_in_tool_mm = {0, -L};
  m.before["P"] = {800, 600};
  m.after["P"] =
      Eigen::Vector2d(800, 600) + s * Eigen::Vector2d(L * std::cos(theta), -L * std::sin(theta));
  DirectionCalibrationOptions o;
  o.px_per_mm = s;
  auto r = CalibrateDirection({m}, o);
  REQUIRE(r.ok());
  CHECK(r->camera_rotation_deg == Approx(3.0).margin(1e-10));
}

TEST_CASE(
    "Direction calibration: stated sigma matches the scatter, scale error shows in scale_ratio") {
  std::mt19937_64 rng(6);
  DirectionCalibrationOptions o;
  o.px_per_mm = 50.0;
  double ss = 0, sig = 0;
  const int trials = 3000;
  for (int i = 0; i < trials; ++i) {
    auto s = CalibrateDirection(
        {Simulate({5, 0}, 0.4, 90, 50.0, 0.1, rng), Simulate({0, 10}, 0.4, 90, 50.0, 0.1, rng)}, o);
    REQUIRE(s.ok());
    ss += (s->camera_rotation_deg - 0.4) * (s->camera_rotation_deg - 0.4);
    sig += s->sigma_rotation_deg;
  }
  INFO("rms " << std::sqrt(ss / trials) << " stated " << sig / trials);
  CHECK(sig / trials / std::sqrt(ss / trials) == Approx(1.0).epsilon(0.2));
  auto scaled = CalibrateDirection({Simulate({5, 0}, 0.0, 90, 51.0, 0.0, rng)}, o);
  REQUIRE(scaled.ok());
  CHECK(scaled->scale_ratio == Approx(51.0 / 50.0).epsilon(1e-12));
}

TEST_CASE("Direction calibration: bad input") {
  DirectionCalibrationOptions o;
  CHECK_FALSE(CalibrateDirection({}, o).ok());  // no scale
  o.px_per_mm = 50;
  CHECK(CalibrateDirection({}, o).error().message.find("at least one") != std::string::npos);
  DirectionMove tiny;
  tiny.move_in_tool_mm = {0.01, 0};
  tiny.before["P1"] = {0, 0};
  tiny.after["P1"] = {0, 0};
  CHECK(CalibrateDirection({tiny}, o).error().message.find("shorter") != std::string::npos);
  DirectionMove nohole;
  nohole.move_in_tool_mm = {5, 0};
  nohole.before["P1"] = {0, 0};
  nohole.after["P2"] = {0, 0};
  CHECK(CalibrateDirection({nohole}, o).error().code == ErrorCode::kNotFound);
}

TEST_CASE("MoveInTool expresses a base move in the tool frame of the first pose") {
  const XyzAbc before{100, 200, 300, 90, 0, 0};  // tool X = base Y
  const XyzAbc after{100, 205, 300, 90, 0, 0};
  const Eigen::Vector3d d = MoveInTool(before, after);
  CHECK((d - Eigen::Vector3d(5, 0, 0)).norm() < 1e-12);
}
