#pragma once

// Step 4: base detection. The operator chooses three-hole (direct and least squares side by
// side) or two-hole; while the datum holes are measured the camera view shows every image; then
// each method's compensation frame with its residuals, inter-hole distance checks, uncertainty
// and predicted error at the program's holes, and a 3D view of nominal vs measured holes.
#include "ui/auth/sign_in.h"
#include "ui/wizard/step_page.h"
#include "ui/wizard/workflow_types.h"

#include <QFutureWatcher>

#include <functional>
#include <map>
#include <optional>

class QLabel;
class QPushButton;
class QSpinBox;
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
  // shown: re-measure (the operator's; asks why with the reason asker), exclude from the fit and
  // include again (they change the frame: an engineer's sign-in with a reason, kResolve, through
  // the sign-in asker; the verified name is audited). Every reason is stored.
  QTableWidget* holeTable() const { return holes_; }
  QPushButton* remeasureButton() const { return remeasure_; }
  QPushButton* excludeButton() const { return exclude_; }
  // Base detection was refused by a head check: the engineer's override button is offered (it asks
  // for an engineer's sign-in and a reason; the verified name, role and the reason are stored in
  // the audit log when the step runs).
  void showHeadCheckRefusal(const QString& reason);
  QPushButton* headCheckOverrideButton() const { return head_override_; }
  // Asks the technician why (title, prompt); nullopt when cancelled. Default: a text dialog.
  using ReasonAsker = std::function<std::optional<QString>(const QString&, const QString&)>;
  void setReasonAsker(ReasonAsker asker) { ask_reason_ = std::move(asker); }
  // Asks for a verified sign-in (ui/auth/sign_in.h); nullopt when none, with the last refusal in
  // `refusal`. Default: AskSignIn with the login dialog. The wizard sets its own.
  using SignInAsker =
      std::function<std::optional<SignedIn>(const SignInRequest& request, QString* refusal)>;
  void setSignInAsker(SignInAsker asker) { sign_in_ = std::move(asker); }
  // Selects the row of hole `id` in the table (false when it is not there).
  bool selectHole(const QString& id);
  // The comparison shown for a re-solved run (empty for a measured one).
  QString comparisonText() const;
  // A zoned part (docs/CELL_CONFIG.md, "Zones"): one row per zone of the cell (name, base index,
  // datum holes, verdict, predicted error at its program holes, measured or not yet); hidden on a
  // part without zones. Clicking a measured zone's row shows that zone's run.
  QTableWidget* zoneTable() const { return zone_table_; }
  // Shows the newest run of zone `name` received on this page (false when there is none).
  bool showZone(const QString& name);

  // The plan panel, shown before measuring (docs/UNCERTAINTY.md, "Plan for the tolerance"): the
  // core's PredictBasePlanOptions for the cell's datum holes and roles, the captures per hole and
  // the chosen method, against the cell's program_hole_tolerance_mm, with the effect of one
  // capture more and of making the check holes fit holes. The spin box starts at the cell file's
  // repeats_per_hole; the step measures with its value (another value is audited).
  void setPlanInputs(const workflow::CellConfig& cfg, const HeadCalibration& head);
  // The same from a session file: its cell configuration and the head calibration its steps 1-3
  // give (false, panel unchanged, when it has neither yet).
  bool loadPlanFromSession(const QString& path);
  QString planText() const;
  QSpinBox* planRepeatsBox() const { return plan_repeats_; }
  // The prediction runs off the GUI thread (20 000 draws per option): true once the plan shown is
  // the one for the current inputs, processing events for at most `timeout_ms` (tests).
  bool waitForPlan(int timeout_ms = 60000);

 signals:
  void holeEditRequested(const drillcal::ui::HoleEdit& edit);
  void headCheckOverrideRequested(const QString& engineer, const QString& reason);

 private:
  void requestEdit(HoleEdit::Kind kind);
  void requestHeadCheckOverride();
  std::optional<QString> askText(const QString& title, const QString& prompt);
  void updatePlan();
  void planPredicted();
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
  QPushButton* head_override_ = nullptr;
  QLabel* comparison_ = nullptr;
  QTableWidget* zone_table_ = nullptr;
  std::map<QString, BaseOutcome> zone_runs_;  // the newest run of each zone shown on this page
  void showZoneOverview(const BaseOutcome& o);
  QString plan_html_;  // the plan panel's text (shown in the left panel before measuring)
  QSpinBox* plan_repeats_ = nullptr;
  std::optional<workflow::CellConfig> plan_cfg_;
  std::optional<HeadCalibration> plan_head_;
  // What the background prediction returns (QFuture needs a default-constructible value).
  struct PlanPrediction {
    std::optional<workflow::BasePlanOptions> options;
    QString error;
    int file_repeats = 1;
    double robot_repeatability_mm = 0;
  };
  QFutureWatcher<PlanPrediction>* plan_watcher_ = nullptr;
  bool plan_again_ = false;  // the inputs changed while a prediction ran
  ReasonAsker ask_reason_;
  SignInAsker sign_in_;
  std::optional<BaseOutcome> outcome_;
  double last_laser_mm_ = 0;
};

// Rich text of one method's result in `outcome` (frame, residuals, distances, uncertainty,
// predicted error at the program holes), or why it could not run.
QString BaseMethodHtml(const BaseOutcome& outcome, BaseMethod method);

}  // namespace drillcal::ui
