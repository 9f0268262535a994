#pragma once

// The long part of docs/UNCERTAINTY.md, "Zones" (issue 15, item 6), shared by bench_zones and the
// zone tests: a wing-skin-like panel 3 m long and 0.5 m wide, split into three 1 m zones, each with
// four datum holes near its corners and a 3 x 3 grid of program holes; the workpiece frame's
// origin in the middle of the part's long edge, x along the part.
#include "core/physcell/physical_cell.h"
#include "core/sim/virtual_cell_config.h"
#include "core/workflow/cell_io.h"
#include "core/workflow/compensation_zone.h"
#include "core/workflow/physical_cell_io.h"
#include "core/workflow/procedure.h"
#include "core/workflow/zones.h"

#include <optional>
#include <string>
#include <vector>

namespace drillcal::bench {

inline constexpr double kLongPartLengthMm = 3000.0;
inline constexpr double kLongPartWidthMm = 500.0;
inline constexpr int kLongPartZones = 3;

// `scene` with its part replaced by the long part (datum holes "A1".."C4", program holes zone by
// zone, 9 each), laid along the robot base's y axis in front of the robot.
inline sim::VirtualCellConfig LongPartScene(sim::VirtualCellConfig scene) {
  scene.nominal_base = {1800.0, 0.0, 520.0, 90.0, 180.0, 0.0};
  scene.datum_holes.clear();
  scene.program_holes.clear();
  const double zone = kLongPartLengthMm / kLongPartZones;
  for (int k = 0; k < kLongPartZones; ++k) {
    const double x0 = -0.5 * kLongPartLengthMm + k * zone, x1 = x0 + zone;
    const std::string letter(1, static_cast<char>('A' + k));
    const double xs[4] = {x0 + 60, x1 - 60, x0 + 60, x1 - 60};
    const double ys[4] = {40, 40, kLongPartWidthMm - 40, kLongPartWidthMm - 40};
    for (int h = 0; h < 4; ++h) {
      Hole d;
      d.id = letter + std::to_string(h + 1);
      d.p_mm = {xs[h], ys[h], 0.0};
      d.normal = Eigen::Vector3d(0, 0, 1);
      scene.datum_holes.push_back(d);
    }
    for (double fx : {0.2, 0.5, 0.8})
      for (double y : {100.0, 250.0, 400.0})
        scene.program_holes.emplace_back(x0 + fx * zone, y, 0.0);
  }
  return scene;
}

// The long part's zones: "A", "B", "C", bases 2..4, each its four datum holes and nine program
// holes.
inline std::vector<workflow::CompensationZone> LongPartZones() {
  std::vector<workflow::CompensationZone> out;
  for (int k = 0; k < kLongPartZones; ++k) {
    workflow::CompensationZone z;
    const std::string letter(1, static_cast<char>('A' + k));
    z.name = letter;
    z.base_index = 2 + k;
    for (int h = 1; h <= 4; ++h) z.datum_hole_ids.push_back(letter + std::to_string(h));
    for (int p = 0; p < 9; ++p) z.program_holes.push_back(9 * k + p);
    out.push_back(z);
  }
  return out;
}

// The actual error of one frame at one program hole: where a drill commanded to C p lands (the
// robot's absolute error there included) against where the hole really is (the part placed, warm
// and bent), with what the budget predicted there.
struct HoleScore {
  int program_hole = 0;  // index into the cell's program_holes
  double actual_mm = 0;
  double sigma_mm = 0;  // predicted rms radial error (sqrt of the trace)
  double r95_mm = 0, r99_mm = 0;
};

// `frame`'s scores at the cell's program holes `indices`, its options' targets_nominal[k] being
// program hole indices[k] (as the solver used it: scaled for the declared temperature).
inline std::vector<HoleScore> ScoreFrame(const physcell::PhysicalCell& cell,
                                         const BaseDetectionSummary& frame,
                                         const BaseDetectionOptions& options,
                                         const std::vector<int>& indices) {
  const std::vector<Eigen::Vector3d> truth = cell.TrueProgramHolesInBase();
  std::vector<HoleScore> out;
  for (std::size_t k = 0;
       k < indices.size() && k < options.targets_nominal.size() && k < frame.target_errors.size();
       ++k) {
    const int i = indices[k];
    const TargetError& te = frame.target_errors[k];
    out.push_back(
        {i,
         (cell.DrillPoint(frame.actual_from_nominal * options.targets_nominal[k]) - truth[i])
             .norm(),
         te.sigma_norm_mm, te.radius95_mm, te.radius99_mm});
  }
  return out;
}

// One run of the long part on the independent cell: the head calibrated (steps 1-3b), step 4 zone
// by zone, one rigid frame from the same holes, and the scores of every zone's frame (its method)
// and of the rigid least-squares frame.
struct LongPartRun {
  std::vector<workflow::ZoneStepResult> zones;
  workflow::BaseStepResult whole;
  std::vector<std::vector<HoleScore>> zone_scores;  // per zone
  std::vector<HoleScore> whole_scores;              // every program hole
};

inline Result<LongPartRun> RunLongPart(physcell::PhysicalCell& cell,
                                       const workflow::CellConfig& cfg) {
  workflow::PhysicalCellIo io(cell);
  workflow::NullSink sink;
  auto pos = workflow::RunPositionCalibration(io, cfg, sink);
  if (!pos) return pos.error();
  auto dir = workflow::RunDirectionCalibration(io, cfg, *pos, sink);
  if (!dir) return dir.error();
  auto laser = workflow::RunLaserCalibration(io, cfg, sink);
  if (!laser) return laser.error();
  auto zero = workflow::RunLaserZero(io, cfg, sink);
  if (!zero) return zero.error();
  const HeadCalibration head = workflow::AssembleHeadCalibration(cfg, *pos, *dir, *laser, *zero);
  auto zones = workflow::RunZonedBaseDetection(io, cfg, head, sink);
  if (!zones) return zones.error();
  auto whole = workflow::SolveWholePart(cfg, head, *zones);
  if (!whole) return whole.error();
  LongPartRun run{std::move(*zones), std::move(*whole), {}, {}};
  for (const workflow::ZoneStepResult& z : run.zones) {
    auto f = z.base.frames.find(z.zone.method);
    if (f == z.base.frames.end())
      return MakeError(ErrorCode::kInternal,
                       "zone '" + z.zone.name + "': no " + BaseMethodName(z.zone.method) +
                           " frame: " +
                           (z.base.errors.count(z.zone.method) ? z.base.errors.at(z.zone.method)
                                                               : std::string("?")));
    run.zone_scores.push_back(
        ScoreFrame(cell, f->second, z.base.options.at(z.zone.method), z.zone.program_holes));
  }
  auto f = run.whole.frames.find(BaseMethod::kLeastSquares);
  if (f == run.whole.frames.end())
    return MakeError(ErrorCode::kInternal, "the whole part's least-squares frame did not solve");
  std::vector<int> all(cfg.program_holes.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  run.whole_scores =
      ScoreFrame(cell, f->second, run.whole.options.at(BaseMethod::kLeastSquares), all);
  return run;
}

}  // namespace drillcal::bench
