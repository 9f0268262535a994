// Settings > Tolerances is an engineer's action (docs/ROLES.md): OK with a changed tolerance asks
// for an engineer's sign-in; an operator, a wrong password and a cancelled sign-in are refused in
// the dialog, and then nothing is applied, saved (QSettings) or logged. An engineer's change is
// applied and recorded with the verified name and role in the PC's tolerance log and the open
// session's audit log. Other settings need no sign-in.
#include "core/session/session_reader.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/settings_dialog.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QTimer>
#include <catch2/catch.hpp>

#include <optional>
#include <string>
#include <vector>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

namespace {

// What one File > Settings did.
struct SettingsRun {
  bool shown = false;     // the dialog opened
  bool accepted = false;  // it closed with OK
  QString refusal;        // why OK was refused (SettingsDialog::refusal)
  QString shown_text;     // the dialog's message line after OK
  int asked = 0;          // sign-in questions
};

// Opens File > Settings, lets `edit` change the fields, presses OK, answering each sign-in
// question with `answer`; a dialog still open after OK is cancelled.
SettingsRun RunSettings(MainWindow& window, const std::function<void(SettingsDialog&)>& edit,
                        const SignInHandler& answer) {
  SettingsRun run;
  window.setSignInHandler([&run, answer](const SignInRequest& r) {
    ++run.asked;
    return answer(r);
  });
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    auto* d = qobject_cast<SettingsDialog*>(QApplication::activeModalWidget());
    if (d == nullptr || run.shown) return;
    run.shown = true;
    edit(*d);
    d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    if (!d->isVisible()) {
      run.accepted = true;
      return;
    }
    run.refusal = d->refusal();
    for (QLabel* l : d->findChildren<QLabel*>())
      if (l->isVisible() && l->text() == run.refusal) run.shown_text = l->text();
    d->reject();
  });
  poll.start(50);
  window.openSettings();
  poll.stop();
  window.setSignInHandler({});
  return run;
}

// Raises the first tolerance by 0.01.
void RaiseFirstTolerance(SettingsDialog& d) {
  QDoubleSpinBox* spin = d.findChildren<QDoubleSpinBox*>().front();
  spin->setValue(spin->value() + 0.01);
}

std::vector<session::AuditRecord> AuditWith(const QString& path, const std::string& what) {
  std::vector<session::AuditRecord> out;
  auto reader = session::SessionReader::Open(path.toStdString());
  if (!reader) return out;
  auto audit = (*reader)->AuditLog();
  if (!audit) return out;
  for (const auto& a : *audit)
    if (a.what.find(what) != std::string::npos) out.push_back(a);
  return out;
}

QVariant StoredTolerance(const ToleranceField& f) {
  QSettings store;
  return store.value(QStringLiteral("tolerances/") + QLatin1String(f.key));
}

}  // namespace

TEST_CASE_METHOD(WizardWindow,
                 "settings: a tolerance change is applied only with an engineer's sign-in, "
                 "recorded with the verified name") {
  TestUsersFile();
  REQUIRE(wizard.controller().setAutoConfirm(true));
  wizard.controller().setLiveView(false);
  REQUIRE(StartSession(window, wizard));
  const QString path = wizard.controller().sessionPath();
  QFile::remove(ToleranceLogPath());
  const ToleranceField& field = ToleranceFields().front();
  const double before = window.settings().limits.*(field.member);

  // Other settings need no sign-in (OK saves every setting, the tolerances as they were).
  const QString cell = window.settings().cell_name;
  SettingsRun renamed = RunSettings(
      window,
      [&](SettingsDialog& d) {
        for (QLineEdit* e : d.findChildren<QLineEdit*>())
          if (e->text() == cell) e->setText(cell + QStringLiteral(" B"));
      },
      SignInAsEngineer());
  CHECK(renamed.accepted);
  CHECK(renamed.asked == 0);
  CHECK(window.settings().cell_name == cell + QStringLiteral(" B"));
  const QVariant stored_before = StoredTolerance(field);
  CHECK(stored_before.toDouble() == before);
  auto unchanged = [&] {
    CHECK(window.settings().limits.*(field.member) == before);
    CHECK(StoredTolerance(field) == stored_before);
    CHECK_FALSE(QFile::exists(ToleranceLogPath()));
    CHECK(AuditWith(path, "tolerances changed").empty());
  };

  // The typed "Changed by" field is gone.
  {
    SettingsDialog d(window.settings());
    CHECK(d.findChild<QLineEdit*>(QStringLiteral("ToleranceChangedBy")) == nullptr);
  }

  // An operator may not change them: the dialog says why, nothing is applied.
  QString refusal;
  SettingsRun by_operator = RunSettings(window, RaiseFirstTolerance,
                                        SignInOnce(kOperator, kOperatorPassword, "", &refusal));
  REQUIRE(by_operator.shown);
  CHECK_FALSE(by_operator.accepted);
  CHECK(by_operator.asked == 2);  // refused, asked again (and cancelled)
  INFO(by_operator.refusal.toStdString());
  CHECK(
      refusal.contains("O. Perator is an operator: only an engineer or an administrator may "
                       "change the tolerances"));
  CHECK(by_operator.refusal.contains("Nothing was applied or saved"));
  CHECK(by_operator.refusal.contains("O. Perator is an operator"));
  CHECK(by_operator.shown_text == by_operator.refusal);  // shown in the dialog
  unchanged();

  // A wrong password: refused with the store's message.
  SettingsRun wrong = RunSettings(window, RaiseFirstTolerance,
                                  SignInOnce(kEngineer, "not-the-password", "", &refusal));
  CHECK_FALSE(wrong.accepted);
  CHECK(wrong.refusal.contains("Wrong password for E. Engineer"));
  unchanged();

  // The sign-in cancelled: nothing applied, the dialog says the change needs a sign-in.
  SettingsRun cancelled =
      RunSettings(window, RaiseFirstTolerance,
                  [](const SignInRequest&) -> std::optional<SignInAnswer> { return std::nullopt; });
  CHECK_FALSE(cancelled.accepted);
  CHECK(cancelled.asked == 1);
  CHECK(cancelled.refusal.contains("needs an engineer's sign-in"));
  unchanged();

  // An engineer: applied, saved, in the tolerance log and the session's audit log as
  // "E. Engineer (engineer)".
  SettingsRun signed_run = RunSettings(window, RaiseFirstTolerance, SignInAsEngineer());
  INFO(signed_run.refusal.toStdString());
  REQUIRE(signed_run.accepted);
  CHECK(signed_run.asked == 1);
  const double after = window.settings().limits.*(field.member);
  CHECK(after == Approx(before + 0.01));
  CHECK(StoredTolerance(field).toDouble() == Approx(after));
  QFile log(ToleranceLogPath());
  REQUIRE(log.open(QIODevice::ReadOnly));
  const QByteArray lines = log.readAll();
  CHECK(lines.count('\n') == 1);
  CHECK(lines.contains("\"who\":\"E. Engineer (engineer)\""));
  CHECK(lines.contains("\"role\":\"engineer\""));
  CHECK(lines.contains(field.key));
  CHECK_FALSE(lines.contains("engineer-pw-1"));
  REQUIRE(WaitUntil([&] { return AuditWith(path, "tolerances changed").size() == 1; }, 10000));
  const session::AuditRecord audit = AuditWith(path, "tolerances changed").front();
  CHECK(audit.who == "E. Engineer (engineer)");
  CHECK(audit.details.value("signed_by", std::string()) == "E. Engineer");
  CHECK(audit.details.value("role", std::string()) == "engineer");
  CHECK(AuditWith(path, "O. Perator").empty());
}
