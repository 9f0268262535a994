#include "ui/wizard/worker_io.h"

#include "core/common/format.h"
#include "core/sim/virtual_cell_config.h"
#include "core/workflow/simulation_report.h"
#include "devices/cell/virtual_cell_host.h"
#include "devices/robot/motion_handshake.h"
#include "ui/wizard/worker_text.h"

#include "i18n/language.h"
#include <QCoreApplication>
#include <QDateTime>

#include <algorithm>

namespace drillcal::ui {

void StepDisplay::ShowImage(cv::Mat image, std::vector<HoleOverlay> holes, double timestamp_s,
                            std::vector<GuideMark> guides) const {
  if (frames == nullptr || image.empty()) return;
  CameraFrame f;
  f.image = std::move(image);
  f.sequence = ++*frame_sequence;
  f.timestamp_s = timestamp_s >= 0 ? timestamp_s : QDateTime::currentMSecsSinceEpoch() / 1000.0;
  f.holes = std::move(holes);
  f.guides = std::move(guides);
  frames->PushFrame(std::move(f));
}

Error Cancelled(const std::string& what) {
  return MakeError(ErrorCode::kRefused, what + " " + worker_text::kNoFurtherMotion);
}

Status StepIo::Check() const {
  if (d_.stopping->load()) return Cancelled(worker_text::kClosing);
  if (d_.cancel->load()) return Cancelled(worker_text::kCancelledByOperator);
  return Ok{};
}

Result<XyzAbc> StepIo::ReadPose() {
  if (auto s = Check(); !s) return s.error();
  return inner_.ReadPose();
}

Status StepIo::MoveTo(const XyzAbc& target, const std::string& why) {
  if (auto s = Check(); !s) return s.error();
  const session::Step s = step;
  const QString text =
      QCoreApplication::translate("WorkflowWorker", "moving: %1").arg(i18n::CoreText(why));
  QMetaObject::invokeMethod(
      d_.controller, [c = d_.controller, s, text] { emit c->stepProgress(s, text); },
      Qt::QueuedConnection);
  return inner_.MoveTo(target, why);
}

Result<cv::Mat> StepIo::GrabImage() {
  if (auto s = Check(); !s) return s.error();
  auto r = inner_.GrabImage();
  if (r) d_.ShowImage(r->clone(), {}, -1, guides_);  // the step measures on its own copy
  return r;
}

void StepIo::ShowGuidance(const workflow::LiveGuidance& guidance) {
  guides_.clear();
  if (guidance.spindle_px)
    guides_.push_back(GuideMark{GuideMark::Kind::kSpindle,
                                QPointF(guidance.spindle_px->x(), guidance.spindle_px->y()), 0,
                                QCoreApplication::translate("WorkflowWorker", "spindle axis")});
  if (guidance.target_px)
    guides_.push_back(GuideMark{GuideMark::Kind::kTarget,
                                QPointF(guidance.target_px->x(), guidance.target_px->y()),
                                guidance.target_radius_px, i18n::CoreText(guidance.target_label)});
}

Result<double> StepIo::ReadLaserMm() {
  if (auto s = Check(); !s) return s.error();
  auto r = inner_.ReadLaserMm();
  if (r) {
    const double mm = *r;
    QMetaObject::invokeMethod(
        d_.controller, [c = d_.controller, mm] { emit c->laserReading(mm); }, Qt::QueuedConnection);
  }
  return r;
}

Status StepIo::AskOperator(const workflow::OperatorRequest& request) {
  if (auto s = Check(); !s) return s.error();
  return inner_.AskOperator(request);
}

Result<std::int64_t> ProgressSink::Record(session::Step step, const std::string& kind,
                                          const nlohmann::json& payload, const cv::Mat& image) {
  return inner->Record(step, kind, payload, image);
}

void ProgressSink::DatumHoleMeasured(const workflow::DatumMeasurement& hole, int done,
                                     int planned) {
  const QString text =
      QCoreApplication::translate(
          "WorkflowWorker", "datum hole %1 measured (%2 of %3): centre (%4, %5) px, laser %6 mm")
          .arg(QString::fromStdString(hole.id))
          .arg(done)
          .arg(planned)
          .arg(hole.observation.pixel.x(), 0, 'f', 2)
          .arg(hole.observation.pixel.y(), 0, 'f', 2)
          .arg(hole.observation.laser_mm, 0, 'f', 4);
  HoleOverlay o;
  o.centre_px = QPointF(hole.observation.pixel.x(), hole.observation.pixel.y());
  o.semi_axes_px = QSizeF(hole_radius_px, hole_radius_px);
  o.id = QString::fromStdString(hole.id);
  d_.ShowImage(hole.image.clone(), {o}, -1);
  QMetaObject::invokeMethod(
      d_.controller, [c = d_.controller, text] { emit c->datumHoleMeasured(text); },
      Qt::QueuedConnection);
}

SessionSnapshot SnapshotOf(const workflow::CalibrationSession& state) {
  SessionSnapshot snap;
  snap.path = QString::fromStdString(state.path());
  snap.position = state.position().has_value();
  snap.direction = state.direction().has_value();
  snap.laser = state.laser().has_value() && state.zero().has_value();
  for (const auto& run : state.base_runs())
    if (run.outdated) snap.outdated_runs.push_back(run.number);
  snap.frames = state.ExportCandidates();
  if (auto d = state.DefaultExport()) snap.default_frame = d->ref;
  if (snap.laser) {
    if (auto head = state.Head()) {
      snap.plan_config = state.cfg();
      snap.plan_head = *head;
    }
  }
  return snap;
}

RobotWriteReport ReportOf(const workflow::RobotWriteAttempt& a, const workflow::FrameRef& frame,
                          const std::string& target) {
  RobotWriteReport report;
  report.frame = frame;
  report.verdict = a.verdict;
  report.gate_refused = a.gate_refused;
  report.cancelled = a.cancelled;
  if (!a.outcome) {
    report.message = WorkerText(a.outcome.error().message);
    return report;
  }
  report.ok = true;
  report.outcome = *a.outcome;
  report.message = QCoreApplication::translate(
                       "WorkflowWorker",
                       "BASE_DATA[%1] written to %2 and read back (difference %3 mm / %4 deg).")
                       .arg(a.base_index)
                       .arg(i18n::CoreText(target))
                       .arg(a.outcome->difference.translation_mm, 0, 'g', 3)
                       .arg(a.outcome->difference.rotation_deg, 0, 'g', 3);
  if (!a.session_note.empty()) report.message += " " + i18n::CoreText(a.session_note);
  return report;
}

ZoneWriteReport ZoneReportOf(const workflow::ZoneWriteAttempt& a, const std::string& target) {
  ZoneWriteReport r;
  r.ok = a.outcome.ok();
  r.gate_refused = a.gate_refused;
  r.cancelled = a.cancelled;
  r.target = i18n::CoreText(target);
  r.zones = a.zones;
  if (!a.outcome) {
    r.message = WorkerText(a.outcome.error().message);
    return r;
  }
  QStringList bases;
  for (const workflow::ZoneWriteLine& z : a.zones)
    bases << QCoreApplication::translate("WorkflowWorker", "zone '%1' BASE_DATA[%2]")
                 .arg(QString::fromStdString(z.zone))
                 .arg(z.base_index);
  r.message =
      QCoreApplication::translate("WorkflowWorker", "Every zone written to %1 and read back: %2.")
          .arg(r.target, bases.join(QStringLiteral(", ")));
  if (!a.session_note.empty()) r.message += " " + i18n::CoreText(a.session_note);
  return r;
}

BaseOutcome OutcomeWithTruth(const workflow::BaseRun& run,
                             const workflow::CalibrationSession& state,
                             const workflow::CellConfig& cfg, devices::VirtualCellHost* host) {
  BaseOutcome out = OutcomeOf(run);
  if (run.zone >= 0) {
    // Every zone of the cell, measured or not yet (NewestZoneRuns is in the zones' order).
    const std::vector<workflow::CompensationZone>& zones = state.cfg().zones;
    const std::vector<const workflow::BaseRun*> newest = state.NewestZoneRuns();
    for (std::size_t i = 0; i < zones.size() && i < newest.size(); ++i) {
      const workflow::CompensationZone& zone = zones[i];
      ZoneOutcome zo;
      zo.name = QString::fromStdString(zone.name);
      zo.base_index = zone.base_index;
      zo.current = static_cast<int>(i) == run.zone;
      zo.method = zone.method;
      zo.program_holes = static_cast<int>(zone.program_holes.size());
      for (const std::string& id : zone.datum_hole_ids) zo.datum_ids << QString::fromStdString(id);
      if (const workflow::BaseRun* z = newest[i]) {
        zo.measured_now = true;
        zo.run = z->number;
        zo.base_index = z->base_index;
        zo.nominal = z->nominal_holes;
        zo.measured = workflow::MeasuredHoles(z->result.holes, z->nominal_holes);
        if (auto a = z->result.acceptance.find(zone.method); a != z->result.acceptance.end())
          zo.verdict = a->second;
        if (auto f = z->result.frames.find(zone.method);
            f != z->result.frames.end() && !f->second.target_errors.empty()) {
          double sigma = 0, r95 = 0;
          for (const auto& t : f->second.target_errors) {
            sigma = std::max(sigma, t.sigma_norm_mm);
            r95 = std::max(r95, t.radius95_mm);
          }
          zo.worst_sigma_mm = sigma;
          zo.worst_radius95_mm = r95;
        }
      }
      out.zones.push_back(std::move(zo));
    }
  }
  if (const workflow::BaseRun* before = state.Run(run.derived_from)) {
    out.before = before->result;
    out.comparison = i18n::CoreText(workflow::CompareRuns(*before, run));
  }
  if (auto pr = state.ProcedureRunOf(run); pr && host != nullptr)
    out.truth_report_json =
        QString::fromStdString(workflow::SimulationReportJson(*pr, cfg, host->cell()).dump());
  return out;
}

DeviceStatus StatusOf(bool simulated, const std::string& label, const QString& error) {
  DeviceStatus s;
  s.state = error.isEmpty() ? DeviceState::kConnected : DeviceState::kError;
  s.address = simulated ? QString::fromLatin1(kVirtualAddress) : QString::fromStdString(label);
  s.detail = error.isEmpty() ? QString::fromStdString(label) : error;
  s.simulated = simulated;
  return s;
}

DeviceKind KindOf(ErrorSource device) {
  switch (device) {
    case ErrorSource::kCamera:
      return DeviceKind::kCamera;
    case ErrorSource::kLaser:
      return DeviceKind::kLaser;
    case ErrorSource::kRobot:
    case ErrorSource::kNone:
      break;
  }
  return DeviceKind::kRobot;
}

std::vector<std::pair<DeviceKind, DeviceStatus>> ContactStatuses(
    bool simulated, const devices::ContactReport& report) {
  std::vector<std::pair<DeviceKind, DeviceStatus>> out;
  for (const devices::DeviceContact& d : report.devices) {
    DeviceStatus st = StatusOf(simulated, d.label, i18n::CoreText(d.error));
    if (d.error.empty() && !d.state.empty())
      st.detail += QStringLiteral(" - ") + i18n::CoreText(d.state);
    out.emplace_back(KindOf(d.device), st);
  }
  return out;
}

std::vector<DeviceCheck> ChecksForDisplay(const std::vector<devices::DeviceCheck>& checks) {
  std::vector<DeviceCheck> out;
  for (const devices::DeviceCheck& c : checks)
    out.push_back(DeviceCheck{KindOf(c.device), QString::fromStdString(c.label),
                              i18n::CoreText(c.what), i18n::CoreText(c.value), c.ok, c.blocking,
                              i18n::CoreText(c.advice)});
  return out;
}

DeviceStatus RobotStatusOf(bool simulated, const std::string& label,
                           const Result<devices::ControllerPoll>& poll) {
  DeviceStatus s =
      StatusOf(simulated, label, poll ? QString() : i18n::CoreText(poll.error().message));
  if (!poll) return s;
  const devices::ControllerState& st = poll->state;
  const bool helper_alive = poll->helper_alive;
  s.detail = QString::fromStdString(label) + QStringLiteral(" - ") +
             i18n::CoreText(devices::DescribeControllerState(st)) + QStringLiteral(" - ") +
             (helper_alive ? QCoreApplication::translate("WorkflowWorker", "helper heartbeat")
                           : QCoreApplication::translate("WorkflowWorker", "no helper heartbeat"));
  // The visible part: what the technician checks at a glance before pressing a step button.
  QString mode = QString::fromStdString(st.mode);
  if (mode.startsWith(QLatin1Char('#'))) mode.remove(0, 1);
  if (mode == QStringLiteral("EX")) mode = QStringLiteral("EXT");
  s.summary = QCoreApplication::translate("WorkflowWorker", "%1, override %2 %")
                  .arg(mode)
                  .arg(st.override_pct);
  if (!st.drives_ready) s.summary += QCoreApplication::translate("WorkflowWorker", ", drives off");
  if (st.stop_message) s.summary += QCoreApplication::translate("WorkflowWorker", ", stop message");
  s.summary += helper_alive
                   ? QCoreApplication::translate("WorkflowWorker", ", helper running")
                   : QCoreApplication::translate("WorkflowWorker", ", no helper heartbeat");
  return s;
}

Result<std::unique_ptr<devices::CellDevices>> OpenCellDevices(const AppSettings& settings) {
  const bool virtual_cell = UsesVirtualCell(settings);
  const bool all_virtual = IsVirtualAddress(settings.robot_address) &&
                           IsVirtualAddress(settings.camera_address) &&
                           IsVirtualAddress(settings.laser_address);
  if (virtual_cell && !all_virtual)
    return MakeError(ErrorCode::kInvalidArgument,
                     std::string(worker_text::kMixedDevices) + " " + worker_text::kCheckDevices);
  if (virtual_cell) {
    sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
    if (const QString file = settings.virtual_scenario_file.trimmed(); !file.isEmpty()) {
      auto loaded = sim::LoadScenarioFile(file.toStdString());
      if (!loaded)
        return MakeError(loaded.error().code,
                         Format(worker_text::kScenario, file.toStdString().c_str(),
                                loaded.error().message.c_str()));
      vc = *loaded;
    }
    auto cell = devices::CellDevices::OpenVirtual(vc, settings.limits);
    if (!cell) return cell.error();
    if (const QString zones = settings.virtual_zones_file.trimmed(); !zones.isEmpty()) {
      // The zones name the scenario's datum holes: a zone file of another part is refused here,
      // with the zone and hole it does not find.
      if (auto s = (*cell)->UseZonesFile(zones.toStdString()); !s)
        return MakeError(s.error().code, Format(worker_text::kZones, s.error().message.c_str()));
    }
    return cell;
  }
  // One address for two devices (and every other settings rule): the rules Settings applies.
  if (const QString problem = settings.Validate(); !problem.isEmpty())
    return MakeError(ErrorCode::kInvalidArgument,
                     problem.toStdString() + " " + worker_text::kCheckDevices);
  return devices::CellDevices::OpenReal({settings.robot_address.trimmed().toStdString(),
                                         settings.camera_address.trimmed().toStdString(),
                                         settings.laser_address.trimmed().toStdString(),
                                         settings.cell_config_file.trimmed().toStdString()},
                                        settings.limits);
}

}  // namespace drillcal::ui
