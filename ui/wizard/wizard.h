#pragma once

// The operator wizard: installs the five step pages into the MainWindow, wires them to a
// WorkflowController (sessions, steps, dialogs, live camera frames) and gates Next on each page's
// verdict. Create it after the MainWindow and destroy it before (it joins the worker thread,
// which pushes frames into the pages' camera views).
#include "ui/auth/sign_in.h"
#include "ui/frame_source.h"
#include "ui/main_window.h"
#include "ui/wizard/workflow_types.h"

#include <QObject>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>

namespace drillcal::ui {

class BaseDetectionPage;
class DirectionPage;
class ExportPage;
class LaserPage;
class PositionPage;
class ReviewPage;
class StepPage;
class WorkflowController;

// A FrameSink that forwards to one target sink chosen in the GUI thread (or drops frames). Once
// setTarget() returned, no frame reaches the previous target (a page can be deleted then).
class FrameRouter : public FrameSink {
 public:
  void setTarget(FrameSink* target);
  FrameSink* target() const;
  void PushFrame(CameraFrame frame) override;
  void PushError(const QString& message) override;

 private:
  mutable std::mutex mutex_;
  FrameSink* target_ = nullptr;
};

class Wizard : public QObject {
  Q_OBJECT
 public:
  // Installs the pages into `window` (steps 1-5) using `window.settings()`. The step pages belong
  // to one session: every session that opens (new or resumed) gets new, empty page objects.
  explicit Wizard(MainWindow& window, QObject* parent = nullptr);
  ~Wizard() override;

  // The controller of the current settings (replaced when the settings changed and a new session
  // starts).
  WorkflowController& controller() { return *controller_; }
  PositionPage* positionPage() const { return position_; }
  DirectionPage* directionPage() const { return direction_; }
  LaserPage* laserPage() const { return laser_; }
  BaseDetectionPage* baseDetectionPage() const { return base_; }
  ExportPage* exportPage() const { return export_; }
  // The session review screen (Review step), listing the session folder of the current settings.
  ReviewPage* reviewPage() const { return review_; }
  // The page of a workflow step.
  StepPage* page(session::Step step) const;

  // Looks for the newest incomplete session in the session folder and offers it on the start
  // page (returns its path, empty when none).
  QString offerResumableSession();

  // Asks for an engineer's sign-in (name, password, reason) for an override: accepting a result
  // that is not green, the plausibility gate, the head check (docs/ROLES.md). Each answer is
  // verified against the users file of the settings; a refusal is shown with the next question.
  // Default: LoginDialog. Tests replace it.
  using OverrideHandler = SignInHandler;
  void setOverrideHandler(OverrideHandler handler) { override_handler_ = std::move(handler); }
  // Asks for the electronic sign-off of a robot write (any user's name and password), after the
  // write was confirmed and before anything is written. Default: LoginDialog. Tests replace it.
  void setSignOffHandler(SignInHandler handler) { sign_off_handler_ = std::move(handler); }
  // The Test devices dialog (created on first use; nullptr before).
  class TestDevicesDialog* testDevicesDialog() const {
    return test_dialog_;
  }
  // Asks the operator to confirm a robot write (default: WriteConfirmDialog); kept for every
  // controller the wizard creates. Tests replace it.
  using WriteHandler = std::function<bool(const robot_export::WritePreview& preview)>;
  void setWriteHandler(WriteHandler handler);

  // Asks where "Finish session and write the report" writes the PDF (given the suggested path
  // next to the session file; empty: cancelled, nothing is finished). Default: a save dialog.
  // Tests replace it.
  using ReportChooser = std::function<QString(const QString& suggested)>;
  void setReportChooser(ReportChooser chooser) { report_chooser_ = std::move(chooser); }

 signals:
  // A session was finished from the export page (its file closed) and its report written to
  // `report` (empty when the report failed: the start page says why).
  void sessionFinished(const QString& path, const QString& report);
  // A session is open (new or resumed) and the wizard moved to its first step to do.
  void sessionReady(const QString& path);

 private:
  void connectPage(StepPage* page, session::Step step);
  // New, empty step pages for a session (the old ones are deleted).
  void installSessionPages();
  // Mirrors the worker's session state: results no longer current, exportable frames.
  void applySnapshot(const SessionSnapshot& snapshot);
  // True when a result from the controller belongs to the session the pages show.
  bool showsResults() const { return !opening_; }
  // Creates the controller for the window's current settings and connects it.
  void makeController();
  // After the settings changed: a new controller (devices, session folder) for the next session.
  void applyChangedSettings();
  void onSessionOpened(const SessionInfo& info);
  void updateNext();
  void updateRouting();
  void requestOverride(StepPage* page, session::Step step);
  void writeToRobot();
  void writeZonesToRobot();
  // "Finish session and write the report": asks for the PDF, then the controller finishes.
  void finishSession();
  void onSessionFinished(const QString& path, const QString& error);
  void setSessionSteps(bool enabled);

  MainWindow& window_;
  std::unique_ptr<WorkflowController> controller_;
  FrameRouter router_;
  PositionPage* position_ = nullptr;
  DirectionPage* direction_ = nullptr;
  LaserPage* laser_ = nullptr;
  BaseDetectionPage* base_ = nullptr;
  ExportPage* export_ = nullptr;
  ReviewPage* review_ = nullptr;
  OverrideHandler override_handler_;
  SignInHandler sign_off_handler_;
  WriteHandler write_handler_;
  ReportChooser report_chooser_;
  QString pending_report_;  // where the report of the session being finished goes
  class TestDevicesDialog* test_dialog_ = nullptr;
  std::optional<session::Step> running_;
  bool settings_changed_ = false;
  bool opening_ = false;  // a session is being opened: results of the old one are dropped
  bool export_gate_refused_ = false;  // the last write was refused by the plausibility gate
  bool export_gate_zones_ = false;    // ... and it was "write every zone"
};

}  // namespace drillcal::ui
