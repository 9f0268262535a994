// WorkflowWorker's session file: create, resume (restore what was stored), audit entries, close.
#include "core/session/session_reader.h"
#include "core/workflow/session_restore.h"
#include "devices/cell/cell_devices.h"
#include "drillcal/version.h"
#include "ui/wizard/workflow_controller.h"
#include "ui/wizard/workflow_worker.h"

#include <QDir>
#include <QFileInfo>

namespace drillcal::ui {

void WorkflowWorker::CreateSession(const NewSessionRequest& request, const QString& path) {
  // The previous session ends here, whatever happens next: its state cannot reach the new one.
  CloseSession();
  if (auto s = EnsureConnected(); !s) {
    const QString msg = QString::fromStdString(s.error().message);
    Post([msg](WorkflowController& c) { emit c.sessionFailed(msg); });
    return;
  }
  // The session is filed under the cell the configuration file is for.
  const QString cell_name = QString::fromStdString(cell_->cell_name());
  if (!cell_name.isEmpty() && cell_name.trimmed() != request.cell.trimmed()) {
    const QString msg =
        QStringLiteral(
            "The cell configuration file is for cell \"%1\", but the session was "
            "started for cell \"%2\": choose that cell on the start page (File > "
            "Settings > Devices > Cell name) or use that cell's configuration file.")
            .arg(cell_name, request.cell);
    Post([msg](WorkflowController& c) { emit c.sessionFailed(msg); });
    return;
  }
  session::SessionMetadata meta;
  meta.cell = request.cell.toStdString();
  meta.workpiece = request.workpiece.toStdString();
  meta.operator_name = request.operator_name.toStdString();
  meta.software_version = kVersion;
  meta.device_config = cell_->SessionDeviceConfig();
  meta.planned_steps = {session::Step::kPositionCalibration, session::Step::kDirectionCalibration,
                        session::Step::kLaserCalibration,    session::Step::kLaserZeroing,
                        session::Step::kBaseDetection,       session::Step::kExport};
  QDir().mkpath(QFileInfo(path).absolutePath());
  auto w = session::SessionWriter::Create(path.toStdString(), meta);
  if (!w) {
    const QString msg = QString::fromStdString(w.error().message);
    Post([msg](WorkflowController& c) { emit c.sessionFailed(msg); });
    return;
  }
  writer_ = std::move(*w);
  operator_name_ = request.operator_name;
  state_ = std::make_unique<workflow::CalibrationSession>(writer_->path(), cell_->config());
  runner_ = std::make_unique<workflow::SessionRunner>(*state_, writer_.get(), who());
  SessionInfo info;
  info.path = QString::fromStdString(writer_->path());
  info.notes = preflight_notes_;
  Post([info](WorkflowController& c) {
    c.session_path_ = info.path;
    emit c.sessionOpened(info);
  });
  PostSnapshot();
}

void WorkflowWorker::ResumeSession(const QString& path) {
  CloseSession();
  auto fail = [this](const std::string& m) {
    const QString msg = QString::fromStdString(m);
    Post([msg](WorkflowController& c) { emit c.sessionFailed(msg); });
  };
  if (auto s = EnsureConnected(); !s) return fail(s.error().message);
  std::shared_ptr<workflow::RestoredSession> restored;
  {
    auto reader = session::SessionReader::Open(path.toStdString());
    if (!reader) return fail(reader.error().message);
    auto r = workflow::RestoreSession(**reader);
    if (!r) return fail(r.error().message);
    restored = std::make_shared<workflow::RestoredSession>(std::move(*r));
  }
  auto w = session::SessionWriter::Open(path.toStdString());
  if (!w) return fail(w.error().message);
  writer_ = std::move(*w);
  operator_name_ = QString::fromStdString(restored->session.metadata.operator_name);
  state_ = std::make_unique<workflow::CalibrationSession>(
      workflow::CalibrationSession::Resumed(writer_->path(), *restored, cell_->config()));
  runner_ = std::make_unique<workflow::SessionRunner>(*state_, writer_.get(), who());
  if (auto a = writer_->Audit(who(), std::nullopt,
                              "session resumed in drillcal " + std::string(kVersion),
                              {{"resume", restored->resume.message}});
      !a) {
    return fail(a.error().message);
  }
  SessionInfo info;
  info.path = QString::fromStdString(writer_->path());
  info.notes = preflight_notes_;
  info.resumed = true;
  info.restored = restored;
  if (!state_->base_runs().empty()) info.base = OutcomeOf(state_->base_runs().front());
  Post([info](WorkflowController& c) {
    c.session_path_ = info.path;
    emit c.sessionOpened(info);
  });
  PostSnapshot();
}

void WorkflowWorker::RecordAudit(std::optional<session::Step> step, const QString& who_text,
                                 const QString& what, const nlohmann::json& details) {
  if (!writer_) {
    Post([](WorkflowController& c) {
      emit c.auditFailed(QStringLiteral("No session is open, so nothing could be recorded."));
    });
    return;
  }
  if (auto a = writer_->Audit(who_text.toStdString(), step, what.toStdString(), details); !a) {
    const QString msg = QString::fromStdString(a.error().message);
    Post([msg](WorkflowController& c) { emit c.auditFailed(msg); });
  }
}

void WorkflowWorker::RecordExportSaved(const QString& file, const QString& format,
                                       const QString& session_path) {
  if (!writer_ || !state_ || session_path != QString::fromStdString(state_->path())) {
    Post([](WorkflowController& c) {
      emit c.auditFailed(
          QStringLiteral("The export was not of the open session, so it was not recorded."));
    });
    return;
  }
  const std::string what = "export (" + format.toStdString() + ") saved to " + file.toStdString();
  auto a = writer_->Audit(who(), session::Step::kExport, what,
                          {{"format", format.toStdString()}, {"file", file.toStdString()}});
  Status s = a ? writer_->MarkStepCompleted(session::Step::kExport, who()) : Status(a.error());
  if (!s) {
    const QString msg = QString::fromStdString(s.error().message);
    Post([msg](WorkflowController& c) { emit c.auditFailed(msg); });
  }
}

void WorkflowWorker::CloseSession() {
  runner_.reset();
  if (writer_) (void)writer_->Close();
  writer_.reset();
  state_.reset();
  step_start_pose_.reset();
  Post([](WorkflowController& c) { c.session_path_.clear(); });
  PostSnapshot();
}

}  // namespace drillcal::ui
