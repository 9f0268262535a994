#include "ui/wizard/wizard.h"

#include "core/session/session_library.h"
#include "ui/camera_view.h"
#include "ui/device_status_bar.h"
#include "ui/review/review_page.h"
#include "ui/start_page.h"
#include "ui/wizard/base_page.h"
#include "ui/wizard/direction_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/laser_page.h"
#include "ui/wizard/position_page.h"
#include "ui/wizard/workflow_controller.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>

namespace drillcal::ui {
namespace {

WizardStep ToWizard(WorkflowStep s) {
  switch (s) {
    case WorkflowStep::kPosition:
      return WizardStep::kPosition;
    case WorkflowStep::kDirection:
      return WizardStep::kDirection;
    case WorkflowStep::kLaser:
      return WizardStep::kLaser;
    case WorkflowStep::kBase:
      return WizardStep::kBase;
    case WorkflowStep::kExport:
      return WizardStep::kExport;
  }
  return WizardStep::kStart;
}

WizardStep FromSessionStep(session::Step s) {
  switch (s) {
    case session::Step::kPositionCalibration:
      return WizardStep::kPosition;
    case session::Step::kDirectionCalibration:
      return WizardStep::kDirection;
    case session::Step::kLaserCalibration:
    case session::Step::kLaserZeroing:
      return WizardStep::kLaser;
    case session::Step::kBaseDetection:
      return WizardStep::kBase;
    case session::Step::kExport:
      return WizardStep::kExport;
  }
  return WizardStep::kPosition;
}

// The engineer's name and reason for accepting a verdict.
bool OverrideDialog(QWidget* parent, const StepPage& page, QString* engineer, QString* reason) {
  QDialog d(parent);
  d.setObjectName(QStringLiteral("OverrideDialog"));
  d.setWindowTitle(QObject::tr("Accept anyway (engineer)"));
  auto* form = new QFormLayout(&d);
  auto* text = new QLabel(
      QObject::tr("The result of %1 is not green. Accepting it is recorded in the session's audit "
                  "log with your name and reason.")
          .arg(WizardStepTitle(page.step())),
      &d);
  text->setWordWrap(true);
  form->addRow(text);
  auto* name = new QLineEdit(&d);
  name->setObjectName(QStringLiteral("OverrideEngineer"));
  auto* why = new QLineEdit(&d);
  why->setObjectName(QStringLiteral("OverrideReason"));
  why->setMinimumWidth(420);
  form->addRow(QObject::tr("Engineer:"), name);
  form->addRow(QObject::tr("Reason:"), why);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
  QPushButton* ok = buttons->button(QDialogButtonBox::Ok);
  ok->setEnabled(false);
  auto check = [=] {
    ok->setEnabled(!name->text().trimmed().isEmpty() && !why->text().trimmed().isEmpty());
  };
  QObject::connect(name, &QLineEdit::textChanged, &d, check);
  QObject::connect(why, &QLineEdit::textChanged, &d, check);
  QObject::connect(buttons, &QDialogButtonBox::accepted, &d, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, &d, &QDialog::reject);
  form->addRow(buttons);
  if (d.exec() != QDialog::Accepted) return false;
  *engineer = name->text().trimmed();
  *reason = why->text().trimmed();
  return true;
}

}  // namespace

void FrameRouter::PushFrame(CameraFrame frame) {
  if (FrameSink* t = target_.load()) t->PushFrame(std::move(frame));
}

void FrameRouter::PushError(const QString& message) {
  if (FrameSink* t = target_.load()) t->PushError(message);
}

Wizard::Wizard(MainWindow& window, QObject* parent) : QObject(parent), window_(window) {
  position_ = new PositionPage;
  direction_ = new DirectionPage;
  laser_ = new LaserPage;
  base_ = new BasePage;
  export_ = new ExportPage;
  window.setStepPage(WizardStep::kPosition, position_);
  window.setStepPage(WizardStep::kDirection, direction_);
  window.setStepPage(WizardStep::kLaser, laser_);
  window.setStepPage(WizardStep::kBase, base_);
  window.setStepPage(WizardStep::kExport, export_);
  review_ = new ReviewPage;
  // In a scroll area: the review's minimum size must not force the window beyond the screen
  // (1280x800 and 1920x1080 at 2x stay as asked).
  auto* review_area = new QScrollArea;
  review_area->setObjectName(QStringLiteral("ReviewScrollArea"));
  review_area->setWidget(review_);
  review_area->setWidgetResizable(true);
  review_area->setFrameShape(QFrame::NoFrame);
  window.setStepPage(WizardStep::kReview, review_area);
  connectPage(position_, WorkflowStep::kPosition);
  connectPage(direction_, WorkflowStep::kDirection);
  connectPage(laser_, WorkflowStep::kLaser);
  connectPage(base_, WorkflowStep::kBase);
  connectPage(export_, WorkflowStep::kExport);
  connect(export_, &ExportPage::writeRequested, this, &Wizard::writeToRobot);
  connect(export_, &ExportPage::saved, this, [this](const QString& file, const QString& format) {
    controller_->recordExportSaved(file, format);
  });
  makeController();
  connect(&window, &MainWindow::settingsChanged, this, [this] {
    settings_changed_ = true;
    offerResumableSession();  // the session folder may have changed
  });

  connect(&window, &MainWindow::currentStepChanged, this, [this](WizardStep step) {
    updateNext();
    updateRouting();
    // The review lists the session folder of the settings in use, refreshed on every visit (a
    // session finished a minute ago must be there).
    if (step == WizardStep::kReview)
      review_->setLibraryDirectory(WorkflowController::SessionDirectory(window_.settings()));
  });
  if (StartPage* sp = window.startPage()) {
    connect(sp, &StartPage::newSessionRequested, this, [this](const NewSessionRequest& r) {
      applyChangedSettings();
      operator_name_ = r.operator_name;
      if (StartPage* s = window_.startPage())
        s->setMessage(tr("Connecting the cell and creating the session..."));
      controller_->newSession(r);
    });
    connect(sp, &StartPage::reviewRequested, this,
            [this] { window_.goToStep(WizardStep::kReview); });
    connect(sp, &StartPage::resumeRequested, this, [this](const QString& path) {
      applyChangedSettings();
      if (StartPage* s = window_.startPage())
        s->setMessage(tr("Connecting the cell and opening %1...").arg(path));
      controller_->resumeSession(path);
    });
  }
  setSessionSteps(false);
  updateNext();
}

void Wizard::applyChangedSettings() {
  if (!settings_changed_ || controller_->busy()) return;
  settings_changed_ = false;
  router_.setTarget(nullptr);
  controller_.reset();  // closes the open session and the devices
  makeController();
}

void Wizard::makeController() {
  controller_ = std::make_unique<WorkflowController>(window_.settings());
  controller_->setFrameSink(&router_);
  controller_->setDialogParent(&window_);
  WorkflowController* c = controller_.get();
  connect(c, &WorkflowController::deviceStatusChanged, this,
          [this](DeviceKind kind, const DeviceStatus& s) {
            window_.deviceStatusBar()->setStatus(kind, s);
          });
  connect(c, &WorkflowController::sessionOpened, this, &Wizard::onSessionOpened);
  connect(c, &WorkflowController::sessionFailed, this, [this](const QString& msg) {
    if (StartPage* sp = window_.startPage())
      sp->setMessage(tr("The session could not start: %1").arg(msg), true);
  });
  connect(c, &WorkflowController::stepStarted, this, [this](WorkflowStep s) {
    running_ = s;
    page(s)->setBusy(true, tr("Running the %1...").arg(WorkflowStepName(s)));
    updateRouting();
  });
  connect(c, &WorkflowController::stepProgress, this,
          [this](WorkflowStep s, const QString& t) { page(s)->setBusy(true, t); });
  connect(c, &WorkflowController::datumHoleMeasured, base_, &BasePage::showProgress);
  connect(c, &WorkflowController::stepFailed, this, [this](WorkflowStep s, const QString& msg) {
    running_.reset();
    page(s)->showError(msg);
    updateRouting();
  });
  connect(c, &WorkflowController::positionDone, this,
          [this](const workflow::PositionStepResult& r) {
            running_.reset();
            invalidateAfter(WorkflowStep::kPosition);
            position_->setBusy(false);
            position_->showResult(r);
            window_.setStepMark(WizardStep::kPosition, MarkOf(r.acceptance.verdict));
            updateRouting();
          });
  connect(c, &WorkflowController::directionDone, this,
          [this](const workflow::DirectionStepResult& r) {
            running_.reset();
            invalidateAfter(WorkflowStep::kDirection);
            direction_->setBusy(false);
            direction_->showResult(r);
            window_.setStepMark(WizardStep::kDirection, MarkOf(r.acceptance.verdict));
            updateRouting();
          });
  connect(c, &WorkflowController::laserDone, this, [this](const LaserAndZeroResult& r) {
    running_.reset();
    invalidateAfter(WorkflowStep::kLaser);
    laser_->setBusy(false);
    laser_->showResult(r);
    window_.setStepMark(WizardStep::kLaser, MarkOf(laser_->acceptance()->verdict));
  });
  connect(c, &WorkflowController::baseDone, this, [this](const BaseOutcome& o) {
    running_.reset();
    base_->setBusy(false);
    base_->showResult(o);
    window_.setStepMark(WizardStep::kBase, MarkOf(base_->acceptance()->verdict));
    export_->setFrame(
        o, base_->primaryMethod(),
        tr("drillcal session %1").arg(QFileInfo(controller_->sessionPath()).fileName()));
    updateRouting();
  });
  connect(c, &WorkflowController::robotWriteDone, this, [this](const RobotWriteReport& r) {
    running_.reset();
    export_->showWriteReport(r);
    window_.setStepMark(WizardStep::kExport, r.ok ? StepMark::kGreen : StepMark::kRed);
  });
  connect(c, &WorkflowController::laserReading, this, [this](double mm) {
    if (running_ == WorkflowStep::kLaser) laser_->showReading(mm);
    if (running_ == WorkflowStep::kBase) base_->showReading(mm);
  });
  connect(c, &WorkflowController::auditFailed, this, [this](const QString& msg) {
    if (auto* p = qobject_cast<StepPage*>(window_.stepPage(window_.currentStep())))
      p->showError(tr("Not recorded in the session: %1").arg(msg));
  });
}

Wizard::~Wizard() {
  router_.setTarget(nullptr);
  controller_.reset();  // joins the worker before the pages (and their frame sinks) go
}

StepPage* Wizard::page(WorkflowStep step) const {
  switch (step) {
    case WorkflowStep::kPosition:
      return position_;
    case WorkflowStep::kDirection:
      return direction_;
    case WorkflowStep::kLaser:
      return laser_;
    case WorkflowStep::kBase:
      return base_;
    case WorkflowStep::kExport:
      return export_;
  }
  return position_;
}

void Wizard::connectPage(StepPage* p, WorkflowStep step) {
  if (step != WorkflowStep::kExport) {
    connect(p, &StepPage::measureRequested, this, [this, p, step] {
      WorkflowController* c = controller_.get();
      p->setBusy(true, tr("Starting the %1...").arg(WorkflowStepName(step)));
      running_ = step;
      updateRouting();
      switch (step) {
        case WorkflowStep::kPosition:
          c->runPosition();
          break;
        case WorkflowStep::kDirection:
          c->runDirection();
          break;
        case WorkflowStep::kLaser:
          c->runLaser();
          break;
        case WorkflowStep::kBase:
          c->runBase(base_->choice());
          break;
        case WorkflowStep::kExport:
          break;
      }
    });
  }
  connect(p, &StepPage::cancelRequested, this, [this] { controller_->cancelStep(); });
  connect(p, &StepPage::overrideRequested, this, [this, p, step] { requestOverride(p, step); });
  connect(p, &StepPage::acceptabilityChanged, this, [this, p] {
    if (window_.stepPage(window_.currentStep()) == p) updateNext();
  });
}

void Wizard::setSessionSteps(bool enabled) {
  for (WizardStep s : {WizardStep::kPosition, WizardStep::kDirection, WizardStep::kLaser,
                       WizardStep::kBase, WizardStep::kExport})
    window_.setStepEnabled(s, enabled);
}

void Wizard::invalidateAfter(WorkflowStep step) {
  if (step == WorkflowStep::kPosition && direction_->acceptance()) {
    direction_->setAcceptance(std::nullopt);
    window_.setStepMark(WizardStep::kDirection, StepMark::kNone);
  }
  if (base_->acceptance()) {
    base_->setAcceptance(std::nullopt);
    base_->showProgress(tr("The head calibration changed: measure the datum holes again."));
    window_.setStepMark(WizardStep::kBase, StepMark::kNone);
  }
  if (export_->hasFrame()) {
    export_->clearFrame();
    window_.setStepMark(WizardStep::kExport, StepMark::kNone);
  }
}

void Wizard::updateNext() {
  const WizardStep s = window_.currentStep();
  if (s == WizardStep::kStart) {
    const bool open = !controller_->sessionPath().isEmpty();
    window_.setNextEnabled(open, tr("Start a new session or resume one first."));
    return;
  }
  if (auto* p = qobject_cast<StepPage*>(window_.stepPage(s))) {
    window_.setNextEnabled(p->acceptable(), p->blockReason());
    return;
  }
  window_.setNextEnabled(true);
}

void Wizard::updateRouting() {
  const WizardStep s = window_.currentStep();
  CameraView* view = nullptr;
  StepPage* p = nullptr;
  if (s == WizardStep::kPosition) {
    view = position_->cameraView();
    p = position_;
  } else if (s == WizardStep::kDirection) {
    view = direction_->cameraView();
    p = direction_;
  } else if (s == WizardStep::kBase) {
    view = base_->cameraView();
    p = base_;
  }
  // Live (or step) frames while the page has nothing captured to show, or while it measures.
  const bool live = p != nullptr && (p->isBusy() || !p->acceptance().has_value());
  router_.setTarget(live ? view->sink() : nullptr);
}

void Wizard::requestOverride(StepPage* p, WorkflowStep step) {
  if (!p->acceptance()) return;
  QString engineer, reason;
  const bool ok = override_handler_ ? override_handler_(*p, &engineer, &reason)
                                    : OverrideDialog(&window_, *p, &engineer, &reason);
  if (!ok || engineer.isEmpty() || reason.isEmpty()) return;
  controller_->recordOverride(step, engineer, reason, *p->acceptance());
  if (step == WorkflowStep::kExport)
    export_->setGateOverride(robot_export::Override{engineer.toStdString(), reason.toStdString()});
  p->markOverridden(engineer, reason);
  window_.setStepMark(ToWizard(step), MarkOf(p->acceptance()->verdict));
}

void Wizard::writeToRobot() {
  if (!export_->request()) return;
  robot_export::RobotWriteRequest rq;
  rq.frame = *export_->request();
  rq.limits.max_translation_mm = window_.settings().limits.plausible_translation_mm;
  rq.limits.max_rotation_deg = window_.settings().limits.plausible_rotation_deg;
  rq.override_decision = export_->gateOverride();
  rq.who = operator_name_.isEmpty() ? std::string("operator") : operator_name_.toStdString();
  export_->setBusy(true,
                   tr("Writing BASE_DATA[%1] and reading it back...").arg(rq.frame.base_index));
  running_ = WorkflowStep::kExport;
  controller_->writeToRobot(rq);
}

void Wizard::onSessionOpened(const SessionInfo& info) {
  setSessionSteps(true);
  for (StepPage* p : {static_cast<StepPage*>(position_), static_cast<StepPage*>(direction_),
                      static_cast<StepPage*>(laser_), static_cast<StepPage*>(base_),
                      static_cast<StepPage*>(export_)}) {
    p->setAcceptance(std::nullopt);
    p->setBusy(false);
  }
  for (WizardStep s : {WizardStep::kPosition, WizardStep::kDirection, WizardStep::kLaser,
                       WizardStep::kBase, WizardStep::kExport})
    window_.setStepMark(s, StepMark::kNone);
  WizardStep first = WizardStep::kPosition;
  if (info.resumed && info.restored) {
    const workflow::RestoredSession& rs = *info.restored;
    operator_name_ = QString::fromStdString(rs.session.metadata.operator_name);
    if (rs.position) {
      position_->showResult(*rs.position);
      window_.setStepMark(WizardStep::kPosition, MarkOf(rs.position->acceptance.verdict));
    }
    if (rs.direction) {
      direction_->showResult(*rs.direction);
      window_.setStepMark(WizardStep::kDirection, MarkOf(rs.direction->acceptance.verdict));
    }
    if (rs.laser && rs.zero) {
      laser_->showResult({*rs.laser, *rs.zero});
      window_.setStepMark(WizardStep::kLaser, MarkOf(laser_->acceptance()->verdict));
    }
    if (rs.base) {
      BaseOutcome o;
      o.result = *rs.base;
      const bool three = o.result.frames.count(BaseMethod::kLeastSquares) > 0 ||
                         o.result.errors.count(BaseMethod::kLeastSquares) > 0;
      o.choice = three ? BaseChoice::kThreeHole : BaseChoice::kTwoHole;
      if (rs.cell_config) {
        o.program_holes = rs.cell_config->program_holes;
        o.nominal_holes = rs.cell_config->datum_holes;
        if (!three && o.nominal_holes.size() > 2) o.nominal_holes.resize(2);
        o.base_from_workpiece_nominal = RigidFromXyzAbc(rs.cell_config->nominal_base);
        o.base_index = rs.cell_config->base_index;
      }
      base_->showResult(o);
      window_.setStepMark(WizardStep::kBase, MarkOf(base_->acceptance()->verdict));
      export_->setFrame(o, base_->primaryMethod(),
                        tr("drillcal session %1").arg(QFileInfo(info.path).fileName()));
    }
    first = rs.resume.complete || !rs.resume.step ? WizardStep::kExport
                                                  : FromSessionStep(*rs.resume.step);
  }
  if (StartPage* sp = window_.startPage())
    sp->setMessage(
        tr("Session %1: %2").arg(info.resumed ? tr("resumed") : tr("started"), info.path));
  window_.goToStep(first);
  updateNext();
  updateRouting();
  emit sessionReady(info.path);
}

QString Wizard::offerResumableSession() {
  StartPage* sp = window_.startPage();
  if (sp == nullptr) return {};
  auto list =
      session::ListSessions(WorkflowController::SessionDirectory(window_.settings()).toStdString());
  if (!list) {
    sp->setResumableSession(std::nullopt);
    return {};
  }
  for (const auto& l : *list) {
    if (!l.readable || l.resume.complete) continue;
    ResumableSession r;
    r.id = QString::fromStdString(l.path);
    r.description =
        tr("%1 / %2, operator %3: %4")
            .arg(QString::fromStdString(l.cell), QString::fromStdString(l.workpiece),
                 QString::fromStdString(l.operator_name), QString::fromStdString(l.resume.message));
    r.last_change = QDateTime::fromString(QString::fromStdString(l.created_utc), Qt::ISODateWithMs);
    sp->setResumableSession(r);
    return r.id;
  }
  sp->setResumableSession(std::nullopt);
  return {};
}

}  // namespace drillcal::ui
