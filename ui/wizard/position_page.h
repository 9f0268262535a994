#pragma once

// Step 1: position calibration. Shows the plate image with the identified holes P1..P5, the
// pixel scale with its uncertainty and the spindle position in the visual frame.
#include "core/workflow/procedure.h"
#include "ui/wizard/step_page.h"

class QLabel;
class QTableWidget;

namespace drillcal::ui {

class CameraView;

class PositionPage : public StepPage {
  Q_OBJECT
 public:
  explicit PositionPage(QWidget* parent = nullptr);
  CameraView* cameraView() const { return camera_; }
  // Shows a completed position calibration (the captured image with its holes and the numbers).
  void showResult(const workflow::PositionStepResult& r);
  QString summaryText() const;

 private:
  CameraView* camera_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* holes_ = nullptr;
};

}  // namespace drillcal::ui
