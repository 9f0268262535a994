#include "core/calibration/calibration.h"
#include "core/geometry/rotation.h"

#include <catch2/catch.hpp>

#include <limits>
#include <random>

using namespace drillcal;

namespace {
// Pixel positions of the plate holes for a known scale, rotation and offset, plus noise.
PixelHoles Project(const PlateDefinition& plate, double s, double rot_deg,
                   const Eigen::Vector2d& origin_px, double noise_px, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  const double a = DegToRad(rot_deg);
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  PixelHoles out;
  for (const auto& h : plate.holes)
    out[h.id] = origin_px + s * r * h.p_mm + noise_px * Eigen::Vector2d(g(rng), g(rng));
  return out;
}
}  // namespace

TEST_CASE("Plate scale: exact without noise, at any rotation") {
  std::mt19937_64 rng(1);
  PlateScaleOptions o;
  o.plate = PaperFiveHolePlate();
  for (double rot : {0.0, 29.7, -135.0, 181.0}) {
    auto s = CalibratePlateScale(Project(o.plate, 50.11, rot, {800, 600}, 0.0, rng), o);
    REQUIRE(s.ok());
    CHECK(s->px_per_mm == Approx(50.11).epsilon(1e-12));
    CHECK(s->pairs.size() == 10);
    CHECK(s->rms_px < 1e-9);
  }
}

TEST_CASE("Plate scale: the stated uncertainty matches the spread over repeated images") {
  std::mt19937_64 rng(2);
  PlateScaleOptions o;
  o.plate = PaperFiveHolePlate();
  const int trials = 4000;
  double sum = 0, sum2 = 0, sig = 0;
  for (int i = 0; i < trials; ++i) {
    auto s = CalibratePlateScale(Project(o.plate, 47.7, 10.0, {812, 590}, 0.05, rng), o);
    REQUIRE(s.ok());
    sum += s->px_per_mm;
    sum2 += s->px_per_mm * s->px_per_mm;
    sig += s->sigma_px_per_mm;
  }
  const double mean = sum / trials;
  const double spread = std::sqrt(sum2 / trials - mean * mean);
  CHECK(mean == Approx(47.7).epsilon(1e-4));
  INFO("spread " << spread << " mean stated sigma " << sig / trials);
  CHECK(sig / trials / spread == Approx(1.0).epsilon(0.1));
}

TEST_CASE("Plate scale: pairs with the first hole only (the paper's d12..d15)") {
  PlateScaleOptions o;
  o.plate = PaperFiveHolePlate();
  o.all_pairs = false;
  // Table 1 of the paper.
  PixelHoles t1 = {{"P1", {872.5, 594.5}},
                   {"P2", {437.25, 344.5}},
                   {"P3", {1120.5, 158.25}},
                   {"P4", {623.5, 1028.5}},
                   {"P5", {1307.25, 842}}};
  auto s = CalibratePlateScale(t1, o);
  REQUIRE(s.ok());
  CHECK(s->pairs.size() == 4);
  // 50.10935: the mean of |P1 Pk| / 10 mm, computed without drillcal's code by
  // tests/core/paper/independent_values.py.
  CHECK(s->px_per_mm == Approx(50.10935).margin(2e-4));
}

TEST_CASE("Plate scale: bad input") {
  PlateScaleOptions o;
  o.plate = PaperFiveHolePlate();
  CHECK(CalibratePlateScale({}, o).error().code == ErrorCode::kNotFound);
  CHECK(CalibratePlateScale({{"P1", {1, 1}}}, o).error().code == ErrorCode::kNotFound);
  PixelHoles nan = {{"P1", {1, 1}}, {"P2", {std::numeric_limits<double>::quiet_NaN(), 1}}};
  CHECK(CalibratePlateScale(nan, o).error().code == ErrorCode::kInvalidArgument);
  PixelHoles same = {{"P1", {1, 1}}, {"P2", {1, 1}}};
  CHECK(CalibratePlateScale(same, o).error().code == ErrorCode::kDegenerateGeometry);
  auto single = CalibratePlateScale({{"P1", {0, 0}}, {"P5", {501.1, 0}}}, o);
  REQUIRE(single.ok());
  CHECK(single->sigma_px_per_mm == 0.0);
  CHECK(single->message.find("two holes") != std::string::npos);
  PlateScaleOptions bad = o;
  bad.plate.holes[1].id = "P1";
  CHECK_FALSE(CalibratePlateScale({}, bad).ok());
}
