#include "core/workflow/procedure.h"

#include <catch2/catch.hpp>

#include <random>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {
// Six fit holes over a 600 mm panel, measured with 0.005 mm noise; hole `bad` off by `extra_mm`.
BaseStepResult SixHoles(CellConfig* cfg, int bad, double extra_mm) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 0.005);
  cfg->datum_holes.clear();
  cfg->program_holes = {{1300, 400, 520}};
  BaseStepResult r;
  const Rigid3 truth = RigidFromXyzAbc({0.8, -0.4, 0.2, 0.05, -0.02, 0.01});
  for (int i = 0; i < 6; ++i) {
    Hole h;
    h.id = "H" + std::to_string(i + 1);
    h.p_mm = Eigen::Vector3d(1000 + 120 * i, 250 + (i % 2) * 400, 520 + 3 * (i % 3));
    cfg->datum_holes.push_back(h);
    DatumMeasurement d;
    d.id = h.id;
    d.p_base = truth * h.p_mm + Eigen::Vector3d(g(rng), g(rng), g(rng));
    if (i == bad) d.p_base.y() += extra_mm;
    r.holes.push_back(d);
  }
  return r;
}
}  // namespace

TEST_CASE("Step 4 fits five or more holes robustly and names the outlier") {
  CellConfig cfg;
  BaseStepResult r = SixHoles(&cfg, 2, 0.3);
  SolveAllMethods(cfg, &r);
  const BaseDetectionOptions& o = r.options.at(BaseMethod::kLeastSquares);
  CHECK(o.ceres_refine);
  CHECK(o.loss == RobustLoss::kHuber);
  CHECK(o.loss_scale_mm == Approx(3 * std::sqrt(3.0) * cfg.hole_sigma_mm));
  const BaseDetectionSummary& robust = r.frames.at(BaseMethod::kLeastSquares);
  // The plain least-squares fit of the same holes, for comparison.
  BaseDetectionOptions plain = o;
  plain.ceres_refine = false;
  plain.loss = RobustLoss::kNone;
  HoleList measured;
  for (const auto& d : r.holes) {
    Hole h;
    h.id = d.id;
    h.p_mm = d.p_base;
    measured.push_back(h);
  }
  auto ls = DetectBase(cfg.datum_holes, measured, plain);
  REQUIRE(ls.ok());
  // The good holes fit better when the outlier weighs linearly.
  double good_robust = 0, good_plain = 0;
  for (size_t i = 0; i < robust.residuals.size(); ++i) {
    if (robust.residuals[i].id == "H3") continue;
    good_robust += robust.residuals[i].norm_mm;
    good_plain += ls->residuals[i].norm_mm;
  }
  CHECK(good_robust < good_plain);
  const Acceptance& a = r.acceptance.at(BaseMethod::kLeastSquares);
  bool named = false;
  for (const auto& reason : a.reasons)
    named = named || reason.find("hole H3 is the likely outlier") != std::string::npos;
  CHECK(named);
  CHECK(a.verdict != Verdict::kGreen);

  // Without the outlier: the same robust fit, no hole named.
  BaseStepResult clean = SixHoles(&cfg, -1, 0);
  SolveAllMethods(cfg, &clean);
  for (const auto& reason : clean.acceptance.at(BaseMethod::kLeastSquares).reasons)
    CHECK(reason.find("likely outlier") == std::string::npos);

  // Four fit holes: plain least squares.
  BaseStepResult four = SixHoles(&cfg, -1, 0);
  four.holes.resize(4);
  cfg.datum_holes.resize(4);
  SolveAllMethods(cfg, &four);
  CHECK(four.options.at(BaseMethod::kLeastSquares).loss == RobustLoss::kNone);
}
