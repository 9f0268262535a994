#include "devices/cell/cell_devices.h"

#include "core/common/format.h"
#include "core/workflow/cell_config_file.h"
#include "core/workflow/open_session.h"
#include "core/workflow/zones.h"
#include "devices/camera/camera_uri.h"
#include "devices/camera/open_camera.h"
#include "devices/cell/virtual_cell_host.h"
#include "devices/common/endpoint.h"
#include "devices/laser/keyence_laser.h"
#include "devices/robot/krl_value.h"
#include "devices/robot/kuka_frame_writer.h"
#include "devices/robot/kuka_robot.h"

#include <QEventLoop>
#include <QTimer>

#include <cstdio>

namespace drillcal::devices {

CellDevices::CellDevices() = default;
CellDevices::~CellDevices() {
  // Clients first, then the servers they talk to.
  camera_.reset();
  laser_.reset();
  robot_.reset();
  if (host_) host_->Stop();
}

Result<std::unique_ptr<CellDevices>> CellDevices::OpenVirtual(
    const drillcal::sim::VirtualCellConfig& vc,
    const std::optional<BaseAcceptanceLimits>& operator_limits) {
  std::unique_ptr<CellDevices> d(new CellDevices());
  d->host_ = std::make_unique<VirtualCellHost>(vc);
  auto ports = d->host_->Start();
  if (!ports) return ports.error();
  d->robot_ = std::make_unique<KukaRobot>(d->host_->simulators().kuka_endpoint());
  d->laser_ = std::make_unique<KeyenceDlEn1Laser>(d->host_->simulators().laser_endpoint());
  auto uri = ParseCameraUri(d->host_->simulators().insight_uri());
  if (!uri) return uri.error();
  auto camera = OpenCamera(*uri);
  if (!camera) return camera.error();
  d->camera_ = std::move(*camera);
  d->config_ = workflow::CellConfigForVirtualCell(d->host_->cell());
  if (operator_limits) d->config_.limits = *operator_limits;
  d->limits_source_ = operator_limits ? "Settings" : "defaults";
  return d;
}

Status CellDevices::UseZonesFile(const std::string& path) {
  if (!host_)
    return MakeError(ErrorCode::kRefused,
                     "a real cell's zones are the ones of its cell configuration file");
  auto zoned = workflow::WithZonesFile(config_, path);
  if (!zoned) return zoned.error();
  config_ = std::move(*zoned);
  return Ok{};
}

Result<std::unique_ptr<CellDevices>> CellDevices::OpenReal(
    const RealCellAddresses& a, const BaseAcceptanceLimits& operator_limits) {
  if (a.cell_config_file.empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     "A real cell needs its cell configuration file (plate, taught poses, datum "
                     "holes): set it in File > Settings > Files (`drillcal-cli sim cell-config` "
                     "prints a template, `drillcal-cli cell-config check FILE` checks one).");
  auto loaded = workflow::LoadCellConfigFile(a.cell_config_file);
  if (!loaded) return loaded.error();
  if (!loaded->limits_from_file) (void)workflow::UseSettingsLimits(&*loaded, operator_limits);
  auto kuka = ParseHostPort(a.robot);
  if (!kuka)
    return MakeError(kuka.error().code, "Robot address \"" + a.robot +
                                            "\" (KUKAVARPROXY HOST:PORT): " + kuka.error().message);
  auto keyence = ParseHostPort(a.laser);
  if (!keyence)
    return MakeError(
        keyence.error().code,
        "Laser address \"" + a.laser + "\" (Keyence DL-EN1 HOST:PORT): " + keyence.error().message);
  auto uri = ParseCameraUri(a.camera);
  if (!uri) return uri.error();
  auto camera = OpenCamera(*uri);
  if (!camera) return camera.error();
  std::unique_ptr<CellDevices> d(new CellDevices());
  d->robot_ = std::make_unique<KukaRobot>(*kuka);
  d->laser_ = std::make_unique<KeyenceDlEn1Laser>(*keyence);
  d->camera_ = std::move(*camera);
  d->limits_source_ = loaded->limits_from_file ? "the cell configuration file" : "Settings";
  d->cell_name_ = loaded->cell_name;
  d->config_ = std::move(loaded->config);
  return d;
}

nlohmann::json CellDevices::SessionDeviceConfig() const {
  nlohmann::json j = {{"cell_config", workflow::CellConfigToJson(config_)},
                      {"robot", robot_->label()},
                      {"camera", camera_->label()},
                      {"laser", laser_->label()},
                      {"virtual_cell", is_virtual()},
                      {"limits_from", limits_source_}};
  if (host_) j["scenario"] = drillcal::sim::VirtualCellConfigToJson(host_->cell().config());
  return j;
}

std::string CellDevices::LabelOf(ErrorSource source) const {
  switch (source) {
    case ErrorSource::kRobot:
      return robot_->label();
    case ErrorSource::kCamera:
      return camera_->label();
    case ErrorSource::kLaser:
      return laser_->label();
    case ErrorSource::kNone:
      break;
  }
  return {};
}

std::unique_ptr<DeviceCellIo> CellDevices::MakeIo(DeviceCellIo::ConfirmMotion confirm,
                                                  DeviceCellIo::OperatorHandler op) const {
  return std::make_unique<DeviceCellIo>(*robot_, *camera_, *laser_, std::move(confirm),
                                        std::move(op));
}

std::vector<DeviceCheck> CellDevices::Check() {
  std::vector<DeviceCheck> out;
  auto add = [&](ErrorSource device, const std::string& label, const std::string& what,
                 const std::string& value, bool ok, bool blocking, const std::string& advice = {}) {
    out.push_back(DeviceCheck{device, label, what, value, ok, blocking && !ok, advice});
  };
  const workflow::CellConfig& cfg = config_;
  const std::string rl = robot_->label();
  // Robot: the pose, the controller state, the frames the targets refer to, the helper.
  auto pose = robot_->ReadPose(3000).Wait();
  add(ErrorSource::kRobot, rl, "$POS_ACT (TCP pose)",
      pose ? FormatXyzAbc(*pose, 2) : pose.error().message, pose.ok(), true,
      "check KUKAVARPROXY runs on the controller and the address in Settings");
  if (pose) {
    auto st = robot_->ReadControllerState(3000).Wait();
    add(ErrorSource::kRobot, rl, "controller state ($MODE_OP, $OV_PRO, $PERI_RDY, $PRO_STATE1)",
        st ? DescribeControllerState(*st) : st.error().message, st.ok(), true);
    if (st) {
      auto may = CheckMotionPreconditions(*st, rl);
      add(ErrorSource::kRobot, rl, "may move now", may ? std::string("yes") : may.error().message,
          may.ok(), false);
    }
    auto frame_of = [&](const std::string& name) -> Result<XyzAbc> {
      auto v = robot_->ReadVariable(name, 3000).Wait();
      if (!v) return v.error();
      return ParseKrlFrame(*v);
    };
    const auto same = [](const XyzAbc& a, const XyzAbc& b) {
      const FrameDifference d = CompareFrames(RigidFromXyzAbc(a), RigidFromXyzAbc(b));
      return d.translation_mm <= 0.01 && d.rotation_deg <= 0.001;
    };
    auto b = frame_of("$BASE");
    add(ErrorSource::kRobot, rl, "$BASE = robot base", b ? FormatKrlFrame(*b) : b.error().message,
        b && same(*b, XyzAbc{}), true,
        "drillcal's targets and $POS_ACT are in robot base coordinates: start DRILLCAL_MOVE "
        "(BASE_NO = 0 selects the robot base)");
    auto t = frame_of("$TOOL");
    auto t1 = frame_of("TOOL_DATA[1]");
    add(ErrorSource::kRobot, rl, "$TOOL = TOOL_DATA[1] (measuring head)",
        t ? FormatKrlFrame(*t) : t.error().message, t && t1 && same(*t, *t1), true,
        "start DRILLCAL_MOVE (TOOL_NO = 1) or select tool 1; declare TOOL_DATA in $config.dat");
    auto beat0 = robot_->ReadVariable(kMoveBeatVar, 3000).Wait();
    {
      // Wait three beats with this thread's events running (the virtual cell's helper beats on
      // this thread, as its replies do while a request waits).
      QEventLoop wait;
      QTimer::singleShot(3 * kMoveBeatPeriodMs, &wait, &QEventLoop::quit);
      wait.exec();
    }
    auto beat1 = robot_->ReadVariable(kMoveBeatVar, 3000).Wait();
    const bool alive = beat0 && beat1 && *beat0 != *beat1;
    add(ErrorSource::kRobot, rl, "helper heartbeat (DRILLCAL_BEAT)",
        !beat0 || !beat1 ? (beat0 ? beat1.error().message : beat0.error().message)
        : alive          ? "advancing (" + *beat0 + " -> " + *beat1 + ")"
                         : "not advancing (" + *beat0 + ")",
        alive, false,
        "DRILLCAL_MOVE is stopped or not running (in T1 it runs while Start is held); install "
        "drillcal_move.src/.dat (docs/COMMISSIONING.md)");
    const std::string base_name = "BASE_DATA[" + std::to_string(cfg.base_index) + "]";
    auto nb = frame_of(base_name);
    if (nb) {
      const FrameDifference d =
          CompareFrames(RigidFromXyzAbc(*nb), RigidFromXyzAbc(cfg.nominal_base));
      // The programs taught in base n run in BASE_DATA[n]: far from the nominal base means
      // another base index, or a base that was never measured (a note, not a refusal).
      const bool near = d.translation_mm <= cfg.limits.plausible_translation_mm &&
                        d.rotation_deg <= cfg.limits.plausible_rotation_deg;
      add(ErrorSource::kRobot, rl, base_name + " against the cell file's nominal base",
          Format("%s (%.3f mm, %.4f deg from nominal)", FormatKrlFrame(*nb).c_str(),
                 d.translation_mm, d.rotation_deg),
          near, false,
          Format("it is farther from the nominal base than the plausibility limits (%.1f mm, "
                 "%.2f deg): check base_index in the cell file and that the part's programs use "
                 "this base",
                 cfg.limits.plausible_translation_mm, cfg.limits.plausible_rotation_deg));
    } else {
      add(ErrorSource::kRobot, rl, base_name, nb.error().message, false, false,
          "declare BASE_DATA in $config.dat");
    }
  }
  // Camera: one frame of the size the cell configuration (and the calibration) assumes.
  const std::string cl = camera_->label();
  auto frame = camera_->Grab(5000).Wait();
  if (!frame) {
    add(ErrorSource::kCamera, cl, "one frame", frame.error().message, false, true);
  } else {
    const bool size_ok =
        frame->image.cols == cfg.image_width && frame->image.rows == cfg.image_height;
    add(ErrorSource::kCamera, cl, "frame size",
        size_ok ? Format("%d x %d px", frame->image.cols, frame->image.rows)
                : Format("it delivers %d x %d px images, the cell configuration says %d x %d "
                         "(image_width, image_height)",
                         frame->image.cols, frame->image.rows, cfg.image_width, cfg.image_height),
        size_ok, true, "fix the camera's resolution or the configuration before any calibration");
  }
  // Laser: one reading (a reading out of range is still an answer from the sensor).
  const std::string ll = laser_->label();
  auto reading = laser_->Read(1500).Wait();
  std::string value = reading ? std::string("answered") : reading.error().message;
  if (reading) {
    auto mm = RequireDistance(*reading, ll);
    value = mm ? Format("%.4f mm", *mm) : "answered: " + mm.error().message;
  }
  add(ErrorSource::kLaser, ll, "one reading", value, reading.ok(), true,
      "check the DL-EN1's address and port (64000) and the sensor head");
  return out;
}

ContactReport CellDevices::Contact() {
  // Each device is asked once; its entry turns green only when IT answered as the cell
  // configuration expects, and a device that does not is named (not painted on the others).
  const std::vector<DeviceCheck> checks = Check();
  ContactReport report;
  for (const DeviceCheck& c : checks)
    if (!c.ok && !c.blocking) report.notes.push_back(c.what + " (" + c.value + "): " + c.advice);
  for (ErrorSource device : {ErrorSource::kRobot, ErrorSource::kCamera, ErrorSource::kLaser}) {
    DeviceContact contact;
    contact.device = device;
    contact.label = LabelOf(device);
    for (const DeviceCheck& c : checks) {
      if (c.device != device) continue;
      if (c.blocking && contact.error.empty()) contact.error = c.what + ": " + c.value;
      if (c.what.rfind("controller state", 0) == 0 && c.ok) contact.state = c.value;
    }
    if (!contact.error.empty() && !report.first_error)
      report.first_error =
          FromDevice(MakeError(ErrorCode::kDevice, contact.label + ": " + contact.error), device);
    report.devices.push_back(std::move(contact));
  }
  return report;
}

Result<ControllerPoll> CellDevices::Poll(int timeout_ms) {
  auto st = robot_->ReadControllerState(timeout_ms).Wait();
  auto beat =
      st ? robot_->ReadVariable(kMoveBeatVar, timeout_ms).Wait() : Result<std::string>(st.error());
  if (!beat) {
    last_beat_.reset();
    return beat.error();
  }
  const bool alive = last_beat_ && *last_beat_ != *beat;
  last_beat_ = *beat;
  return ControllerPoll{*st, *beat, alive};
}

Status CellDevices::ActAsOperator(const workflow::OperatorRequest& r) {
  if (!is_virtual()) return Ok{};
  const double g =
      r.kind == workflow::OperatorRequest::Kind::kPlaceGauge ? r.gauge_height_mm : -1.0;
  char value[64];
  std::snprintf(value, sizeof(value), "%.4f", g);
  auto w = robot_->WriteVariable(kSimGaugeVariable, value).Wait();
  if (!w) return w.error();
  return Ok{};
}

workflow::RobotWriteAttempt CellDevices::WriteFrame(
    workflow::OpenSession& session, const std::string& session_path, const workflow::FrameRef& ref,
    const std::optional<robot_export::Override>& gate_override,
    const robot_export::ConfirmWrite& confirm, std::string* target) {
  KukaFrameWriter writer(*robot_);
  if (target != nullptr) *target = writer.Describe();
  return session.WriteToRobot(writer, session_path, ref, gate_override, confirm,
                              [this]() -> Status {
                                auto state = robot_->ReadControllerState(3000).Wait();
                                if (!state) return state.error();
                                return CheckWritePreconditions(*state, {}, robot_->label());
                              });
}

workflow::ZoneWriteAttempt CellDevices::WriteZones(
    workflow::OpenSession& session, const std::string& session_path,
    const std::optional<robot_export::Override>& gate_override,
    const workflow::ConfirmZoneWrites& confirm, std::string* target) {
  KukaFrameWriter writer(*robot_);
  if (target != nullptr) *target = writer.Describe();
  return workflow::WriteZonesToRobot(session, writer, session_path, gate_override, confirm,
                                     [this]() -> Status {
                                       auto state = robot_->ReadControllerState(3000).Wait();
                                       if (!state) return state.error();
                                       return CheckWritePreconditions(*state, {}, robot_->label());
                                     });
}

}  // namespace drillcal::devices
