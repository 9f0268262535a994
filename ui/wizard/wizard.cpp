#include "ui/wizard/wizard.h"

#include "core/auth/roles.h"
#include "core/common/format.h"
#include "core/session/session_library.h"
#include "ui/camera_view.h"
#include "ui/device_status_bar.h"
#include "ui/number_text.h"
#include "ui/review/review_page.h"
#include "ui/start_page.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/direction_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/laser_page.h"
#include "ui/wizard/position_page.h"
#include "ui/wizard/test_devices_dialog.h"
#include "ui/wizard/worker_text.h"
#include "ui/wizard/workflow_controller.h"

#include "i18n/language.h"
#include <QFileInfo>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>

#include <algorithm>
#include <utility>

namespace drillcal::ui {
namespace {

// The screen of a step: the operator's step number (laser calibration and zero share screen 3).
WizardStep ScreenOf(session::Step s) {
  return static_cast<WizardStep>(session::InfoOf(s).operator_step);
}

}  // namespace

void FrameRouter::setTarget(FrameSink* target) {
  std::lock_guard<std::mutex> lock(mutex_);
  target_ = target;
}

FrameSink* FrameRouter::target() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return target_;
}

void FrameRouter::PushFrame(CameraFrame frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (target_ != nullptr) target_->PushFrame(std::move(frame));
}

void FrameRouter::PushError(const QString& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (target_ != nullptr) target_->PushError(message);
}

Wizard::Wizard(MainWindow& window, QObject* parent) : QObject(parent), window_(window) {
  AddWorkerTemplates();  // in the GUI thread, before the worker reports anything
  review_ = new ReviewPage;
  // In a scroll area: the review's minimum size must not force the window beyond the screen
  // (1280x800 and 1920x1080 at 2x stay as asked).
  auto* review_area = new QScrollArea;
  review_area->setObjectName(QStringLiteral("ReviewScrollArea"));
  review_area->setWidget(review_);
  review_area->setWidgetResizable(true);
  review_area->setFrameShape(QFrame::NoFrame);
  window.setStepPage(WizardStep::kReview, review_area);
  SetUsersFile(window.settings().users_file);
  SetUsersSource(window.settings().users_source, window.settings().plant_database_uri);
  installSessionPages();
  makeController();
  connect(&window, &MainWindow::settingsChanged, this, [this] {
    SetUsersFile(window_.settings().users_file);  // sign-in follows the settings at once
    SetUsersSource(window_.settings().users_source, window_.settings().plant_database_uri);
    settings_changed_ = true;
    offerResumableSession();  // the session folder may have changed
  });

  connect(&window, &MainWindow::testDevicesRequested, this, [this] {
    if (test_dialog_ == nullptr) {
      test_dialog_ = new TestDevicesDialog(&window_);
      connect(test_dialog_, &TestDevicesDialog::testRequested, this, [this] {
        // The devices of the settings in use; an open session keeps its own until it ends.
        if (controller_->sessionPath().isEmpty()) applyChangedSettings();
        controller_->testDevices();
      });
    }
    test_dialog_->setRunning();
    test_dialog_->show();
    test_dialog_->raise();
    if (controller_->sessionPath().isEmpty()) applyChangedSettings();
    controller_->testDevices();
  });
  connect(&window, &MainWindow::tolerancesChanged, this,
          [this](const auth::SignedInUser& who, const QString& description,
                 const std::vector<ToleranceChange>& changes) {
            nlohmann::json list = nlohmann::json::array();
            for (const auto& c : changes)
              list.push_back({{"tolerance", c.field->key},
                              {"old", c.old_value},
                              {"new", c.new_value},
                              {"unit", c.field->unit}});
            // The verified engineer (auth::AuditName), never typed text.
            controller_->recordToleranceChange(
                QString::fromStdString(auth::AuditName(who)),
                // The audit log stays English (docs/TRANSLATION.md).
                QStringLiteral("tolerances changed in Settings (used from the next session on): %1")
                    .arg(description),
                {{"changes", list}, {"signed_by", who.name}, {"role", auth::RoleName(who.role)}});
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
    // Starting or resuming a session ends the one shown: its pages go at once (the steps are
    // not reachable) and every result still on its way from the old session is dropped.
    auto leave_session = [this] {
      opening_ = true;
      running_.reset();
      setSessionSteps(false);
      applyChangedSettings();
    };
    connect(sp, &StartPage::newSessionRequested, this,
            [this, leave_session](const NewSessionRequest& r) {
              leave_session();
              if (StartPage* s = window_.startPage())
                s->setMessage(tr("Connecting the cell and creating the session..."));
              controller_->newSession(r);
            });
    connect(sp, &StartPage::reviewRequested, this,
            [this] { window_.goToStep(WizardStep::kReview); });
    connect(sp, &StartPage::headCheckRequested, this,
            [this](const QString& cell, const QString& who) {
              if (StartPage* s = window_.startPage()) {
                s->headCheckButton()->setEnabled(false);
                s->setMessage(tr("Head check of %1: connecting and measuring...").arg(cell));
              }
              controller_->runHeadCheck(cell, who);
            });
    connect(sp, &StartPage::resumeRequested, this, [this, leave_session](const QString& path) {
      leave_session();
      if (StartPage* s = window_.startPage())
        s->setMessage(tr("Connecting the cell and opening %1...").arg(path));
      controller_->resumeSession(path);
    });
  }
  setSessionSteps(false);
  updateNext();
}

void Wizard::setWriteHandler(WriteHandler handler) {
  write_handler_ = std::move(handler);
  if (controller_) controller_->setWriteHandler(write_handler_);
}

void Wizard::installSessionPages() {
  router_.setTarget(nullptr);  // no frame may reach a page that is being replaced
  running_.reset();
  export_gate_refused_ = false;
  export_gate_zones_ = false;
  position_ = new PositionPage;
  direction_ = new DirectionPage;
  laser_ = new LaserPage;
  base_ = new BaseDetectionPage;
  export_ = new ExportPage;
  window_.setStepPage(WizardStep::kPosition, position_);
  window_.setStepPage(WizardStep::kDirection, direction_);
  window_.setStepPage(WizardStep::kLaser, laser_);
  window_.setStepPage(WizardStep::kBase, base_);
  window_.setStepPage(WizardStep::kExport, export_);
  connectPage(position_, session::Step::kPositionCalibration);
  connectPage(direction_, session::Step::kDirectionCalibration);
  connectPage(laser_, session::Step::kLaserCalibration);
  connectPage(base_, session::Step::kBaseDetection);
  connectPage(export_, session::Step::kExport);
  connect(base_, &BaseDetectionPage::holeEditRequested, this, [this](const HoleEdit& e) {
    if (running_) {
      base_->showNote(tr("Wait until the %1 has finished.").arg(WorkflowStepName(*running_)));
      return;
    }
    base_->setBusy(true, e.kind == HoleEdit::Kind::kRemeasure ? tr("Re-measuring %1...").arg(e.hole)
                                                              : tr("Re-solving the frames..."));
    running_ = session::Step::kBaseDetection;
    updateRouting();
    controller_->editHole(e);
  });
  connect(base_, &BaseDetectionPage::headCheckOverrideRequested, this,
          [this](const QString& engineer, const QString& reason) {
            controller_->overrideHeadCheck(engineer, reason);
          });
  base_->setSignInAsker([this](const SignInRequest& r, QString* refusal) {
    return AskSignIn(&window_, r, override_handler_, refusal);
  });
  connect(export_, &ExportPage::writeRequested, this, &Wizard::writeToRobot);
  connect(export_, &ExportPage::zonesWriteRequested, this, &Wizard::writeZonesToRobot);
  connect(export_, &ExportPage::finishRequested, this, &Wizard::finishSession);
  connect(export_, &ExportPage::saved, this, [this](const QString& file, const QString& format) {
    controller_->recordExportSaved(file, format, export_->sessionPath());
  });
  for (WizardStep s : {WizardStep::kPosition, WizardStep::kDirection, WizardStep::kLaser,
                       WizardStep::kBase, WizardStep::kExport})
    window_.setStepMark(s, StepMark::kNone);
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
  if (write_handler_) controller_->setWriteHandler(write_handler_);
  controller_->setSignOffHandler(
      [this](const robot_export::WritePreview& p) -> std::optional<auth::SignedInUser> {
        const XyzAbc& v = p.replacement;
        SignInRequest r;
        r.action = auth::Action::kSignRobotWrite;
        r.title = tr("Sign the robot write");
        r.text = tr("I sign the writing of BASE_DATA[%1] = {%2} (%3 verdict) to %4.")
                     .arg(p.base_index)
                     .arg(QString::fromStdString(
                         Format("X %.3f, Y %.3f, Z %.3f mm, A %.4f, B %.4f, C %.4f deg", v.x, v.y,
                                v.z, v.a, v.b, v.c)))
                     .arg(VerdictText(p.verdict.verdict), i18n::CoreText(p.target));
        QString refusal;
        auto s = AskSignIn(&window_, r, sign_off_handler_, &refusal);
        if (!s && !refusal.isEmpty()) export_->showNote(tr("Not signed: %1").arg(refusal));
        if (!s) return std::nullopt;
        return s->user;
      });
  controller_->setZoneSignOffHandler([this](const std::vector<workflow::ZoneWriteLine>& zones)
                                         -> std::optional<auth::SignedInUser> {
    // One sign-off naming every zone, its base index and the value written to it.
    QStringList lines;
    for (const workflow::ZoneWriteLine& z : zones) {
      const XyzAbc& v = z.preview.replacement;
      lines << tr("zone %1: BASE_DATA[%2] = {%3} (%4)")
                   .arg(QString::fromStdString(z.zone))
                   .arg(z.base_index)
                   .arg(QString::fromStdString(
                       Format("X %.3f, Y %.3f, Z %.3f mm, A %.4f, B %.4f, C %.4f deg", v.x, v.y,
                              v.z, v.a, v.b, v.c)))
                   .arg(VerdictText(z.preview.verdict.verdict));
    }
    SignInRequest r;
    r.action = auth::Action::kSignRobotWrite;
    r.title = tr("Sign the robot write of every zone");
    r.text = tr("I sign the writing of every zone's base to %1:<br>%2")
                 .arg(zones.empty() ? QString() : i18n::CoreText(zones.front().preview.target),
                      lines.join(QStringLiteral("<br>")));
    QString refusal;
    auto s = AskSignIn(&window_, r, sign_off_handler_, &refusal);
    if (!s && !refusal.isEmpty()) export_->showNote(tr("Not signed: %1").arg(refusal));
    if (!s) return std::nullopt;
    return s->user;
  });
  WorkflowController* c = controller_.get();
  // Every handler looks up the CURRENT page: the pages are replaced for every session.
  connect(c, &WorkflowController::deviceStatusChanged, this,
          [this](DeviceKind kind, const DeviceStatus& s) {
            window_.deviceStatusBar()->setStatus(kind, s);
          });
  connect(c, &WorkflowController::sessionOpened, this, &Wizard::onSessionOpened);
  connect(c, &WorkflowController::sessionFailed, this, [this](const QString& msg) {
    if (opening_) {  // nothing is open now: empty pages, steps not reachable
      opening_ = false;
      installSessionPages();
      setSessionSteps(false);
      window_.goToStep(WizardStep::kStart);
    }
    if (StartPage* sp = window_.startPage())
      sp->setMessage(tr("The session could not start: %1").arg(msg), true);
  });
  connect(c, &WorkflowController::sessionStateChanged, this, &Wizard::applySnapshot);
  connect(c, &WorkflowController::sessionFinished, this, &Wizard::onSessionFinished);
  connect(c, &WorkflowController::devicesTested, this, [this](const DeviceTestReport& r) {
    if (test_dialog_ != nullptr) test_dialog_->showReport(r);
  });
  connect(c, &WorkflowController::stepStarted, this, [this](session::Step s) {
    if (!showsResults()) return;
    running_ = s;
    page(s)->showRobotAway(std::nullopt);
    page(s)->setBusy(true, tr("Running the %1...").arg(WorkflowStepName(s)));
    updateRouting();
  });
  connect(c, &WorkflowController::stepProgress, this, [this](session::Step s, const QString& t) {
    if (showsResults()) page(s)->setBusy(true, t);
  });
  connect(c, &WorkflowController::datumHoleMeasured, this, [this](const QString& text) {
    if (showsResults()) base_->showProgress(text);
  });
  connect(c, &WorkflowController::stepFailed, this,
          [this](session::Step s, const QString& msg, bool cancelled) {
            if (!showsResults()) return;
            running_.reset();
            page(s)->showError(msg, cancelled);
            updateRouting();
          });
  connect(c, &WorkflowController::robotAwayFromStepStart, this,
          [this](session::Step s, const RobotPosition& p) {
            if (!showsResults()) return;
            page(s)->showRobotAway(
                tr("The robot stopped at X %1 Y %2 Z %3 A %4 B %5 C %6, %7 mm and %8 deg from "
                   "where the step started. Return to start pose moves it back (you confirm the "
                   "motion).")
                    .arg(Num(p.now.x, 2), Num(p.now.y, 2), Num(p.now.z, 2), Num(p.now.a, 3),
                         Num(p.now.b, 3), Num(p.now.c, 3))
                    .arg(Num(p.distance_mm, 2), Num(p.rotation_deg, 3)));
          });
  connect(c, &WorkflowController::robotReturnedToStepStart, this, [this](session::Step s) {
    if (!showsResults()) return;
    running_.reset();
    page(s)->showRobotAway(std::nullopt);
    page(s)->setBusy(false, tr("The robot is back at the pose where the step started."));
    updateRouting();
  });
  connect(c, &WorkflowController::positionDone, this,
          [this](const workflow::PositionStepResult& r) {
            if (!showsResults()) return;
            running_.reset();
            position_->setBusy(false);
            position_->showResult(r);
            window_.setStepMark(WizardStep::kPosition, MarkOf(r.acceptance.verdict));
            updateRouting();
          });
  connect(c, &WorkflowController::directionDone, this,
          [this](const workflow::DirectionStepResult& r) {
            if (!showsResults()) return;
            running_.reset();
            direction_->setBusy(false);
            direction_->showResult(r);
            window_.setStepMark(WizardStep::kDirection, MarkOf(r.acceptance.verdict));
            updateRouting();
          });
  connect(c, &WorkflowController::laserDone, this, [this](const LaserAndZeroResult& r) {
    if (!showsResults()) return;
    running_.reset();
    laser_->setBusy(false);
    laser_->showResult(r);
    window_.setStepMark(WizardStep::kLaser, MarkOf(laser_->acceptance()->verdict));
  });
  connect(c, &WorkflowController::headCheckDone, this, [this](const HeadCheckReport& r) {
    StartPage* s = window_.startPage();
    if (s == nullptr) return;
    s->headCheckButton()->setEnabled(true);
    if (!r.error.isEmpty()) {
      s->setMessage(tr("Head check not done: %1").arg(r.error), true);
      return;
    }
    s->setMessage(r.summary + QStringLiteral("\n") + r.lines.join(QStringLiteral("\n")) +
                      QStringLiteral("\n") + tr("Stored in %1.").arg(r.path),
                  r.drift || !r.judged);
  });
  connect(c, &WorkflowController::headCheckRefused, this,
          [this](const QString& reason) { base_->showHeadCheckRefusal(reason); });
  connect(c, &WorkflowController::baseDone, this, [this](const BaseOutcome& o) {
    if (!showsResults()) return;
    running_.reset();
    base_->setBusy(false);
    base_->showResult(o);
    window_.setStepMark(WizardStep::kBase, MarkOf(base_->acceptance()->verdict));
    updateRouting();
  });
  connect(c, &WorkflowController::robotWriteDone, this, [this](const RobotWriteReport& r) {
    if (!showsResults()) return;
    running_.reset();
    export_gate_refused_ = r.gate_refused;
    export_gate_zones_ = false;
    export_->showWriteReport(r);
    window_.setStepMark(WizardStep::kExport, export_->acceptance()
                                                 ? MarkOf(export_->acceptance()->verdict)
                                                 : StepMark::kNone);
  });
  connect(c, &WorkflowController::zoneWriteDone, this, [this](const ZoneWriteReport& r) {
    if (!showsResults()) return;
    running_.reset();
    // A zone beyond the plausibility limits: an engineer's override writes every zone.
    export_gate_refused_ = r.gate_refused;
    export_gate_zones_ = r.gate_refused;
    export_->showZoneWriteReport(r);
    window_.setStepMark(WizardStep::kExport, export_->acceptance()
                                                 ? MarkOf(export_->acceptance()->verdict)
                                                 : StepMark::kNone);
  });
  connect(c, &WorkflowController::laserReading, this, [this](double mm) {
    if (!showsResults()) return;
    if (running_ == session::Step::kLaserCalibration) laser_->showReading(mm);
    if (running_ == session::Step::kBaseDetection) base_->showReading(mm);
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

StepPage* Wizard::page(session::Step step) const {
  switch (step) {
    case session::Step::kPositionCalibration:
      return position_;
    case session::Step::kDirectionCalibration:
      return direction_;
    case session::Step::kLaserCalibration:
    case session::Step::kLaserZeroing:  // one page: laser calibration and zero
      return laser_;
    case session::Step::kBaseDetection:
      return base_;
    case session::Step::kExport:
      return export_;
  }
  return position_;
}

void Wizard::connectPage(StepPage* p, session::Step step) {
  if (step != session::Step::kExport) {
    connect(p, &StepPage::measureRequested, this, [this, p, step] {
      WorkflowController* c = controller_.get();
      p->setBusy(true, tr("Starting the %1...").arg(WorkflowStepName(step)));
      running_ = step;
      updateRouting();
      switch (step) {
        case session::Step::kPositionCalibration:
          c->runPosition();
          break;
        case session::Step::kDirectionCalibration:
          c->runDirection();
          break;
        case session::Step::kLaserCalibration:
        case session::Step::kLaserZeroing:
          c->runLaser();  // calibration, then zero
          break;
        case session::Step::kBaseDetection:
          c->runBase(base_->choice(), base_->planRepeatsBox()->value());
          break;
        case session::Step::kExport:
          break;
      }
    });
  }
  connect(p, &StepPage::cancelRequested, this, [this] { controller_->cancelStep(); });
  connect(p, &StepPage::returnRequested, this, [this, p] {
    p->setBusy(true, tr("Returning to the step's start pose..."));
    controller_->returnToStepStart();
  });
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

void Wizard::applySnapshot(const SessionSnapshot& snap) {
  if (opening_) return;
  if (snap.path != controller_->sessionPath()) return;  // not the session the pages show
  // The core's invalidation rules decide; the pages only show what is no longer current.
  const std::pair<StepPage*, bool> current[] = {
      {position_, snap.position}, {direction_, snap.direction}, {laser_, snap.laser}};
  for (const auto& [p, ok] : current) {
    if (ok || !p->acceptance() || p->isBusy()) continue;
    p->setAcceptance(std::nullopt);
    p->showError(tr("Out of date: an earlier step was repeated. Run this step again."));
    window_.setStepMark(p->step(), StepMark::kNone);
  }
  if (snap.plan_config && snap.plan_head && !base_->outcome() && !base_->isBusy())
    base_->setPlanInputs(*snap.plan_config, *snap.plan_head);
  if (base_->outcome() && base_->acceptance() &&
      std::find(snap.outdated_runs.begin(), snap.outdated_runs.end(), base_->outcome()->run) !=
          snap.outdated_runs.end()) {
    base_->setAcceptance(std::nullopt);
    base_->showProgress(tr("The head calibration changed: measure the datum holes again."));
    window_.setStepMark(WizardStep::kBase, StepMark::kNone);
  }
  export_->setFrames(snap.path, snap.frames, snap.default_frame);
  export_->setSessionComplete(snap.complete);
  if (!export_->acceptance()) window_.setStepMark(WizardStep::kExport, StepMark::kNone);
  if (window_.currentStep() == WizardStep::kExport) updateNext();
}

void Wizard::updateNext() {
  const WizardStep s = window_.currentStep();
  if (s == WizardStep::kStart) {
    const bool open = !opening_ && !controller_->sessionPath().isEmpty();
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
  if (live) view->resumeLive();
  router_.setTarget(live ? view->sink() : nullptr);
}

void Wizard::requestOverride(StepPage* p, session::Step step) {
  if (!p->acceptance()) return;
  const bool gate = step == session::Step::kExport && export_gate_refused_;
  SignInRequest r;
  r.action = gate ? auth::Action::kOverridePlausibilityGate : auth::Action::kAcceptResult;
  r.title = tr("Accept anyway (engineer)");
  r.text = tr("The result of %1 is %2, not green. Accepting it is recorded in the session's audit "
              "log with your name, role and reason.")
               .arg(WizardStepTitle(p->step()), VerdictText(p->acceptance()->verdict));
  r.needs_reason = true;
  QString refusal;
  const std::optional<SignedIn> s = AskSignIn(&window_, r, override_handler_, &refusal);
  if (!s) {
    if (!refusal.isEmpty()) p->showNote(tr("Not accepted: %1").arg(refusal));
    return;
  }
  // The audit log names the verified user and role, never typed text.
  const QString engineer = QString::fromStdString(auth::AuditName(s->user));
  const QString reason = s->reason;
  controller_->recordOverride(step, engineer, reason, *p->acceptance());
  p->markOverridden(engineer, reason);
  window_.setStepMark(ScreenOf(step), MarkOf(p->acceptance()->verdict));
  if (step == session::Step::kExport && export_gate_refused_) {
    // The engineer accepted the refused write: it goes ahead now (still confirmed old -> new,
    // signed off): the one frame, or every zone when that was refused.
    export_->setGateOverride(robot_export::Override{engineer.toStdString(), reason.toStdString()});
    if (export_gate_zones_)
      writeZonesToRobot();
    else
      writeToRobot();
  }
}

void Wizard::writeZonesToRobot() {
  // A zoned part: every zone's newest frame, each to its own BASE_DATA[n].
  export_->setBusy(true, tr("Reading every zone's BASE_DATA[n] before asking you to confirm..."));
  running_ = session::Step::kExport;
  controller_->writeZonesToRobot(ZoneWriteOrder{export_->sessionPath(), export_->gateOverride()});
}

void Wizard::writeToRobot() {
  const auto& f = export_->frame();
  if (!f) return;
  RobotWriteOrder order;
  order.session_path = export_->sessionPath();
  order.frame = f->ref;
  order.gate_override = export_->gateOverride();
  export_->setBusy(
      true,
      tr("Reading BASE_DATA[%1] before asking you to confirm the write...").arg(f->base_index));
  running_ = session::Step::kExport;
  controller_->writeToRobot(order);
}

void Wizard::onSessionOpened(const SessionInfo& info) {
  // A new set of pages for this session: nothing shown before belongs to it.
  opening_ = false;
  installSessionPages();
  setSessionSteps(true);
  WizardStep first = WizardStep::kPosition;
  if (info.resumed && info.restored) {
    const workflow::RestoredSession& rs = *info.restored;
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
    if (info.base) {
      base_->showResult(*info.base);
      window_.setStepMark(WizardStep::kBase, MarkOf(base_->acceptance()->verdict));
    }
    first = rs.resume.complete || !rs.resume.step ? WizardStep::kExport : ScreenOf(*rs.resume.step);
  }
  if (StartPage* sp = window_.startPage())
    sp->setMessage(
        tr("Session %1: %2").arg(info.resumed ? tr("resumed") : tr("started"), info.path));
  window_.goToStep(first);
  for (session::Step ws :
       {session::Step::kPositionCalibration, session::Step::kDirectionCalibration,
        session::Step::kLaserCalibration, session::Step::kBaseDetection}) {
    if (ScreenOf(ws) != first) continue;
    QStringList lines;
    if (ws == session::Step::kBaseDetection && !info.kept_holes.isEmpty()) lines << info.kept_holes;
    if (!info.notes.isEmpty())
      lines << tr("Before the robot moves, look at: %1").arg(info.notes.join(QStringLiteral("; ")));
    if (!lines.isEmpty()) page(ws)->showNote(lines.join(QStringLiteral("\n")));
  }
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
                 QString::fromStdString(l.operator_name), i18n::CoreText(l.resume.message));
    // The last change is when the session file (or its journal) was last written, not when the
    // session was created.
    const QString file = QString::fromStdString(l.path);
    QDateTime last = QFileInfo(file).lastModified();
    for (const QString& journal :
         {file + QStringLiteral("-wal"), file + QStringLiteral("-journal")})
      if (QFileInfo::exists(journal)) last = std::max(last, QFileInfo(journal).lastModified());
    r.last_change = last;
    sp->setResumableSession(r);
    return r.id;
  }
  sp->setResumableSession(std::nullopt);
  return {};
}

}  // namespace drillcal::ui
