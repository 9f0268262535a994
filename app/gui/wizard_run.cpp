#include "app/gui/wizard_run.h"

#include "core/auth/user_store.h"
#include "ui/auth/sign_in.h"
#include "ui/main_window.h"
#include "ui/start_page.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/motion_dialog.h"
#include "ui/wizard/step_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"
#include "ui/wizard/write_confirm_dialog.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMessageBox>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QUuid>

#include <memory>

namespace drillcal::gui {
namespace {

// Runs the event loop (sleeping while there is nothing to do, not spinning) until `done`.
bool WaitFor(const std::function<bool()>& done, int timeout_ms) {
  if (done()) return true;
  QElapsedTimer t;
  t.start();
  QEventLoop loop;
  QTimer check;
  QObject::connect(&check, &QTimer::timeout, &loop, [&] {
    if (done() || t.elapsed() > timeout_ms) loop.quit();
  });
  check.start(10);
  loop.exec();
  return done();
}

}  // namespace

bool RunWizardOnVirtualCell(ui::MainWindow& window, ui::Wizard& wizard,
                            const std::function<bool(int)>& after_step, QString* error,
                            int step_timeout_ms,
                            const std::function<void(QWidget*, const QString&)>& on_dialog,
                            bool live_view) {
  auto fail = [&](const QString& m) {
    if (error) *error = m;
    return false;
  };
  ui::WorkflowController& c = wizard.controller();
  if (!c.setAutoConfirm(true))
    return fail(
        QStringLiteral("The settings select a real cell; the sample run needs the virtual "
                       "cell."));
  c.setLiveView(live_view);
  // The sample run writes its frame to the virtual robot: the confirmation is shown (and
  // photographed) and answered "Write" here, never by auto-confirm.
  auto write_shown = std::make_shared<bool>(false);
  wizard.setWriteHandler([&window, on_dialog, write_shown](const robot_export::WritePreview& p) {
    if (on_dialog && !*write_shown) {
      *write_shown = true;
      ui::WriteConfirmDialog d(p, &window);
      d.show();
      on_dialog(&d, QStringLiteral("dialog_write"));
    }
    return true;
  });
  // The write's electronic sign-off (docs/ROLES.md) by the user "Sample run" (operator) of a
  // user store of its own that lives as long as the run, never the PC's.
  QTemporaryDir users_dir;
  const QString users_file = users_dir.filePath(QStringLiteral("users.json"));
  const std::string admin_pw = QUuid::createUuid().toString().toStdString();
  const std::string sample_pw = QUuid::createUuid().toString().toStdString();
  {
    auth::UserStore store(users_file.toStdString());
    Status made = users_dir.isValid()
                      ? store.AddFirstAdministrator("Sample run administrator", admin_pw)
                      : MakeError(ErrorCode::kIo, "no temporary folder");
    if (made)
      made = store.AddUser({"Sample run administrator", admin_pw}, "Sample run",
                           auth::Role::kOperator, sample_pw);
    if (!made)
      return fail(QStringLiteral("No user store for the sample run's sign-off: %1")
                      .arg(QString::fromStdString(made.error().message)));
  }
  const QString previous_users_file = ui::UsersFile();
  const QString previous_source = ui::UsersSource(), previous_plant_uri = ui::PlantUsersUri();
  ui::SetUsersFile(users_file);
  ui::SetUsersSource(QString::fromLatin1(ui::kUsersFromFile), QString());
  wizard.setSignOffHandler([sample_pw](const ui::SignInRequest&) {
    return std::optional<ui::SignInAnswer>(ui::SignInAnswer{
        QStringLiteral("Sample run"), QString::fromStdString(sample_pw), QString()});
  });
  struct ResetWriteHandler {  // the automatic "Write" and its sign-off end with the sample run
    ui::Wizard& w;
    QString users_file, source, plant_uri;
    ~ResetWriteHandler() {
      w.setWriteHandler({});
      w.setSignOffHandler({});
      ui::SetUsersFile(users_file);
      ui::SetUsersSource(source, plant_uri);
    }
  } reset_write{wizard, previous_users_file, previous_source, previous_plant_uri};
  if (on_dialog) {
    c.setAutoConfirm(false);
    auto motion_shown = std::make_shared<bool>(false);
    auto operator_shown = std::make_shared<bool>(false);
    c.setMotionHandler([&window, on_dialog, motion_shown](const ui::MotionRequest& r) {
      if (!*motion_shown) {
        *motion_shown = true;
        ui::MotionDialog d(r, &window);
        d.show();
        on_dialog(&d, QStringLiteral("dialog_motion"));
      }
      return ui::MotionAnswer{true, false};
    });
    c.setOperatorHandler([&window, on_dialog, operator_shown](const workflow::OperatorRequest& r) {
      if (!*operator_shown) {
        *operator_shown = true;
        auto box = ui::MakeOperatorBox(r, true, &window);
        box->show();
        on_dialog(box.get(), QStringLiteral("dialog_operator"));
      }
      return true;
    });
  }
  ui::StartPage* start = window.startPage();
  if (start == nullptr) return fail(QStringLiteral("The start page is missing."));
  window.goToStep(ui::WizardStep::kStart);
  start->setRequest(
      {window.settings().cell_name, QStringLiteral("Wing panel WP-17"), QStringLiteral("J. Doe")});
  bool ready = false;
  auto conn = QObject::connect(&wizard, &ui::Wizard::sessionReady, [&] { ready = true; });
  emit start->newSessionRequested(start->request());
  const bool opened = WaitFor([&] { return ready || !start->message().contains("..."); }, 60000);
  QObject::disconnect(conn);
  if (!opened || !ready) return fail(QStringLiteral("No session: %1").arg(start->message()));
  const ui::WizardStep steps[] = {ui::WizardStep::kPosition, ui::WizardStep::kDirection,
                                  ui::WizardStep::kLaser, ui::WizardStep::kBase,
                                  ui::WizardStep::kExport};
  for (int i = 0; i < 5; ++i) {
    window.goToStep(steps[i]);
    auto* page = qobject_cast<ui::StepPage*>(window.stepPage(steps[i]));
    if (page == nullptr) return fail(QStringLiteral("Step %1 has no wizard page.").arg(i + 1));
    auto* base = qobject_cast<ui::BaseDetectionPage*>(page);
    if (base != nullptr && on_dialog) {
      // The two-hole frame's page too (photographed as the window), then the three-hole run the
      // export uses.
      base->setChoice(workflow::BaseChoice::kTwoHole);
      page->measureButton()->click();
      if (!WaitFor([&] { return !page->isBusy(); }, step_timeout_ms))
        return fail(QStringLiteral("Step 4 (two-hole) did not finish in time."));
      if (!page->acceptance())
        return fail(QStringLiteral("Step 4 (two-hole) failed: %1").arg(page->message()));
      on_dialog(&window, QStringLiteral("04_4_base_two_hole"));
      base->setChoice(workflow::BaseChoice::kThreeHole);
    }
    page->measureButton()->click();
    if (!WaitFor([&] { return !page->isBusy(); }, step_timeout_ms))
      return fail(QStringLiteral("Step %1 did not finish in time.").arg(i + 1));
    if (!page->acceptance())
      return fail(QStringLiteral("Step %1 failed: %2").arg(i + 1).arg(page->message()));
    if (base != nullptr && on_dialog && base->outcome() &&
        base->outcome()->result.holes.size() > 1) {
      // Recovery: the second datum hole re-measured, the frames before and after side by side.
      const QString id = QString::fromStdString(base->outcome()->result.holes[1].id);
      base->setReasonAsker([](const QString&, const QString&) {
        return std::optional<QString>(QStringLiteral("chip on the hole edge"));
      });
      if (base->selectHole(id)) {
        base->remeasureButton()->click();
        if (!WaitFor([&] { return !page->isBusy(); }, step_timeout_ms))
          return fail(QStringLiteral("Re-measuring %1 did not finish in time.").arg(id));
        on_dialog(&window, QStringLiteral("04_5_base_remeasured"));
      }
      base->setReasonAsker({});
    }
    if (after_step && !after_step(i + 1)) return false;
  }
  return true;
}

}  // namespace drillcal::gui
