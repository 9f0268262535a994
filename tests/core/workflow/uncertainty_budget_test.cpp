// The uncertainty budget in the whole procedure on the virtual cell: step 4's frames are solved
// with the budget's covariance, and a change of one budget input moves the predicted error and the
// verdict as the budget's own table says it will.
#include "core/basedetect/acceptance.h"
#include "core/sim/virtual_cell.h"
#include "core/uncertainty/hole_budget.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;

TEST_CASE(
    "Budget in step 4: a 3x declared robot repeatability moves the predicted error and the "
    "verdict as the budget table says") {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.robot_repeatability_mm = 0.08;
  vc.noise.robot_orientation_deg = 0.005;
  vc.noise.laser_noise_mm = 0.02;
  vc.noise.seed = 4242;
  sim::VirtualCell cell(vc);
  CellConfig cfg = CellConfigForVirtualCell(cell);
  SimCellIo io(cell);
  auto run = RunWholeProcedure(io, cfg);
  REQUIRE(run.ok());
  BaseStepResult base = run->base;
  CHECK(base.budget_note.empty());
  REQUIRE(base.head.uncertainty.Known());
  const BaseDetectionSummary& s = base.frames.at(BaseMethod::kLeastSquares);
  REQUIRE(base.options.at(BaseMethod::kLeastSquares).hole_covariance);
  REQUIRE(s.budget_target >= 0);
  REQUIRE(s.residual_test);
  CHECK(s.residual_test->dof == 3 * static_cast<int>(s.fit_ids.size()) - 6);
  double share = 0, robot_share = 0;
  for (const auto& b : s.budget) {
    share += b.share;
    if (b.input == budget_input::kRobotPosition) robot_share = b.share;
  }
  CHECK(share == Approx(1.0).epsilon(1e-9));
  REQUIRE(robot_share > 0.05);
  for (const auto& h : base.holes) {
    CHECK(h.detected.sigma_px > 0);
    CHECK(h.laser_sigma_mm > 0);
  }

  // The same measurements re-solved with the robot declared 3x less repeatable: only the
  // per-hole robot line grows (x9 in variance), so u^2 grows by 8 x its share.
  const TargetError before = s.target_errors.at(static_cast<size_t>(s.budget_target));
  CellConfig worse = cfg;
  worse.robot_repeatability_mm = 3 * cfg.RobotRepeatabilityMm();
  const double expected = before.sigma_norm_mm * std::sqrt(1 + 8 * robot_share);
  // Limits between the two predictions: the budget says the target gate turns amber.
  worse.limits.target_sigma_green_mm = 0.5 * (before.sigma_norm_mm + expected);
  worse.limits.target_sigma_red_mm = 10 * expected;
  BaseStepResult again = base;
  SolveAllMethods(worse, &again);
  const BaseDetectionSummary& s3 = again.frames.at(BaseMethod::kLeastSquares);
  const TargetError after = s3.target_errors.at(static_cast<size_t>(s.budget_target));
  CHECK(after.sigma_norm_mm == Approx(expected).epsilon(1e-6));
  CHECK(s3.actual_from_nominal.isApprox(s.actual_from_nominal, 1e-12));  // same frame
  const Acceptance a_before = AcceptBaseDetection(s, worse.limits);
  const Acceptance a_after = again.acceptance.at(BaseMethod::kLeastSquares);
  auto names_target = [](const Acceptance& a) {
    for (const auto& r : a.reasons)
      if (r.find("predicted error") != std::string::npos) return true;
    return false;
  };
  CHECK(!names_target(a_before));
  CHECK(names_target(a_after));
  CHECK(a_after.verdict != Verdict::kGreen);
}

TEST_CASE("Budget in step 4: a declared datum hole tolerance is one more per-hole line") {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = 4243;
  sim::VirtualCell cell(vc);
  CellConfig cfg = CellConfigForVirtualCell(cell);
  SimCellIo io(cell);
  auto run = RunWholeProcedure(io, cfg);
  REQUIRE(run.ok());
  const BaseDetectionSummary& s = run->base.frames.at(BaseMethod::kLeastSquares);
  for (const auto& b : s.budget) CHECK(b.input != std::string(budget_input::kDatumTolerance));

  CellConfig toleranced = cfg;
  toleranced.datum_hole_tolerance_mm = 0.1;  // +/-0.1 mm: 0.05 mm per axis
  BaseStepResult again = run->base;
  SolveAllMethods(toleranced, &again);
  const auto& cov = *again.options.at(BaseMethod::kLeastSquares).hole_covariance;
  const CovarianceContribution* tol = nullptr;
  for (const auto& c : cov.parts)
    if (c.input == budget_input::kDatumTolerance) tol = &c;
  REQUIRE(tol);
  CHECK_FALSE(tol->common);
  CHECK(tol->mm2.isApprox(
      Eigen::MatrixXd::Identity(tol->mm2.rows(), tol->mm2.cols()) * (0.05 * 0.05), 1e-12));
  CHECK(tol->source.find("0.1") != std::string::npos);
  const BaseDetectionSummary& s2 = again.frames.at(BaseMethod::kLeastSquares);
  double share = 0;
  for (const auto& b : s2.budget)
    if (b.input == budget_input::kDatumTolerance) share = b.share;
  // 0.05 mm per axis is larger than the whole ideal-cell budget at a hole: it dominates.
  CHECK(share > 0.5);
  const size_t k = static_cast<size_t>(s.budget_target);
  CHECK(s2.target_errors.at(k).sigma_norm_mm > s.target_errors.at(k).sigma_norm_mm);
}
