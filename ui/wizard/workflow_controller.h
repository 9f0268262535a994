#pragma once

// The GUI-thread facade of the operator workflow: it starts a worker thread that owns the devices
// (the virtual cell when the settings say "virtual") and the session file, runs one step at a time
// on request and reports the results back as queued signals (copies). Motions and manual actions
// the worker needs are asked in the GUI thread through the handlers below (dialogs by default);
// nothing is started before the first request, so start-up stays fast.
#include "core/auth/roles.h"
#include "core/export/frame_writer.h"
#include "ui/app_settings.h"
#include "ui/device_status_bar.h"
#include "ui/frame_source.h"
#include "ui/session_request.h"
#include "ui/wizard/workflow_types.h"

#include <QObject>
#include <QPointer>
#include <nlohmann/json.hpp>

#include <functional>
#include <memory>

class QThread;
class QWidget;

namespace drillcal::devices {
class VirtualCellHost;
}

namespace drillcal::ui {

class WorkflowWorker;

class WorkflowController : public QObject {
  Q_OBJECT
 public:
  // Uses the devices and session folder of `settings`.
  explicit WorkflowController(const AppSettings& settings, QObject* parent = nullptr);
  // Stops a running step (motions are refused, devices closed) and joins the worker thread.
  ~WorkflowController() override;

  // Asks the operator to confirm one motion (GUI thread); default: MotionDialog.
  using MotionHandler = std::function<MotionAnswer(const MotionRequest& request)>;
  // Asks the operator to do something by hand; true when done (false cancels the step).
  using OperatorHandler = std::function<bool(const workflow::OperatorRequest& request)>;
  void setMotionHandler(MotionHandler handler) { motion_handler_ = std::move(handler); }
  void setOperatorHandler(OperatorHandler handler) { operator_handler_ = std::move(handler); }
  // Asks the operator to confirm a robot write (old value -> new value, verdict); true writes.
  // Default: WriteConfirmDialog. Never answered automatically, not even on the virtual cell.
  using WriteHandler = std::function<bool(const robot_export::WritePreview& preview)>;
  void setWriteHandler(WriteHandler handler) { write_handler_ = std::move(handler); }
  // After the confirmation, the electronic sign-off of the write (docs/ROLES.md): the verified
  // user who signs it, nullopt refuses the write. Without a handler nothing is written.
  using SignOffHandler =
      std::function<std::optional<auth::SignedInUser>(const robot_export::WritePreview& preview)>;
  void setSignOffHandler(SignOffHandler handler) { sign_off_handler_ = std::move(handler); }
  // The one sign-off of "write every zone" (every zone's preview, in the zones' order). Without a
  // handler nothing is written.
  using ZoneSignOffHandler = std::function<std::optional<auth::SignedInUser>(
      const std::vector<workflow::ZoneWriteLine>& zones)>;
  void setZoneSignOffHandler(ZoneSignOffHandler handler) {
    zone_sign_off_handler_ = std::move(handler);
  }
  // Parent of the default dialogs.
  void setDialogParent(QWidget* parent) { dialog_parent_ = parent; }

  // Every frame the worker grabs (live and during steps) goes to `sink` (not owned; set before the
  // first request, valid until the controller is destroyed).
  void setFrameSink(FrameSink* sink) { frame_sink_ = sink; }
  // Live frames while no step runs: the camera streams at its rate (at most the settings'
  // live_max_fps), each frame with the holes the live detector finds in it (default on).
  void setLiveView(bool on);

  // True when the settings select the virtual cell.
  bool isVirtualCell() const { return virtual_cell_; }
  // Virtual cell only: confirm every motion and manual action without asking (tests,
  // screenshots). Ignored (returns false) on a real cell.
  bool setAutoConfirm(bool on);
  bool autoConfirm() const;

  // Folder of the session files: AppSettings::session_directory, or AppDataLocation/sessions.
  static QString SessionDirectory(const AppSettings& settings);
  QString sessionDirectory() const { return SessionDirectory(settings_); }
  // The open session file (empty before newSession/resumeSession succeeded).
  QString sessionPath() const { return session_path_; }
  // True while a request runs in the worker.
  bool busy() const { return pending_ > 0; }

 public slots:
  // Connects the devices and creates a session file in the session folder.
  void newSession(const drillcal::ui::NewSessionRequest& request);
  // Connects the devices and continues the session in `path` where it stopped.
  void resumeSession(const QString& path);
  // The measurement steps (each needs the previous ones).
  void runPosition();
  void runDirection();
  void runLaser();
  // `repeats_per_hole`: captures per datum hole (the plan panel's; 0: the cell file's).
  void runBase(drillcal::ui::BaseChoice choice, int repeats_per_hole = 0);
  // Re-measures, excludes or includes one datum hole of a stored base run and re-solves it (a new
  // run; baseDone with it, or stepFailed with why nothing changed).
  void editHole(const drillcal::ui::HoleEdit& edit);
  // An engineer lets base detection run although a head check refused it (this session's
  // following runs; audited when used).
  void overrideHeadCheck(const QString& engineer, const QString& reason);
  void runHeadCheck(const QString& cell, const QString& operator_name);
  // Writes a frame stored in the open session: gate, read the current BASE_DATA[n], the operator's
  // confirmation, write, read back, audit (KUKA; the virtual cell's robot is a KUKA).
  void writeToRobot(const drillcal::ui::RobotWriteOrder& order);
  // Writes the newest frame of every compensation zone of the open session to its own
  // BASE_DATA[n]: every zone's current value read, each zone confirmed (the write handler, before
  // anything is written), one sign-off naming every zone and base index, then zone after zone
  // written and read back, all audited (zoneWriteDone).
  void writeZonesToRobot(const drillcal::ui::ZoneWriteOrder& order);
  // After a step stopped part-way: moves the robot back to where the step started (confirmed).
  void returnToStepStart();
  // Reads each device once and reports what it got (devicesTested).
  void testDevices();
  // Records an engineer's acceptance of a non-green verdict in the session's audit log.
  void recordOverride(drillcal::session::Step step, const QString& engineer, const QString& reason,
                      const drillcal::Acceptance& acceptance);
  // Records an export of the session in `session_path` saved to a file (audited with the session's
  // operator) and marks the export step completed.
  void recordExportSaved(const QString& file, const QString& format, const QString& session_path);
  // Finishes the session in `session_path` (workflow::OpenSession::Finish: refused unless it is
  // the open session and every planned step is completed): "session finished" audited, the file
  // closed and whole. sessionFinished reports it.
  void finishSession(const QString& session_path);
  // Records a change of the tolerances in the open session's audit log (when one is open).
  void recordToleranceChange(const QString& who, const QString& what,
                             const nlohmann::json& details);
  // Cancels the running step at its next device call.
  void cancelStep();

 public:
  // Tests: runs `fn` on the virtual cell's host in the worker thread (e.g. to inject a device
  // fault); nothing happens on a real cell.
  void withVirtualCell(std::function<void(devices::VirtualCellHost&)> fn);

 signals:
  void deviceStatusChanged(drillcal::ui::DeviceKind kind, const drillcal::ui::DeviceStatus& status);
  void sessionOpened(const drillcal::ui::SessionInfo& info);
  void sessionFailed(const QString& message);
  void stepStarted(drillcal::session::Step step);
  // One line about what the step is doing ("moving: search for P2").
  void stepProgress(drillcal::session::Step step, const QString& text);
  // The step stopped; `message` is the device's or procedure's sentence.
  // `cancelled`: the operator cancelled the step or declined one of its motions (the page says
  // which button repeats it).
  void stepFailed(drillcal::session::Step step, const QString& message, bool cancelled = false);
  void positionDone(const drillcal::workflow::PositionStepResult& result);
  void directionDone(const drillcal::workflow::DirectionStepResult& result);
  void laserDone(const drillcal::ui::LaserAndZeroResult& result);
  void baseDone(const drillcal::ui::BaseOutcome& outcome);
  // Base detection was refused by the head-check gate (`reason`: the checks and quantities).
  void headCheckRefused(const QString& reason);
  void headCheckDone(const drillcal::ui::HeadCheckReport& report);
  void robotWriteDone(const drillcal::ui::RobotWriteReport& report);
  void zoneWriteDone(const drillcal::ui::ZoneWriteReport& report);
  // What the open session holds (after it opened, after every step, when it closed).
  void sessionStateChanged(const drillcal::ui::SessionSnapshot& snapshot);
  // A step stopped with the robot away from where the step started.
  void robotAwayFromStepStart(drillcal::session::Step step,
                              const drillcal::ui::RobotPosition& position);
  void robotReturnedToStepStart(drillcal::session::Step step);
  void devicesTested(const drillcal::ui::DeviceTestReport& report);
  // Step 4: one datum hole measured ("datum hole P2 measured (2 of 4): centre ... laser ...").
  void datumHoleMeasured(const QString& text);
  // A laser reading taken during a step, mm.
  void laserReading(double mm);
  // An audit entry could not be written.
  void auditFailed(const QString& message);
  // The session in `path` was finished (`error` empty: audited, its file closed, no session open
  // now) or not (`error` says why; the session stays open as it was).
  void sessionFinished(const QString& path, const QString& error);
  void busyChanged(bool busy);

 private:
  friend class WorkflowWorker;
  void post(std::function<void(WorkflowWorker&)> job, bool counts_as_request = true);
  void ensureThread();
  void requestDone();
  MotionAnswer askMotion(const MotionRequest& request);
  bool askOperator(const workflow::OperatorRequest& request);
  bool askWrite(const robot_export::WritePreview& preview);
  std::optional<auth::SignedInUser> askSignOff(const robot_export::WritePreview& preview);
  std::optional<auth::SignedInUser> askZoneSignOff(
      const std::vector<workflow::ZoneWriteLine>& zones);

  AppSettings settings_;
  bool virtual_cell_ = true;
  FrameSink* frame_sink_ = nullptr;
  QThread* thread_ = nullptr;
  WorkflowWorker* worker_ = nullptr;
  bool live_view_ = true;
  bool auto_confirm_ = false;
  int pending_ = 0;
  QString session_path_;
  MotionHandler motion_handler_;
  OperatorHandler operator_handler_;
  WriteHandler write_handler_;
  SignOffHandler sign_off_handler_;
  ZoneSignOffHandler zone_sign_off_handler_;
  QPointer<QWidget> dialog_parent_;
};

}  // namespace drillcal::ui
