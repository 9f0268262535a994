#pragma once

// Step 3: laser calibration and zero. Shows the gauge heights table with the readings and fit
// residuals, the fit plot, the beam angle and the laser zero s_z0.
#include "ui/wizard/step_page.h"
#include "ui/wizard/workflow_types.h"

class QLabel;
class QTableWidget;

namespace drillcal::ui {

class LaserFitPlot;

class LaserPage : public StepPage {
  Q_OBJECT
 public:
  explicit LaserPage(QWidget* parent = nullptr);
  // Shows a completed laser calibration and zero; the verdict is the worse of the two.
  void showResult(const LaserAndZeroResult& r);
  // Shows a reading taken during the step (live data).
  void showReading(double mm);
  LaserFitPlot* plot() const { return plot_; }
  QString summaryText() const;

 private:
  LaserFitPlot* plot_ = nullptr;
  QLabel* live_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  int readings_ = 0;
};

}  // namespace drillcal::ui
