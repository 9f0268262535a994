#include "ui/wizard/workflow_worker.h"

#include "core/common/format.h"
#include "core/workflow/head_check.h"
#include "core/workflow/sim_cell_io.h"
#include "devices/cell/cell_devices.h"
#include "devices/cell/device_cell_io.h"
#include "devices/cell/virtual_cell_host.h"
#include "devices/robot/kuka_robot.h"
#include "ui/wizard/workflow_controller.h"

#include <QTimer>

namespace drillcal::ui {

using C = WorkflowController;

WorkflowWorker::WorkflowWorker(AppSettings settings, WorkflowController* controller,
                               FrameSink* sink)
    : settings_(std::move(settings)), controller_(controller), frames_(sink) {
  virtual_cell_ = UsesVirtualCell(settings_);
  if (frames_ != nullptr) live_detector_ = std::make_unique<LiveDetector>(frames_);
}

WorkflowWorker::~WorkflowWorker() = default;

void WorkflowWorker::Enqueue(std::function<void()> job) {
  queue_.push_back(std::move(job));
  StopLiveStream();  // the job grabs its own frames
  RunQueuedJobs();   // unless a device call of a running job spins the event loop: then after it
}

void WorkflowWorker::RunQueuedJobs() {
  if (depth_ > 0) return;
  while (!queue_.empty() && depth_ == 0) {
    auto next = std::move(queue_.front());
    queue_.pop_front();
    ++depth_;
    next();
    --depth_;
  }
  UpdateLiveStream();
}

void WorkflowWorker::WhenIdle(const std::function<void()>& device_call) {
  if (depth_ > 0 || !queue_.empty() || !connected_) return;
  ++depth_;
  device_call();
  --depth_;
  RunQueuedJobs();  // jobs posted while the device call waited run now
}

void WorkflowWorker::Post(std::function<void(WorkflowController&)> fn) {
  QMetaObject::invokeMethod(
      controller_, [c = controller_, fn] { fn(*c); }, Qt::QueuedConnection);
}

void WorkflowWorker::PostSnapshot() {
  SessionSnapshot snap = session_ ? SnapshotOf(session_->state()) : SessionSnapshot{};
  if (session_) {
    auto point = session_->writer().Resume();
    snap.complete = point && point->complete;
  }
  Emit(&C::sessionStateChanged, snap);
}

StepDisplay WorkflowWorker::display() {
  FrameSink* frames = live_detector_ ? static_cast<FrameSink*>(live_detector_.get()) : frames_;
  return StepDisplay{controller_, frames, &frame_sequence_, &stopping, &cancel};
}

void WorkflowWorker::ShowDevice(ErrorSource device, const QString& error) {
  const std::string label = cell_ ? cell_->LabelOf(device) : "";
  Emit(&C::deviceStatusChanged, KindOf(device), StatusOf(virtual_cell_, label, error));
}

void WorkflowWorker::DropDevices() {
  StopLiveStream();
  live_camera_ = nullptr;  // destroyed with the clients below (and its connections with it)
  if (live_detector_) live_detector_->SetOptions(std::nullopt);
  connected_ = false;
  io_.reset();  // each refers to the one below it
  clocked_io_.reset();
  device_io_.reset();
  cell_.reset();  // clients, then the virtual cell's servers
}

Status WorkflowWorker::EnsureConnected() {
  if (connected_) return Ok{};
  DropDevices();  // what an earlier, failed attempt left
  auto cell = OpenCellDevices(settings_);
  if (!cell) return cell.error();
  cell_ = std::move(*cell);
  device_io_ =
      cell_->MakeIo([this](const devices::MotionProposal& p,
                           const std::string& why) { return ConfirmMotion(p, why); },
                    [this](const workflow::OperatorRequest& r) { return HandleOperator(r); });
  // The virtual cell's steps run on its modelled clock (the cycle time a real KR 500 would take);
  // a real cell's on the measured wall time.
  if (cell_->host() != nullptr)
    clocked_io_ =
        std::make_unique<workflow::VirtualClockCellIo>(*device_io_, cell_->host()->cell());
  io_ = std::make_unique<StepIo>(display(), clocked_io_
                                                ? static_cast<workflow::CellIo&>(*clocked_io_)
                                                : static_cast<workflow::CellIo&>(*device_io_));
  // Every device answers once before the operator starts; the strip shows what each answered.
  const devices::ContactReport report = cell_->Contact();
  preflight_notes_.clear();
  for (const std::string& n : report.notes) preflight_notes_ << i18n::CoreText(n);
  for (const auto& [kind, status] : ContactStatuses(virtual_cell_, report))
    Emit(&C::deviceStatusChanged, kind, status);
  if (report.first_error) return *report.first_error;
  connected_ = true;
  if (live_detector_) live_detector_->SetOptions(cell_->config().detector);
  if (state_timer_ == nullptr) {
    state_timer_ = new QTimer(this);
    connect(state_timer_, &QTimer::timeout, this, &WorkflowWorker::PollControllerState);
  }
  state_timer_->start(1000);
  return Ok{};
}

void WorkflowWorker::Connect() {
  if (auto s = EnsureConnected(); !s) Emit(&C::sessionFailed, Text(s.error()));
}

void WorkflowWorker::TestDevices() {
  DeviceTestReport report;
  // Devices left from an earlier attempt are dropped first, so devices that exist after a failed
  // connection are this attempt's: each device's checks are shown, not only the first error.
  if (!connected_)
    if (auto s = EnsureConnected(); !s) report.error = Text(s.error());
  if (cell_) report.checks = ChecksForDisplay(cell_->Check());
  Emit(&C::devicesTested, report);
}

void WorkflowWorker::PollControllerState() {
  // Idle only: the robot's line in the strip shows mode, override and the helper's heartbeat.
  WhenIdle([this] {
    const Result<devices::ControllerPoll> poll = cell_->Poll();
    const DeviceStatus s = RobotStatusOf(virtual_cell_, cell_->LabelOf(ErrorSource::kRobot), poll);
    if (s.detail == last_robot_detail_) return;
    last_robot_detail_ = s.detail;
    Emit(&C::deviceStatusChanged, DeviceKind::kRobot, s);
  });
}

void WorkflowWorker::SetLiveView(bool on) {
  live_wanted_ = on;
  if (on)
    UpdateLiveStream();
  else
    StopLiveStream();
}

void WorkflowWorker::StopLiveStream() {
  if (live_retry_ != nullptr) live_retry_->stop();
  if (live_camera_ != nullptr) live_camera_->StopStream();
}

void WorkflowWorker::UpdateLiveStream() {
  if (!live_wanted_ || !connected_ || !cell_ || depth_ > 0 || !queue_.empty() || stopping.load() ||
      frames_ == nullptr) {
    return StopLiveStream();
  }
  devices::Camera& camera = cell_->camera();
  if (live_camera_ != &camera) {  // a new connection: a new camera client
    live_camera_ = &camera;
    connect(&camera, &devices::Camera::frameReady, this, [this](const devices::CameraFrame& f) {
      live_error_shown_ = false;
      display().ShowImage(f.image, {}, f.timestamp_ns / 1e9);  // the frame owns its pixels
    });
    connect(&camera, &devices::Camera::streamFailed, this, [this](const Error& e) {
      if (!live_error_shown_) frames_->PushError(tr("Live view: %1").arg(Text(e)));
      live_error_shown_ = true;
      if (live_retry_ == nullptr) {
        live_retry_ = new QTimer(this);
        live_retry_->setSingleShot(true);
        connect(live_retry_, &QTimer::timeout, this, &WorkflowWorker::UpdateLiveStream);
      }
      live_retry_->start(2000);  // the camera may come back (a cable, a reboot)
    });
  }
  if (camera.streaming() || (live_retry_ != nullptr && live_retry_->isActive())) return;
  const int fps = settings_.live_max_fps;
  camera.StartStream(fps > 0 ? (1000 + fps - 1) / fps : 0);
}

bool WorkflowWorker::ConfirmMotion(const devices::MotionProposal& p, const std::string& why) {
  if (!attempt_.MustAsk(virtual_cell_, auto_confirm.load())) return true;
  MotionRequest req{p.targets,           p.start,      p.velocity_mm_s, p.LargestStepMm(),
                    i18n::CoreText(why), virtual_cell_};
  WorkflowController* c = controller_;
  auto a = AskGui<MotionAnswer>(display(), [c, req] { return c->askMotion(req); });
  return attempt_.Answer(a.has_value(), a && a->move, a && a->confirm_rest_of_step, virtual_cell_);
}

Status WorkflowWorker::HandleOperator(const workflow::OperatorRequest& r) {
  if (attempt_.MustAsk(virtual_cell_, auto_confirm.load())) {
    WorkflowController* c = controller_;
    auto done = AskGui<bool>(display(), [c, r] { return c->askOperator(r); });
    if (!done || !*done) {
      attempt_.Decline();
      return Cancelled(Format(worker_text::kNotConfirmed, r.instruction.c_str()));
    }
  }
  return cell_->ActAsOperator(r);  // the virtual cell's stand-in for the operator's hands
}

workflow::MeasurementSink& WorkflowWorker::sink() {
  if (!progress_sink_) progress_sink_ = std::make_unique<ProgressSink>(display());
  progress_sink_->inner = &session_->runner().sink();  // a step runs only in an open session
  return *progress_sink_;
}

void WorkflowWorker::RunStep(session::Step step, const std::function<Status()>& run) {
  cancel.store(false);
  attempt_.Clear();
  Emit(&C::stepStarted, step);
  Status ready = session_ ? EnsureConnected()
                          : MakeError(ErrorCode::kInvalidArgument, worker_text::kNoSession);
  if (ready) ready = session_->state().CanRun(step);
  if (!ready) return Fail(step, ready.error());
  if (device_failed_) {  // a new attempt: back to "connected" until a device fails again
    device_failed_ = false;
    for (ErrorSource d : {ErrorSource::kRobot, ErrorSource::kCamera, ErrorSource::kLaser})
      ShowDevice(d);
  }
  io_->step = step;
  io_->ClearGuidance();
  // The session stamps this step's measurements and times with the cell's clock.
  session_->runner().sink().UseClock(
      [this] { return io_ ? io_->CellTimeS() : workflow::WallClockS(); }, io_->CellClockKind());
  attempt_.Begin(step, *device_io_);
  if (auto s = run(); !s) return Fail(step, s.error());  // the runner records start and end
}

void WorkflowWorker::Fail(session::Step step, const Error& error) {
  const QString msg = WorkerText(attempt_.FailureMessage(error));
  const bool cancelled =
      error.code == ErrorCode::kRefused && (attempt_.declined() || cancel.load());
  Emit(&C::stepFailed, step, msg, cancelled);
  ReportRobotPosition(step);
  // The status strip marks the device the error came from (Error::source, set where the device's
  // reply or silence became the error).
  if (!connected_ || !IsDeviceError(error) || error.source == ErrorSource::kNone) return;
  device_failed_ = true;
  ShowDevice(error.source, msg);
}

void WorkflowWorker::ReportRobotPosition(session::Step step) {
  if (!connected_) return;
  if (auto a = attempt_.AwayFromStart(*device_io_)) Emit(&C::robotAwayFromStepStart, step, *a);
}

void WorkflowWorker::ReturnToStepStart() {
  if (!attempt_.start_pose() || !io_ || !connected_) return;
  const session::Step step = attempt_.step();
  cancel.store(false);
  Emit(&C::stepStarted, step);
  if (auto s = attempt_.ReturnToStart(*io_, session_.get()); !s) {
    Emit(&C::stepFailed, step, Text(s.error()), false);
    return ReportRobotPosition(step);
  }
  Emit(&C::robotReturnedToStepStart, step);
}

void WorkflowWorker::RunPosition() {
  RunStep(session::Step::kPositionCalibration, [this] {
    return Announce(session_->runner().RunPosition(*io_, &sink()), &C::positionDone);
  });
}

void WorkflowWorker::RunDirection() {
  RunStep(session::Step::kDirectionCalibration, [this] {
    return Announce(session_->runner().RunDirection(*io_, &sink()), &C::directionDone);
  });
}

void WorkflowWorker::RunLaser() {
  RunStep(session::Step::kLaserCalibration, [this]() -> Status {
    if (auto s = session_->runner().RunLaser(*io_, &sink()); !s) return s;
    PostSnapshot();
    Emit(&C::laserDone, LaserAndZeroResult{*session_->state().laser(), *session_->state().zero()});
    return Ok{};
  });
}

void WorkflowWorker::RunBase(BaseChoice choice, int repeats_per_hole) {
  RunStep(session::Step::kBaseDetection, [this, choice, repeats_per_hole]() -> Status {
    const workflow::CellConfig cfg = session_->state().BaseConfig(choice);
    workflow::MeasurementSink& measurements = sink();
    progress_sink_->hole_radius_px =
        0.5 * cfg.datum_hole_diameter_mm * session_->state().Head()->px_per_mm;
    if (!cfg.zones.empty()) {
      // A part split into compensation zones: every zone measured, one run (and frame) per zone,
      // each shown as it is and exportable to its own base.
      auto runs = session_->runner().RunZones(*io_, &measurements, repeats_per_hole);
      if (!runs && session_->runner().head_check_refused())
        Emit(&C::headCheckRefused, Text(runs.error()));
      if (!runs) return runs.error();
      PostSnapshot();
      for (const workflow::BaseRun& run : *runs)
        Emit(&C::baseDone, OutcomeWithTruth(run, session_->state(),
                                            session_->state().RunConfig(run), cell_->host()));
      return Ok{};
    }
    auto run = session_->runner().RunBase(*io_, choice, &measurements, repeats_per_hole);
    if (!run && session_->runner().head_check_refused())
      Emit(&C::headCheckRefused, Text(run.error()));
    if (!run) return run.error();
    PostSnapshot();
    Emit(&C::baseDone, OutcomeWithTruth(*run, session_->state(), cfg, cell_->host()));
    return Ok{};
  });
}

void WorkflowWorker::OverrideHeadCheck(const std::string& engineer, const std::string& reason) {
  if (session_) session_->runner().OverrideHeadCheck(workflow::HeadCheckOverride{engineer, reason});
}

void WorkflowWorker::RunHeadCheck(const QString& cell, const QString& operator_name) {
  cancel.store(false);
  auto report = [&]() -> Result<workflow::HeadCheckRun> {
    if (auto s = EnsureConnected(); !s) return s.error();
    const std::string folder = WorkflowController::SessionDirectory(settings_).toStdString();
    auto calibration = workflow::NewestCalibrationSession(folder, cell.toStdString());
    if (!calibration && calibration.error().code == ErrorCode::kNotFound)
      return MakeError(ErrorCode::kNotFound, Format(worker_text::kNoHeadSession,
                                                    cell.toStdString().c_str(), folder.c_str()));
    if (!calibration) return calibration.error();
    auto ref = workflow::HeadCheckReferenceFromSession(*calibration, cell_->config());
    if (!ref) return ref.error();
    workflow::HeadCheckRequest req;
    req.folder = folder;
    req.cell = cell.toStdString();
    req.operator_name = operator_name.isEmpty() ? "operator" : operator_name.toStdString();
    req.device_config = cell_->SessionDeviceConfig();
    io_->step = session::Step::kPositionCalibration;  // the check's moves are step 1's
    io_->ClearGuidance();
    attempt_.Begin(session::Step::kPositionCalibration, *device_io_);
    return workflow::RunHeadCheck(*io_, cell_->config(), *ref, req);
  }();
  HeadCheckReport r;
  if (!report) {
    r.error = Text(report.error());
  } else {
    r.drift = report->result.verdict == workflow::DriftVerdict::kDrift;
    r.judged = report->result.verdict != workflow::DriftVerdict::kNotJudged;
    r.summary = i18n::CoreText(report->result.summary);
    r.path = QString::fromStdString(report->path);
    for (const workflow::QuantityDrift& q : report->result.quantities)
      r.lines << i18n::CoreText(q.reason);
  }
  Emit(&C::headCheckDone, r);
}

void WorkflowWorker::EditHole(const HoleEdit& edit) {
  RunStep(session::Step::kBaseDetection, [this, edit]() -> Status {
    const workflow::BaseRun* from = session_->state().Run(edit.run);
    const workflow::CellConfig cfg =
        session_->state().BaseConfig(from ? from->choice : BaseChoice::kThreeHole);
    const std::string id = edit.hole.toStdString(), why = edit.why.toStdString();
    workflow::SessionRunner& runner = session_->runner();
    Result<workflow::BaseRun> run = MakeError(ErrorCode::kInvalidArgument, "unknown change");
    switch (edit.kind) {
      case HoleEdit::Kind::kRemeasure: {
        workflow::MeasurementSink& measurements = sink();
        if (const auto head = session_->state().Head())
          progress_sink_->hole_radius_px = 0.5 * cfg.datum_hole_diameter_mm * head->px_per_mm;
        run = runner.RemeasureHole(*io_, edit.run, id, why, &measurements);
        break;
      }
      case HoleEdit::Kind::kExclude:
        run = runner.ExcludeHole(edit.run, id, why, edit.by.toStdString());
        break;
      case HoleEdit::Kind::kInclude:
        run = runner.IncludeHole(edit.run, id, why, edit.by.toStdString());
        break;
    }
    if (!run) return run.error();
    PostSnapshot();
    Emit(&C::baseDone, OutcomeWithTruth(*run, session_->state(), cfg, cell_->host()));
    return Ok{};
  });
}

void WorkflowWorker::WriteToRobot(const RobotWriteOrder& order) {
  cancel.store(false);
  Emit(&C::stepStarted, session::Step::kExport);
  RobotWriteReport report;
  report.frame = order.frame;
  Status ready = session_ ? EnsureConnected()
                          : MakeError(ErrorCode::kRefused, worker_text::kWriteNeedsSession);
  if (!ready) {
    report.message = Text(ready.error());
    return Emit(&C::robotWriteDone, report);
  }
  WorkflowController* c = controller_;
  auto confirm = [&](const robot_export::WritePreview& preview) {
    if (!AskGui<bool>(display(), [c, preview] { return c->askWrite(preview); }).value_or(false))
      return false;
    // The electronic sign-off, audited before anything is written (docs/ROLES.md).
    const std::optional<auth::SignedInUser> signer =
        AskGui<std::optional<auth::SignedInUser>>(display(), [c, preview] {
          return c->askSignOff(preview);
        }).value_or(std::nullopt);
    return signer.has_value() && RecordSignOff(*signer, preview);
  };
  std::string target;
  const workflow::RobotWriteAttempt a =
      cell_->WriteFrame(*session_, order.session_path.toStdString(), order.frame,
                        order.gate_override, confirm, &target);
  PostSnapshot();  // a verified write completes the export step: the session may be finished
  Emit(&C::robotWriteDone, ReportOf(a, order.frame, target));
}

void WorkflowWorker::WriteZonesToRobot(const ZoneWriteOrder& order) {
  cancel.store(false);
  Emit(&C::stepStarted, session::Step::kExport);
  Status ready = session_ ? EnsureConnected()
                          : MakeError(ErrorCode::kRefused, worker_text::kWriteNeedsSession);
  if (!ready) {
    ZoneWriteReport report;
    report.message = Text(ready.error());
    return Emit(&C::zoneWriteDone, report);
  }
  WorkflowController* c = controller_;
  auto confirm = [&](const std::vector<workflow::ZoneWriteLine>& zones) {
    // Every zone's old -> new value, each confirmed before anything is written.
    for (const workflow::ZoneWriteLine& z : zones) {
      const robot_export::WritePreview p = z.preview;
      if (!AskGui<bool>(display(), [c, p] { return c->askWrite(p); }).value_or(false)) return false;
    }
    // One electronic sign-off for every zone, audited before the first write (docs/ROLES.md).
    const std::optional<auth::SignedInUser> signer =
        AskGui<std::optional<auth::SignedInUser>>(display(), [c, zones] {
          return c->askZoneSignOff(zones);
        }).value_or(std::nullopt);
    return signer.has_value() && RecordZoneSignOff(*signer, zones);
  };
  std::string target;
  const workflow::ZoneWriteAttempt a = cell_->WriteZones(
      *session_, order.session_path.toStdString(), order.gate_override, confirm, &target);
  PostSnapshot();
  Emit(&C::zoneWriteDone, ZoneReportOf(a, target));
}

void WorkflowWorker::Shutdown() {
  live_wanted_ = false;
  StopLiveStream();
  if (state_timer_) state_timer_->stop();
  CloseSession();
  DropDevices();
}

bool WorkflowWorker::WithVirtualCell(const std::function<void(devices::VirtualCellHost&)>& fn) {
  if (!cell_ || !cell_->host()) return false;
  fn(*cell_->host());
  return true;
}

}  // namespace drillcal::ui
