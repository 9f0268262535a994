#include "core/basedetect/acceptance.h"

#include "tests/core/basedetect/synthetic.h"

#include <catch2/catch.hpp>

using namespace drillcal;
using drillcal::testing::Measure;
using drillcal::testing::RandomPanel;

namespace {
BaseDetectionSummary Solve(double noise, const Rigid3& truth, int n = 6, double extra = 0.0,
                           double claimed_sigma = 0.01) {
  std::mt19937_64 rng(20);
  HoleList nominal = RandomPanel(rng, n, Eigen::Vector3d(500, -2000, 1200), 600);
  HoleList measured = Measure(nominal, truth, rng, noise);
  measured[0].p_mm.x() += extra;
  BaseDetectionOptions o;
  o.hole_sigma_mm = std::max(noise, claimed_sigma);
  o.targets_nominal = {nominal[0].p_mm};
  auto s = DetectBase(nominal, measured, o);
  REQUIRE(s.ok());
  return *s;
}
}  // namespace

TEST_CASE("Acceptance: green for a clean fit, amber and red as residuals grow") {
  const Rigid3 truth = RigidFromXyzAbc({12, -5, -12, -0.3, -0.05, -0.01});
  CHECK(AcceptBaseDetection(Solve(0.005, truth)).verdict == Verdict::kGreen);
  // A 0.12 mm outlier where each hole claims 0.06 mm: within the budget, amber by its residual.
  const Acceptance amber = AcceptBaseDetection(Solve(0.005, truth, 6, 0.12, 0.06));
  CHECK(amber.verdict == Verdict::kAmber);
  // The same outlier where each hole claims 0.01 mm: 12 sigma, red by the residual test.
  const Acceptance tight = AcceptBaseDetection(Solve(0.005, truth, 6, 0.12));
  CHECK(tight.verdict == Verdict::kRed);
  bool names_budget = false;
  for (const auto& r : tight.reasons)
    names_budget = names_budget || r.find("uncertainty budget") != std::string::npos;
  CHECK(names_budget);
  // ... and the hole it comes from is named by its normalised residual.
  bool names_hole = false;
  for (const auto& r : tight.reasons)
    names_hole = names_hole || r.find("hole H1 is the likely outlier") != std::string::npos;
  CHECK(names_hole);
  const Acceptance red = AcceptBaseDetection(Solve(0.005, truth, 6, 0.6));
  CHECK(red.verdict == Verdict::kRed);
  REQUIRE_FALSE(red.reasons.empty());
  CHECK(red.reasons.front().find("mm") != std::string::npos);
}

TEST_CASE("Acceptance: implausible frames are red with the reason") {
  const Acceptance far = AcceptBaseDetection(Solve(0.0, RigidFromXyzAbc({80, 0, 0, 0, 0, 0})));
  CHECK(far.verdict == Verdict::kRed);
  CHECK(far.reasons.front().find("plausible 50 mm") != std::string::npos);
  const Acceptance turned = AcceptBaseDetection(Solve(0.0, RigidFromXyzAbc({0, 0, 0, 3, 0, 0})));
  CHECK(turned.verdict == Verdict::kRed);
  bool says_turn = false;
  for (const auto& r : turned.reasons)
    says_turn = says_turn || r.find("turns the part by 3.00 deg") != std::string::npos;
  CHECK(says_turn);
}

TEST_CASE(
    "Acceptance: the plausibility gate judges the shift at the part, not at the base origin") {
  // A 1.5 deg turn (about base Z) through the panel's centre, 2.06 m from the base's Z axis: |t|
  // of C is 2 r sin(0.75 deg) = 54 mm, but no hole of the 600 mm panel moves more than
  // 0.6 * sqrt(0.5) m * 2 sin(0.75 deg) = 11.1 mm (computed here, not by the solver).
  const Eigen::Vector3d centre(500, -2000, 1200);
  const Eigen::Matrix3d r = RotationFromKukaAbc(Abc{1.5, 0, 0});
  const Rigid3 about_centre = MakeRigid(r, centre - r * centre);
  REQUIRE(about_centre.translation().norm() ==
          Approx(2 * centre.head<2>().norm() * std::sin(DegToRad(0.75))).epsilon(1e-9));
  REQUIRE(about_centre.translation().norm() > 50);
  const BaseDetectionSummary s = Solve(0.0, about_centre);
  REQUIRE(s.part_shift);
  CHECK(s.part_shift->mm < 600 * std::sqrt(0.5) * 2 * std::sin(DegToRad(0.75)) + 1.0);
  CHECK(s.part_shift->at.rfind("datum hole H", 0) == 0);
  const Acceptance a = AcceptBaseDetection(s);
  for (const auto& reason : a.reasons) CHECK(reason.find("plausible") == std::string::npos);
  // The same turn about the base origin moves the part by ~54 mm: red, and the reason names the
  // hole.
  const Acceptance far = AcceptBaseDetection(Solve(0.0, MakeRigid(r, Eigen::Vector3d::Zero())));
  CHECK(far.verdict == Verdict::kRed);
  CHECK(far.reasons.front().find("mm at datum hole H") != std::string::npos);
  // A result stored before the part shift existed is judged by |t|, and says so.
  BaseDetectionSummary old = s;
  old.part_shift.reset();
  const Acceptance legacy = AcceptBaseDetection(old);
  CHECK(legacy.verdict == Verdict::kRed);
  CHECK(legacy.reasons.front().find("at the robot-base origin") != std::string::npos);
}

TEST_CASE("Acceptance: a frame without redundancy says that its residuals prove nothing") {
  const BaseDetectionSummary three = Solve(0.0, Rigid3::Identity(), 3);
  const Acceptance a = AcceptBaseDetection(three);
  bool says = false;
  for (const auto& r : a.reasons) says |= r.find("no redundancy") != std::string::npos;
  CHECK(says);
  // Four fit holes do have redundancy: no such remark.
  const Acceptance four = AcceptBaseDetection(Solve(0.0, Rigid3::Identity(), 4));
  for (const auto& r : four.reasons) CHECK(r.find("redundancy") == std::string::npos);
}

TEST_CASE(
    "Acceptance: predicted errors at many program holes give one line naming the worst hole") {
  BaseDetectionSummary s = Solve(0.0, Rigid3::Identity(), 4);
  s.target_errors.clear();
  for (int i = 0; i < 7; ++i) {
    TargetError t;
    t.p_nominal_mm = Eigen::Vector3d(100.0 * i, 0, 0);
    t.sigma_norm_mm = 0.06 + 0.001 * (i == 4 ? 30 : i);  // hole 5 is the worst: 0.090 mm
    s.target_errors.push_back(t);
  }
  const Acceptance a = AcceptBaseDetection(s);
  CHECK(a.verdict == Verdict::kAmber);
  int lines = 0;
  std::string line;
  for (const auto& r : a.reasons) {
    if (r.find("program hole") != std::string::npos) {
      ++lines;
      line = r;
    }
  }
  CHECK(lines == 1);
  INFO(line);
  CHECK(line.find("0.090 mm") != std::string::npos);
  CHECK(line.find("program hole 5 (X 400.0") != std::string::npos);
  CHECK(line.find("7 of 7 program holes") != std::string::npos);
}
