#pragma once

// The operator wizard: installs the five step pages into the MainWindow, wires them to a
// WorkflowController (sessions, steps, dialogs, live camera frames) and gates Next on each page's
// verdict. Create it after the MainWindow and destroy it before (it joins the worker thread,
// which pushes frames into the pages' camera views).
#include "ui/frame_source.h"
#include "ui/main_window.h"
#include "ui/wizard/workflow_types.h"

#include <QObject>

#include <atomic>
#include <functional>
#include <memory>

namespace drillcal::ui {

class BasePage;
class DirectionPage;
class ExportPage;
class LaserPage;
class PositionPage;
class ReviewPage;
class StepPage;
class WorkflowController;

// A FrameSink that forwards to one target sink chosen in the GUI thread (or drops frames).
class FrameRouter : public FrameSink {
 public:
  void setTarget(FrameSink* target) { target_.store(target); }
  FrameSink* target() const { return target_.load(); }
  void PushFrame(CameraFrame frame) override;
  void PushError(const QString& message) override;

 private:
  std::atomic<FrameSink*> target_{nullptr};
};

class Wizard : public QObject {
  Q_OBJECT
 public:
  // Installs the pages into `window` (steps 1-5) using `window.settings()`.
  explicit Wizard(MainWindow& window, QObject* parent = nullptr);
  ~Wizard() override;

  // The controller of the current settings (replaced when the settings changed and a new session
  // starts).
  WorkflowController& controller() { return *controller_; }
  PositionPage* positionPage() const { return position_; }
  DirectionPage* directionPage() const { return direction_; }
  LaserPage* laserPage() const { return laser_; }
  BasePage* basePage() const { return base_; }
  ExportPage* exportPage() const { return export_; }
  // The session review screen (Review step), listing the session folder of the current settings.
  ReviewPage* reviewPage() const { return review_; }
  // The page of a workflow step.
  StepPage* page(WorkflowStep step) const;

  // Looks for the newest incomplete session in the session folder and offers it on the start
  // page (returns its path, empty when none).
  QString offerResumableSession();

  // Asks for the engineer's name and reason of an override; false when cancelled. Default: a
  // dialog. Tests replace it.
  using OverrideHandler = std::function<bool(StepPage& page, QString* engineer, QString* reason)>;
  void setOverrideHandler(OverrideHandler handler) { override_handler_ = std::move(handler); }

 signals:
  // A session is open (new or resumed) and the wizard moved to its first step to do.
  void sessionReady(const QString& path);

 private:
  void connectPage(StepPage* page, WorkflowStep step);
  // Creates the controller for the window's current settings and connects it.
  void makeController();
  // After the settings changed: a new controller (devices, session folder) for the next session.
  void applyChangedSettings();
  void onSessionOpened(const SessionInfo& info);
  void updateNext();
  void updateRouting();
  void requestOverride(StepPage* page, WorkflowStep step);
  void writeToRobot();
  void setSessionSteps(bool enabled);
  // A calibration step ran again: the results after `step` that depend on it are out of date.
  void invalidateAfter(WorkflowStep step);

  MainWindow& window_;
  std::unique_ptr<WorkflowController> controller_;
  FrameRouter router_;
  PositionPage* position_ = nullptr;
  DirectionPage* direction_ = nullptr;
  LaserPage* laser_ = nullptr;
  BasePage* base_ = nullptr;
  ExportPage* export_ = nullptr;
  ReviewPage* review_ = nullptr;
  OverrideHandler override_handler_;
  QString operator_name_;
  std::optional<WorkflowStep> running_;
  bool settings_changed_ = false;
};

}  // namespace drillcal::ui
