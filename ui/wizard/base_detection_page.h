#pragma once

// Step 4: base detection. The operator chooses three-hole (direct and least squares side by
// side) or two-hole; while the datum holes are measured the camera view shows every image; then
// each method's compensation frame with its residuals, inter-hole distance checks, uncertainty
// and predicted error at the program's holes, and a 3D view of nominal vs measured holes.
#include "ui/wizard/step_page.h"
#include "ui/wizard/workflow_types.h"

#include <functional>
#include <optional>

class QLabel;
class QPushButton;
class QRadioButton;
class QTableWidget;

namespace drillcal::ui {

class CameraView;
class SceneView;

class BaseDetectionPage : public StepPage {
  Q_OBJECT
 public:
  explicit BaseDetectionPage(QWidget* parent = nullptr);
  CameraView* cameraView() const { return camera_; }
  SceneView* sceneView() const { return scene_; }
  // The method set the operator chose.
  BaseChoice choice() const;
  void setChoice(BaseChoice choice);
  // Shows a completed base detection (the verdict is the chosen primary method's).
  void showResult(const BaseOutcome& outcome);
  // Progress text of the datum-hole measurement (from the controller).
  void showProgress(const QString& text);
  // A laser reading taken during the step.
  void showReading(double mm);
  // The method whose frame is exported: least squares (three-hole) or two-hole.
  BaseMethod primaryMethod() const;
  const std::optional<BaseOutcome>& outcome() const { return outcome_; }
  QString methodText(BaseMethod m) const;

  // The datum hole table (most suspect first) and the buttons that change one hole of the run
  // shown: re-measure, exclude from the fit, include again. Each asks why (the reason is stored).
  QTableWidget* holeTable() const { return holes_; }
  QPushButton* remeasureButton() const { return remeasure_; }
  QPushButton* excludeButton() const { return exclude_; }
  // Asks the technician why (title, prompt); nullopt when cancelled. Default: a text dialog.
  using ReasonAsker = std::function<std::optional<QString>(const QString&, const QString&)>;
  void setReasonAsker(ReasonAsker asker) { ask_reason_ = std::move(asker); }
  // Selects the row of hole `id` in the table (false when it is not there).
  bool selectHole(const QString& id);
  // The comparison shown for a re-solved run (empty for a measured one).
  QString comparisonText() const;

 signals:
  void holeEditRequested(const drillcal::ui::HoleEdit& edit);

 private:
  void requestEdit(HoleEdit::Kind kind);
  void updateEditButtons();
  QString selectedHole() const;

  CameraView* camera_ = nullptr;
  SceneView* scene_ = nullptr;
  QRadioButton* three_ = nullptr;
  QRadioButton* two_ = nullptr;
  QLabel* progress_ = nullptr;
  QLabel* left_panel_ = nullptr;
  QLabel* right_panel_ = nullptr;
  QLabel* truth_ = nullptr;
  QTableWidget* holes_ = nullptr;
  QPushButton* remeasure_ = nullptr;
  QPushButton* exclude_ = nullptr;
  QLabel* comparison_ = nullptr;
  ReasonAsker ask_reason_;
  std::optional<BaseOutcome> outcome_;
  double last_laser_mm_ = 0;
};

// Rich text of one method's result in `outcome` (frame, residuals, distances, uncertainty,
// predicted error at the program holes), or why it could not run.
QString BaseMethodHtml(const BaseOutcome& outcome, BaseMethod method);

}  // namespace drillcal::ui
