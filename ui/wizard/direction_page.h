#pragma once

// Step 2: direction calibration. Shows the robot moves, the per-hole displacements with their
// residuals, and the camera angle with its uncertainty.
#include "core/workflow/procedure.h"
#include "ui/wizard/step_page.h"

class QLabel;
class QTableWidget;

namespace drillcal::ui {

class CameraView;

class DirectionPage : public StepPage {
  Q_OBJECT
 public:
  explicit DirectionPage(QWidget* parent = nullptr);
  CameraView* cameraView() const { return camera_; }
  // Shows a completed direction calibration.
  void showResult(const workflow::DirectionStepResult& r);
  QString summaryText() const;

 private:
  CameraView* camera_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* moves_ = nullptr;
};

}  // namespace drillcal::ui
