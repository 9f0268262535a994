#include "ui/wizard/workflow_worker.h"

#include "core/codec/json_codec.h"
#include "core/common/format.h"
#include "core/export/plausibility_gate.h"
#include "core/session/measurement_kinds.h"
#include "core/session/session_audit_sink.h"
#include "core/session/session_reader.h"
#include "core/session/session_types.h"
#include "core/sim/virtual_cell_config.h"
#include "core/workflow/cell_config_file.h"
#include "core/workflow/session_restore.h"
#include "core/workflow/simulation_report.h"
#include "devices/camera/camera_uri.h"
#include "devices/camera/open_camera.h"
#include "devices/cell/device_cell_io.h"
#include "devices/cell/virtual_cell_host.h"
#include "devices/common/device_error.h"
#include "devices/common/endpoint.h"
#include "devices/laser/keyence_laser.h"
#include "devices/robot/krl_value.h"
#include "devices/robot/kuka_frame_writer.h"
#include "devices/robot/kuka_robot.h"
#include "devices/robot/motion_handshake.h"
#include "drillcal/version.h"
#include "ui/wizard/workflow_controller.h"

#include <QDateTime>
#include <QDir>
#include <QEventLoop>
#include <QFileInfo>
#include <QThread>
#include <QTimer>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

namespace drillcal::ui {
namespace {

// Runs `ask` in the GUI thread (through `controller`'s event queue) and blocks the worker until it
// answered; nullopt when the controller shuts down or the step is cancelled meanwhile.
template <typename T>
std::optional<T> AskGui(WorkflowController* controller, const std::atomic<bool>& stopping,
                        const std::atomic<bool>& cancel, std::function<T()> ask) {
  struct State {
    std::mutex mutex;
    std::condition_variable cv;
    std::optional<T> answer;
  };
  auto state = std::make_shared<State>();
  QMetaObject::invokeMethod(
      controller,
      [state, ask] {
        T value = ask();
        std::lock_guard<std::mutex> lock(state->mutex);
        state->answer = std::move(value);
        state->cv.notify_all();
      },
      Qt::QueuedConnection);
  std::unique_lock<std::mutex> lock(state->mutex);
  while (!state->answer) {
    if (stopping.load() || cancel.load()) return std::nullopt;
    state->cv.wait_for(lock, std::chrono::milliseconds(50));
  }
  return state->answer;
}

Error Cancelled(const std::string& what) {
  return MakeError(ErrorCode::kRefused, what +
                                            " The robot made no further motion; press the "
                                            "button again to repeat the step.");
}

// The status-strip entry of one device: connected (empty `error`) or failed with `error`.
DeviceStatus StatusOf(bool simulated, const std::string& label, const QString& error) {
  DeviceStatus s;
  s.state = error.isEmpty() ? DeviceState::kConnected : DeviceState::kError;
  s.address = simulated ? QString::fromLatin1(kVirtualAddress) : QString::fromStdString(label);
  s.detail = error.isEmpty() ? QString::fromStdString(label) : error;
  s.simulated = simulated;
  return s;
}

}  // namespace

// CellIo of one step: forwards to DeviceCellIo, shows every grabbed frame and laser reading,
// reports progress and stops at the next device call once the step is cancelled.
class WorkflowWorker::StepIo : public workflow::CellIo {
 public:
  StepIo(WorkflowWorker& w, workflow::CellIo& inner) : w_(w), inner_(inner) {}
  session::Step step = session::Step::kPositionCalibration;

  Result<XyzAbc> ReadPose() override {
    if (auto s = Check(); !s) return s.error();
    return inner_.ReadPose();
  }
  Status MoveTo(const XyzAbc& target, const std::string& why) override {
    if (auto s = Check(); !s) return s.error();
    Progress(QStringLiteral("moving: %1").arg(QString::fromStdString(why)));
    return inner_.MoveTo(target, why);
  }
  Result<cv::Mat> GrabImage() override {
    if (auto s = Check(); !s) return s.error();
    auto r = inner_.GrabImage();
    if (r && w_.frames_ != nullptr) {
      CameraFrame f;
      f.image = r->clone();
      f.sequence = ++w_.frame_sequence_;
      f.timestamp_s = QDateTime::currentMSecsSinceEpoch() / 1000.0;
      w_.frames_->PushFrame(std::move(f));
    }
    return r;
  }
  Result<double> ReadLaserMm() override {
    if (auto s = Check(); !s) return s.error();
    auto r = inner_.ReadLaserMm();
    if (r) {
      const double mm = *r;
      QMetaObject::invokeMethod(
          w_.controller_, [c = w_.controller_, mm] { emit c->laserReading(mm); },
          Qt::QueuedConnection);
    }
    return r;
  }
  Status AskOperator(const workflow::OperatorRequest& request) override {
    if (auto s = Check(); !s) return s.error();
    return inner_.AskOperator(request);
  }

 private:
  Status Check() {
    if (w_.stopping.load()) return Cancelled("The application is closing.");
    if (w_.cancel.load()) return Cancelled("The step was cancelled by the operator.");
    return Ok{};
  }
  void Progress(const QString& text) {
    const session::Step s = step;
    QMetaObject::invokeMethod(
        w_.controller_, [c = w_.controller_, s, text] { emit c->stepProgress(s, text); },
        Qt::QueuedConnection);
  }
  WorkflowWorker& w_;
  workflow::CellIo& inner_;
};

// Passes every raw measurement on to the session and shows each measured datum hole: its image
// with the hole's centre and the laser reading (the per-hole progress of step 4).
class WorkflowWorker::ProgressSink : public workflow::MeasurementSink {
 public:
  explicit ProgressSink(WorkflowWorker& w) : w_(w) {}
  workflow::MeasurementSink* inner = nullptr;
  double hole_radius_px = 0;  // drawn radius of a datum hole

  Result<std::int64_t> Record(session::Step step, const std::string& kind,
                              const nlohmann::json& payload, const cv::Mat& image) override {
    return inner->Record(step, kind, payload, image);
  }
  void DatumHoleMeasured(const workflow::DatumMeasurement& hole, int done, int planned) override {
    const QString text =
        QObject::tr("datum hole %1 measured (%2 of %3): centre (%4, %5) px, laser %6 mm")
            .arg(QString::fromStdString(hole.id))
            .arg(done)
            .arg(planned)
            .arg(hole.observation.pixel.x(), 0, 'f', 2)
            .arg(hole.observation.pixel.y(), 0, 'f', 2)
            .arg(hole.observation.laser_mm, 0, 'f', 4);
    if (w_.frames_ != nullptr && !hole.image.empty()) {
      CameraFrame f;
      f.image = hole.image.clone();
      f.sequence = ++w_.frame_sequence_;
      HoleOverlay o;
      o.centre_px = QPointF(hole.observation.pixel.x(), hole.observation.pixel.y());
      o.semi_axes_px = QSizeF(hole_radius_px, hole_radius_px);
      o.id = QString::fromStdString(hole.id);
      f.holes.push_back(o);
      w_.frames_->PushFrame(std::move(f));
    }
    w_.Post([text](WorkflowController& c) { emit c.datumHoleMeasured(text); });
  }

 private:
  WorkflowWorker& w_;
};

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
  if (depth_ > 0) return;  // a device call of a running job spins the event loop; run after it
  while (!queue_.empty()) {
    auto next = std::move(queue_.front());
    queue_.pop_front();
    ++depth_;
    next();
    --depth_;
  }
}

void WorkflowWorker::Post(std::function<void(WorkflowController&)> fn) {
  QMetaObject::invokeMethod(
      controller_, [c = controller_, fn] { fn(*c); }, Qt::QueuedConnection);
}

void WorkflowWorker::PostSnapshot() {
  SessionSnapshot snap;
  if (state_) {
    snap.path = QString::fromStdString(state_->path());
    snap.position = state_->position().has_value();
    snap.direction = state_->direction().has_value();
    snap.laser = state_->laser().has_value() && state_->zero().has_value();
    for (const auto& run : state_->base_runs())
      if (run.outdated) snap.outdated_runs.push_back(run.number);
    snap.frames = state_->ExportCandidates();
    if (auto d = state_->DefaultExport()) snap.default_frame = d->ref;
  }
  Post([snap](WorkflowController& c) { emit c.sessionStateChanged(snap); });
}

void WorkflowWorker::ReportDevices(const QString& error) {
  const DeviceStatus r = StatusOf(virtual_cell_, robot_ ? robot_->label() : std::string(), error);
  const DeviceStatus c = StatusOf(virtual_cell_, camera_ ? camera_->label() : std::string(), error);
  const DeviceStatus l = StatusOf(virtual_cell_, laser_ ? laser_->label() : std::string(), error);
  Post([r, c, l](WorkflowController& ctl) {
    emit ctl.deviceStatusChanged(DeviceKind::kRobot, r);
    emit ctl.deviceStatusChanged(DeviceKind::kCamera, c);
    emit ctl.deviceStatusChanged(DeviceKind::kLaser, l);
  });
}

std::vector<DeviceCheck> WorkflowWorker::CheckDevices() {
  std::vector<DeviceCheck> out;
  auto add = [&](DeviceKind kind, const std::string& label, const std::string& what,
                 const std::string& value, bool ok, bool blocking, const std::string& advice = {}) {
    out.push_back(DeviceCheck{kind, QString::fromStdString(label), QString::fromStdString(what),
                              QString::fromStdString(value), ok, blocking && !ok,
                              QString::fromStdString(advice)});
  };
  const std::string rl = robot_->label();
  // Robot: the pose, the controller state, the frames the targets refer to, the helper.
  auto pose = robot_->ReadPose(3000).Wait();
  add(DeviceKind::kRobot, rl, "$POS_ACT (TCP pose)",
      pose ? FormatXyzAbc(*pose, 2) : pose.error().message, pose.ok(), true,
      "check KUKAVARPROXY runs on the controller and the address in Settings");
  if (pose) {
    auto st = robot_->ReadControllerState(3000).Wait();
    add(DeviceKind::kRobot, rl, "controller state ($MODE_OP, $OV_PRO, $PERI_RDY, $PRO_STATE1)",
        st ? devices::DescribeControllerState(*st) : st.error().message, st.ok(), true);
    if (st) {
      auto may = devices::CheckMotionPreconditions(*st, rl);
      add(DeviceKind::kRobot, rl, "may move now", may ? std::string("yes") : may.error().message,
          may.ok(), false);
    }
    auto frame_of = [&](const std::string& name) -> Result<XyzAbc> {
      auto v = robot_->ReadVariable(name, 3000).Wait();
      if (!v) return v.error();
      return devices::ParseKrlFrame(*v);
    };
    const auto same = [](const XyzAbc& a, const XyzAbc& b) {
      const FrameDifference d = CompareFrames(RigidFromXyzAbc(a), RigidFromXyzAbc(b));
      return d.translation_mm <= 0.01 && d.rotation_deg <= 0.001;
    };
    auto b = frame_of("$BASE");
    add(DeviceKind::kRobot, rl, "$BASE = robot base",
        b ? devices::FormatKrlFrame(*b) : b.error().message, b && same(*b, XyzAbc{}), true,
        "drillcal's targets and $POS_ACT are in robot base coordinates: start DRILLCAL_MOVE "
        "(BASE_NO = 0 selects the robot base)");
    auto t = frame_of("$TOOL");
    auto t1 = frame_of("TOOL_DATA[1]");
    add(DeviceKind::kRobot, rl, "$TOOL = TOOL_DATA[1] (measuring head)",
        t ? devices::FormatKrlFrame(*t) : t.error().message, t && t1 && same(*t, *t1), true,
        "start DRILLCAL_MOVE (TOOL_NO = 1) or select tool 1; declare TOOL_DATA in $config.dat");
    auto beat0 = robot_->ReadVariable(devices::kMoveBeatVar, 3000).Wait();
    {
      // Wait three beats with this thread's events running (the virtual cell's helper beats on
      // this thread, as its replies do while a request waits).
      QEventLoop wait;
      QTimer::singleShot(3 * devices::kMoveBeatPeriodMs, &wait, &QEventLoop::quit);
      wait.exec();
    }
    auto beat1 = robot_->ReadVariable(devices::kMoveBeatVar, 3000).Wait();
    const bool alive = beat0 && beat1 && *beat0 != *beat1;
    add(DeviceKind::kRobot, rl, "helper heartbeat (DRILLCAL_BEAT)",
        !beat0 || !beat1 ? (beat0 ? beat1.error().message : beat0.error().message)
        : alive          ? "advancing (" + *beat0 + " -> " + *beat1 + ")"
                         : "not advancing (" + *beat0 + ")",
        alive, false,
        "DRILLCAL_MOVE is stopped or not running (in T1 it runs while Start is held); install "
        "drillcal_move.src/.dat (docs/COMMISSIONING.md)");
    const std::string base_name = "BASE_DATA[" + std::to_string(cfg_.base_index) + "]";
    auto nb = frame_of(base_name);
    if (nb) {
      const FrameDifference d =
          CompareFrames(RigidFromXyzAbc(*nb), RigidFromXyzAbc(cfg_.nominal_base));
      // The programs taught in base n run in BASE_DATA[n]: far from the nominal base means
      // another base index, or a base that was never measured (a note, not a refusal).
      const bool near = d.translation_mm <= cfg_.limits.plausible_translation_mm &&
                        d.rotation_deg <= cfg_.limits.plausible_rotation_deg;
      add(DeviceKind::kRobot, rl, base_name + " against the cell file's nominal base",
          Format("%s (%.3f mm, %.4f deg from nominal)", devices::FormatKrlFrame(*nb).c_str(),
                 d.translation_mm, d.rotation_deg),
          near, false,
          Format("it is farther from the nominal base than the plausibility limits (%.1f mm, "
                 "%.2f deg): check base_index in the cell file and that the part's programs use "
                 "this base",
                 cfg_.limits.plausible_translation_mm, cfg_.limits.plausible_rotation_deg));
    } else {
      add(DeviceKind::kRobot, rl, base_name, nb.error().message, false, false,
          "declare BASE_DATA in $config.dat");
    }
  }
  // Camera: one frame of the size the cell configuration (and the calibration) assumes.
  const std::string cl = camera_->label();
  auto frame = camera_->Grab(5000).Wait();
  if (!frame) {
    add(DeviceKind::kCamera, cl, "one frame", frame.error().message, false, true);
  } else {
    const bool size_ok =
        frame->image.cols == cfg_.image_width && frame->image.rows == cfg_.image_height;
    add(DeviceKind::kCamera, cl, "frame size",
        size_ok ? Format("%d x %d px", frame->image.cols, frame->image.rows)
                : Format("it delivers %d x %d px images, the cell configuration says %d x %d "
                         "(image_width, image_height)",
                         frame->image.cols, frame->image.rows, cfg_.image_width, cfg_.image_height),
        size_ok, true, "fix the camera's resolution or the configuration before any calibration");
  }
  // Laser: one reading (a reading out of range is still an answer from the sensor).
  const std::string ll = laser_->label();
  auto reading = laser_->Read(1500).Wait();
  std::string value = reading ? std::string("answered") : reading.error().message;
  if (reading) {
    auto mm = devices::RequireDistance(*reading, ll);
    value = mm ? Format("%.4f mm", *mm) : "answered: " + mm.error().message;
  }
  add(DeviceKind::kLaser, ll, "one reading", value, reading.ok(), true,
      "check the DL-EN1's address and port (64000) and the sensor head");
  return out;
}

Status WorkflowWorker::ContactDevices() {
  // Each device is asked once; its entry in the strip turns green only when IT answered as the
  // cell configuration expects, and a device that does not is named (not painted on the others).
  const std::vector<DeviceCheck> checks = CheckDevices();
  preflight_notes_.clear();
  for (const DeviceCheck& c : checks)
    if (!c.ok && !c.blocking)
      preflight_notes_ << QStringLiteral("%1 (%2): %3").arg(c.what, c.value, c.advice);
  std::optional<Error> first;
  for (DeviceKind kind : {DeviceKind::kRobot, DeviceKind::kCamera, DeviceKind::kLaser}) {
    QString label, error, state;
    for (const DeviceCheck& c : checks) {
      if (c.kind != kind) continue;
      label = c.label;
      if (c.blocking && error.isEmpty()) error = c.what + QStringLiteral(": ") + c.value;
      if (c.what.startsWith(QStringLiteral("controller state")) && c.ok) state = c.value;
    }
    if (!error.isEmpty() && !first)
      first = FromDevice(
          MakeError(ErrorCode::kDevice, label.toStdString() + ": " + error.toStdString()),
          kind == DeviceKind::kRobot    ? ErrorSource::kRobot
          : kind == DeviceKind::kCamera ? ErrorSource::kCamera
                                        : ErrorSource::kLaser);
    DeviceStatus st = StatusOf(virtual_cell_, label.toStdString(), error);
    if (error.isEmpty() && !state.isEmpty()) st.detail += QStringLiteral(" - ") + state;
    Post([kind, st](WorkflowController& c) { emit c.deviceStatusChanged(kind, st); });
  }
  if (first) return *first;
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
    robot_.reset();
    camera_.reset();
    laser_.reset();
    if (auto s = EnsureConnected(); !s) report.error = QString::fromStdString(s.error().message);
  }
  if (robot_ && camera_ && laser_) report.checks = CheckDevices();
  Post([report](WorkflowController& c) { emit c.devicesTested(report); });
}

void WorkflowWorker::PollControllerState() {
  // Idle only: the robot's line in the strip shows mode, override and the helper's heartbeat.
  if (depth_ > 0 || !queue_.empty() || !connected_ || !robot_) return;
  ++depth_;
  auto st = robot_->ReadControllerState(1500).Wait();
  auto beat = st ? robot_->ReadVariable(devices::kMoveBeatVar, 1500).Wait()
                 : Result<std::string>(st.error());
  --depth_;
  QString detail, summary;
  bool ok = st.ok() && beat.ok();
  if (ok) {
    const bool alive = last_beat_ && *last_beat_ != *beat;
    last_beat_ = *beat;
    detail =
        QString::fromStdString(robot_->label() + " - " + devices::DescribeControllerState(*st)) +
        (alive ? QStringLiteral(" - helper heartbeat") : QStringLiteral(" - no helper heartbeat"));
    // The visible part: what the technician checks at a glance before pressing a step button.
    QString mode = QString::fromStdString(st->mode);
    if (mode.startsWith(QLatin1Char('#'))) mode.remove(0, 1);
    if (mode == QStringLiteral("EX")) mode = QStringLiteral("EXT");
    summary = tr("%1, override %2 %").arg(mode).arg(st->override_pct);
    if (!st->drives_ready) summary += tr(", drives off");
    if (st->stop_message) summary += tr(", stop message");
    summary += alive ? tr(", helper running") : tr(", no helper heartbeat");
  } else {
    last_beat_.reset();
  }
  DeviceStatus s =
      StatusOf(virtual_cell_, robot_->label(),
               ok ? QString() : QString::fromStdString((st ? beat.error() : st.error()).message));
  if (ok) {
    s.detail = detail;
    s.summary = summary;
  }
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
  const bool all_virtual = IsVirtualAddress(settings_.robot_address) &&
                           IsVirtualAddress(settings_.camera_address) &&
                           IsVirtualAddress(settings_.laser_address);
  if (virtual_cell_ && !all_virtual) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "Robot, camera and laser must be all \"virtual\" (the simulated cell) or all "
                     "real device addresses; mixing them is not supported. Check File > Settings > "
                     "Devices.");
  }
  if (virtual_cell_) {
    auto vc = sim::VirtualCellConfig::Default();
    host_ = std::make_unique<devices::VirtualCellHost>(vc);
    auto ports = host_->Start();
    if (!ports) return ports.error();
    robot_ = std::make_unique<devices::KukaRobot>(host_->simulators().kuka_endpoint());
    laser_ = std::make_unique<devices::KeyenceDlEn1Laser>(host_->simulators().laser_endpoint());
    auto uri = devices::ParseCameraUri(host_->simulators().insight_uri());
    if (!uri) return uri.error();
    auto camera = devices::OpenCamera(*uri);
    if (!camera) return camera.error();
    camera_ = std::move(*camera);
    cfg_ = workflow::CellConfigForVirtualCell(host_->cell());
    // The virtual cell's tolerances are the operator's (Settings > Tolerances).
    cfg_.limits = settings_.limits;
    limits_source_ = "Settings";
    cell_name_.clear();
  } else {
    // A real cell: its configuration file (plate, taught poses, datum holes) and three devices.
    // Read strictly (docs/CELL_CONFIG.md): no mistake in it can become a motion.
    if (settings_.cell_config_file.trimmed().isEmpty())
      return MakeError(ErrorCode::kInvalidArgument,
                       "A real cell needs its cell configuration file (plate, taught poses, datum "
                       "holes): set it in File > Settings > Files (`drillcal-cli sim cell-config` "
                       "prints a template, `drillcal-cli cell-config check FILE` checks one).");
    auto loaded = workflow::LoadCellConfigFile(settings_.cell_config_file.trimmed().toStdString());
    if (!loaded) return loaded.error();
    // The cell file's limits are the cell's; without them, the operator's (Settings).
    if (!loaded->limits_from_file) (void)workflow::UseSettingsLimits(&*loaded, settings_.limits);
    limits_source_ = loaded->limits_from_file ? "the cell configuration file" : "Settings";
    cell_name_ = QString::fromStdString(loaded->cell_name);
    auto kuka = devices::ParseHostPort(settings_.robot_address.trimmed().toStdString());
    if (!kuka)
      return MakeError(kuka.error().code,
                       "Robot address \"" + settings_.robot_address.toStdString() +
                           "\" (KUKAVARPROXY HOST:PORT): " + kuka.error().message);
    auto keyence = devices::ParseHostPort(settings_.laser_address.trimmed().toStdString());
    if (!keyence)
      return MakeError(keyence.error().code,
                       "Laser address \"" + settings_.laser_address.toStdString() +
                           "\" (Keyence DL-EN1 HOST:PORT): " + keyence.error().message);
    // One address for two devices (and every other settings rule): the rules Settings applies.
    if (const QString problem = settings_.Validate(); !problem.isEmpty())
      return MakeError(ErrorCode::kInvalidArgument,
                       problem.toStdString() + " Check File > Settings > Devices.");
    auto uri = devices::ParseCameraUri(settings_.camera_address.trimmed().toStdString());
    if (!uri) return uri.error();
    auto camera = devices::OpenCamera(*uri);
    if (!camera) return camera.error();
    robot_ = std::make_unique<devices::KukaRobot>(*kuka);
    laser_ = std::make_unique<devices::KeyenceDlEn1Laser>(*keyence);
    camera_ = std::move(*camera);
    cfg_ = std::move(loaded->config);
  }
  device_io_ = std::make_unique<devices::DeviceCellIo>(
      *robot_, *camera_, *laser_,
      [this](const devices::MotionProposal& p, const std::string& why) {
        return ConfirmMotion(p, why);
      },
      [this](const workflow::OperatorRequest& r) { return HandleOperator(r); });
  io_ = std::make_unique<StepIo>(*this, *device_io_);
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
  MotionRequest req;
  req.targets = p.targets;
  req.start = p.start;
  req.velocity_mm_s = p.velocity_mm_s;
  req.largest_step_mm = p.LargestStepMm();
  req.why = QString::fromStdString(why);
  req.virtual_cell = virtual_cell_;
  WorkflowController* c = controller_;
  auto answer =
      AskGui<MotionAnswer>(controller_, stopping, cancel, [c, req] { return c->askMotion(req); });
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
    auto done = AskGui<bool>(controller_, stopping, cancel, [c, r] { return c->askOperator(r); });
    if (!done || !*done) {
      motion_cancelled_ = true;
      return Cancelled("The step was cancelled: the operator did not confirm \"" + r.instruction +
                       "\".");
    }
  }
  if (!virtual_cell_) return Ok{};
  // The virtual cell's stand-in for the operator's hands (as `drillcal-cli simulate` does).
  const double g =
      r.kind == workflow::OperatorRequest::Kind::kPlaceGauge ? r.gauge_height_mm : -1.0;
  char value[64];
  std::snprintf(value, sizeof(value), "%.4f", g);
  auto w = robot_->WriteVariable(devices::kSimGaugeVariable, value).Wait();
  if (!w) return w.error();
  return Ok{};
}

workflow::MeasurementSink& WorkflowWorker::sink() {
  if (!progress_sink_) progress_sink_ = std::make_unique<ProgressSink>(*this);
  progress_sink_->inner = &runner_->sink();  // a step runs only in an open session
  return *progress_sink_;
}

bool WorkflowWorker::BeginStep(session::Step step) {
  cancel.store(false);
  step_auto_ = false;
  motion_cancelled_ = false;
  step_start_pose_.reset();
  Post([step](WorkflowController& c) { emit c.stepStarted(step); });
  if (!state_ || !writer_ || !runner_) {
    Fail(step, MakeError(ErrorCode::kInvalidArgument,
                         "Start a new session or resume one first: every measurement is stored "
                         "in a session."));
    return false;
  }
  if (auto s = EnsureConnected(); !s) {
    Fail(step, s.error());
    return false;
  }
  if (auto s = state_->CanRun(step); !s) {
    Fail(step, s.error());
    return false;
  }
  if (device_failed_) {  // a new attempt: back to "connected" until a device fails again
    device_failed_ = false;
    ReportDevices();
  }
  io_->step = step;
  if (auto pose = robot_->ReadPose(3000).Wait()) step_start_pose_ = *pose;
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
  if (!connected_ || !IsDeviceError(error)) return;
  auto mark = [&](DeviceKind kind, const std::string& label) {
    const DeviceStatus d = StatusOf(virtual_cell_, label, msg);
    device_failed_ = true;
    Post([kind, d](WorkflowController& c) { emit c.deviceStatusChanged(kind, d); });
  };
  switch (error.source) {
    case ErrorSource::kRobot:
      if (robot_) mark(DeviceKind::kRobot, robot_->label());
      break;
    case ErrorSource::kCamera:
      if (camera_) mark(DeviceKind::kCamera, camera_->label());
      break;
    case ErrorSource::kLaser:
      if (laser_) mark(DeviceKind::kLaser, laser_->label());
      break;
    case ErrorSource::kNone:
      break;
  }
}

void WorkflowWorker::ReportRobotPosition(session::Step step) {
  if (!connected_ || !robot_ || !step_start_pose_) return;
  auto now = robot_->ReadPose(3000).Wait();
  if (!now) return;
  RobotPosition p;
  p.now = *now;
  p.step_start = *step_start_pose_;
  const FrameDifference d = CompareFrames(RigidFromXyzAbc(p.step_start), RigidFromXyzAbc(p.now));
  p.distance_mm = d.translation_mm;
  p.rotation_deg = d.rotation_deg;
  if (p.distance_mm < 0.05 && p.rotation_deg < 0.01) return;  // where the step started
  Post([step, p](WorkflowController& c) { emit c.robotAwayFromStepStart(step, p); });
}

void WorkflowWorker::ReturnToStepStart() {
  if (!step_start_pose_ || !io_ || !connected_) return;
  const XyzAbc target = *step_start_pose_;
  const session::Step step = io_->step;
  cancel.store(false);
  step_auto_ = false;
  motion_cancelled_ = false;
  Post([step](WorkflowController& c) { emit c.stepStarted(step); });
  auto s =
      io_->MoveTo(target, "back to where the " + WorkflowStepName(step).toStdString() + " started");
  if (!s) {
    const QString msg = QStringLiteral("The robot did not return to the step's start pose: %1")
                            .arg(QString::fromStdString(s.error().message));
    Post([step, msg](WorkflowController& c) { emit c.stepFailed(step, msg); });
    ReportRobotPosition(step);
    return;
  }
  if (writer_)
    (void)writer_->Audit(who(), step,
                         "robot returned to the start pose of the " +
                             WorkflowStepName(step).toStdString() + " after it stopped");
  Post([step](WorkflowController& c) { emit c.robotReturnedToStepStart(step); });
}

void WorkflowWorker::RunPosition() {
  const session::Step step = session::Step::kPositionCalibration;
  if (!BeginStep(step)) return;
  auto r = runner_->RunPosition(*io_, &sink());
  if (!r) return Fail(step, r.error());
  Post([copy = *r](WorkflowController& c) { emit c.positionDone(copy); });
  PostSnapshot();
}

void WorkflowWorker::RunDirection() {
  const session::Step step = session::Step::kDirectionCalibration;
  if (!BeginStep(step)) return;
  auto r = runner_->RunDirection(*io_, &sink());
  if (!r) return Fail(step, r.error());
  Post([copy = *r](WorkflowController& c) { emit c.directionDone(copy); });
  PostSnapshot();
}

void WorkflowWorker::RunLaser() {
  const session::Step step = session::Step::kLaserCalibration;
  if (!BeginStep(step)) return;
  if (auto s = runner_->RunLaser(*io_, &sink()); !s) return Fail(step, s.error());
  LaserAndZeroResult copy{*state_->laser(), *state_->zero()};
  Post([copy](WorkflowController& c) { emit c.laserDone(copy); });
  PostSnapshot();
}

void WorkflowWorker::RunBase(BaseChoice choice) {
  const session::Step step = session::Step::kBaseDetection;
  if (!BeginStep(step)) return;
  const HeadCalibration head = *state_->Head();  // CanRun checked it
  const workflow::CellConfig cfg = state_->BaseConfig(choice);
  workflow::MeasurementSink& measurements = sink();
  progress_sink_->hole_radius_px = 0.5 * cfg.datum_hole_diameter_mm * head.px_per_mm;
  auto run = runner_->RunBase(*io_, choice, &measurements);
  if (!run) return Fail(step, run.error());
  BaseOutcome out = OutcomeOf(*run);
  if (virtual_cell_ && host_ && state_->position() && state_->direction() && state_->laser() &&
      state_->zero()) {
    workflow::ProcedureRun pr{
        *state_->position(), *state_->direction(), *state_->laser(), *state_->zero(), head,
        run->result};
    out.truth_report_json =
        QString::fromStdString(workflow::SimulationReportJson(pr, cfg, host_->cell()).dump());
  }
  Post([out](WorkflowController& c) { emit c.baseDone(out); });
  PostSnapshot();
}

void WorkflowWorker::WriteToRobot(const RobotWriteOrder& order) {
  const session::Step step = session::Step::kExport;
  cancel.store(false);
  Post([step](WorkflowController& c) { emit c.stepStarted(step); });
  RobotWriteReport report;
  report.frame = order.frame;
  Result<robot_export::RobotWriteRequest> request =
      MakeError(ErrorCode::kRefused, "Open a session first: every robot write is audited.");
  if (state_ && writer_)
    request = state_->RobotWriteRequestFor(order.session_path.toStdString(), order.frame,
                                           order.gate_override, who());
  if (!request) {
    report.message = QString::fromStdString(request.error().message);
  } else if (auto s = EnsureConnected(); !s) {
    report.message = QString::fromStdString(s.error().message);
  } else {
    const robot_export::RobotWriteRequest& rq = *request;
    const robot_export::PlausibilityCheck gate =
        robot_export::CheckPlausibility(rq.frame.actual_from_nominal, rq.limits);
    report.verdict = robot_export::ExportVerdict(rq.frame_acceptance, gate, order.gate_override);
    devices::KukaFrameWriter frame_writer(*robot_);
    session::SessionAuditSink audit(*writer_);
    bool asked = false;
    auto state = robot_->ReadControllerState(3000).Wait();
    Status may_write = state ? devices::CheckWritePreconditions(*state, {}, robot_->label())
                             : Status(state.error());
    if (!may_write) {
      report.message = QString::fromStdString(may_write.error().message);
      (void)audit.Record(who(), "robot write refused: " + may_write.error().message,
                         {{"base_index", rq.frame.base_index}});
      Post([report](WorkflowController& c) { emit c.robotWriteDone(report); });
      return;
    }
    WorkflowController* c = controller_;
    auto confirm = [&](const robot_export::WritePreview& preview) {
      asked = true;
      auto yes = AskGui<bool>(controller_, stopping, cancel,
                              [c, preview] { return c->askWrite(preview); });
      return yes.value_or(false);
    };
    auto out = robot_export::WriteBaseToRobot(frame_writer, rq, audit, confirm);
    if (!out) {
      report.message = QString::fromStdString(out.error().message);
      report.gate_refused =
          out.error().code == ErrorCode::kRefused && !gate.within && !order.gate_override;
      report.cancelled = out.error().code == ErrorCode::kRefused && asked;
    } else {
      report.ok = true;
      report.outcome = *out;
      report.verdict = out->verdict;
      report.message =
          QStringLiteral("BASE_DATA[%1] written to %2 and read back (difference %3 mm / %4 deg).")
              .arg(rq.frame.base_index)
              .arg(QString::fromStdString(frame_writer.Describe()))
              .arg(out->difference.translation_mm, 0, 'g', 3)
              .arg(out->difference.rotation_deg, 0, 'g', 3);
      if (auto s = writer_->MarkStepCompleted(session::Step::kExport, who()); !s)
        report.message += QStringLiteral(" The session could not mark the export completed: %1")
                              .arg(QString::fromStdString(s.error().message));
    }
  }
  Post([report](WorkflowController& c) { emit c.robotWriteDone(report); });
}

void WorkflowWorker::Shutdown() {
  if (live_timer_) live_timer_->stop();
  if (state_timer_) state_timer_->stop();
  CloseSession();
  io_.reset();
  device_io_.reset();
  camera_.reset();
  laser_.reset();
  robot_.reset();
  if (host_) host_->Stop();
  host_.reset();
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
  if (depth_ > 0 || !queue_.empty() || !connected_ || !camera_ || frames_ == nullptr) return;
  ++depth_;
  auto f = camera_->Grab(2000).Wait();
  --depth_;
  if (!f) {
    if (!live_error_shown_)
      frames_->PushError(
          QStringLiteral("Live view: %1").arg(QString::fromStdString(f.error().message)));
    live_error_shown_ = true;
  } else {
    live_error_shown_ = false;
    CameraFrame frame;
    frame.image = f->image;
    frame.sequence = ++frame_sequence_;
    frame.timestamp_s = f->timestamp_ns / 1e9;
    frames_->PushFrame(std::move(frame));
  }
  RunQueuedJobs();  // jobs posted while the grab waited run now
}

bool WorkflowWorker::WithVirtualCell(const std::function<void(devices::VirtualCellHost&)>& fn) {
  if (!host_) return false;
  fn(*host_);
  return true;
}

}  // namespace drillcal::ui
