// Roles and sign-off in the wizard (docs/ROLES.md), against the test user store: accepting a red
// result needs an engineer's sign-in (an operator's and a wrong password are refused, with the
// reason), the audit log holds the verified engineer's name and role; a robot write needs an
// electronic sign-off, and without one nothing is written.
#include "core/session/session_reader.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/auth/login_dialog.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QDialogButtonBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <catch2/catch.hpp>

#include <optional>
#include <string>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

namespace {

// A 1 mm plausibility limit: the session's frame exceeds it, the export is red.
struct StrictWizardWindow : WizardWindow {
  StrictWizardWindow()
      : WizardWindow([](AppSettings& s) { s.limits.plausible_translation_mm = 1.0; }) {}
};

// The audit entries whose text contains `what`.
std::vector<session::AuditRecord> AuditWith(const QString& path, const std::string& what) {
  std::vector<session::AuditRecord> out;
  auto reader = session::SessionReader::Open(path.toStdString());
  if (!reader) return out;
  auto log = (*reader)->AuditLog();
  if (!log) return out;
  for (const auto& a : *log)
    if (a.what.find(what) != std::string::npos) out.push_back(a);
  return out;
}

}  // namespace

TEST_CASE_METHOD(StrictWizardWindow,
                 "a red override needs an engineer's sign-in and a robot write an electronic "
                 "sign-off, both audited with the verified name and role") {
  wizard.controller().setLiveView(false);
  REQUIRE(wizard.controller().setAutoConfirm(true));
  int writes_asked = 0;
  wizard.setWriteHandler([&](const robot_export::WritePreview&) {
    ++writes_asked;
    return true;
  });
  REQUIRE(StartSession(window, wizard));
  REQUIRE(Calibrate(wizard));
  REQUIRE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  const QString path = wizard.controller().sessionPath();
  window.goToStep(WizardStep::kExport);
  ExportPage* ex = wizard.exportPage();
  REQUIRE(ClickAndWait(*ex));  // the plausibility gate refuses the write: red
  REQUIRE(ex->acceptance()->verdict == Verdict::kRed);
  REQUIRE(ex->overrideButton()->isVisible());
  const std::string base_before = VirtualBaseData(wizard.controller(), 1);

  // An operator's sign-in is refused, saying why; nothing is accepted or recorded.
  QString refusal;
  wizard.setOverrideHandler(
      SignInOnce(kOperator, kOperatorPassword, QStringLiteral("looks fine"), &refusal));
  QTest::mouseClick(ex->overrideButton(), Qt::LeftButton);
  INFO(refusal.toStdString());
  CHECK(refusal.contains(
      QStringLiteral("only an engineer or an administrator may override the plausibility gate")));
  CHECK_FALSE(ex->gateOverride().has_value());
  CHECK_FALSE(ex->overridden());
  // A name that is no user, and the engineer's name with a wrong password: refused too.
  wizard.setOverrideHandler(
      SignInOnce(QStringLiteral("E. Ngineer"), kEngineerPassword, QStringLiteral("x"), &refusal));
  QTest::mouseClick(ex->overrideButton(), Qt::LeftButton);
  CHECK(refusal.contains(QStringLiteral("There is no user 'E. Ngineer'")));
  wizard.setOverrideHandler(
      SignInOnce(kEngineer, QStringLiteral("engineer-pw-2"), QStringLiteral("x"), &refusal));
  QTest::mouseClick(ex->overrideButton(), Qt::LeftButton);
  CHECK(refusal.contains(QStringLiteral("Wrong password for E. Engineer")));
  CHECK_FALSE(refusal.contains(QStringLiteral("engineer-pw")));  // never the password
  CHECK_FALSE(ex->gateOverride().has_value());
  CHECK(writes_asked == 0);
  CHECK(CountAudit(path, "engineer override") == 0);
  CHECK(CountAudit(path, "plausibility override") == 0);

  // The engineer's override, then a sign-off with a wrong password: the write is confirmed but
  // not signed, so nothing is written and no sign-off is recorded.
  QString sign_off_refusal;
  wizard.setSignOffHandler(
      SignInOnce(kOperator, QStringLiteral("operator-pw-2"), QString(), &sign_off_refusal));
  wizard.setOverrideHandler(SignInAsEngineer(QStringLiteral("fixture moved 2 mm on purpose")));
  QTest::mouseClick(ex->overrideButton(), Qt::LeftButton);
  REQUIRE(ex->gateOverride().has_value());
  CHECK(ex->gateOverride()->engineer == "E. Engineer (engineer)");
  REQUIRE(WaitUntil([&] { return !ex->isBusy() && writes_asked == 1; }, 60000));
  CHECK(sign_off_refusal.contains(QStringLiteral("Wrong password for O. Perator")));
  CHECK(CountAudit(path, "electronic sign-off") == 0);
  CHECK(VirtualBaseData(wizard.controller(), 1) == base_before);
  CHECK_FALSE(ex->outcomeText().contains(QStringLiteral("Written and verified")));

  // Signed by the operator: written, and the sign-off names who, the role and what went where.
  wizard.setSignOffHandler(SignInAs(kOperator, kOperatorPassword, QString()));
  REQUIRE(ClickAndWait(*ex));
  REQUIRE(WaitUntil([&] { return ex->outcomeText().contains("Written and verified"); }, 60000));
  CHECK(writes_asked == 2);
  CHECK(VirtualBaseData(wizard.controller(), 1) != base_before);

  const auto overrides = AuditWith(path, "engineer override");
  REQUIRE(overrides.size() == 1);
  CHECK(overrides[0].who == "E. Engineer (engineer)");
  CHECK(overrides[0].what.find("red verdict") != std::string::npos);
  CHECK(overrides[0].details.at("override_reason") == "fixture moved 2 mm on purpose");
  const auto gate = AuditWith(path, "plausibility override");
  REQUIRE(gate.size() == 2);  // the gate audits its override at each write: declined, written
  for (const auto& g : gate) {
    INFO(g.who << ": " << g.what);
    CHECK(g.who == "E. Engineer (engineer)");
  }
  const auto signed_off = AuditWith(path, "electronic sign-off by O. Perator (operator)");
  REQUIRE(signed_off.size() == 1);
  CHECK(signed_off[0].who == "O. Perator (operator)");
  CHECK(signed_off[0].what.find("writing BASE_DATA[1] = {X ") != std::string::npos);
  CHECK(signed_off[0].details.at("role") == "operator");
  CHECK(signed_off[0].details.at("base_index") == 1);
  CHECK(!signed_off[0].at_utc.empty());
  // Nobody unverified is in the log.
  CHECK(AuditWith(path, "E. Ngineer").empty());
}

TEST_CASE("the login dialog hides the password, needs every field and shows the refusal") {
  App();
  SignInRequest r;
  r.action = auth::Action::kAcceptResult;
  r.title = QStringLiteral("Accept anyway (engineer)");
  r.text = QStringLiteral("The result of step 4 is red.");
  r.needs_reason = true;
  r.refusal = QStringLiteral("Wrong password for E. Engineer (2 tries left before a lockout).");
  LoginDialog d(r);
  d.show();
  auto* name = d.findChild<QLineEdit*>(QStringLiteral("LoginName"));
  auto* password = d.findChild<QLineEdit*>(QStringLiteral("LoginPassword"));
  auto* reason = d.findChild<QLineEdit*>(QStringLiteral("LoginReason"));
  auto* refusal = d.findChild<QLabel*>(QStringLiteral("LoginRefusal"));
  auto* buttons = d.findChild<QDialogButtonBox*>();
  REQUIRE(name != nullptr);
  REQUIRE(password != nullptr);
  REQUIRE(reason != nullptr);
  REQUIRE(refusal != nullptr);
  REQUIRE(buttons != nullptr);
  QPushButton* ok = buttons->button(QDialogButtonBox::Ok);
  CHECK(refusal->text() == r.refusal);
  CHECK(password->echoMode() == QLineEdit::Password);
  CHECK_FALSE(ok->isEnabled());
  QTest::keyClicks(name, QStringLiteral("E. Engineer"));
  QTest::keyClicks(password, QStringLiteral("engineer-pw-1"));
  CHECK_FALSE(ok->isEnabled());  // the reason is required too
  QTest::keyClicks(reason, QStringLiteral("fixture moved"));
  CHECK(ok->isEnabled());
  const SignInAnswer a = d.answer();
  CHECK(a.name == QStringLiteral("E. Engineer"));
  CHECK(a.password == QStringLiteral("engineer-pw-1"));
  CHECK(a.reason == QStringLiteral("fixture moved"));
}

TEST_CASE("sign-in locks a user after three wrong passwords and refuses a damaged users file") {
  App();
  SignInRequest r;
  r.action = auth::Action::kAcceptResult;
  r.needs_reason = true;
  // Three wrong passwords: each refusal is shown with the next question, the third locks.
  std::vector<QString> refusals;
  int asked = 0;
  TestUsersFile();
  auto wrong = [&](const SignInRequest& q) -> std::optional<SignInAnswer> {
    if (!q.refusal.isEmpty()) refusals.push_back(q.refusal);
    if (++asked > 4) return std::nullopt;
    return SignInAnswer{kEngineer, QStringLiteral("not-it-%1").arg(asked), QStringLiteral("r")};
  };
  QString last;
  CHECK_FALSE(AskSignIn(nullptr, r, wrong, &last).has_value());
  REQUIRE(refusals.size() == 4);
  CHECK(refusals[0].contains(QStringLiteral("2 tries left")));
  CHECK(refusals[1].contains(QStringLiteral("1 try left")));
  CHECK(refusals[2].contains(QStringLiteral("locked for 30 s after 3 wrong passwords")));
  CHECK(refusals[3].contains(QStringLiteral("E. Engineer is locked for")));  // not even checked
  // The right password while locked: still refused.
  QString refusal;
  CHECK_FALSE(
      AskSignIn(nullptr, r, SignInOnce(kEngineer, kEngineerPassword, "r", &refusal)).has_value());
  CHECK(refusal.contains(QStringLiteral("is locked for")));

  // A damaged users file, and none at all: nobody signs in, the message says why.
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  const QString damaged = dir.filePath(QStringLiteral("users.json"));
  QFile f(damaged);
  REQUIRE(f.open(QIODevice::WriteOnly));
  f.write("{\"format\": \"drillcal-users\", \"version\": 1, \"users\": [");
  f.close();
  // (SignInOnce sets the test store: make the handler before choosing the file.)
  SignInHandler once = SignInOnce(kEngineer, kEngineerPassword, "r", &refusal);
  SetUsersFile(damaged);
  CHECK_FALSE(AskSignIn(nullptr, r, once).has_value());
  CHECK(refusal.contains(damaged + QStringLiteral(" is damaged")));
  CHECK(refusal.contains(QStringLiteral("nobody can sign in")));
  once = SignInOnce(kEngineer, kEngineerPassword, "r", &refusal);
  SetUsersFile(dir.filePath(QStringLiteral("none.json")));
  CHECK_FALSE(AskSignIn(nullptr, r, once).has_value());
  CHECK(refusal.contains(QStringLiteral("No user is set up on this PC")));
  SetUsersFile(TestUsersFile());
}
