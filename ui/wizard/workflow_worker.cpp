#include "ui/wizard/workflow_worker.h"

#include "core/workflow/simulation_report.h"
#include "devices/cell/cell_devices.h"
#include "devices/cell/device_cell_io.h"
#include "devices/cell/virtual_cell_host.h"
#include "devices/robot/kuka_robot.h"
#include "ui/wizard/workflow_controller.h"

#include <QTimer>

namespace drillcal::ui {

WorkflowWorker::WorkflowWorker(AppSettings settings, WorkflowController* controller,
                               FrameSink* sink)
    : settings_(std::move(settings)), controller_(controller), frames_(sink) {
  virtual_cell_ = UsesVirtualCell(settings_);
}

WorkflowWorker::~WorkflowWorker() = default;

void WorkflowWorker::Enqueue(std::function<void()> job) {
  if (live_timer_ == nullptr) {  // first job: we are in the worker thread now
    live_timer_ = new QTimer(this);
    connect(live_timer_, &QTimer::timeout, this, &WorkflowWorker::LiveTick);
  }
  queue_.push_back(std::move(job));
  RunQueuedJobs();  // unless a device call of a running job spins the event loop: then after it
}

void WorkflowWorker::Post(std::function<void(WorkflowController&)> fn) {
  QMetaObject::invokeMethod(
      controller_, [c = controller_, fn] { fn(*c); }, Qt::QueuedConnection);
}

void WorkflowWorker::PostSnapshot() {
  const SessionSnapshot snap = session_ ? SnapshotOf(session_->state()) : SessionSnapshot{};
  Post([snap](WorkflowController& c) { emit c.sessionStateChanged(snap); });
}

StepDisplay WorkflowWorker::display() {
  return StepDisplay{controller_, frames_, &frame_sequence_, &stopping, &cancel};
}

void WorkflowWorker::ReportDevices(const QString& error) {
  for (ErrorSource d : {ErrorSource::kRobot, ErrorSource::kCamera, ErrorSource::kLaser}) {
    const DeviceStatus s = StatusOf(virtual_cell_, cell_ ? cell_->LabelOf(d) : "", error);
    Post([k = KindOf(d), s](WorkflowController& c) { emit c.deviceStatusChanged(k, s); });
  }
}

Status WorkflowWorker::ContactDevices() {
  const devices::ContactReport report = cell_->Contact();
  preflight_notes_.clear();
  for (const std::string& n : report.notes) preflight_notes_ << QString::fromStdString(n);
  for (const devices::DeviceContact& d : report.devices) {
    DeviceStatus st = StatusOf(virtual_cell_, d.label, QString::fromStdString(d.error));
    if (d.error.empty() && !d.state.empty()) st.detail += QString::fromStdString(" - " + d.state);
    Post([k = KindOf(d.device), st](WorkflowController& c) { emit c.deviceStatusChanged(k, st); });
  }
  if (report.first_error) return *report.first_error;
  return Ok{};
}

void WorkflowWorker::TestDevices() {
  DeviceTestReport report;
  if (!connected_) {
    // Devices left from an earlier attempt are dropped first, so devices that exist after a
    // failed connection are this attempt's: then each device's checks are shown, the one that did
    // not answer among them, not only the first error.
    io_.reset();
    device_io_.reset();
    cell_.reset();
    if (auto s = EnsureConnected(); !s) report.error = QString::fromStdString(s.error().message);
  }
  if (cell_) report.checks = ChecksForDisplay(cell_->Check());
  Post([report](WorkflowController& c) { emit c.devicesTested(report); });
}

void WorkflowWorker::PollControllerState() {
  // Idle only: the robot's line in the strip shows mode, override and the helper's heartbeat.
  if (depth_ > 0 || !queue_.empty() || !connected_ || !cell_) return;
  ++depth_;
  const Result<devices::ControllerPoll> poll = cell_->Poll();
  --depth_;
  const DeviceStatus s = RobotStatusOf(virtual_cell_, cell_->LabelOf(ErrorSource::kRobot), poll);
  if (s.detail != last_robot_detail_) {
    last_robot_detail_ = s.detail;
    Post([s](WorkflowController& c) { emit c.deviceStatusChanged(DeviceKind::kRobot, s); });
  }
  RunQueuedJobs();  // jobs posted while the reads waited run now
}

void WorkflowWorker::RunQueuedJobs() {
  while (!queue_.empty() && depth_ == 0) {
    auto next = std::move(queue_.front());
    queue_.pop_front();
    ++depth_;
    next();
    --depth_;
  }
}

Status WorkflowWorker::EnsureConnected() {
  if (connected_) return Ok{};
  io_.reset();  // what an earlier, failed attempt left (it refers to that attempt's devices)
  device_io_.reset();
  cell_.reset();
  auto cell = OpenCellDevices(settings_);
  if (!cell) return cell.error();
  cell_ = std::move(*cell);
  device_io_ =
      cell_->MakeIo([this](const devices::MotionProposal& p,
                           const std::string& why) { return ConfirmMotion(p, why); },
                    [this](const workflow::OperatorRequest& r) { return HandleOperator(r); });
  io_ = std::make_unique<StepIo>(display(), *device_io_);
  // Every device answers once before the operator starts.
  if (auto s = ContactDevices(); !s) return s.error();
  connected_ = true;
  if (state_timer_ == nullptr) {
    state_timer_ = new QTimer(this);
    connect(state_timer_, &QTimer::timeout, this, &WorkflowWorker::PollControllerState);
  }
  state_timer_->start(1000);
  return Ok{};
}

void WorkflowWorker::Connect() {
  if (auto s = EnsureConnected(); !s) {
    const QString msg = QString::fromStdString(s.error().message);
    Post([msg](WorkflowController& c) { emit c.sessionFailed(msg); });
  }
}

bool WorkflowWorker::ConfirmMotion(const devices::MotionProposal& p, const std::string& why) {
  if (virtual_cell_ && (auto_confirm.load() || step_auto_)) return true;
  MotionRequest req{
      p.targets,    p.start, p.velocity_mm_s, p.LargestStepMm(), QString::fromStdString(why),
      virtual_cell_};
  WorkflowController* c = controller_;
  auto answer = AskGui<MotionAnswer>(display(), [c, req] { return c->askMotion(req); });
  if (!answer || !answer->move) {
    motion_cancelled_ = true;
    return false;
  }
  if (answer->confirm_rest_of_step && virtual_cell_) step_auto_ = true;
  return true;
}

Status WorkflowWorker::HandleOperator(const workflow::OperatorRequest& r) {
  if (!(virtual_cell_ && (auto_confirm.load() || step_auto_))) {
    WorkflowController* c = controller_;
    auto done = AskGui<bool>(display(), [c, r] { return c->askOperator(r); });
    if (!done || !*done) {
      motion_cancelled_ = true;
      return Cancelled("The step was cancelled: the operator did not confirm \"" + r.instruction +
                       "\".");
    }
  }
  return cell_->ActAsOperator(r);  // the virtual cell's stand-in for the operator's hands
}

workflow::MeasurementSink& WorkflowWorker::sink() {
  if (!progress_sink_) progress_sink_ = std::make_unique<ProgressSink>(display());
  progress_sink_->inner = &session_->runner().sink();  // a step runs only in an open session
  return *progress_sink_;
}

bool WorkflowWorker::BeginStep(session::Step step) {
  cancel.store(false);
  step_auto_ = false;
  motion_cancelled_ = false;
  step_start_pose_.reset();
  Post([step](WorkflowController& c) { emit c.stepStarted(step); });
  Status ready = session_
                     ? EnsureConnected()
                     : MakeError(ErrorCode::kInvalidArgument,
                                 "Start a new session or resume one first: every measurement is "
                                 "stored in a session.");
  if (ready) ready = session_->state().CanRun(step);
  if (!ready) {
    Fail(step, ready.error());
    return false;
  }
  if (device_failed_) {  // a new attempt: back to "connected" until a device fails again
    device_failed_ = false;
    ReportDevices();
  }
  io_->step = step;
  if (auto pose = device_io_->ReadPose()) step_start_pose_ = *pose;
  return true;  // the runner records the step's start
}

void WorkflowWorker::Fail(session::Step step, const Error& error) {
  QString msg = QString::fromStdString(error.message);
  if (motion_cancelled_ && error.code == ErrorCode::kRefused && !msg.contains("press the button"))
    msg = QStringLiteral(
              "The step was cancelled: %1. The robot made no further motion; press the button "
              "again to repeat the step.")
              .arg(msg);
  Post([step, msg](WorkflowController& c) { emit c.stepFailed(step, msg); });
  ReportRobotPosition(step);
  // The status strip marks the device the error came from (Error::source, set where the device's
  // reply or silence became the error).
  if (!connected_ || !IsDeviceError(error) || error.source == ErrorSource::kNone) return;
  device_failed_ = true;
  const DeviceStatus d = StatusOf(virtual_cell_, cell_->LabelOf(error.source), msg);
  Post([k = KindOf(error.source), d](WorkflowController& c) { emit c.deviceStatusChanged(k, d); });
}

void WorkflowWorker::ReportRobotPosition(session::Step step) {
  if (!connected_ || !step_start_pose_) return;
  RobotPosition p;
  p.step_start = *step_start_pose_;
  auto d = cell_->DistanceFrom(p.step_start, &p.now);
  if (!d || (d->translation_mm < 0.05 && d->rotation_deg < 0.01)) return;  // where it started
  p.distance_mm = d->translation_mm;
  p.rotation_deg = d->rotation_deg;
  Post([step, p](WorkflowController& c) { emit c.robotAwayFromStepStart(step, p); });
}

void WorkflowWorker::ReturnToStepStart() {
  if (!step_start_pose_ || !io_ || !connected_) return;
  const session::Step step = io_->step;
  cancel.store(false);
  step_auto_ = false;
  motion_cancelled_ = false;
  Post([step](WorkflowController& c) { emit c.stepStarted(step); });
  const std::string name = WorkflowStepName(step).toStdString();
  if (auto s = io_->MoveTo(*step_start_pose_, "back to where the " + name + " started"); !s) {
    const QString msg = QStringLiteral("The robot did not return to the step's start pose: %1")
                            .arg(QString::fromStdString(s.error().message));
    Post([step, msg](WorkflowController& c) { emit c.stepFailed(step, msg); });
    ReportRobotPosition(step);
    return;
  }
  if (session_)
    (void)session_->writer().Audit(
        session_->who(), step,
        "robot returned to the start pose of the " + name + " after it stopped");
  Post([step](WorkflowController& c) { emit c.robotReturnedToStepStart(step); });
}

void WorkflowWorker::RunPosition() {
  const session::Step step = session::Step::kPositionCalibration;
  if (!BeginStep(step)) return;
  auto r = session_->runner().RunPosition(*io_, &sink());
  if (!r) return Fail(step, r.error());
  Post([copy = *r](WorkflowController& c) { emit c.positionDone(copy); });
  PostSnapshot();
}

void WorkflowWorker::RunDirection() {
  const session::Step step = session::Step::kDirectionCalibration;
  if (!BeginStep(step)) return;
  auto r = session_->runner().RunDirection(*io_, &sink());
  if (!r) return Fail(step, r.error());
  Post([copy = *r](WorkflowController& c) { emit c.directionDone(copy); });
  PostSnapshot();
}

void WorkflowWorker::RunLaser() {
  const session::Step step = session::Step::kLaserCalibration;
  if (!BeginStep(step)) return;
  if (auto s = session_->runner().RunLaser(*io_, &sink()); !s) return Fail(step, s.error());
  LaserAndZeroResult copy{*session_->state().laser(), *session_->state().zero()};
  Post([copy](WorkflowController& c) { emit c.laserDone(copy); });
  PostSnapshot();
}

void WorkflowWorker::RunBase(BaseChoice choice) {
  const session::Step step = session::Step::kBaseDetection;
  if (!BeginStep(step)) return;
  const workflow::CellConfig cfg = session_->state().BaseConfig(choice);
  workflow::MeasurementSink& measurements = sink();
  progress_sink_->hole_radius_px =
      0.5 * cfg.datum_hole_diameter_mm * session_->state().Head()->px_per_mm;
  auto run = session_->runner().RunBase(*io_, choice, &measurements);
  if (!run) return Fail(step, run.error());
  BaseOutcome out = OutcomeOf(*run);
  if (auto pr = session_->state().ProcedureRunOf(*run); pr && cell_->host())
    out.truth_report_json = QString::fromStdString(
        workflow::SimulationReportJson(*pr, cfg, cell_->host()->cell()).dump());
  Post([out](WorkflowController& c) { emit c.baseDone(out); });
  PostSnapshot();
}

void WorkflowWorker::WriteToRobot(const RobotWriteOrder& order) {
  cancel.store(false);
  Post([](WorkflowController& c) { emit c.stepStarted(session::Step::kExport); });
  RobotWriteReport report;
  report.frame = order.frame;
  Status ready = session_ ? EnsureConnected()
                          : MakeError(ErrorCode::kRefused,
                                      "Open a session first: every robot write is audited.");
  if (ready) {
    WorkflowController* c = controller_;
    auto confirm = [&](const robot_export::WritePreview& preview) {
      return AskGui<bool>(display(), [c, preview] { return c->askWrite(preview); }).value_or(false);
    };
    auto writer = cell_->MakeFrameWriter();
    const workflow::RobotWriteAttempt a = session_->WriteToRobot(
        *writer, order.session_path.toStdString(), order.frame, order.gate_override, confirm,
        [this] { return cell_->MayWriteNow(); });
    report = ReportOf(a, order.frame, writer->Describe());
  } else {
    report.message = QString::fromStdString(ready.error().message);
  }
  Post([report](WorkflowController& c) { emit c.robotWriteDone(report); });
}

void WorkflowWorker::Shutdown() {
  if (live_timer_) live_timer_->stop();
  if (state_timer_) state_timer_->stop();
  CloseSession();
  io_.reset();
  device_io_.reset();
  cell_.reset();  // clients, then the virtual cell's servers
  connected_ = false;
}

void WorkflowWorker::SetLiveInterval(int interval_ms) {
  if (live_timer_ == nullptr) return;
  if (interval_ms <= 0) {
    live_timer_->stop();
  } else {
    live_timer_->start(interval_ms);
  }
}

void WorkflowWorker::LiveTick() {
  if (depth_ > 0 || !queue_.empty() || !connected_ || frames_ == nullptr) return;
  ++depth_;
  auto f = cell_->camera().Grab(2000).Wait();
  --depth_;
  if (!f && !live_error_shown_)
    frames_->PushError(
        QStringLiteral("Live view: %1").arg(QString::fromStdString(f.error().message)));
  live_error_shown_ = !f;
  if (f) display().ShowImage(f->image, {}, f->timestamp_ns / 1e9);
  RunQueuedJobs();  // jobs posted while the grab waited run now
}

bool WorkflowWorker::WithVirtualCell(const std::function<void(devices::VirtualCellHost&)>& fn) {
  if (!cell_ || !cell_->host()) return false;
  fn(*cell_->host());
  return true;
}

}  // namespace drillcal::ui
