// bench_plan: does the measurement plan predicted before step 4 (PredictBasePlan: holes used,
// captures per hole) hold what actually happens? Runs the whole procedure on the KR 500-like
// virtual cell over many seeds, every datum hole captured --max-repeats times from independent
// approach moves, then solves least squares for every plan from the same captures (the first K of
// each hole's, the plan's fit holes) and compares, per plan: the predicted worst-hole 99 % radius
// and the predicted probability that every program hole is within the tolerance, with the actual
// share of seeds whose largest program-hole error is within it and the coverage of the predicted
// radii. docs/UNCERTAINTY.md, "Plan for the tolerance".
//
//   build/bin/bench_plan [--seeds N] [--first-seed S] [--max-repeats K] [--tolerance MM]
//                        [--holes 4|6]
//                        [--check-plan K,FITS,MIN_COVERAGE_R99]  (exit 1 when that plan's 99 %
//                        radius holds fewer of the worst program holes than MIN, or its u is
//                        more than 10 % off the measured run's; a loose test)
#include "core/basedetect/base_detection.h"
#include "core/sim/virtual_cell.h"
#include "core/uncertainty/measurement_plan.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"

#include "bench/bench_scenes.h"
#include "bench/bench_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace drillcal::bench {
namespace {

struct Plan {
  int repeats = 1;
  int fit_holes = 3;  // the first n datum holes are fit holes, the rest check holes
  // Per seed.
  std::vector<double> pred_u, pred_r99, pred_joint, run_u, max_err;
  int within_tol = 0, worst_in_r99 = 0, holes = 0, in_run_r95 = 0, in_pred_r99 = 0, failed = 0;
  std::string Name() const {
    char b[64];
    std::snprintf(b, sizeof(b), "K=%d, %d fit", repeats, fit_holes);
    return b;
  }
};

workflow::CellConfig WithFitHoles(workflow::CellConfig c, int n) {
  for (size_t i = 0; i < c.datum_holes.size(); ++i)
    c.datum_holes[i].role = static_cast<int>(i) < n ? HoleRole::kFit : HoleRole::kCheck;
  return c;
}

// The step-4 result as a plan with `repeats` captures per hole would have measured it: the first
// `repeats` captures of each hole (every capture is an independent approach).
workflow::BaseStepResult FirstCaptures(workflow::BaseStepResult b, int repeats) {
  for (auto& d : b.holes) {
    d.repeats.resize(std::min(d.repeats.size(), static_cast<size_t>(repeats - 1)));
    d.p_base = workflow::DatumHoleInBase(d, b.head);
  }
  return b;
}

int Run(int argc, char** argv) {
  int seeds = 200, max_repeats = 4, holes = 6;
  uint64_t first = 1000;
  double tolerance = 0.1;
  int check_k = 0, check_fit = 0;
  double check_min = 0;
  std::string check_plan;
  CLI::App app{"The measurement plan's predicted error at the program holes against Monte Carlo",
               "bench_plan"};
  app.add_option("--seeds", seeds, "seeds to run");
  app.add_option("--first-seed", first, "first seed");
  app.add_option("--max-repeats", max_repeats, "captures per hole up to");
  app.add_option("--tolerance", tolerance, "program-hole tolerance, mm");
  app.add_option("--holes", holes, "datum holes (4 or 6)");
  app.add_option("--check-plan", check_plan,
                 "K,FITS,MIN: exit 1 unless that plan keeps MIN of the seeds within tolerance");
  if (auto code = ParseBenchArgs(app, argc, argv)) return *code;
  if (!check_plan.empty() &&
      std::sscanf(check_plan.c_str(), "%d,%d,%lf", &check_k, &check_fit, &check_min) != 3) {
    std::fprintf(stderr, "bench_plan: --check-plan wants K,FITS,MIN (e.g. 2,4,0.9)\n");
    return 2;
  }
  if (seeds < 1 || max_repeats < 1 || max_repeats > workflow::kMaxRepeatsPerHole ||
      !(tolerance > 0) || (holes != 4 && holes != 6)) {
    std::fprintf(stderr,
                 "bench_plan: bad arguments (seeds >= 1, max-repeats 1..%d, "
                 "tolerance > 0, holes 4 or 6)\n",
                 workflow::kMaxRepeatsPerHole);
    return 2;
  }
  sim::VirtualCellConfig scene = Kr500Scene();
  if (holes == 6) {
    // Two more datum holes at the middle of the long edges (check holes in the cell file; a plan
    // may make them fit holes).
    for (const auto& [id, x, y] : {std::tuple<const char*, double, double>{"P5", 300, 0},
                                   std::tuple<const char*, double, double>{"P6", 300, 400}}) {
      Hole h;
      h.id = id;
      h.p_mm = {x, y, 0};
      h.normal = Eigen::Vector3d(0, 0, 1);
      h.role = HoleRole::kCheck;
      scene.datum_holes.push_back(h);
    }
  }
  std::vector<Plan> plans;
  for (int fit : holes == 6 ? std::vector<int>{3, 4, 6} : std::vector<int>{3, 4})
    for (int k = 1; k <= max_repeats; ++k) {
      Plan p;
      p.repeats = k;
      p.fit_holes = fit;
      plans.push_back(p);
    }

  for (int s = 0; s < seeds; ++s) {
    sim::VirtualCellConfig vc = scene;
    vc.noise.seed = first + static_cast<uint64_t>(s);
    sim::VirtualCell cell(vc);
    workflow::CellConfig cfg = workflow::CellConfigForVirtualCell(cell);
    cfg.repeats_per_hole = max_repeats;
    cfg.program_hole_tolerance_mm = tolerance;
    workflow::SimCellIo io(cell);
    auto run = workflow::RunWholeProcedure(io, cfg);
    if (!run) {
      std::fprintf(stderr, "bench_plan: seed %llu: %s\n",
                   static_cast<unsigned long long>(vc.noise.seed), run.error().message.c_str());
      for (Plan& p : plans) ++p.failed;
      continue;
    }
    const Rigid3 truth = cell.TrueActualFromNominal();
    if (s == 0) {
      // What the plan's error is made of (first seed): the budget at the worst program hole.
      for (int k : {1, max_repeats}) {
        auto pred = workflow::PredictBasePlan(WithFitHoles(cfg, 4), run->head, k);
        if (!pred) continue;
        std::printf(
            "budget of the plan K=%d, 4 fit holes (seed %llu), worst program hole: u %.4f "
            "mm, r99 %.4f mm, reduced by repeats %.1f %% of the variance\n",
            k, static_cast<unsigned long long>(vc.noise.seed), pred->worst_sigma_norm_mm,
            pred->worst_radius99_mm, 100 * pred->random_share);
        for (const BudgetLine& l : pred->budget)
          if (l.share >= 0.005)
            std::printf("  %5.1f %%  %.4f mm  %s%s\n", 100 * l.share, l.sigma_norm_mm,
                        l.input.c_str(), ReducedByRepeats(l.input) ? " (random: / sqrt K)" : "");
      }
    }
    for (Plan& p : plans) {
      const workflow::CellConfig pc = WithFitHoles(cfg, p.fit_holes);
      auto pred = workflow::PredictBasePlan(pc, run->head, p.repeats);
      workflow::BaseStepResult b = FirstCaptures(run->base, p.repeats);
      workflow::SolveAllMethods(pc, &b);
      auto f = b.frames.find(BaseMethod::kLeastSquares);
      if (!pred || f == b.frames.end() ||
          f->second.target_errors.size() != pc.program_holes.size()) {
        ++p.failed;
        continue;
      }
      p.pred_u.push_back(pred->worst_sigma_norm_mm);
      p.pred_r99.push_back(pred->worst_radius99_mm);
      p.pred_joint.push_back(pred->p_within.value_or(pred->p_within_low));
      double worst = 0, run_u = 0;
      const auto& targets = b.options.at(BaseMethod::kLeastSquares).targets_nominal;
      for (size_t h = 0; h < targets.size(); ++h) {
        const double e = (f->second.actual_from_nominal * targets[h] - truth * targets[h]).norm();
        worst = std::max(worst, e);
        run_u = std::max(run_u, f->second.target_errors[h].sigma_norm_mm);
        ++p.holes;
        p.in_run_r95 += e <= f->second.target_errors[h].radius95_mm;
        p.in_pred_r99 += e <= pred->program[h].radius99_mm;
      }
      p.run_u.push_back(run_u);
      p.max_err.push_back(worst);
      p.within_tol += worst <= tolerance;
      p.worst_in_r99 += worst <= pred->worst_radius99_mm;
    }
    if ((s + 1) % 10 == 0) std::fprintf(stderr, "bench_plan: %d of %d seeds\n", s + 1, seeds);
  }

  std::printf(
      "\nKR 500-like virtual cell (RP 0.08 mm, 0.005 deg, laser 0.02 mm, image noise 5, blur 1.5 "
      "px, standoff 250 mm), %d datum holes (P1-P3 fit, the rest check holes in the cell file), "
      "%zu program holes; %d seeds from %llu; least squares; tolerance %.3g mm\n",
      holes, scene.program_holes.size(), seeds, static_cast<unsigned long long>(first), tolerance);
  std::printf("%-12s %5s %8s %8s %8s %15s %9s %9s %9s %8s %8s\n", "plan", "seeds", "pred u",
              "run u", "pred r99", "pred", "actual", "max|e|", "max|e|", "in r95", "in r99");
  std::printf("%-12s %5s %8s %8s %8s %15s %9s %9s %9s %8s %8s\n", "", "", "mm", "mm", "mm",
              "all<=t", "all<=t", "median", "p99", "(run)", "(plan)");
  bool ok = true;
  for (const Plan& p : plans) {
    const int n = static_cast<int>(p.max_err.size());
    if (n == 0) {
      std::printf("%-12s %5d  (every seed failed)\n", p.Name().c_str(), 0);
      ok = false;
      continue;
    }
    std::printf("%-12s %5d %8.4f %8.4f %8.4f %14.1f%% %8.1f%% %9.4f %9.4f %7.1f%% %7.1f%%\n",
                p.Name().c_str(), n, Quantile(p.pred_u, 0.5), Quantile(p.run_u, 0.5),
                Quantile(p.pred_r99, 0.5), 100 * Quantile(p.pred_joint, 0.5),
                100.0 * p.within_tol / n, Quantile(p.max_err, 0.5), Quantile(p.max_err, 0.99),
                100.0 * p.in_run_r95 / p.holes, 100.0 * p.in_pred_r99 / p.holes);
    if (p.failed) std::printf("  (%d seeds failed)\n", p.failed);
    if (p.repeats == check_k && p.fit_holes == check_fit) {
      const double worst_cov = static_cast<double>(p.worst_in_r99) / n;
      std::printf(
          "  check: the worst program hole within the plan's predicted 99 %% radius in "
          "%.1f %% of %d seeds (required %.1f %%); predicted u / run u %.3f\n",
          100 * worst_cov, n, 100 * check_min, Quantile(p.pred_u, 0.5) / Quantile(p.run_u, 0.5));
      // The plan's u is the measured run's budget to first order.
      const double ratio = Quantile(p.pred_u, 0.5) / Quantile(p.run_u, 0.5);
      if (!(worst_cov >= check_min) || !(ratio > 0.9 && ratio < 1.1)) ok = false;
    }
  }
  std::printf(
      "(pred: PredictBasePlan before step 4 with the run's head calibration, median over seeds; "
      "run u: the measured run's own budget; actual all<=t: share of seeds whose largest "
      "program-hole error is within the tolerance; in r95 (run) / in r99 (plan): share of program "
      "holes inside the run's 95 %% radius and the plan's 99 %% radius)\n");
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace drillcal::bench

int main(int argc, char** argv) { return drillcal::bench::Run(argc, argv); }
