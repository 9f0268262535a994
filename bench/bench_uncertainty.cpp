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
#include "core/workflow/physical_cell_io.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"

#include "bench/bench_scenes.h"
#include "bench/bench_stats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::bench {
namespace {

struct Scenario {
  std::string name, what;
  sim::VirtualCellConfig config;
  // Set: the run is on the independent physical cell (core/physcell) built from `config` with these
  // imperfections, and scored by where a drill lands against where the hole really is.
  std::optional<workflow::PhysicalEffects> physical;
  // The cell file declares what a technician knows of the effects (the part's temperature, the
  // datum tolerance, the robot survey); false: it declares none of them (what the declarations
  // buy).
  bool declared = true;
};

// The real cell's imperfections (docs/UNCERTAINTY.md, "The independent cell"): a machine-vision
// lens with about 3 px barrel distortion in the image corner, its sensor and optical axis tilted by
// a few tenths of a degree; plate holes within +/-0.01 mm, datum holes within +/-0.05 mm of the
// drawing; an aluminium part 4 K above 20 degC; a large robot's absolute accuracy (+/-0.5 mm,
// 0.02 deg over the workspace); the plate pose taught within 0.02 mm.
workflow::PhysicalEffects RealCellEffects() {
  workflow::PhysicalEffects e;
  e.k1 = -0.45;
  e.k2 = 0.8;
  e.p1 = 1.5e-4;
  e.p2 = -1.0e-4;
  e.sensor_tilt_x_deg = 0.3;
  e.sensor_tilt_y_deg = -0.2;
  e.optical_axis_tilt_deg = 0.3;
  e.optical_axis_tilt_dir_deg = 40;
  e.plate_tolerance_mm = 0.01;
  e.part_tolerance_mm = 0.05;
  e.delta_t_k = 4.0;
  e.abs_position_mm = 0.5;
  e.abs_orientation_deg = 0.02;
  e.teach_sigma_mm = 0.02;
  return e;
}

std::vector<Scenario> Scenarios() {
  std::vector<Scenario> out;
  {
    Scenario s{"ideal", "the embedded virtual cell (RP 0.02 mm, laser 0.005 mm, telecentric)",
               sim::VirtualCellConfig::Default(), std::nullopt};
    out.push_back(s);
  }
  out.push_back(
      {"kr500", "RP 0.08 mm, 0.005 deg, laser 0.02 mm, image noise 5, blur 1.5 px, standoff 250 mm",
       Kr500Scene(), std::nullopt});
  // The independent cell with the kr500 noise: perfect (the two forward models should agree), all
  // imperfections together, and each imperfection alone (to size it).
  out.push_back({"physical-perfect", "independent pinhole cell, kr500 noise, no imperfection",
                 Kr500Scene(), workflow::PhysicalEffects{}});
  out.push_back({"physical",
                 "independent cell, kr500 noise + distortion, tilts, plate/part tolerance, +4 K, "
                 "absolute accuracy 0.5 mm / 0.02 deg, teach 0.02 mm",
                 Kr500Scene(), RealCellEffects()});
  const workflow::PhysicalEffects all = RealCellEffects();
  workflow::PhysicalEffects lens;
  lens.k1 = all.k1;
  lens.k2 = all.k2;
  lens.p1 = all.p1;
  lens.p2 = all.p2;
  lens.sensor_tilt_x_deg = all.sensor_tilt_x_deg;
  lens.sensor_tilt_y_deg = all.sensor_tilt_y_deg;
  lens.optical_axis_tilt_deg = all.optical_axis_tilt_deg;
  lens.optical_axis_tilt_dir_deg = all.optical_axis_tilt_dir_deg;
  out.push_back({"physical-lens", "independent cell, kr500 noise + distortion and tilts only",
                 Kr500Scene(), lens});
  workflow::PhysicalEffects tol;
  tol.plate_tolerance_mm = all.plate_tolerance_mm;
  tol.part_tolerance_mm = all.part_tolerance_mm;
  tol.teach_sigma_mm = all.teach_sigma_mm;
  out.push_back({"physical-tolerance",
                 "independent cell, kr500 noise + plate/part tolerance and teach error only",
                 Kr500Scene(), tol});
  workflow::PhysicalEffects thermal;
  thermal.delta_t_k = all.delta_t_k;
  out.push_back({"physical-thermal", "independent cell, kr500 noise + part at +4 K only",
                 Kr500Scene(), thermal});
  workflow::PhysicalEffects absacc;
  absacc.abs_position_mm = all.abs_position_mm;
  absacc.abs_orientation_deg = all.abs_orientation_deg;
  out.push_back({"physical-absolute",
                 "independent cell, kr500 noise + robot absolute accuracy only", Kr500Scene(),
                 absacc});
  Scenario undeclared{"physical-undeclared",
                      "as physical, but the cell file declares neither the part's temperature, "
                      "the datum tolerance nor the robot survey",
                      Kr500Scene(), all};
  undeclared.declared = false;
  out.push_back(undeclared);
  return out;
}

struct Tally {
  std::vector<double> ratio;  // |actual| / sigma_norm per program hole
  int inside = 0, holes = 0, failed = 0, seeds = 0;
  std::vector<double> worst_actual, worst_r95;
};

int Run(int argc, char** argv) {
  int seeds = 200;
  uint64_t first = 1000;
  std::string only;
  double min_coverage = -1;
  CLI::App app{"Monte Carlo of the whole procedure over seeds: predicted vs actual error, coverage",
               "bench_uncertainty"};
  app.add_option("--seeds", seeds, "seeds to run");
  app.add_option("--first-seed", first, "first seed");
  app.add_option("--scenario", only, "run only this scenario");
  app.add_option("--min-coverage", min_coverage, "exit 1 when a coverage is below this share");
  if (auto code = ParseBenchArgs(app, argc, argv)) return *code;
  if (!only.empty()) {
    bool known = false;
    std::string names;
    for (const Scenario& sc : Scenarios()) {
      known = known || sc.name == only;
      names += " " + sc.name;
    }
    if (!known) {
      std::fprintf(stderr, "bench_uncertainty: no scenario '%s'; there are:%s\n", only.c_str(),
                   names.c_str());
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
    // The physical cells' robot survey (declared absolute accuracy), per seed.
    std::vector<double> survey_rot, survey_grad;
    // The head calibration's values against their truth (virtual cell only: the physical cell's
    // head is an emitter, optics and a reference length, with no calibration values of its own):
    // actual error over the budget's sigma for each, per seed.
    struct InputCheck {
      const char* name;
      const char* unit;
      std::vector<double> error, sigma;
    };
    std::vector<InputCheck> inputs = {
        {"pixel scale", "px/mm", {}, {}},    {"spindle offset x", "mm", {}, {}},
        {"spindle offset y", "mm", {}, {}},  {"camera rotation", "deg", {}, {}},
        {"laser beam angle", "deg", {}, {}}, {"laser zero s_z0", "mm", {}, {}}};
    const auto note = [&](const char* step, const Acceptance& a) {
      if (a.verdict == Verdict::kGreen || a.reasons.empty()) return;
      const std::string& r = a.reasons.front();
      ++why[std::string(step) + ": " + r.substr(0, r.find_first_of("0123456789"))];
    };
    for (int k = 0; k < seeds; ++k) {
      sim::VirtualCellConfig vc = sc.config;
      vc.noise.seed = first + static_cast<uint64_t>(k);
      // The cell, what the software knows of it, the run, and the actual error of a frame at
      // program hole h: on the virtual cell against its true frame; on the physical cell where a
      // drill lands (commanded to C p, moved by the robot's absolute error there) against where
      // the hole really is (the part placed and warm).
      std::optional<sim::VirtualCell> vcell;
      std::optional<physcell::PhysicalCell> pcell;
      workflow::CellConfig cfg;
      Result<workflow::ProcedureRun> run = MakeError(ErrorCode::kInternal, "not run");
      std::function<double(const Rigid3&, const Eigen::Vector3d&, size_t)> actual_error;
      if (sc.physical) {
        auto pc = workflow::PhysicalCellConfigFromScene(vc, *sc.physical);
        if (!pc) {
          std::fprintf(stderr, "bench_uncertainty: %s: %s\n", sc.name.c_str(),
                       pc.error().message.c_str());
          return 2;
        }
        pcell.emplace(*pc);
        cfg = workflow::CellConfigForScene(vc, pcell->TaughtPlatePose());
        if (sc.declared) workflow::DeclareEffects(*sc.physical, &cfg);
        if (sc.declared &&
            (sc.physical->abs_position_mm > 0 || sc.physical->abs_orientation_deg > 0)) {
          workflow::DeclareAbsoluteAccuracySurvey(*pcell, &cfg);
          survey_rot.push_back(cfg.robot_abs_orientation_deg);
          survey_grad.push_back(cfg.robot_abs_gradient_mm_per_m);
        }
        workflow::PhysicalCellIo io(*pcell);
        run = workflow::RunWholeProcedure(io, cfg);
        const std::vector<Eigen::Vector3d> holes = pcell->TrueProgramHolesInBase();
        // The drill goes to C times the program hole the solver used (scaled for the declared
        // temperature).
        actual_error = [&pcell, holes](const Rigid3& c, const Eigen::Vector3d& p, size_t h) {
          return (pcell->DrillPoint(c * p) - holes[h]).norm();
        };
      } else {
        vcell.emplace(vc);
        cfg = workflow::CellConfigForVirtualCell(*vcell);
        workflow::SimCellIo io(*vcell);
        run = workflow::RunWholeProcedure(io, cfg);
        const Rigid3 truth = vcell->TrueActualFromNominal();
        if (run) {
          const HeadCalibration t = vcell->TrueHead(), &h = run->head;
          const HeadUncertainty& u = h.uncertainty;
          const double e[] = {h.px_per_mm - t.px_per_mm,
                              h.spindle_in_visual_mm.x() - t.spindle_in_visual_mm.x(),
                              h.spindle_in_visual_mm.y() - t.spindle_in_visual_mm.y(),
                              h.camera_rotation_deg - t.camera_rotation_deg,
                              h.laser_beam_angle_deg - t.laser_beam_angle_deg,
                              h.laser_zero_mm - t.laser_zero_mm};
          const double sg[] = {u.px_per_mm,           u.spindle_mm,           u.spindle_mm,
                               u.camera_rotation_deg, u.laser_beam_angle_deg, u.laser_zero_mm};
          for (std::size_t i = 0; i < inputs.size(); ++i) {
            inputs[i].error.push_back(e[i]);
            inputs[i].sigma.push_back(sg[i]);
          }
        }
        actual_error = [truth](const Rigid3& c, const Eigen::Vector3d& p, size_t) {
          return (c * p - truth * p).norm();
        };
      }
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
          const double e = actual_error(f->second.actual_from_nominal,
                                        run->base.options.at(m).targets_nominal[h], h);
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
    // A calibrated sigma gives rms(error / sigma) 1 and 95 % within 1.96 sigma.
    bool header = false;
    for (const InputCheck& in : inputs) {
      if (in.error.empty()) continue;
      if (!header) {
        std::printf(
            "head calibration against its truth (rms(error / sigma) is 1 when calibrated):\n");
        std::printf("  %-18s %14s %14s %14s %12s\n", "value", "rms error", "median sigma",
                    "rms(e/sigma)", "in 1.96 s");
        header = true;
      }
      double ss = 0, zz = 0;
      int within = 0, judged = 0;
      for (std::size_t i = 0; i < in.error.size(); ++i) {
        ss += in.error[i] * in.error[i];
        if (!(in.sigma[i] > 0)) continue;
        const double z = in.error[i] / in.sigma[i];
        zz += z * z;
        within += std::abs(z) <= 1.96;
        ++judged;
      }
      const double n = static_cast<double>(in.error.size());
      std::printf("  %-18s %10.5f %-3s %10.5f %-3s %14.2f %11.1f%%\n", in.name, std::sqrt(ss / n),
                  in.unit, Quantile(in.sigma, 0.5), in.unit,
                  judged ? std::sqrt(zz / judged) : std::nan(""),
                  judged ? 100.0 * within / judged : std::nan(""));
    }
    if (!survey_rot.empty()) {
      auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
      };
      std::printf(
          "declared robot survey (median over seeds): absolute orientation %.4f deg, gradient "
          "%.3f mm/m (1 sigma per component)\n",
          median(survey_rot), median(survey_grad));
    }
  }
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace drillcal::bench

int main(int argc, char** argv) { return drillcal::bench::Run(argc, argv); }
