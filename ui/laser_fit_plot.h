#pragma once

#include "core/calibration/calibration.h"

#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

class QChart;
class QChartView;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace drillcal::ui {

// Laser calibration plot (step 3): gauge height vs laser reading with the fitted line above, and
// the fit residuals in micrometres below. Shows what CalibrateLaser computed; fits nothing itself.
class LaserFitPlot : public QWidget {
  Q_OBJECT
 public:
  explicit LaserFitPlot(QWidget* parent = nullptr);

  // Gauge heights and readings (mm, same length) and the fit (its residuals_mm, if present, must
  // have one entry per point). Mismatched or non-finite input is shown as a message, not plotted.
  void setData(const std::vector<double>& gauge_heights_mm, const std::vector<double>& readings_mm,
               const std::optional<LaserCalibrationSummary>& fit);
  // Why the data could not be plotted (empty when it was).
  QString problem() const { return problem_; }

  // The series, for tests and for styling by the embedding page.
  QScatterSeries* pointSeries() const { return points_; }
  QLineSeries* fitSeries() const { return line_; }
  QScatterSeries* residualSeries() const { return residuals_; }

 private:
  void clear(const QString& problem);

  QChart* fit_chart_ = nullptr;
  QChart* residual_chart_ = nullptr;
  QScatterSeries* points_ = nullptr;
  QLineSeries* line_ = nullptr;
  QScatterSeries* residuals_ = nullptr;
  QLineSeries* zero_ = nullptr;
  QValueAxis* fit_x_ = nullptr;
  QValueAxis* fit_y_ = nullptr;
  QValueAxis* res_x_ = nullptr;
  QValueAxis* res_y_ = nullptr;
  QString problem_;
};

}  // namespace drillcal::ui
