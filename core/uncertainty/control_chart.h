#pragma once

// A Shewhart individuals chart of one measured quantity (docs/UNCERTAINTY.md, "Head check trend"):
// centre line and control limits from the first kControlBaselineCount points (their mean +/- 3
// standard deviations), and the Western Electric rules 1-4 judged at every point. Pure functions,
// no storage: the head check's trend (core/workflow/head_check.h) feeds it the stored checks of a
// cell, oldest first.
#include "core/common/result.h"

#include <optional>
#include <string>
#include <vector>

namespace drillcal {

// How many points fix the limits: fewer, and the chart has none ("limits not yet established").
inline constexpr int kControlBaselineCount = 20;

// The centre line and the zones of the chart, from the baseline's mean and sample standard
// deviation (n - 1).
struct ControlLimits {
  int baseline_count = 0;  // the points they were computed from
  double centre = 0;       // their mean
  double sigma = 0;        // their sample standard deviation (> 0)
  double lower = 0;        // centre - 3 sigma (lower control limit)
  double upper = 0;        // centre + 3 sigma (upper control limit)
};

// One Western Electric rule broken at a point (the point that completes the pattern).
//   1: the point lies beyond 3 sigma.
//   2: two of the last three points lie beyond 2 sigma on the same side (this one among them).
//   3: four of the last five points lie beyond 1 sigma on the same side (this one among them).
//   4: the last eight points lie on the same side of the centre line.
struct RuleFlag {
  int rule = 0;        // 1..4
  std::string reason;  // "2 of the last 3 points beyond +2 sigma (above 0.5120)"
};

struct ChartPoint {
  double value = 0;
  double z = 0;              // (value - centre) / sigma; 0 without limits
  bool in_baseline = false;  // one of the points the limits come from
  std::vector<RuleFlag> flags;
};

struct ControlChart {
  std::optional<ControlLimits> limits;  // nullopt: not yet established (see note)
  // Without limits, why ("limits not yet established: 7 of the 20 checks they need"); with
  // them, empty.
  std::string note;
  std::vector<ChartPoint> points;  // the series, in order
};

// The chart of `values` (oldest first). A value that is not finite is refused (kInvalidArgument,
// naming its position); an empty series is a chart without points and without limits. A baseline
// without any scatter (all equal) gives no limits either: a zero-width band judges nothing.
Result<ControlChart> BuildControlChart(const std::vector<double>& values,
                                       int baseline_count = kControlBaselineCount);

// The rules broken at point `index` of `values` against `limits` (the rule tests alone, for a
// series judged against limits fixed elsewhere).
std::vector<RuleFlag> WesternElectricFlags(const std::vector<double>& values, std::size_t index,
                                           const ControlLimits& limits);

}  // namespace drillcal
