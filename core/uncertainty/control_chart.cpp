#include "core/uncertainty/control_chart.h"

#include "core/common/format.h"
#include "core/common/text.h"

#include <cmath>

namespace drillcal {
namespace {

// Points among values[first..index] lying beyond `k` sigma on side `side` (+1 above, -1 below).
int CountBeyond(const std::vector<double>& values, std::size_t first, std::size_t index,
                const ControlLimits& l, double side, double k) {
  int n = 0;
  for (std::size_t j = first; j <= index; ++j) {
    if (side * (values[j] - l.centre) / l.sigma > k) ++n;
  }
  return n;
}

}  // namespace

std::vector<RuleFlag> WesternElectricFlags(const std::vector<double>& values, std::size_t index,
                                           const ControlLimits& l) {
  std::vector<RuleFlag> out;
  if (index >= values.size() || !(l.sigma > 0)) return out;
  const double z = (values[index] - l.centre) / l.sigma;
  if (z == 0) return out;  // on the centre line: no side, no zone
  const double side = z > 0 ? 1.0 : -1.0;
  const char sign = side > 0 ? '+' : '-';
  auto bound = [&](double k) { return l.centre + side * k * l.sigma; };
  // Rule 1: beyond the control limit.
  if (std::abs(z) > 3) {
    out.push_back(
        {1, Format(side > 0 ? DRILLCAL_TEXT("beyond %c3 sigma: %.6g is above the control limit "
                                            "%.6g (%.1f sigma)")
                            : DRILLCAL_TEXT("beyond %c3 sigma: %.6g is below the control limit "
                                            "%.6g (%.1f sigma)"),
                   sign, values[index], bound(3), z)});
  }
  // Rule 2: two of three beyond 2 sigma on one side, this point one of them.
  if (index >= 2 && side * z > 2 && CountBeyond(values, index - 2, index, l, side, 2) >= 2) {
    out.push_back({2, Format(side > 0 ? DRILLCAL_TEXT("2 of the last 3 points beyond %c2 sigma "
                                                      "(above %.6g)")
                                      : DRILLCAL_TEXT("2 of the last 3 points beyond %c2 sigma "
                                                      "(below %.6g)"),
                             sign, bound(2))});
  }
  // Rule 3: four of five beyond 1 sigma on one side, this point one of them.
  if (index >= 4 && side * z > 1 && CountBeyond(values, index - 4, index, l, side, 1) >= 4) {
    out.push_back({3, Format(side > 0 ? DRILLCAL_TEXT("4 of the last 5 points beyond %c1 sigma "
                                                      "(above %.6g)")
                                      : DRILLCAL_TEXT("4 of the last 5 points beyond %c1 sigma "
                                                      "(below %.6g)"),
                             sign, bound(1))});
  }
  // Rule 4: eight in a row on one side of the centre line.
  if (index >= 7 && CountBeyond(values, index - 7, index, l, side, 0) == 8) {
    out.push_back(
        {4, Format(side > 0 ? DRILLCAL_TEXT("the last 8 points all above the centre line %.6g")
                            : DRILLCAL_TEXT("the last 8 points all below the centre line %.6g"),
                   l.centre)});
  }
  return out;
}

Result<ControlChart> BuildControlChart(const std::vector<double>& values, int baseline_count) {
  if (baseline_count < 2)
    return MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("a control chart needs a baseline of at least 2 points (got %d)"),
               baseline_count));
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]))
      return MakeError(
          ErrorCode::kInvalidArgument,
          Format(DRILLCAL_TEXT("control chart: point %zu of %zu is not a finite number"), i + 1,
                 values.size()));
  }
  ControlChart chart;
  for (std::size_t i = 0; i < values.size(); ++i) {
    ChartPoint p;
    p.value = values[i];
    p.in_baseline = static_cast<int>(i) < baseline_count;
    chart.points.push_back(p);
  }
  const int n = static_cast<int>(values.size());
  if (n < baseline_count) {
    chart.note = Format(DRILLCAL_TEXT("limits not yet established: %d of the %d checks they need"),
                        n, baseline_count);
    return chart;
  }
  double mean = 0;
  for (int i = 0; i < baseline_count; ++i) mean += values[i];
  mean /= baseline_count;
  double ss = 0;
  for (int i = 0; i < baseline_count; ++i) ss += (values[i] - mean) * (values[i] - mean);
  const double sigma = std::sqrt(ss / (baseline_count - 1));
  if (!(sigma > 0)) {
    chart.note = Format(
        DRILLCAL_TEXT("limits not established: the first %d checks are all %.6g (no scatter to "
                      "judge against)"),
        baseline_count, mean);
    return chart;
  }
  ControlLimits l;
  l.baseline_count = baseline_count;
  l.centre = mean;
  l.sigma = sigma;
  l.lower = mean - 3 * sigma;
  l.upper = mean + 3 * sigma;
  chart.limits = l;
  for (std::size_t i = 0; i < values.size(); ++i) {
    chart.points[i].z = (values[i] - mean) / sigma;
    chart.points[i].flags = WesternElectricFlags(values, i, l);
  }
  return chart;
}

}  // namespace drillcal
