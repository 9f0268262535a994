// bench_uncertainty: is the predicted error of a compensation frame what actually happens? Runs
// the whole procedure (steps 1-4, every method) on the virtual cell over many seeds per scenario
// and compares, at every program hole, the actual error of the frame (against the cell's truth)
// with the error the uncertainty budget predicted: the ratio |actual| / sigma_norm (rms radial
// error; a calibrated prediction gives a median of 0.89 for an isotropic 3D error) and the share
// of holes whose actual error lies inside the predicted 95 % radius (target 95 %).
// docs/UNCERTAINTY.md, "Monte-Carlo verification".
//
//   build/bin/bench_uncertainty [--seeds N] [--scenario NAME] [--first-seed S]
//                               [--min-coverage C]   (exit 1 when any method covers less)
#include "core/basedetect/base_detection.h"
#include "core/sim/virtual_cell.h"
#include "core/sim/virtual_cell_config.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace drillcal::bench {
namespace {

struct Scenario {
  std::string name, what;
  sim::VirtualCellConfig config;
};

std::vector<Scenario> Scenarios() {
  std::vector<Scenario> out;
  {
    Scenario s{"ideal", "the embedded virtual cell (RP 0.02 mm, laser 0.005 mm, telecentric)",
               sim::VirtualCellConfig::Default()};
    out.push_back(s);
  }
  {
    // The noisier cell of issue 13: a KR 500-class robot, a noisier laser and camera, a
    // perspective lens at 250 mm and another installation error.
    Scenario s{"kr500",
               "RP 0.08 mm, 0.005 deg, laser 0.02 mm, image noise 5, blur 1.5 px, standoff 250 mm",
               sim::VirtualCellConfig::Default()};
    s.config.noise.robot_repeatability_mm = 0.08;
    s.config.noise.robot_orientation_deg = 0.005;
    s.config.noise.laser_noise_mm = 0.02;
    s.config.noise.image_noise_grey = 5;
    s.config.noise.blur_sigma_px = 1.5;
    s.config.head.camera_standoff_mm = 250;
    s.config.installation_error = {8, 4, -6, 0.2, -0.1, 0.15};
    out.push_back(s);
  }
  return out;
}

struct Tally {
  std::vector<double> ratio;  // |actual| / sigma_norm per program hole
  int inside = 0, holes = 0, failed = 0, seeds = 0;
  std::vector<double> worst_actual, worst_r95;
};

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

int Run(int argc, char** argv) {
  int seeds = 200;
  uint64_t first = 1000;
  std::string only;
  double min_coverage = -1;
  for (int i = 1; i < argc; ++i) {
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_uncertainty: %s needs a value\n", argv[i]);
        std::exit(2);
      }
      return argv[++i];
    };
    if (!std::strcmp(argv[i], "--seeds"))
      seeds = std::atoi(next());
    else if (!std::strcmp(argv[i], "--first-seed"))
      first = std::strtoull(next(), nullptr, 10);
    else if (!std::strcmp(argv[i], "--scenario"))
      only = next();
    else if (!std::strcmp(argv[i], "--min-coverage"))
      min_coverage = std::atof(next());
    else {
      std::fprintf(stderr,
                   "usage: bench_uncertainty [--seeds N] [--first-seed S] [--scenario NAME] "
                   "[--min-coverage C]\n");
      return 2;
    }
  }
  if (seeds < 1) {
    std::fprintf(stderr, "bench_uncertainty: --seeds must be at least 1\n");
    return 2;
  }
  bool ok = true;
  for (const Scenario& sc : Scenarios()) {
    if (!only.empty() && sc.name != only) continue;
    std::map<BaseMethod, Tally> tally;
    // The calibration steps' verdicts (green, amber, red) per step, and how often the direction
    // step would be red by the paper's fixed 0.06 mm limit.
    std::map<std::string, std::array<int, 3>> steps;
    int paper_direction_red = 0, runs = 0;
    // Why a step was not green: its first reason up to the first number, counted.
    std::map<std::string, int> why;
    const auto note = [&](const char* step, const Acceptance& a) {
      if (a.verdict == Verdict::kGreen || a.reasons.empty()) return;
      const std::string& r = a.reasons.front();
      ++why[std::string(step) + ": " + r.substr(0, r.find_first_of("0123456789"))];
    };
    for (int k = 0; k < seeds; ++k) {
      sim::VirtualCellConfig vc = sc.config;
      vc.noise.seed = first + static_cast<uint64_t>(k);
      sim::VirtualCell cell(vc);
      const workflow::CellConfig cfg = workflow::CellConfigForVirtualCell(cell);
      workflow::SimCellIo io(cell);
      auto run = workflow::RunWholeProcedure(io, cfg);
      if (!run) {
        std::fprintf(stderr, "bench_uncertainty: %s seed %llu: %s\n", sc.name.c_str(),
                     static_cast<unsigned long long>(vc.noise.seed), run.error().message.c_str());
        for (BaseMethod m : {BaseMethod::kDirect, BaseMethod::kLeastSquares, BaseMethod::kTwoHole})
          ++tally[m].failed;
        continue;
      }
      ++runs;
      ++steps["position"][static_cast<int>(run->position.acceptance.verdict)];
      ++steps["direction"][static_cast<int>(run->direction.acceptance.verdict)];
      ++steps["laser"][static_cast<int>(run->laser.acceptance.verdict)];
      ++steps["laser zero"][static_cast<int>(run->zero.acceptance.verdict)];
      paper_direction_red += run->direction.summary.max_length_error_mm > 0.06;
      note("position", run->position.acceptance);
      note("direction", run->direction.acceptance);
      note("laser", run->laser.acceptance);
      note("laser zero", run->zero.acceptance);
      const Rigid3 truth = cell.TrueActualFromNominal();
      for (BaseMethod m : {BaseMethod::kDirect, BaseMethod::kLeastSquares, BaseMethod::kTwoHole}) {
        Tally& t = tally[m];
        auto f = run->base.frames.find(m);
        if (f == run->base.frames.end() ||
            f->second.target_errors.size() != cfg.program_holes.size()) {
          ++t.failed;
          continue;
        }
        ++t.seeds;
        double worst = 0, worst_r = 0;
        for (size_t h = 0; h < cfg.program_holes.size(); ++h) {
          const Eigen::Vector3d p = cfg.program_holes[h];
          const double e = (f->second.actual_from_nominal * p - truth * p).norm();
          const TargetError& te = f->second.target_errors[h];
          t.ratio.push_back(e / te.sigma_norm_mm);
          t.inside += e <= te.radius95_mm;
          ++t.holes;
          worst = std::max(worst, e);
          worst_r = std::max(worst_r, te.radius95_mm);
        }
        t.worst_actual.push_back(worst);
        t.worst_r95.push_back(worst_r);
      }
    }
    std::printf("\nscenario %s: %s; %d seeds from %llu, %zu program holes each\n", sc.name.c_str(),
                sc.what.c_str(), seeds, static_cast<unsigned long long>(first),
                sc.config.program_holes.size());
    std::printf("%-9s %6s %8s %8s %8s %10s %12s %12s\n", "method", "seeds", "median", "p95",
                "failed", "coverage", "worst |e|", "worst r95");
    std::printf("%-9s %6s %8s %8s %8s %10s %12s %12s\n", "", "", "|e|/u", "|e|/u", "", "in r95",
                "median mm", "median mm");
    for (auto& [m, t] : tally) {
      const double coverage = t.holes ? static_cast<double>(t.inside) / t.holes : std::nan("");
      std::printf("%-9s %6d %8.3f %8.3f %8d %9.1f%% %12.4f %12.4f\n", BaseMethodName(m), t.seeds,
                  Quantile(t.ratio, 0.5), Quantile(t.ratio, 0.95), t.failed, 100 * coverage,
                  Quantile(t.worst_actual, 0.5), Quantile(t.worst_r95, 0.5));
      if (min_coverage > 0 && !(coverage >= min_coverage)) {
        std::printf("  -> %s covers %.1f %% < the required %.1f %%\n", BaseMethodName(m),
                    100 * coverage, 100 * min_coverage);
        ok = false;
      }
    }
    std::printf(
        "(u = predicted rms radial error sqrt(trace); a calibrated prediction gives a median "
        "|e|/u of 0.89 and 95 %% in r95)\n");
    std::printf("step verdicts (green/amber/red of %d runs):", runs);
    for (const auto& [name, v] : steps)
      std::printf("  %s %d/%d/%d", name.c_str(), v[0], v[1], v[2]);
    std::printf("\ndirection step red by the paper's fixed 0.06 mm limit: %d of %d runs\n",
                paper_direction_red, runs);
    for (const auto& [reason, count] : why) std::printf("  %3d x %s...\n", count, reason.c_str());
  }
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace drillcal::bench

int main(int argc, char** argv) { return drillcal::bench::Run(argc, argv); }
