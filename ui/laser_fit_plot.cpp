#include "ui/laser_fit_plot.h"

#include "ui/chart_style.h"

#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace drillcal::ui {
namespace {

QChartView* MakeView(QChart* chart, QWidget* parent) {
  chart->setMargins(QMargins(4, 2, 8, 2));  // the default 20 px cost the plots their labels
  auto* view = new QChartView(chart, parent);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(130);  // two of them fit a 1280x800 window at the 11 pt font
  return view;
}

}  // namespace

LaserFitPlot::LaserFitPlot(QWidget* parent) : QWidget(parent) {
  fit_chart_ = new QChart;
  StyleChart(fit_chart_);
  points_ = new QScatterSeries(fit_chart_);
  points_->setName(tr("Measured readings"));
  points_->setMarkerSize(11);
  points_->setColor(QColor(30, 110, 200));
  line_ = new QLineSeries(fit_chart_);
  line_->setName(tr("Least-squares fit"));
  line_->setPen(QPen(QColor(220, 120, 0), 2.5));
  fit_chart_->addSeries(line_);
  fit_chart_->addSeries(points_);
  fit_x_ = new QValueAxis(fit_chart_);
  fit_y_ = new QValueAxis(fit_chart_);
  StyleAxis(fit_x_, tr("Gauge height (mm)"));
  StyleAxis(fit_y_, tr("Reading (mm)"));
  // The title names the dots and the line: no legend, the plot keeps the height (at 1280x800 the
  // charts are some 180 and 120 px high).
  fit_chart_->legend()->hide();
  fit_chart_->addAxis(fit_x_, Qt::AlignBottom);
  fit_chart_->addAxis(fit_y_, Qt::AlignLeft);
  for (auto* s : {static_cast<QXYSeries*>(points_), static_cast<QXYSeries*>(line_)}) {
    s->attachAxis(fit_x_);
    s->attachAxis(fit_y_);
  }

  residual_chart_ = new QChart;
  StyleChart(residual_chart_);
  // The unit in the title, not on a vertical axis title: the residual chart is about 70 px high
  // at 1280x800, too short for "Residual (µm)" upright (it was elided to "Residua...").
  residual_chart_->setTitle(tr("Residual: reading - fit (µm)"));
  residuals_ = new QScatterSeries(residual_chart_);
  residuals_->setName(tr("Residual"));
  residuals_->setMarkerSize(10);
  residuals_->setColor(QColor(200, 60, 60));
  zero_ = new QLineSeries(residual_chart_);
  zero_->setPen(QPen(QColor(120, 120, 120), 1, Qt::DashLine));
  residual_chart_->addSeries(zero_);
  residual_chart_->addSeries(residuals_);
  residual_chart_->legend()->hide();
  res_x_ = new QValueAxis(residual_chart_);
  res_y_ = new QValueAxis(residual_chart_);
  // The same gauge-height ticks as the fit right above it; its title is there.
  StyleAxis(res_x_, QString());
  res_x_->setTitleVisible(false);
  StyleAxis(res_y_, QString());
  res_y_->setTitleVisible(false);
  residual_chart_->addAxis(res_x_, Qt::AlignBottom);
  residual_chart_->addAxis(res_y_, Qt::AlignLeft);
  for (auto* s : {static_cast<QXYSeries*>(residuals_), static_cast<QXYSeries*>(zero_)}) {
    s->attachAxis(res_x_);
    s->attachAxis(res_y_);
  }

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(MakeView(fit_chart_, this), 3);
  layout->addWidget(MakeView(residual_chart_, this), 2);
  clear(tr("No laser calibration data yet."));
}

void LaserFitPlot::clear(const QString& problem) {
  problem_ = problem;
  points_->clear();
  line_->clear();
  residuals_->clear();
  zero_->clear();
  fit_chart_->setTitle(problem);
  fit_x_->setRange(0, 1);
  fit_y_->setRange(0, 1);
  res_x_->setRange(0, 1);
  res_y_->setRange(-1, 1);
}

void LaserFitPlot::setData(const std::vector<double>& h, const std::vector<double>& r,
                           const std::optional<LaserCalibrationSummary>& fit) {
  if (h.size() != r.size()) {
    clear(tr("Cannot plot: %1 gauge heights but %2 readings.").arg(h.size()).arg(r.size()));
    return;
  }
  if (h.empty()) {
    clear(tr("No laser calibration data yet."));
    return;
  }
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (!std::isfinite(h[i]) || !std::isfinite(r[i])) {
      clear(tr("Cannot plot: point %1 is not a number (gauge %2, reading %3).")
                .arg(i + 1)
                .arg(h[i])
                .arg(r[i]));
      return;
    }
  }
  if (fit && !fit->residuals_mm.empty() && fit->residuals_mm.size() != h.size()) {
    clear(tr("Cannot plot: the fit has %1 residuals for %2 points.")
              .arg(fit->residuals_mm.size())
              .arg(h.size()));
    return;
  }
  problem_.clear();
  points_->clear();
  line_->clear();
  residuals_->clear();
  zero_->clear();
  double hlo = *std::min_element(h.begin(), h.end()), hhi = *std::max_element(h.begin(), h.end());
  double rlo = *std::min_element(r.begin(), r.end()), rhi = *std::max_element(r.begin(), r.end());
  for (std::size_t i = 0; i < h.size(); ++i) points_->append(h[i], r[i]);
  PadRange(hlo, hhi, 0.08, 0.1);
  fit_x_->setRange(hlo, hhi);
  fit_x_->applyNiceNumbers();
  hlo = fit_x_->min();
  hhi = fit_x_->max();
  const bool have_fit = fit && std::isfinite(fit->slope) && std::isfinite(fit->intercept_mm);
  if (have_fit) {
    for (double x : {hlo, hhi}) {  // the line spans the whole axis
      const double y = fit->slope * x + fit->intercept_mm;
      line_->append(x, y);
      rlo = std::min(rlo, y);
      rhi = std::max(rhi, y);
    }
    // The fit's numbers (slope, beam angle with its sigma, RMS) are in the table beside the plot
    // with all their digits; in the title they were elided at 1280x800.
    fit_chart_->setTitle(tr("Readings (dots) and least-squares fit (line)"));
  } else {
    fit_chart_->setTitle(tr("Laser calibration: %1 readings (no fit yet)").arg(h.size()));
  }
  PadRange(rlo, rhi, 0.05, 0.1);
  fit_y_->setRange(rlo, rhi);
  fit_y_->applyNiceNumbers();
  res_x_->setRange(hlo, hhi);
  res_x_->setTickCount(fit_x_->tickCount());  // the same ticks as the fit above it
  zero_->append(hlo, 0);
  zero_->append(hhi, 0);
  double ulo = 0, uhi = 0;
  if (fit && !fit->residuals_mm.empty()) {
    for (std::size_t i = 0; i < h.size(); ++i) {
      const double um = fit->residuals_mm[i] * 1000.0;
      if (!std::isfinite(um)) continue;
      residuals_->append(h[i], um);
      ulo = std::min(ulo, um);
      uhi = std::max(uhi, um);
    }
  }
  const double m = std::max({std::abs(ulo), std::abs(uhi), 1.0}) * 1.2;
  res_y_->setRange(-m, m);
  res_y_->applyNiceNumbers();
}

}  // namespace drillcal::ui
