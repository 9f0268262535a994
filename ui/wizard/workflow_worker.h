#pragma once

// The worker side of the workflow controller: lives in the controller's QThread and owns
// everything that talks to devices (the virtual cell's servers, the robot, camera and laser
// clients, DeviceCellIo) and the session writer. Device clients block by spinning a local event
// loop, so jobs are queued and never run nested: a job posted while another one waits for a device
// runs after it.
#include "core/session/session_writer.h"
#include "core/workflow/calibration_session.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/session_recording.h"
#include "core/workflow/session_runner.h"
#include "ui/app_settings.h"
#include "ui/frame_source.h"
#include "ui/session_request.h"
#include "ui/wizard/workflow_types.h"

#include <QObject>
#include <QTimer>

#include <atomic>
#include <deque>
#include <functional>
#include <memory>
#include <optional>

namespace drillcal::devices {
class Camera;
class DeviceCellIo;
class KeyenceDlEn1Laser;
class KukaRobot;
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
  void RunBase(BaseChoice choice);
  // Writes a frame stored in the open session (never anything else) after the operator confirmed
  // the old and new value.
  void WriteToRobot(const RobotWriteOrder& order);
  // Moves the robot back to where the last stopped step started (motion confirmed as always).
  void ReturnToStepStart();
  // Reads each device once (connecting first) and reports what it got.
  void TestDevices();
  void RecordAudit(std::optional<session::Step> step, const QString& who, const QString& what,
                   const nlohmann::json& details);
  // An export saved to `file` from the session in `session_path`: audited with the session's
  // operator, the export step marked completed.
  void RecordExportSaved(const QString& file, const QString& format, const QString& session_path);
  void CloseSession();
  void Shutdown();
  // Live frames every `interval_ms` while idle (0: off).
  void SetLiveInterval(int interval_ms);
  // Runs `fn` on the virtual cell host (tests inject device faults with it); false on a real cell.
  bool WithVirtualCell(const std::function<void(devices::VirtualCellHost&)>& fn);

  // Any thread.
  std::atomic<bool> auto_confirm{false};  // virtual cell only: confirm every motion
  std::atomic<bool> cancel{false};        // cancel the running step at its next device call
  std::atomic<bool> stopping{false};      // the controller is shutting down

 private:
  class StepIo;
  class ProgressSink;
  Status EnsureConnected();
  void LiveTick();
  bool BeginStep(session::Step step);
  void Fail(session::Step step, const Error& error);
  workflow::MeasurementSink& sink();
  bool ConfirmMotion(const devices::MotionProposal& proposal, const std::string& why);
  Status HandleOperator(const workflow::OperatorRequest& request);
  void ReportDevices(const QString& error = {});
  // Reads each device once and says what it got (the pre-flight and the Test devices page).
  std::vector<DeviceCheck> CheckDevices();
  // Contacts each device once; each status is green only after its device answered as the cell
  // configuration expects (robot: pose, controller state, $BASE = robot base, $TOOL =
  // TOOL_DATA[1]; camera: a frame of the configured size; laser: a reading).
  Status ContactDevices();
  QStringList preflight_notes_;  // ContactDevices' checks that failed without blocking
  // Idle: the controller state and the helper's heartbeat for the status strip (every second).
  void PollControllerState();
  // Runs the jobs that were queued while a device call of a timer waited.
  void RunQueuedJobs();
  void Post(std::function<void(WorkflowController&)> fn);
  // Sends the session's state (current steps, out-of-date runs, exportable frames) to the GUI.
  void PostSnapshot();
  // After a step stopped part-way: reports where the robot is if it is away from the step's start.
  void ReportRobotPosition(session::Step step);
  std::string who() const { return operator_name_.toStdString(); }

  AppSettings settings_;
  WorkflowController* controller_;
  FrameSink* frames_;
  std::deque<std::function<void()>> queue_;
  int depth_ = 0;
  QTimer* live_timer_ = nullptr;
  QTimer* state_timer_ = nullptr;
  std::optional<std::string> last_beat_;
  QString last_robot_detail_;
  bool live_error_shown_ = false;
  std::uint64_t frame_sequence_ = 0;

  bool virtual_cell_ = true;
  std::unique_ptr<devices::VirtualCellHost> host_;
  std::unique_ptr<devices::KukaRobot> robot_;
  std::unique_ptr<devices::KeyenceDlEn1Laser> laser_;
  std::unique_ptr<devices::Camera> camera_;
  std::unique_ptr<devices::DeviceCellIo> device_io_;
  std::unique_ptr<StepIo> io_;
  std::unique_ptr<ProgressSink> progress_sink_;
  workflow::CellConfig cfg_;
  std::string limits_source_;  // where cfg_.limits come from ("Settings", the cell file)
  QString cell_name_;          // a real cell file's cell_name (empty: virtual cell)
  bool connected_ = false;
  bool step_auto_ = false;
  bool motion_cancelled_ = false;
  bool device_failed_ =
      false;  // a step failed on a device: the status strip shows it until the next step

  std::unique_ptr<session::SessionWriter> writer_;
  QString operator_name_ = QStringLiteral("operator");
  // Everything the open session measured and may export: one object per session, replaced (not
  // cleared) when another session opens.
  std::unique_ptr<workflow::CalibrationSession> state_;
  // Runs and records the steps of state_ into writer_ (declared after both: destroyed first).
  std::unique_ptr<workflow::SessionRunner> runner_;
  std::optional<XyzAbc> step_start_pose_;  // TCP pose when the running step started
};

}  // namespace drillcal::ui
