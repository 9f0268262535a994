#pragma once

// The worker side of the workflow controller: a thread shell. It lives in the controller's QThread,
// runs the job queue and owns the cell's devices (devices::CellDevices) and the open session
// (core/workflow: CalibrationSession, SessionRunner, the writer); each job calls them and posts
// the outcome to the controller. Device clients block by spinning a local event loop, so jobs are
// queued and never run nested: a job posted while another one waits for a device runs after it.
#include "core/auth/roles.h"
#include "core/workflow/open_session.h"
#include "core/workflow/step_attempt.h"
#include "ui/app_settings.h"
#include "ui/frame_source.h"
#include "ui/gui_stall_probe.h"
#include "ui/session_request.h"
#include "ui/wizard/live_detector.h"
#include "ui/wizard/worker_io.h"
#include "ui/wizard/worker_text.h"
#include "ui/wizard/workflow_types.h"

#include "i18n/language.h"
#include <QMetaMethod>
#include <QObject>
#include <QTimer>

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <optional>

namespace drillcal::workflow {
class VirtualClockCellIo;
}  // namespace drillcal::workflow

namespace drillcal::devices {
class Camera;
class CellDevices;
class DeviceCellIo;
struct MotionProposal;
class VirtualCellHost;
}  // namespace drillcal::devices

namespace drillcal::ui {

class WorkflowController;

class WorkflowWorker : public QObject {
  Q_OBJECT
 public:
  // `controller` (GUI thread) receives the results; `sink` receives every frame the worker grabs.
  WorkflowWorker(AppSettings settings, WorkflowController* controller, FrameSink* sink);
  ~WorkflowWorker() override;

  // Worker thread: queues `job` and runs the queue unless a job is already running.
  void Enqueue(std::function<void()> job);

  // The jobs (worker thread). Each reports its outcome to the controller.
  void Connect();
  void CreateSession(const NewSessionRequest& request, const QString& path);
  void ResumeSession(const QString& path);
  void RunPosition();
  void RunDirection();
  void RunLaser();
  void RunBase(BaseChoice choice, int repeats_per_hole = 0);
  void EditHole(const HoleEdit& edit);
  void OverrideHeadCheck(const std::string& engineer, const std::string& reason);
  // The shift check of the measuring head of `cell` (as its sessions are filed) against the
  // newest calibration of that cell in the sessions folder; stored as its own head-check session.
  void RunHeadCheck(const QString& cell, const QString& operator_name);
  // Writes a frame stored in the open session (never anything else) after the operator confirmed
  // the old and new value.
  void WriteToRobot(const RobotWriteOrder& order);
  // Writes the newest frame of every zone of the open session (CellDevices::WriteZones): each
  // zone's old -> new value confirmed, then one sign-off naming every zone and base index.
  void WriteZonesToRobot(const ZoneWriteOrder& order);
  // Moves the robot back to where the last stopped step started (motion confirmed as always).
  void ReturnToStepStart();
  // Reads each device once (connecting first) and reports what it got.
  void TestDevices();
  // The sign-off of a robot write in the audit log (who, role, what is written where); false (and
  // auditFailed) when it could not be recorded: then nothing is written.
  bool RecordSignOff(const auth::SignedInUser& signer, const robot_export::WritePreview& preview);
  // The one sign-off of "write every zone": every zone, base index and value in one audit entry.
  bool RecordZoneSignOff(const auth::SignedInUser& signer,
                         const std::vector<workflow::ZoneWriteLine>& zones);
  // True when the sign-off was recorded; else the failure is shown (auditFailed).
  bool SignOffRecorded(const Status& s);
  void RecordAudit(std::optional<session::Step> step, const QString& who, const QString& what,
                   const nlohmann::json& details);
  // An export saved to `file` from the session in `session_path`: audited with the session's
  // operator, the export step marked completed.
  void RecordExportSaved(const QString& file, const QString& format, const QString& session_path);
  void FinishSession(const QString& session_path);
  void CloseSession();
  void Shutdown();
  // The live view: while connected and no job runs or waits, the camera streams (at most
  // AppSettings::live_max_fps) and every frame goes through the live hole detector to the view;
  // off: no frames between steps.
  void SetLiveView(bool on);
  // Runs `fn` on the virtual cell host (tests inject device faults with it); false on a real cell.
  bool WithVirtualCell(const std::function<void(devices::VirtualCellHost&)>& fn);

  // Any thread.
  std::atomic<bool> auto_confirm{false};  // virtual cell only: confirm every motion
  std::atomic<bool> cancel{false};        // cancel the running step at its next device call
  std::atomic<bool> stopping{false};      // the controller is shutting down

 private:
  Status EnsureConnected();
  // Starts the camera's stream when the live view is wanted, connected and idle; stops it
  // otherwise (a job grabs its own frames).
  void UpdateLiveStream();
  void StopLiveStream();
  // One step: connects, checks that the session may run it, begins the attempt and runs `run`
  // (which posts the session's new state, then its result); Fail on any error.
  void RunStep(session::Step step, const std::function<Status()>& run);
  void Fail(session::Step step, const Error& error);
  workflow::MeasurementSink& sink();
  bool ConfirmMotion(const devices::MotionProposal& proposal, const std::string& why);
  Status HandleOperator(const workflow::OperatorRequest& request);
  // The strip's entry of `device`: connected, or failed with `error`.
  void ShowDevice(ErrorSource device, const QString& error = {});
  // Closes the clients (and the virtual cell's servers): not connected.
  void DropDevices();
  QStringList preflight_notes_;  // pre-flight checks that failed without blocking
  StepDisplay display();
  // Idle: the controller state and the helper's heartbeat for the status strip (every second).
  void PollControllerState();
  // Runs the queued jobs unless one is running (a device call of it waits).
  void RunQueuedJobs();
  // A timer's device call, only while connected and no job runs or waits; then the queued jobs.
  void WhenIdle(const std::function<void()>& device_call);
  void Post(std::function<void(WorkflowController&)> fn);
  // Emits the controller's `signal` with copies of `args` in the GUI thread.
  template <typename... Params, typename... Args>
  void Emit(void (WorkflowController::*signal)(Params...), Args... args) {
    Post([signal, args...](WorkflowController& c) {
      NoteGuiCallName(QMetaMethod::fromSignal(signal).name());  // for the stall report
      (c.*signal)(args...);
    });
  }
  // The message in the interface language (the Error itself stays English).
  static QString Text(const Error& e) { return WorkerText(e.message); }
  // A step's result announced with `done` (or its error, for Fail), after the session's new state:
  // when the page shows the result, the frames it made exportable are already there.
  template <typename T, typename... Params>
  Status Announce(Result<T> result, void (WorkflowController::*done)(Params...)) {
    if (!result) return result.error();
    PostSnapshot();
    Emit(done, *result);
    return Ok{};
  }
  // A session created or resumed (or why not): kept and announced to the controller.
  void OpenedSession(Result<std::unique_ptr<workflow::OpenSession>> opened);
  // Sends the session's state (current steps, out-of-date runs, exportable frames) to the GUI.
  void PostSnapshot();
  // After a step stopped part-way: reports where the robot is if it is away from the step's start.
  void ReportRobotPosition(session::Step step);

  AppSettings settings_;
  WorkflowController* controller_;
  FrameSink* frames_;
  std::deque<std::function<void()>> queue_;
  int depth_ = 0;
  bool live_wanted_ = false;
  devices::Camera* live_camera_ = nullptr;       // the camera streaming for the live view, if any
  QTimer* live_retry_ = nullptr;                 // restarts the stream after a camera error
  std::unique_ptr<LiveDetector> live_detector_;  // between the worker and `frames_` (null: none)
  QTimer* state_timer_ = nullptr;
  QString last_robot_detail_;
  bool live_error_shown_ = false;
  std::uint64_t frame_sequence_ = 0;

  bool virtual_cell_ = true;
  std::unique_ptr<devices::CellDevices> cell_;  // the devices (null until connected)
  std::unique_ptr<devices::DeviceCellIo> device_io_;
  std::unique_ptr<workflow::VirtualClockCellIo> clocked_io_;  // the virtual cell's clock (or null)
  std::unique_ptr<StepIo> io_;
  std::unique_ptr<ProgressSink> progress_sink_;
  bool connected_ = false;
  bool device_failed_ =
      false;  // a step failed on a device: the status strip shows it until the next step

  // The open session (writer, state, runner): one object per session, replaced (not cleared)
  // when another session opens.
  std::unique_ptr<workflow::OpenSession> session_;
  // The running (or last stopped) step: its confirmations, a declined motion, its start pose.
  workflow::StepAttempt attempt_;
};

}  // namespace drillcal::ui
