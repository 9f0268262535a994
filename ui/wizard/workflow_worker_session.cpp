// WorkflowWorker's session file (workflow::OpenSession): create, resume, audit entries, close.
#include "core/common/format.h"
#include "devices/cell/cell_devices.h"
#include "drillcal/version.h"
#include "ui/wizard/worker_text.h"
#include "ui/wizard/workflow_controller.h"
#include "ui/wizard/workflow_worker.h"

namespace drillcal::ui {

void WorkflowWorker::CreateSession(const NewSessionRequest& request, const QString& path) {
  // The previous session ends here, whatever happens next: its state cannot reach the new one.
  CloseSession();
  auto opened = [&]() -> Result<std::unique_ptr<workflow::OpenSession>> {
    if (auto s = EnsureConnected(); !s) return s.error();
    workflow::NewSession n{request.cell.toStdString(), request.workpiece.toStdString(),
                           request.operator_name.toStdString(), cell_->SessionDeviceConfig()};
    return workflow::OpenSession::Create(path.toStdString(), n, cell_->config(),
                                         cell_->cell_name());
  }();
  OpenedSession(std::move(opened));
}

void WorkflowWorker::ResumeSession(const QString& path) {
  CloseSession();
  auto opened = [&]() -> Result<std::unique_ptr<workflow::OpenSession>> {
    if (auto s = EnsureConnected(); !s) return s.error();
    return workflow::OpenSession::Resume(path.toStdString(), cell_->config(), kVersion);
  }();
  OpenedSession(std::move(opened));
}

void WorkflowWorker::OpenedSession(Result<std::unique_ptr<workflow::OpenSession>> opened) {
  if (!opened) return Emit(&WorkflowController::sessionFailed, Text(opened.error()));
  session_ = std::move(*opened);
  SessionInfo info;
  info.path = QString::fromStdString(session_->path());
  info.notes = preflight_notes_;
  info.restored = session_->restored();
  info.resumed = info.restored != nullptr;
  info.kept_holes = i18n::CoreText(session_->state().KeptHolesSummary());
  if (info.resumed && !session_->state().base_runs().empty())
    info.base = OutcomeOf(session_->state().base_runs().front());
  Post([info](WorkflowController& c) {
    c.session_path_ = info.path;
    emit c.sessionOpened(info);
  });
  PostSnapshot();
}

void WorkflowWorker::RecordAudit(std::optional<session::Step> step, const QString& who_text,
                                 const QString& what, const nlohmann::json& details) {
  Status s = MakeError(ErrorCode::kRefused, worker_text::kNothingRecorded);
  if (session_) {
    auto a = session_->writer().Audit(who_text.toStdString(), step, what.toStdString(), details);
    s = a ? Status(Ok{}) : Status(a.error());
  }
  if (!s) Emit(&WorkflowController::auditFailed, Text(s.error()));
}

bool WorkflowWorker::RecordSignOff(const auth::SignedInUser& signer,
                                   const robot_export::WritePreview& preview) {
  const XyzAbc& v = preview.replacement;
  const std::string what =
      "electronic sign-off by " + auth::AuditName(signer) + ": writing BASE_DATA[" +
      std::to_string(preview.base_index) + "] = {" +
      Format("X %.3f, Y %.3f, Z %.3f, A %.4f, B %.4f, C %.4f", v.x, v.y, v.z, v.a, v.b, v.c) +
      "} to " + preview.target;
  const nlohmann::json details = {{"signed_by", signer.name},
                                  {"role", auth::RoleName(signer.role)},
                                  {"target", preview.target},
                                  {"base_index", preview.base_index},
                                  {"base_name", preview.name},
                                  {"value", v.ToArray()},
                                  {"previous", preview.current.ToArray()},
                                  {"verdict", VerdictName(preview.verdict.verdict)},
                                  {"gate_overridden", preview.gate_overridden}};
  Status s = MakeError(ErrorCode::kRefused, worker_text::kSignOffNotRecorded);
  if (session_) {
    auto a =
        session_->writer().Audit(auth::AuditName(signer), session::Step::kExport, what, details);
    s = a ? Status(Ok{}) : Status(a.error());
  }
  if (!s) Emit(&WorkflowController::auditFailed, Text(s.error()));
  return s.ok();
}

bool WorkflowWorker::RecordZoneSignOff(const auth::SignedInUser& signer,
                                       const std::vector<workflow::ZoneWriteLine>& zones) {
  std::string bases;
  nlohmann::json list = nlohmann::json::array();
  for (const workflow::ZoneWriteLine& z : zones) {
    const robot_export::WritePreview& p = z.preview;
    const XyzAbc& v = p.replacement;
    bases +=
        (bases.empty() ? "" : "; ") + std::string("zone '") + z.zone + "' BASE_DATA[" +
        std::to_string(p.base_index) + "] = {" +
        Format("X %.3f, Y %.3f, Z %.3f, A %.4f, B %.4f, C %.4f", v.x, v.y, v.z, v.a, v.b, v.c) +
        "}";
    list.push_back({{"zone", z.zone},
                    {"base_index", p.base_index},
                    {"base_name", p.name},
                    {"frame", p.frame_description},
                    {"value", v.ToArray()},
                    {"previous", p.current.ToArray()},
                    {"verdict", VerdictName(p.verdict.verdict)},
                    {"gate_overridden", p.gate_overridden}});
  }
  const std::string target = zones.empty() ? std::string() : zones.front().preview.target;
  const std::string what = "electronic sign-off by " + auth::AuditName(signer) +
                           ": writing every zone's base: " + bases + " to " + target;
  const nlohmann::json details = {{"signed_by", signer.name},
                                  {"role", auth::RoleName(signer.role)},
                                  {"target", target},
                                  {"zones", list}};
  Status s = MakeError(ErrorCode::kRefused, worker_text::kSignOffNotRecorded);
  if (session_) {
    auto a =
        session_->writer().Audit(auth::AuditName(signer), session::Step::kExport, what, details);
    s = a ? Status(Ok{}) : Status(a.error());
  }
  if (!s) Emit(&WorkflowController::auditFailed, Text(s.error()));
  return s.ok();
}

void WorkflowWorker::RecordExportSaved(const QString& file, const QString& format,
                                       const QString& session_path) {
  Status s = session_ ? session_->RecordExportSaved(file.toStdString(), format.toStdString(),
                                                    session_path.toStdString())
                      : MakeError(ErrorCode::kRefused, worker_text::kExportNotRecorded);
  if (!s) Emit(&WorkflowController::auditFailed, Text(s.error()));
}

void WorkflowWorker::CloseSession() {
  if (session_) (void)session_->Close();
  session_.reset();
  attempt_.Clear();
  Post([](WorkflowController& c) { c.session_path_.clear(); });
  PostSnapshot();
}

}  // namespace drillcal::ui
