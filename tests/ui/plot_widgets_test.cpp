#include "tests/ui/ui_test_app.h"
#include "ui/frame_trend_plot.h"
#include "ui/laser_fit_plot.h"

#include <QLineSeries>
#include <QScatterSeries>
#include <QTest>
#include <catch2/catch.hpp>

#include <cmath>

namespace drillcal::ui {
namespace {

// A laser fit as CalibrateLaser would report it for readings = -1.04 * h + 50.2 + e.
LaserCalibrationSummary FitOf(const std::vector<double>& h, const std::vector<double>& r) {
  LaserCalibrationSummary s;
  s.slope = -1.04;
  s.intercept_mm = 50.2;
  s.beam_angle_deg = RadToDeg(std::asin(1 / 1.04));
  for (std::size_t i = 0; i < h.size(); ++i)
    s.residuals_mm.push_back(r[i] - (s.slope * h[i] + s.intercept_mm));
  double ss = 0;
  for (double e : s.residuals_mm) ss += e * e;
  s.rms_mm = std::sqrt(ss / h.size());
  return s;
}

TEST_CASE("laser fit plot shows the points, the fitted line and the residuals in micrometres") {
  test::App();
  const std::vector<double> h{0, 2, 4, 6, 8, 10};
  const std::vector<double> e{0.002, -0.001, 0.0, 0.003, -0.002, -0.001};
  std::vector<double> r;
  for (std::size_t i = 0; i < h.size(); ++i) r.push_back(-1.04 * h[i] + 50.2 + e[i]);
  LaserFitPlot plot;
  plot.resize(900, 700);
  plot.setData(h, r, FitOf(h, r));
  plot.show();
  REQUIRE(QTest::qWaitForWindowExposed(&plot));
  CHECK(plot.problem().isEmpty());
  REQUIRE(plot.pointSeries()->count() == 6);
  CHECK(plot.pointSeries()->at(3) == QPointF(6, r[3]));
  REQUIRE(plot.fitSeries()->count() == 2);
  for (const QPointF& p : plot.fitSeries()->points()) CHECK(p.y() == Approx(-1.04 * p.x() + 50.2));
  CHECK(plot.fitSeries()->at(0).x() < 0);  // the line spans a little beyond the data
  CHECK(plot.fitSeries()->at(1).x() > 10);
  REQUIRE(plot.residualSeries()->count() == 6);
  CHECK(plot.residualSeries()->at(3).y() == Approx(3.0).margin(1e-9));  // 0.003 mm = 3 um
  test::Dump(plot.grab().toImage(), "plot_laser_fit");
}

TEST_CASE("laser fit plot refuses mismatched or non-finite data with a message") {
  test::App();
  LaserFitPlot plot;
  plot.setData({1, 2, 3}, {1, 2}, std::nullopt);
  CHECK(plot.problem().contains("3 gauge heights but 2 readings"));
  CHECK(plot.pointSeries()->count() == 0);
  plot.setData({1, std::nan(""), 3}, {1, 2, 3}, std::nullopt);
  CHECK(plot.problem().contains("point 2"));
  LaserCalibrationSummary bad;
  bad.residuals_mm = {0.1};
  plot.setData({1, 2, 3}, {1, 2, 3}, bad);
  CHECK(plot.problem().contains("1 residuals for 3 points"));
  plot.setData({1, 2, 3}, {3, 2, 1}, std::nullopt);  // points without a fit are fine
  CHECK(plot.problem().isEmpty());
  CHECK(plot.pointSeries()->count() == 3);
  CHECK(plot.fitSeries()->count() == 0);
}

TEST_CASE("trend plot draws six components sorted by date and skips broken sessions") {
  test::App();
  FrameTrendPlot plot;
  plot.resize(1000, 700);
  const QDateTime t0(QDate(2026, 3, 2), QTime(8, 0));
  std::vector<FrameTrendPoint> pts;
  for (int i = 4; i >= 0; --i)  // given newest first
    pts.push_back({t0.addDays(7 * i), XyzAbc{1.0 + 0.1 * i, -0.5, 0.2 * i, 0.01 * i, -0.02, 0.005},
                   QString::number(i)});
  pts.push_back({QDateTime(), XyzAbc{}, "no date"});
  pts.push_back({t0, XyzAbc{std::nan(""), 0, 0, 0, 0, 0}, "nan"});
  plot.setPoints(pts);
  plot.show();
  REQUIRE(QTest::qWaitForWindowExposed(&plot));
  CHECK(plot.skippedCount() == 2);
  for (int c = 0; c < 6; ++c) CHECK(plot.componentSeries(c)->count() == 5);
  const auto xs = plot.componentSeries(0)->points();
  for (int i = 1; i < xs.size(); ++i) CHECK(xs[i].x() > xs[i - 1].x());
  CHECK(xs.front().x() == double(t0.toMSecsSinceEpoch()));
  CHECK(xs.back().y() == Approx(1.4));
  CHECK(plot.componentSeries(2)->points().back().y() == Approx(0.8));
  CHECK(plot.componentSeries(3)->points().back().y() == Approx(0.04));
  test::Dump(plot.grab().toImage(), "plot_frame_trend");
}

TEST_CASE("trend plot: sessions minutes apart are minutes apart, labelled with the clock time") {
  test::App();
  FrameTrendPlot plot;
  plot.resize(1000, 700);
  const QDateTime t0(QDate(2026, 12, 17), QTime(9, 0));
  std::vector<FrameTrendPoint> pts;
  for (int i = 0; i < 3; ++i)  // ten minutes apart
    pts.push_back({t0.addSecs(600 * i), XyzAbc{1.0 + 0.1 * i, 0, 0, 0, 0, 0}, QString::number(i)});
  plot.setPoints(pts);
  CHECK(plot.timeFormat() == "HH:mm");
  const auto [from, to] = plot.timeRange();
  // The 20 minutes of sessions fill most of the axis (not a vertical line in a two-day range).
  const double span_s = from.secsTo(to);
  CHECK(span_s < 3600);
  CHECK(span_s >= 1200);
  CHECK(from <= t0);
  CHECK(to >= t0.addSecs(1200));
  // Sessions over weeks: dates; over two days: date and time.
  CHECK(TimeAxisFor(t0, t0.addDays(30)).format == "yyyy-MM-dd");
  CHECK(TimeAxisFor(t0, t0.addSecs(36 * 3600)).format == "MM-dd HH:mm");
  CHECK(TimeAxisFor(t0, t0.addSecs(3600)).title.contains("2026-12-17"));
  test::Dump(plot.grab().toImage(), "plot_frame_trend_minutes");
}

}  // namespace
}  // namespace drillcal::ui
