// The head check's control chart: limits from the first 20 points only, Western Electric rules
// 1-4 on hand-built series (each rule triggered, and the near misses that must not trigger it).
#include "core/uncertainty/control_chart.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace drillcal;

namespace {

// 20 points alternating 9, 11 (first 9, last 11): mean 10, sample sigma sqrt(20/19) = 1.026.
std::vector<double> Baseline() {
  std::vector<double> v;
  for (int i = 0; i < kControlBaselineCount; ++i) v.push_back(i % 2 == 0 ? 9.0 : 11.0);
  return v;
}

std::vector<double> With(std::vector<double> tail) {
  std::vector<double> v = Baseline();
  v.insert(v.end(), tail.begin(), tail.end());
  return v;
}

// The rules flagged at each point after the baseline.
std::vector<std::vector<int>> RulesAfterBaseline(const std::vector<double>& v) {
  auto chart = BuildControlChart(v);
  REQUIRE(chart.ok());
  REQUIRE(chart->limits.has_value());
  std::vector<std::vector<int>> out;
  for (std::size_t i = kControlBaselineCount; i < chart->points.size(); ++i) {
    std::vector<int> rules;
    for (const RuleFlag& f : chart->points[i].flags) {
      CHECK_FALSE(f.reason.empty());
      rules.push_back(f.rule);
    }
    out.push_back(rules);
  }
  return out;
}

using Rules = std::vector<std::vector<int>>;

}  // namespace

TEST_CASE("Control limits are the mean +/- 3 sigma of the first 20 points only") {
  std::vector<double> v = With({30.0, -50.0});  // later points do not move the limits
  auto chart = BuildControlChart(v);
  REQUIRE(chart.ok());
  REQUIRE(chart->limits.has_value());
  const double sigma = std::sqrt(20.0 / 19.0);
  CHECK(chart->limits->baseline_count == 20);
  CHECK(chart->limits->centre == Approx(10.0));
  CHECK(chart->limits->sigma == Approx(sigma));
  CHECK(chart->limits->upper == Approx(10.0 + 3 * sigma));
  CHECK(chart->limits->lower == Approx(10.0 - 3 * sigma));
  CHECK(chart->note.empty());
  CHECK(chart->points[0].in_baseline);
  CHECK_FALSE(chart->points[20].in_baseline);
  CHECK(chart->points[20].z == Approx(20.0 / sigma));
  // The baseline itself breaks no rule.
  for (int i = 0; i < 20; ++i) CHECK(chart->points[i].flags.empty());
}

TEST_CASE("Fewer than 20 checks have no limits and no flags") {
  std::vector<double> v = Baseline();
  v.resize(19);
  v[18] = 1000.0;  // an outlier among 19: still no limits to flag it against
  auto chart = BuildControlChart(v);
  REQUIRE(chart.ok());
  CHECK_FALSE(chart->limits.has_value());
  CHECK(chart->note == "limits not yet established: 19 of the 20 checks they need");
  REQUIRE(chart->points.size() == 19);
  for (const ChartPoint& p : chart->points) CHECK(p.flags.empty());
  auto empty = BuildControlChart({});
  REQUIRE(empty.ok());
  CHECK(empty->points.empty());
  CHECK_FALSE(empty->limits.has_value());
}

TEST_CASE("A baseline without scatter gives no limits, a non-finite point is refused") {
  auto flat = BuildControlChart(std::vector<double>(25, 3.5));
  REQUIRE(flat.ok());
  CHECK_FALSE(flat->limits.has_value());
  CHECK(flat->note.find("no scatter") != std::string::npos);
  std::vector<double> v = With({std::numeric_limits<double>::quiet_NaN()});
  auto nan = BuildControlChart(v);
  REQUIRE_FALSE(nan.ok());
  CHECK(nan.error().code == ErrorCode::kInvalidArgument);
  CHECK(nan.error().message == "control chart: point 21 of 21 is not a finite number");
  auto inf = BuildControlChart({1.0, std::numeric_limits<double>::infinity()});
  REQUIRE_FALSE(inf.ok());
  CHECK(inf.error().message.find("point 2 of 2") != std::string::npos);
  CHECK_FALSE(BuildControlChart({1.0, 2.0}, 1).ok());
}

TEST_CASE("Rule 1 flags a point beyond 3 sigma and not one just inside") {
  CHECK(RulesAfterBaseline(With({14.0})) == Rules{{1}});  // z = +3.9
  CHECK(RulesAfterBaseline(With({6.0})) == Rules{{1}});   // z = -3.9
  CHECK(RulesAfterBaseline(With({13.0})) == Rules{{}});   // z = +2.92
  CHECK(RulesAfterBaseline(With({7.0})) == Rules{{}});    // z = -2.92
  auto chart = BuildControlChart(With({14.0}));
  REQUIRE(chart.ok());
  CHECK(chart->points.back().flags[0].reason.find("beyond +3 sigma") != std::string::npos);
}

TEST_CASE("Rule 2 flags the second of 3 points beyond 2 sigma on one side") {
  CHECK(RulesAfterBaseline(With({12.5, 10.0, 12.5})) == Rules{{}, {}, {2}});
  CHECK(RulesAfterBaseline(With({7.5, 7.5})) == Rules{{}, {2}});
  // Not: one of three beyond 2 sigma, or two beyond it on opposite sides.
  CHECK(RulesAfterBaseline(With({12.5, 10.0, 10.0})) == Rules{{}, {}, {}});
  CHECK(RulesAfterBaseline(With({12.5, 7.5, 10.0})) == Rules{{}, {}, {}});
  // Not: the two are four points apart.
  CHECK(RulesAfterBaseline(With({12.5, 10.0, 10.0, 12.5})) == Rules{{}, {}, {}, {}});
}

TEST_CASE("Rule 3 flags the fourth of 5 points beyond 1 sigma on one side") {
  CHECK(RulesAfterBaseline(With({11.5, 11.5, 11.5, 11.5})) == Rules{{}, {}, {}, {3}});
  CHECK(RulesAfterBaseline(With({8.5, 8.5, 10.0, 8.5, 8.5})) == Rules{{}, {}, {}, {}, {3}});
  // Not: three of five beyond 1 sigma.
  CHECK(RulesAfterBaseline(With({11.5, 11.5, 10.0, 10.0, 11.5})) == Rules{{}, {}, {}, {}, {}});
  // Not: five beyond 1 sigma, but three above and two below.
  CHECK(RulesAfterBaseline(With({11.5, 8.5, 11.5, 8.5, 11.5})) == Rules{{}, {}, {}, {}, {}});
}

TEST_CASE("Rule 4 flags the eighth point in a row on one side of the centre") {
  // The baseline ends above the centre (11), so eight below start after it.
  CHECK(RulesAfterBaseline(With(std::vector<double>(8, 9.5))) ==
        Rules{{}, {}, {}, {}, {}, {}, {}, {4}});
  // Not: seven below, then one above.
  CHECK(RulesAfterBaseline(With({9.5, 9.5, 9.5, 9.5, 9.5, 9.5, 9.5, 10.5})) ==
        Rules{{}, {}, {}, {}, {}, {}, {}, {}});
  // Not: a point on the centre line breaks the run.
  CHECK(RulesAfterBaseline(With({9.5, 9.5, 9.5, 10.0, 9.5, 9.5, 9.5, 9.5})) ==
        Rules{{}, {}, {}, {}, {}, {}, {}, {}});
  // Counted with the baseline's last point: 11 then seven at 10.5 are eight above.
  CHECK(RulesAfterBaseline(With(std::vector<double>(7, 10.5))) ==
        Rules{{}, {}, {}, {}, {}, {}, {4}});
}

TEST_CASE("One point can break several rules and is flagged with each") {
  // 12.5, 12.5 (rule 2 at the second), then 14: rules 1 and 2; then 11.5: rule 3 (4 of 5 > 1).
  CHECK(RulesAfterBaseline(With({12.5, 12.5, 14.0, 11.5})) == Rules{{}, {2}, {1, 2}, {3}});
}
