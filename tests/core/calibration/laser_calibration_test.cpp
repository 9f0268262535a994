#include "core/calibration/calibration.h"
#include "core/geometry/rotation.h"

#include <catch2/catch.hpp>

#include <limits>
#include <random>

using namespace drillcal;

TEST_CASE("Laser: the paper's Table 6 gives slope -1.04 and theta_z = asin(10/10.4)") {
  const std::vector<double> h = {0, 20, 30, 40, 50, 60, 70};
  const std::vector<double> s = {-60.4, -81.2, -91.6, -102, -112.4, -122.8, -133.2};
  auto r = CalibrateLaser(h, s);
  REQUIRE(r.ok());
  CHECK(r->slope == Approx(-1.04).margin(1e-12));
  CHECK(r->intercept_mm == Approx(-60.4).margin(1e-12));
  CHECK(r->beam_angle_deg == Approx(RadToDeg(std::asin(10.0 / 10.4))).margin(1e-10));
  CHECK(r->reading_sign == -1.0);
  CHECK(r->rms_mm < 1e-12);
}

TEST_CASE("Laser: least squares over all heights, stated sigma matches the scatter") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 0.01);
  const double theta = 72.0;
  const double b = 1.0 / std::sin(DegToRad(theta));
  const std::vector<double> h = {0, 10, 20, 30, 40, 50, 60, 70};
  double ss = 0, sig = 0;
  const int trials = 4000;
  for (int i = 0; i < trials; ++i) {
    std::vector<double> s;
    for (double x : h) s.push_back(-40.0 - b * x + g(rng));
    auto r = CalibrateLaser(h, s);
    REQUIRE(r.ok());
    ss += (r->beam_angle_deg - theta) * (r->beam_angle_deg - theta);
    sig += r->sigma_beam_angle_deg;
  }
  INFO("rms " << std::sqrt(ss / trials) << " stated " << sig / trials);
  CHECK(sig / trials / std::sqrt(ss / trials) == Approx(1.0).epsilon(0.15));
}

TEST_CASE("Laser: bad input is refused with a reason") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(CalibrateLaser({0}, {1}).ok());
  CHECK_FALSE(CalibrateLaser({0, 10}, {1}).ok());
  CHECK_FALSE(CalibrateLaser({0, 10}, {1, nan}).ok());
  CHECK(CalibrateLaser({5, 5, 5}, {1, 2, 3}).error().message.find("equal") != std::string::npos);
  auto shallow = CalibrateLaser({0, 10, 20}, {0, -9, -18});  // slope 0.9 < 1: impossible
  REQUIRE_FALSE(shallow.ok());
  CHECK(shallow.error().message.find("steeper than perpendicular") != std::string::npos);
  auto two = CalibrateLaser({0, 10}, {0, -10.4});
  REQUIRE(two.ok());
  CHECK(two->message.find("two gauge heights") != std::string::npos);
}

TEST_CASE("Laser zero: mean, spread and bad input") {
  auto z = ZeroLaser({-34.8, -34.7, -34.9, -34.8}, 45.0);
  REQUIRE(z.ok());
  CHECK(z->s_z0_mm == Approx(-34.8));
  CHECK(z->count == 4);
  CHECK(z->sigma_mm == Approx(std::sqrt(0.02 / 3)));
  CHECK(z->safety_height_mm == 45.0);
  CHECK_FALSE(ZeroLaser({}, 45).ok());
  CHECK_FALSE(ZeroLaser({1, std::numeric_limits<double>::infinity()}, 45).ok());
}
