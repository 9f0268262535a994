// WorkflowWorker's session file (workflow::OpenSession): create, resume, audit entries, close.
#include "core/workflow/sign_off.h"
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
  return SignOffRecorded(
      session_ ? workflow::RecordRobotWriteSignOff(session_->writer(), signer, preview)
               : MakeError(ErrorCode::kRefused, worker_text::kSignOffNotRecorded));
}

bool WorkflowWorker::RecordZoneSignOff(const auth::SignedInUser& signer,
                                       const std::vector<workflow::ZoneWriteLine>& zones) {
  return SignOffRecorded(session_
                             ? workflow::RecordZoneWriteSignOff(session_->writer(), signer, zones)
                             : MakeError(ErrorCode::kRefused, worker_text::kSignOffNotRecorded));
}

bool WorkflowWorker::SignOffRecorded(const Status& s) {
  if (!s) Emit(&WorkflowController::auditFailed, Text(s.error()));
  return s.ok();
}

void WorkflowWorker::RecordExportSaved(const QString& file, const QString& format,
                                       const QString& session_path) {
  Status s = session_ ? session_->RecordExportSaved(file.toStdString(), format.toStdString(),
                                                    session_path.toStdString())
                      : MakeError(ErrorCode::kRefused, worker_text::kExportNotRecorded);
  if (!s) Emit(&WorkflowController::auditFailed, Text(s.error()));
  PostSnapshot();  // the export step may be completed now: the session may be finished
}

void WorkflowWorker::FinishSession(const QString& session_path) {
  const Status s = session_ ? session_->Finish(session_path.toStdString())
                            : MakeError(ErrorCode::kRefused, worker_text::kNothingToFinish);
  if (!s) return Emit(&WorkflowController::sessionFinished, session_path, Text(s.error()));
  CloseSession();  // the empty snapshot: the session is left (and queued for the plant library)
  Emit(&WorkflowController::sessionFinished, session_path, QString());
}

void WorkflowWorker::CloseSession() {
  if (session_) (void)session_->Close();
  session_.reset();
  attempt_.Clear();
  Post([](WorkflowController& c) { c.session_path_.clear(); });
  PostSnapshot();
}

}  // namespace drillcal::ui
