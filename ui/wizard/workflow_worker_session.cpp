// WorkflowWorker's session file: create, resume (restore what was stored), audit entries, close.
#include "core/session/session_reader.h"
#include "core/workflow/session_restore.h"
#include "devices/camera/camera.h"
#include "devices/laser/keyence_laser.h"
#include "devices/robot/kuka_robot.h"
#include "drillcal/version.h"
#include "ui/wizard/workflow_controller.h"
#include "ui/wizard/workflow_worker.h"

#include <QDir>
#include <QFileInfo>

namespace drillcal::ui {

void WorkflowWorker::CreateSession(const NewSessionRequest& request, const QString& path) {
  if (auto s = EnsureConnected(); !s) {
    ReportDevices(QString::fromStdString(s.error().message));
    const QString msg = QString::fromStdString(s.error().message);
    Post([msg](WorkflowController& c) { emit c.sessionFailed(msg); });
    return;
  }
  session::SessionMetadata meta;
  meta.cell = request.cell.toStdString();
  meta.workpiece = request.workpiece.toStdString();
  meta.operator_name = request.operator_name.toStdString();
  meta.software_version = kVersion;
  meta.device_config = {{"cell_config", workflow::CellConfigToJson(cfg_)},
                        {"robot", robot_->label()},
                        {"camera", camera_->label()},
                        {"laser", laser_->label()},
                        {"virtual_cell", virtual_cell_}};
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
  session_sink_ = std::make_unique<workflow::SessionSink>(*writer_);
  operator_name_ = request.operator_name;
  pos_.reset();
  dir_.reset();
  laser_result_.reset();
  zero_.reset();
  restored_head_.reset();
  base_.reset();
  SessionInfo info;
  info.path = QString::fromStdString(writer_->path());
  Post([info](WorkflowController& c) {
    c.session_path_ = info.path;
    emit c.sessionOpened(info);
  });
}

void WorkflowWorker::ResumeSession(const QString& path) {
  auto fail = [this](const std::string& m) {
    const QString msg = QString::fromStdString(m);
    Post([msg](WorkflowController& c) { emit c.sessionFailed(msg); });
  };
  if (auto s = EnsureConnected(); !s) {
    ReportDevices(QString::fromStdString(s.error().message));
    return fail(s.error().message);
  }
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
  session_sink_ = std::make_unique<workflow::SessionSink>(*writer_);
  operator_name_ = QString::fromStdString(restored->session.metadata.operator_name);
  if (restored->cell_config) cfg_ = *restored->cell_config;
  pos_ = restored->position;
  dir_ = restored->direction;
  laser_result_ = restored->laser;
  zero_ = restored->zero;
  restored_head_ = restored->head;
  base_ = restored->base;
  if (auto a = writer_->Audit(who(), std::nullopt,
                              "session resumed in drillcal " + std::string(kVersion),
                              {{"resume", restored->resume.message}});
      !a) {
    return fail(a.error().message);
  }
  SessionInfo info;
  info.path = QString::fromStdString(writer_->path());
  info.resumed = true;
  info.restored = restored;
  Post([info](WorkflowController& c) {
    c.session_path_ = info.path;
    emit c.sessionOpened(info);
  });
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

void WorkflowWorker::MarkExportCompleted(const QString& who_text) {
  if (!writer_) return;
  if (auto s = writer_->MarkStepCompleted(session::Step::kExport, who_text.toStdString()); !s) {
    const QString msg = QString::fromStdString(s.error().message);
    Post([msg](WorkflowController& c) { emit c.auditFailed(msg); });
  }
}

void WorkflowWorker::CloseSession() {
  if (writer_) (void)writer_->Close();
  session_sink_.reset();
  writer_.reset();
}

}  // namespace drillcal::ui
