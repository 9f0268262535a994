#include "ui/wizard/workflow_controller.h"

#include "ui/wizard/motion_dialog.h"
#include "ui/wizard/workflow_worker.h"
#include "ui/wizard/write_confirm_dialog.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QThread>

namespace drillcal::ui {

QString WorkflowStepName(session::Step step) {
  switch (step) {
    case session::Step::kPositionCalibration:
      return WorkflowController::tr("position calibration");
    case session::Step::kDirectionCalibration:
      return WorkflowController::tr("direction calibration");
    case session::Step::kLaserCalibration:  // the operator runs calibration and zero as one step
      return WorkflowController::tr("laser calibration and zero");
    case session::Step::kLaserZeroing:
      return WorkflowController::tr("laser zero");
    case session::Step::kBaseDetection:
      return WorkflowController::tr("base detection");
    case session::Step::kExport:
      return WorkflowController::tr("export");
  }
  return QString::fromLatin1(session::InfoOf(step).title);
}

BaseOutcome OutcomeOf(const workflow::BaseRun& run) {
  BaseOutcome o;
  o.run = run.number;
  o.result = run.result;
  o.choice = run.choice;
  o.program_holes = run.program_holes;
  o.nominal_holes = run.nominal_holes;
  o.base_from_workpiece_nominal = run.base_from_workpiece_nominal;
  o.base_index = run.base_index;
  o.stored_utc = QString::fromStdString(run.stored_utc);
  o.review = workflow::ReviewHoles(run);
  o.change = QString::fromStdString(run.change);
  o.before_run = run.derived_from;
  o.zone = QString::fromStdString(run.zone_name);
  return o;
}

namespace {
void RegisterTypes() {
  static const bool done = [] {
    qRegisterMetaType<session::Step>();
    qRegisterMetaType<MotionRequest>();
    qRegisterMetaType<LaserAndZeroResult>();
    qRegisterMetaType<BaseOutcome>();
    qRegisterMetaType<HoleEdit>();
    qRegisterMetaType<RobotWriteReport>();
    qRegisterMetaType<ZoneWriteReport>();
    qRegisterMetaType<SessionSnapshot>();
    qRegisterMetaType<RobotPosition>();
    qRegisterMetaType<DeviceTestReport>();
    qRegisterMetaType<SessionInfo>();
    qRegisterMetaType<workflow::PositionStepResult>();
    qRegisterMetaType<workflow::DirectionStepResult>();
    return true;
  }();
  (void)done;
}
}  // namespace

WorkflowController::WorkflowController(const AppSettings& settings, QObject* parent)
    : QObject(parent), settings_(settings), virtual_cell_(UsesVirtualCell(settings)) {
  RegisterTypes();
}

WorkflowController::~WorkflowController() {
  if (thread_ == nullptr) return;
  worker_->stopping.store(true);
  WorkflowWorker* w = worker_;
  QMetaObject::invokeMethod(
      worker_,
      [w] {
        w->Enqueue([w] {
          w->Shutdown();
          QThread::currentThread()->quit();
        });
      },
      Qt::QueuedConnection);
  if (!thread_->wait(20000)) {
    thread_->quit();
    thread_->wait(5000);
  }
  delete worker_;
  delete thread_;
}

QString WorkflowController::SessionDirectory(const AppSettings& settings) {
  if (!settings.session_directory.trimmed().isEmpty()) return settings.session_directory.trimmed();
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/sessions");
}

void WorkflowController::ensureThread() {
  if (thread_ != nullptr) return;
  thread_ = new QThread;
  thread_->setObjectName(QStringLiteral("drillcal-workflow"));
  worker_ = new WorkflowWorker(settings_, this, frame_sink_);
  worker_->auto_confirm.store(auto_confirm_);
  worker_->moveToThread(thread_);
  thread_->start();
  const bool live = live_view_;
  post([live](WorkflowWorker& w) { w.SetLiveView(live); }, false);
}

void WorkflowController::post(std::function<void(WorkflowWorker&)> job, bool counts) {
  ensureThread();
  WorkflowWorker* w = worker_;
  if (counts) {
    if (pending_++ == 0) emit busyChanged(true);
  }
  QPointer<WorkflowController> self(this);
  QMetaObject::invokeMethod(
      worker_,
      [w, job, counts, self] {
        w->Enqueue([w, job, counts, self] {
          job(*w);
          if (counts && !w->stopping.load())
            QMetaObject::invokeMethod(
                self,
                [self] {
                  if (self) self->requestDone();
                },
                Qt::QueuedConnection);
        });
      },
      Qt::QueuedConnection);
}

void WorkflowController::requestDone() {
  if (pending_ > 0 && --pending_ == 0) emit busyChanged(false);
}

void WorkflowController::setLiveView(bool on) {
  live_view_ = on;
  if (thread_ != nullptr) post([on](WorkflowWorker& w) { w.SetLiveView(on); }, false);
}

bool WorkflowController::setAutoConfirm(bool on) {
  if (!virtual_cell_) return false;
  auto_confirm_ = on;
  if (worker_ != nullptr) worker_->auto_confirm.store(on);
  return true;
}

bool WorkflowController::autoConfirm() const { return auto_confirm_; }

void WorkflowController::newSession(const NewSessionRequest& request) {
  QString stem = request.workpiece;
  stem.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_.-]+")), QStringLiteral("_"));
  const QString path =
      QDir(sessionDirectory())
          .filePath(
              QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")) +
              QStringLiteral("_") + stem.left(40) + QStringLiteral(".drillcal"));
  post([request, path](WorkflowWorker& w) { w.CreateSession(request, path); });
}

void WorkflowController::resumeSession(const QString& path) {
  post([path](WorkflowWorker& w) { w.ResumeSession(path); });
}

void WorkflowController::runPosition() {
  post([](WorkflowWorker& w) { w.RunPosition(); });
}
void WorkflowController::runDirection() {
  post([](WorkflowWorker& w) { w.RunDirection(); });
}
void WorkflowController::runLaser() {
  post([](WorkflowWorker& w) { w.RunLaser(); });
}
void WorkflowController::runBase(BaseChoice choice, int repeats_per_hole) {
  post([choice, repeats_per_hole](WorkflowWorker& w) { w.RunBase(choice, repeats_per_hole); });
}
void WorkflowController::overrideHeadCheck(const QString& engineer, const QString& reason) {
  post([e = engineer.toStdString(), r = reason.toStdString()](WorkflowWorker& w) {
    w.OverrideHeadCheck(e, r);
  });
}
void WorkflowController::runHeadCheck(const QString& cell, const QString& operator_name) {
  post([cell, operator_name](WorkflowWorker& w) { w.RunHeadCheck(cell, operator_name); });
}
void WorkflowController::editHole(const HoleEdit& edit) {
  post([edit](WorkflowWorker& w) { w.EditHole(edit); });
}
void WorkflowController::writeToRobot(const RobotWriteOrder& order) {
  post([order](WorkflowWorker& w) { w.WriteToRobot(order); });
}
void WorkflowController::writeZonesToRobot(const ZoneWriteOrder& order) {
  post([order](WorkflowWorker& w) { w.WriteZonesToRobot(order); });
}
void WorkflowController::returnToStepStart() {
  post([](WorkflowWorker& w) { w.ReturnToStepStart(); });
}
void WorkflowController::testDevices() {
  post([](WorkflowWorker& w) { w.TestDevices(); });
}

void WorkflowController::recordOverride(session::Step step, const QString& engineer,
                                        const QString& reason, const Acceptance& acceptance) {
  const std::optional<session::Step> s = step;  // the audit entry's step
  const nlohmann::json details = {{"verdict", VerdictName(acceptance.verdict)},
                                  {"reasons", acceptance.reasons},
                                  {"override_reason", reason.toStdString()}};
  const QString what = QStringLiteral("engineer override: %1 verdict of the %2 accepted (%3)")
                           .arg(QString::fromLatin1(VerdictName(acceptance.verdict)),
                                // the audit log stays English (docs/TRANSLATION.md)
                                step == session::Step::kLaserCalibration
                                    ? QStringLiteral("laser calibration and zero")
                                    : QString::fromLatin1(session::InfoOf(step).title),
                                reason);
  post([s, engineer, what, details](WorkflowWorker& w) {
    w.RecordAudit(s, engineer, what, details);
  });
}

void WorkflowController::recordExportSaved(const QString& file, const QString& format,
                                           const QString& session_path) {
  post([file, format, session_path](WorkflowWorker& w) {
    w.RecordExportSaved(file, format, session_path);
  });
}

void WorkflowController::finishSession(const QString& session_path) {
  post([session_path](WorkflowWorker& w) { w.FinishSession(session_path); });
}

void WorkflowController::recordToleranceChange(const QString& who, const QString& what,
                                               const nlohmann::json& details) {
  if (session_path_.isEmpty()) return;
  post(
      [who, what, details](WorkflowWorker& w) { w.RecordAudit(std::nullopt, who, what, details); });
}

void WorkflowController::cancelStep() {
  if (worker_ != nullptr) worker_->cancel.store(true);
}

void WorkflowController::withVirtualCell(std::function<void(devices::VirtualCellHost&)> fn) {
  post([fn](WorkflowWorker& w) { w.WithVirtualCell(fn); });
}

MotionAnswer WorkflowController::askMotion(const MotionRequest& request) {
  if (motion_handler_) return motion_handler_(request);
  return MotionDialog::Ask(request, dialog_parent_);
}

bool WorkflowController::askWrite(const robot_export::WritePreview& preview) {
  if (write_handler_) return write_handler_(preview);
  return WriteConfirmDialog::Ask(preview, dialog_parent_);
}

std::optional<auth::SignedInUser> WorkflowController::askSignOff(
    const robot_export::WritePreview& preview) {
  if (!sign_off_handler_) return std::nullopt;
  return sign_off_handler_(preview);
}

std::optional<auth::SignedInUser> WorkflowController::askZoneSignOff(
    const std::vector<workflow::ZoneWriteLine>& zones) {
  if (!zone_sign_off_handler_) return std::nullopt;
  return zone_sign_off_handler_(zones);
}

bool WorkflowController::askOperator(const workflow::OperatorRequest& request) {
  if (operator_handler_) return operator_handler_(request);
  return AskOperatorAction(request, virtual_cell_, dialog_parent_);
}

}  // namespace drillcal::ui
