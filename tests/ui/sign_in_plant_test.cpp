// Sign-in against the plant database when the settings say the users are there (docs/ROLES.md,
// docs/PLANT_LIBRARY.md "Users"), on a real PostgreSQL server: the wizard's settings choose the
// store, a plant user signs in and the PC file's users do not, a wrong password is counted in the
// database, a stopped server is refused by name (no fallback to the file), and the Settings
// dialog's combo stores the choice.
#include "core/plant/pg_connection.h"
#include "core/plant/plant_schema.h"
#include "core/plant/plant_users.h"
#include "tests/core/plant/pg_test_server.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/auth/sign_in.h"
#include "ui/settings_dialog.h"

#include <QComboBox>
#include <QLineEdit>
#include <QSettings>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QTimer>
#include <catch2/catch.hpp>

#include <optional>
#include <string>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

namespace {

// The shared test server with a migrated database holding engineer "Pia Plant" (and its
// administrator); "" when the server cannot start.
std::string PlantWithUsers(plant::test::PgTestServer& s) {
  const std::string db = s.NewDatabase();
  if (db.empty()) return "";
  const std::string uri = s.Uri(db);
  auto c = plant::PgConnection::Connect(uri);
  if (!c || !plant::ApplyMigrations(**c).ok()) return "";
  plant::PlantUsers users(uri);
  const auth::Credentials admin{"Plant Admin", "plant-admin-pw"};
  if (!users.AddFirstAdministrator(admin.name, admin.password).ok()) return "";
  if (!users.AddUser(admin, "Pia Plant", auth::Role::kEngineer, "pia-plant-pw").ok()) return "";
  return db;
}

// A handler answering `name`/`password` once; the next question's refusal goes to `refusal`.
SignInHandler AnswerOnce(const QString& name, const QString& password, QString* refusal) {
  refusal->clear();
  auto asked = std::make_shared<int>(0);
  return [=](const SignInRequest& r) -> std::optional<SignInAnswer> {
    if ((*asked)++ == 0) return SignInAnswer{name, password, QStringLiteral("reason")};
    *refusal = r.refusal;
    return std::nullopt;
  };
}

}  // namespace

TEST_CASE("the sign-in asks the plant database when the settings say the users are there") {
  plant::test::PgTestServer& s = plant::test::PgTestServer::Shared();
  INFO(s.error());
  REQUIRE(s.ok());
  const std::string db = PlantWithUsers(s);
  REQUIRE_FALSE(db.empty());
  const QString uri = QString::fromStdString(s.Uri(db));
  TestUsersFile();  // the PC's file holds other users (E. Engineer)
  WizardWindow w([&](AppSettings& a) {
    a.users_source = QString::fromLatin1(kUsersFromPlant);
    a.plant_database_uri = uri;
  });
  CHECK(UsersSource() == QLatin1String(kUsersFromPlant));
  CHECK(UsersLocation().startsWith(QStringLiteral("plant user database at 127.0.0.1:")));
  SignInRequest r;
  r.action = auth::Action::kAcceptResult;

  QString refusal;
  auto pia = AskSignIn(nullptr, r, AnswerOnce("Pia Plant", "pia-plant-pw", &refusal));
  REQUIRE(pia.has_value());
  CHECK(pia->user.name == "Pia Plant");
  CHECK(pia->user.role == auth::Role::kEngineer);
  // The PC file's engineer is not a plant user.
  CHECK_FALSE(
      AskSignIn(nullptr, r, AnswerOnce(kEngineer, kEngineerPassword, &refusal)).has_value());
  CHECK(refusal.contains(QStringLiteral("in the plant user database")));
  // A wrong password is counted on the server.
  CHECK_FALSE(AskSignIn(nullptr, r, AnswerOnce("Pia Plant", "not-her-pw", &refusal)).has_value());
  CHECK(refusal.contains(QStringLiteral("2 tries left")));
  CHECK(s.Query(db, "SELECT failed_attempts FROM drillcal_auth.users WHERE name = 'Pia Plant'") ==
        "1");

  // The server stopped: refused by name, and the file's users do not sign in instead.
  s.Stop();
  const bool pia_down =
      AskSignIn(nullptr, r, AnswerOnce("Pia Plant", "pia-plant-pw", &refusal)).has_value();
  const QString down = refusal;
  const bool file_down =
      AskSignIn(nullptr, r, AnswerOnce(kEngineer, kEngineerPassword, &refusal)).has_value();
  REQUIRE(s.Start().empty());
  CHECK_FALSE(pia_down);
  CHECK_FALSE(file_down);
  CHECK(down.contains(QStringLiteral("plant user database at 127.0.0.1:")));
  CHECK(down.contains(QStringLiteral("unreachable")));
  CHECK(down.contains(QStringLiteral("nobody can sign in until it answers")));

  // Back to the file in the settings: the wizard follows at once.
  AppSettings file = w.window.settings();
  file.users_source = QString::fromLatin1(kUsersFromFile);
  w.window.applySettings(file);
  emit w.window.settingsChanged(w.window.settings());  // as the Settings dialog's OK does
  CHECK(UsersSource() == QLatin1String(kUsersFromFile));
  CHECK(AskSignIn(nullptr, r, AnswerOnce(kEngineer, kEngineerPassword, &refusal)).has_value());
  // The plant chosen without a URI: refused, never the file.
  SetUsersSource(QString::fromLatin1(kUsersFromPlant), QString());
  CHECK_FALSE(
      AskSignIn(nullptr, r, AnswerOnce(kEngineer, kEngineerPassword, &refusal)).has_value());
  CHECK(refusal.contains(QStringLiteral("no plant database URI is set")));
  SetUsersSource(QString::fromLatin1(kUsersFromFile), QString());
}

TEST_CASE("the window keeps painting while a silent plant user database holds the sign-in") {
  // A server that takes the connection and never answers: libpq waits up to its connect
  // timeout. The GUI thread must keep running meanwhile (it froze for those seconds before).
  test::App();
  QTcpServer silent;
  REQUIRE(silent.listen(QHostAddress::LocalHost));
  std::vector<QTcpSocket*> held;
  QObject::connect(&silent, &QTcpServer::newConnection, [&] {
    while (QTcpSocket* c = silent.nextPendingConnection()) held.push_back(c);  // kept, unread
  });
  SetUsersSource(QString::fromLatin1(kUsersFromPlant),
                 QStringLiteral("postgresql://nobody@127.0.0.1:%1/none").arg(silent.serverPort()));
  bool signing_in = false;
  int ticks_while_signing_in = 0;
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, [&] { ticks_while_signing_in += signing_in; });
  tick.start(50);
  SignInRequest r;
  r.action = auth::Action::kAcceptResult;
  QString refusal;
  signing_in = true;
  const bool signed_in =
      AskSignIn(nullptr, r, AnswerOnce("Pia Plant", "pia-plant-pw", &refusal)).has_value();
  signing_in = false;
  SetUsersSource(QString::fromLatin1(kUsersFromFile), QString());
  CHECK_FALSE(signed_in);
  INFO(refusal.toStdString());
  CHECK(refusal.contains(QStringLiteral("unreachable")));
  CHECK_FALSE(held.empty());  // the sign-in did reach the silent server
  // Timers ran during the wait (none could while SignIn blocked the GUI thread).
  CHECK(ticks_while_signing_in > 0);
}

TEST_CASE("the settings dialog stores where the users are and wants a URI for the plant") {
  App();
  AppSettings start;
  SettingsDialog d(start);
  auto* combo = d.findChild<QComboBox*>(QStringLiteral("UsersSource"));
  REQUIRE(combo != nullptr);
  CHECK(d.settings().users_source == QLatin1String(kUsersFromFile));
  combo->setCurrentIndex(combo->findData(QString::fromLatin1(kUsersFromPlant)));
  CHECK(d.problem().contains(QStringLiteral("no plant database URI is set")));
  d.plantUriEdit()->setText(QStringLiteral("postgresql://cell3_pc@db.plant/drillcal"));
  CHECK(d.problem().isEmpty());
  const AppSettings chosen = d.settings();
  CHECK(chosen.users_source == QLatin1String(kUsersFromPlant));

  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  QSettings store(dir.filePath(QStringLiteral("s.ini")), QSettings::IniFormat);
  SaveSettings(chosen, store);
  CHECK(store.value(QStringLiteral("auth/users_source")).toString() == QLatin1String("plant"));
  QStringList warnings;
  CHECK(LoadSettings(store, &warnings).users_source == QLatin1String(kUsersFromPlant));
  CHECK(warnings.isEmpty());
  store.setValue(QStringLiteral("auth/users_source"), QStringLiteral("ldap"));
  const AppSettings odd = LoadSettings(store, &warnings);
  CHECK(odd.users_source == QLatin1String("ldap"));  // kept: nobody signs in, no fallback
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].contains(QStringLiteral("neither the users file")));
  CHECK(warnings[0].contains(QStringLiteral("Nobody can sign in")));
  CHECK_FALSE(odd.Validate().isEmpty());
  // The plant without a URI (a URI with a password is dropped at start): kept, the rest too.
  warnings.clear();
  store.setValue(QStringLiteral("auth/users_source"), QStringLiteral("plant"));
  store.setValue(QStringLiteral("plant/database_uri"), QStringLiteral("postgresql://u:pw@db/x"));
  store.setValue(QStringLiteral("cell/name"), QStringLiteral("Cell 9"));
  const AppSettings no_uri = LoadSettings(store, &warnings);
  CHECK(no_uri.users_source == QLatin1String(kUsersFromPlant));
  CHECK(no_uri.plant_database_uri.isEmpty());
  CHECK(no_uri.cell_name == QStringLiteral("Cell 9"));
  CHECK(warnings.size() == 2);
}
