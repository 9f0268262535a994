// bench_zones: local compensation zones on a bent 3 m part (issue 15, item 6; docs/UNCERTAINTY.md,
// "Zones"). Runs the whole procedure on the independent cell (core/physcell) with the long part of
// bench/zone_scene.h bowed by --sag mm over its length, over many seeds: the head calibrated,
// step 4 zone by zone (three 1 m zones, four datum holes each), and one rigid least-squares frame
// from the same 12 measured holes. Prints per zone and for the rigid frame the actual error at the
// program holes (where a drill lands against where the hole really is): max and RMS, the budget's
// predicted error there, and how often every hole is within the tolerance.
//
//   build/bin/bench_zones [--seeds N] [--first-seed S] [--noise ideal|kr500] [--sag MM]
//                         [--direction DEG] [--repeats K] [--tolerance MM]
//                         [--check]   (exit 1 unless the zones' worst hole beats the rigid frame's)
#include "core/physcell/physical_cell.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/physical_cell_io.h"
#include "core/workflow/zones.h"

#include "bench/bench_scenes.h"
#include "bench/bench_stats.h"
#include "bench/zone_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace drillcal::bench {
namespace {

// One row of the table: a frame over the seeds.
struct Row {
  std::vector<double> worst, worst_u, worst_r99, p_value;  // per seed
  double sum2 = 0;
  int holes = 0, holes_ok = 0, seeds_ok = 0, in_r95 = 0;
  int verdicts[3] = {0, 0, 0};  // the step's acceptance of the frame: green, amber, red
  void Add(const std::vector<HoleScore>& s, double tolerance, std::optional<double> p,
           const Acceptance* verdict = nullptr) {
    if (verdict) ++verdicts[static_cast<int>(verdict->verdict)];
    double w = 0, wu = 0, wr = 0;
    for (const HoleScore& h : s) {
      w = std::max(w, h.actual_mm);
      wu = std::max(wu, h.sigma_mm);
      wr = std::max(wr, h.r99_mm);
      sum2 += h.actual_mm * h.actual_mm;
      ++holes;
      holes_ok += h.actual_mm <= tolerance;
      in_r95 += h.actual_mm <= h.r95_mm;
    }
    worst.push_back(w);
    worst_u.push_back(wu);
    worst_r99.push_back(wr);
    seeds_ok += w <= tolerance;
    if (p) p_value.push_back(*p);
  }
};

int Run(int argc, char** argv) {
  int seeds = 20, repeats = 1;
  uint64_t first = 1000;
  std::string noise = "kr500";
  double sag = 0.4, direction = 45, tolerance = 0.1, form = 0;
  bool check = false;
  CLI::App app{
      "Local compensation zones on the independent cell's bent 3 m part against one rigid frame",
      "bench_zones"};
  app.add_option("--seeds", seeds, "seeds to run");
  app.add_option("--first-seed", first, "first seed");
  app.add_option("--noise", noise, "the cell's noise")->check(CLI::IsMember({"ideal", "kr500"}));
  app.add_option("--sag", sag, "the part's bow over its length, mm");
  app.add_option("--direction", direction, "bending direction from the surface normal, deg");
  app.add_option("--repeats", repeats, "captures per datum hole");
  app.add_option("--tolerance", tolerance, "program-hole tolerance, mm");
  app.add_option("--form", form,
                 "each zone's declared form (zones[].form_mm, +/- mm; 0: none declared)");
  app.add_flag("--check", check, "exit 1 unless the zones' worst hole beats the rigid frame's");
  if (auto code = ParseBenchArgs(app, argc, argv)) return *code;
  if (seeds < 1 || repeats < 1 || repeats > workflow::kMaxRepeatsPerHole || !(tolerance > 0) ||
      !std::isfinite(sag) || !std::isfinite(direction) || !(form >= 0 && form <= 5)) {
    std::fprintf(stderr,
                 "bench_zones: --seeds >= 1, --repeats 1..%d, --tolerance > 0, finite --sag and "
                 "--direction, --form 0..5\n",
                 workflow::kMaxRepeatsPerHole);
    return 2;
  }
  sim::VirtualCellConfig base;
  if (noise == "kr500") {
    base = Kr500Scene();
  } else if (noise == "ideal") {
    base = sim::VirtualCellConfig::Default();
    base.head.camera_standoff_mm = 250;  // the independent cell needs a perspective lens
  } else {
    std::fprintf(stderr, "bench_zones: --noise is 'ideal' or 'kr500', not '%s'\n", noise.c_str());
    return 2;
  }
  const sim::VirtualCellConfig scene0 = LongPartScene(base);
  std::map<std::string, Row> rows;
  std::vector<std::string> order;
  int failed = 0;
  for (int k = 0; k < seeds; ++k) {
    sim::VirtualCellConfig scene = scene0;
    scene.noise.seed = first + static_cast<uint64_t>(k);
    workflow::PhysicalEffects e;
    e.bending.sag_mm = sag;
    e.bending.length_mm = kLongPartLengthMm;
    e.bending.direction_deg = direction;
    auto pc = workflow::PhysicalCellConfigFromScene(scene, e);
    if (!pc) {
      std::fprintf(stderr, "bench_zones: %s\n", pc.error().message.c_str());
      return 2;
    }
    physcell::PhysicalCell cell(*pc);
    workflow::CellConfig cfg = workflow::CellConfigForScene(scene, cell.TaughtPlatePose());
    cfg.zones = LongPartZones();
    for (auto& z : cfg.zones) z.form_mm = form;
    cfg.repeats_per_hole = repeats;
    auto run = RunLongPart(cell, cfg);
    if (!run) {
      std::fprintf(stderr, "bench_zones: seed %llu: %s\n",
                   static_cast<unsigned long long>(scene.noise.seed), run.error().message.c_str());
      ++failed;
      continue;
    }
    const auto p_of = [](const BaseDetectionSummary& f) -> std::optional<double> {
      if (f.residual_test) return f.residual_test->p_value;
      return std::nullopt;
    };
    for (std::size_t z = 0; z < run->zones.size(); ++z) {
      const auto& zr = run->zones[z];
      const std::string name = "zone " + zr.zone.name + " (BASE " +
                               std::to_string(zr.zone.base_index) + ", " +
                               BaseMethodName(zr.zone.method) + ")";
      if (!rows.count(name)) order.push_back(name);
      rows[name].Add(run->zone_scores[z], tolerance, p_of(zr.base.frames.at(zr.zone.method)),
                     &zr.base.acceptance.at(zr.zone.method));
      // The rigid frame at this zone's holes.
      std::vector<HoleScore> rigid;
      for (int i : zr.zone.program_holes) rigid.push_back(run->whole_scores[i]);
      const std::string rname = "  rigid at zone " + zr.zone.name;
      if (!rows.count(rname)) order.push_back(rname);
      rows[rname].Add(rigid, tolerance, std::nullopt);
    }
    std::vector<HoleScore> all;
    for (const auto& s : run->zone_scores) all.insert(all.end(), s.begin(), s.end());
    const std::string zname = "all zones";
    if (!rows.count(zname)) order.push_back(zname);
    rows[zname].Add(all, tolerance, std::nullopt);
    const std::string wname = "one rigid frame (lsq, 12 holes)";
    if (!rows.count(wname)) order.push_back(wname);
    rows[wname].Add(run->whole_scores, tolerance,
                    p_of(run->whole.frames.at(BaseMethod::kLeastSquares)),
                    &run->whole.acceptance.at(BaseMethod::kLeastSquares));
  }
  std::printf(
      "bench_zones: %d seeds from %llu, %s noise, the 3 m part bent %.3g mm (direction %.3g deg "
      "from the normal), %d capture(s) per hole, zones' declared form +/-%.3g mm; %d failed\n",
      seeds, static_cast<unsigned long long>(first), noise.c_str(), sag, direction, repeats, form,
      failed);
  std::printf("%-32s %6s %9s %9s %9s %9s %9s %9s %8s %8s %8s %9s\n", "frame", "holes", "max |e|",
              "max |e|", "rms |e|", "u worst", "r99 worst", "resid p", "all<=tol", "hole<=tol",
              "in r95", "verdict");
  std::printf("%-32s %6s %9s %9s %9s %9s %9s %9s %8s %8s %8s %9s\n", "", "/seed", "median", "worst",
              "mm", "median", "median", "median", "seeds", "", "", "g/a/r");
  for (const std::string& name : order) {
    const Row& r = rows[name];
    const int n = static_cast<int>(r.worst.size());
    std::printf(
        "%-32s %6d %9.4f %9.4f %9.4f %9.4f %9.4f %9s %7.1f%% %8.1f%% %7.1f%% %9s\n", name.c_str(),
        n ? r.holes / n : 0, Quantile(r.worst, 0.5), Quantile(r.worst, 1.0),
        r.holes ? std::sqrt(r.sum2 / r.holes) : std::nan(""), Quantile(r.worst_u, 0.5),
        Quantile(r.worst_r99, 0.5),
        r.p_value.empty() ? "-" : std::to_string(Quantile(r.p_value, 0.5)).substr(0, 7).c_str(),
        n ? 100.0 * r.seeds_ok / n : std::nan(""),
        r.holes ? 100.0 * r.holes_ok / r.holes : std::nan(""),
        r.holes ? 100.0 * r.in_r95 / r.holes : std::nan(""),
        r.verdicts[0] + r.verdicts[1] + r.verdicts[2] == 0
            ? "-"
            : (std::to_string(r.verdicts[0]) + "/" + std::to_string(r.verdicts[1]) + "/" +
               std::to_string(r.verdicts[2]))
                  .c_str());
  }
  std::printf(
      "(|e| = where the drill lands against where the hole really is; u = the budget's predicted "
      "rms radial error, r99 its 99 %% radius, at the worst hole; resid p = the frame's residual "
      "test; tol = %.3g mm)\n",
      tolerance);
  if (check) {
    const double zones = Quantile(rows["all zones"].worst, 0.5);
    const double rigid = Quantile(rows["one rigid frame (lsq, 12 holes)"].worst, 0.5);
    if (failed > 0 || !(zones < rigid)) {
      std::printf("-> check failed: zones' median worst %.4f mm, rigid %.4f mm, %d failed runs\n",
                  zones, rigid, failed);
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace drillcal::bench

int main(int argc, char** argv) { return drillcal::bench::Run(argc, argv); }
