#pragma once

#include "ui/app_settings.h"
#include "ui/auth/sign_in.h"

#include <QMainWindow>

#include <array>
#include <vector>

class QLabel;
class QListWidget;
class QPushButton;
class QStackedWidget;

namespace drillcal::ui {

class DeviceStatusBar;
class PlantPublisher;
class StartPage;

// The screens of the operator application, in wizard order.
enum class WizardStep { kStart = 0, kPosition, kDirection, kLaser, kBase, kExport, kReview };
inline constexpr int kWizardStepCount = 7;

// "Start", "1 Position calibration", ..., "Review" (as shown in the step list).
QString WizardStepTitle(WizardStep step);
// File-name friendly name: "start", "1_position", ..., "review".
QString WizardStepSlug(WizardStep step);

// Verdict mark of a step in the step list (set by the wizard from each step's result).
enum class StepMark { kNone, kGreen, kAmber, kRed };

// Application shell: step list on the left, the current step's page, Back/Next, and the device
// status strip at the bottom. Shortcuts: Alt+N next, Alt+B back, Ctrl+0 start, Ctrl+1..5 steps,
// Ctrl+6 review, Ctrl+, settings, Ctrl+D test devices. Pages other than Start are placeholders
// until the wizard (ui/wizard) installs its pages with setStepPage().
class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(const AppSettings& settings, QWidget* parent = nullptr);
  ~MainWindow() override;

  StartPage* startPage() const { return start_page_; }
  DeviceStatusBar* deviceStatusBar() const { return status_bar_; }
  // Replaces the page of `step` (the window takes ownership; the old page is deleted).
  void setStepPage(WizardStep step, QWidget* page);
  QWidget* stepPage(WizardStep step) const;
  WizardStep currentStep() const;

  // Enables Next; when disabled, `reason` is shown next to the button.
  void setNextEnabled(bool enabled, const QString& reason = {});
  bool nextEnabled() const;
  // Lets the operator jump to `step` from the list and shortcuts (all enabled by default).
  void setStepEnabled(WizardStep step, bool enabled);
  bool stepEnabled(WizardStep step) const;
  // Coloured mark before a step's title.
  void setStepMark(WizardStep step, StepMark mark);

  const AppSettings& settings() const { return settings_; }
  // Publishes closed sessions to the plant library in the background (Settings > Plant library);
  // the app queues each closed session with it. Its line is plantStateLabel() (null until the
  // first run said something).
  PlantPublisher* plantPublisher() const { return publisher_; }
  QLabel* plantStateLabel() const { return plant_state_; }
  // Replaces the settings in use (does not save them) and updates the status strip.
  void applySettings(const AppSettings& settings);
  // Answers the settings dialog's sign-in for a tolerance change (default: the login dialog).
  // Tests answer instead.
  void setSignInHandler(SignInHandler handler) { sign_in_handler_ = std::move(handler); }

 public slots:
  void goToStep(drillcal::ui::WizardStep step);
  void next();
  void back();
  // Opens the settings dialog; on OK saves to QSettings and emits settingsChanged. A tolerance
  // change is accepted only with an engineer's sign-in (SettingsDialog), then recorded in the PC's
  // tolerance log before anything is saved.
  void openSettings();

 signals:
  void currentStepChanged(drillcal::ui::WizardStep step);
  void settingsChanged(const drillcal::ui::AppSettings& settings);
  // File > Test devices: read each device once and show what it got.
  void testDevicesRequested();
  // Tolerances were changed in the settings, signed by the engineer `who` (already in the PC's
  // tolerance log).
  void tolerancesChanged(const drillcal::auth::SignedInUser& who, const QString& description,
                         const std::vector<drillcal::ui::ToleranceChange>& changes);

 private:
  void buildMenus();
  void updateNavigation();
  void refreshStepItem(WizardStep step);
  QWidget* makePlaceholder(WizardStep step);
  // Gives the publisher and the review the plant database of the settings.
  void applyPlantSettings();

  AppSettings settings_;
  QListWidget* steps_ = nullptr;
  QStackedWidget* stack_ = nullptr;
  QLabel* title_ = nullptr;
  QLabel* next_reason_ = nullptr;
  QPushButton* back_ = nullptr;
  QPushButton* next_ = nullptr;
  StartPage* start_page_ = nullptr;
  DeviceStatusBar* status_bar_ = nullptr;
  PlantPublisher* publisher_ = nullptr;
  QLabel* plant_state_ = nullptr;
  bool next_allowed_ = true;
  SignInHandler sign_in_handler_;
  std::array<StepMark, kWizardStepCount> marks_{};
};

}  // namespace drillcal::ui
