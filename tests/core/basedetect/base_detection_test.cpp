#include "core/basedetect/base_detection.h"

#include "core/basedetect/hole_frames.h"
#include "tests/core/basedetect/synthetic.h"

#include <catch2/catch.hpp>

using namespace drillcal;
using drillcal::testing::Measure;
using drillcal::testing::RandomFrame;
using drillcal::testing::RandomPanel;

namespace {
double FrameError(const Rigid3& a, const Rigid3& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("All three methods recover a random frame exactly from noise-free holes") {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const Rigid3 truth = RandomFrame(rng, 20.0, 1.5);
    const HoleList nominal =
        RandomPanel(rng, 3 + trial % 6, Eigen::Vector3d(1500, -2600, 1200), 800);
    const HoleList measured = Measure(nominal, truth, rng, 0.0);
    for (BaseMethod m : {BaseMethod::kDirect, BaseMethod::kLeastSquares, BaseMethod::kTwoHole}) {
      BaseDetectionOptions o;
      o.method = m;
      auto s = DetectBase(nominal, measured, o);
      REQUIRE(s.ok());
      CHECK(FrameError(s->actual_from_nominal, truth) < 1e-9);
      CHECK(s->max_mm < 1e-8);
      CHECK(s->check_max_mm < 1e-8);
    }
  }
}

TEST_CASE("Ceres refinement without loss agrees with the closed form") {
  std::mt19937_64 rng(2);
  const HoleList nominal = RandomPanel(rng, 6, Eigen::Vector3d(200, -2600, 1600), 400);
  const Rigid3 truth = RigidFromXyzAbc({12, -5, -12, -0.3, -0.05, -0.01});
  const HoleList measured = Measure(nominal, truth, rng, 0.02);
  BaseDetectionOptions o;
  auto closed = DetectBase(nominal, measured, o);
  o.ceres_refine = true;
  auto refined = DetectBase(nominal, measured, o);
  REQUIRE(closed.ok());
  REQUIRE(refined.ok());
  CHECK(FrameError(closed->actual_from_nominal, refined->actual_from_nominal) < 1e-8);
  CHECK(refined->ceres_iterations >= 1);
}

TEST_CASE("A robust loss rejects one gross outlier that drags the closed form") {
  std::mt19937_64 rng(3);
  const HoleList nominal = RandomPanel(rng, 8, Eigen::Vector3d(800, -2000, 1000), 600);
  const Rigid3 truth = RandomFrame(rng, 10, 1);
  HoleList measured = Measure(nominal, truth, rng, 0.01);
  measured[3].p_mm += Eigen::Vector3d(2.0, -1.5, 1.0);  // a mis-detected hole
  BaseDetectionOptions o;
  auto plain = DetectBase(nominal, measured, o);
  o.ceres_refine = true;
  o.loss = RobustLoss::kCauchy;
  o.loss_scale_mm = 0.05;
  auto robust = DetectBase(nominal, measured, o);
  REQUIRE(plain.ok());
  REQUIRE(robust.ok());
  auto err_at_holes = [&](const Rigid3& c) {
    double worst = 0;
    for (const auto& h : nominal) worst = std::max(worst, (c * h.p_mm - truth * h.p_mm).norm());
    return worst;
  };
  CHECK(err_at_holes(plain->actual_from_nominal) > 0.3);
  CHECK(err_at_holes(robust->actual_from_nominal) < 0.05);
  // The outlier stands out in the residuals.
  CHECK(robust->residuals[3].norm_mm > 2.0);
}

TEST_CASE("Check holes are kept out of the fit and reported separately") {
  std::mt19937_64 rng(4);
  HoleList nominal = RandomPanel(rng, 6, Eigen::Vector3d(0, -2500, 1500), 500);
  const Rigid3 truth = RandomFrame(rng, 10, 1);
  HoleList measured = Measure(nominal, truth, rng, 0.0);
  nominal[5].role = HoleRole::kCheck;
  measured[5].p_mm += Eigen::Vector3d(0, 0, 0.5);  // a check hole that is off: must not move C
  BaseDetectionOptions o;
  auto s = DetectBase(nominal, measured, o);
  REQUIRE(s.ok());
  CHECK(FrameError(s->actual_from_nominal, truth) < 1e-9);
  REQUIRE(s->residuals.size() == 5);
  REQUIRE(s->check_residuals.size() == 1);
  CHECK(s->check_residuals[0].id == "H6");
  CHECK(s->check_residuals[0].d_mm.z() == Approx(0.5).margin(1e-9));
  CHECK(s->check_max_mm == Approx(0.5).margin(1e-9));
  CHECK(s->fit_ids.size() == 5);
}

TEST_CASE("Direct method: C = F(actual) * F(nominal)^-1 with the paper's frame axes") {
  const Eigen::Vector3d p1(0, 0, 0), p2(10, 0, 0), p3(3, 5, 0);
  auto f = ThreeHoleFrame(p1, p2, p3);
  REQUIRE(f.ok());
  CHECK((f->linear().col(0) - Eigen::Vector3d::UnitX()).norm() < 1e-15);  // x along P1->P2
  CHECK((f->linear().col(2) - Eigen::Vector3d::UnitZ()).norm() < 1e-15);  // z = plane normal
  CHECK((f->linear().col(1) - Eigen::Vector3d::UnitY()).norm() < 1e-15);  // y = z x x
  // Holes beyond the first three are check holes for the direct method.
  std::mt19937_64 rng(5);
  const HoleList nominal = RandomPanel(rng, 5, Eigen::Vector3d(100, 200, 300), 100);
  const HoleList measured = Measure(nominal, RigidFromXyzAbc({1, 2, 3, 0.5, -0.2, 0.1}), rng, 0.0);
  BaseDetectionOptions o;
  o.method = BaseMethod::kDirect;
  auto s = DetectBase(nominal, measured, o);
  REQUIRE(s.ok());
  CHECK(s->residuals.size() == 3);
  CHECK(s->check_residuals.size() == 2);
  // P1 is reproduced exactly even with noise; the frame passes through the measured P1.
  HoleList noisy = Measure(nominal, RigidFromXyzAbc({1, 2, 3, 0.5, -0.2, 0.1}), rng, 0.05);
  auto s2 = DetectBase(nominal, noisy, o);
  REQUIRE(s2.ok());
  CHECK(s2->residuals[0].norm_mm < 1e-9);
}

TEST_CASE(
    "Two-hole method: x = normal, y = P1->P2 orthogonalised, P2 off the tangent plane tolerated") {
  const Eigen::Vector3d n(0, 1, 0);
  auto f = TwoHoleFrame({0, 0, 0}, {10, 0.3, 0}, n);  // P2 slightly off the tangent plane
  REQUIRE(f.ok());
  CHECK((f->linear().col(0) - n).norm() < 1e-15);
  CHECK(std::abs(f->linear().col(1).dot(n)) < 1e-15);
  CHECK((f->linear().col(1) - Eigen::Vector3d::UnitX()).norm() < 1e-15);
  CHECK(std::abs(f->linear().determinant() - 1.0) < 1e-14);
}

TEST_CASE("Rows are matched by id, not by order") {
  std::mt19937_64 rng(6);
  const HoleList nominal = RandomPanel(rng, 5, Eigen::Vector3d(0, 0, 1000), 300);
  const Rigid3 truth = RandomFrame(rng, 5, 1);
  HoleList measured = Measure(nominal, truth, rng, 0.0);
  std::reverse(measured.begin(), measured.end());
  BaseDetectionOptions o;
  auto s = DetectBase(nominal, measured, o);
  REQUIRE(s.ok());
  CHECK(FrameError(s->actual_from_nominal, truth) < 1e-9);
}

TEST_CASE("Inter-hole distance checks compare measured and nominal independently of the fit") {
  std::mt19937_64 rng(7);
  const HoleList nominal = RandomPanel(rng, 4, Eigen::Vector3d(0, 0, 0), 200);
  HoleList measured = Measure(nominal, RandomFrame(rng, 5, 1), rng, 0.0);
  const Eigen::Vector3d away = (measured[1].p_mm - measured[0].p_mm).normalized();
  measured[1].p_mm += 0.2 * away;  // hole 2 is 0.2 mm further from hole 1 than nominal
  BaseDetectionOptions o;
  auto s = DetectBase(nominal, measured, o);
  REQUIRE(s.ok());
  REQUIRE(s->distances.size() == 6);
  CHECK(s->distances[0].id_a == "H1");
  CHECK(s->distances[0].id_b == "H2");
  CHECK(s->distances[0].diff_mm == Approx(0.2).margin(1e-9));
  CHECK(std::abs(s->distances[5].diff_mm) < 1e-9);  // H3-H4 untouched
}

TEST_CASE("Conditioning warnings: clustered far from the base origin, nearly collinear") {
  std::mt19937_64 rng(8);
  // The paper's situation: 30 mm spread, 3100 mm from the base origin.
  HoleList far = RandomPanel(rng, 3, Eigen::Vector3d(200, -2608, 1680), 30);
  BaseDetectionOptions o;
  auto s = DetectBase(far, Measure(far, RandomFrame(rng, 5, 0.3), rng, 0.0), o);
  REQUIRE(s.ok());
  bool lever = false;
  for (const auto& w : s->warnings) lever |= w.find("lever arm") != std::string::npos;
  CHECK(lever);

  HoleList line;
  for (int i = 0; i < 4; ++i) {
    Hole h;
    h.id = "L" + std::to_string(i);
    h.p_mm = Eigen::Vector3d(100.0 * i, 0.5 * (i % 2), 0);  // 1 mm wide, 300 mm long
    line.push_back(h);
  }
  auto s2 = DetectBase(line, Measure(line, RandomFrame(rng, 5, 0.3), rng, 0.0), o);
  REQUIRE(s2.ok());
  bool collinear = false;
  for (const auto& w : s2->warnings) collinear |= w.find("collinear") != std::string::npos;
  CHECK(collinear);
}
