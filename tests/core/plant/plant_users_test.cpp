// The plant's users (core/plant/plant_users.*) against a real PostgreSQL 15 server: the rules of
// the PC's users file on the plant database, one lockout count for two PCs, the reviewers' role
// without the hashes, a stopped server refused by name, and migration 3 on a library with sessions.

#include "core/plant/plant_users.h"

#include "core/auth/roles.h"
#include "core/auth/user_store.h"
#include "core/plant/pg_connection.h"
#include "core/plant/plant_schema.h"
#include "core/plant/publisher.h"
#include "core/plant/session_document.h"
#include "tests/core/plant/pg_test_server.h"
#include "tests/core/plant/plant_test_sessions.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace drillcal::plant {
namespace {

using auth::Action;
using auth::Role;
using auth::SignInStatus;
using test::PgTestServer;

const auth::Credentials kAdmin{"Ada Admin", "admin-password-1"};

// A migrated database with administrator Ada, engineer Eva and operator Otto, and a clock the
// test moves by hand (shared by every PlantUsers of the test: one "server time").
struct Plant {
  PgTestServer& s = test::Server();
  std::string db = s.NewDatabase();
  std::string uri = s.Uri(db);
  std::shared_ptr<std::int64_t> now = std::make_shared<std::int64_t>(1'700'000'000);
  Plant() {
    REQUIRE_FALSE(db.empty());
    auto c = PgConnection::Connect(uri);
    REQUIRE(c.ok());
    auto m = ApplyMigrations(**c);
    INFO((m ? std::string() : m.error().message));
    REQUIRE(m.ok());
    PlantUsers users = Pc();
    REQUIRE(users.AddFirstAdministrator(kAdmin.name, kAdmin.password).ok());
    REQUIRE(users.AddUser(kAdmin, "Eva Engineer", Role::kEngineer, "engineer-pass").ok());
    REQUIRE(users.AddUser(kAdmin, "Otto Operator", Role::kOperator, "operator-pass").ok());
  }
  // One cell PC's view of the plant's users (each call connects on its own).
  PlantUsers Pc(const std::string& as = "") const {
    return PlantUsers(as.empty() ? uri : as, [t = now] { return *t; });
  }
  std::string Failed(const std::string& name) const {
    return s.Query(db,
                   "SELECT failed_attempts FROM drillcal_auth.users WHERE name = '" + name + "'");
  }
};

TEST_CASE("plant users sign in with the file store's rules and the passwords stay hashes") {
  Plant p;
  PlantUsers pc = p.Pc();
  CHECK_THAT(pc.Where(), Catch::StartsWith("plant user database at 127.0.0.1:"));
  auto ok = pc.SignIn("Eva Engineer", "engineer-pass", Action::kAcceptResult);
  REQUIRE(ok.ok());
  CHECK(ok.user->name == "Eva Engineer");
  CHECK(ok.user->role == Role::kEngineer);

  auto low = pc.SignIn("Otto Operator", "operator-pass", Action::kAcceptResult);
  CHECK(low.status == SignInStatus::kRoleTooLow);
  CHECK(low.message ==
        "Otto Operator is an operator: only an engineer or an administrator may accept a result "
        "that is not green.");
  auto unknown = pc.SignIn("Nobody", "whatever-pass", Action::kSignRobotWrite);
  CHECK(unknown.status == SignInStatus::kUnknownUser);
  CHECK(unknown.message == "There is no user 'Nobody' in the plant user database.");
  // The name is exact, as in the file (the uniqueness is regardless of case).
  CHECK(pc.SignIn("eva engineer", "engineer-pass", Action::kAcceptResult).status ==
        SignInStatus::kUnknownUser);

  auto wrong = pc.SignIn("Eva Engineer", "not-her-password", Action::kAcceptResult);
  CHECK(wrong.status == SignInStatus::kWrongPassword);
  CHECK(wrong.message == "Wrong password for Eva Engineer (2 tries left before a lockout).");
  CHECK(wrong.message.find("not-her-password") == std::string::npos);
  CHECK(p.Failed("Eva Engineer") == "1");
  auto list = pc.List();
  REQUIRE(list.ok());
  REQUIRE(list->size() == 3);
  CHECK(list->at(0).name == "Ada Admin");
  CHECK(list->at(1).failed_attempts == 1);
  // The right password ends the count.
  REQUIRE(pc.SignIn("Eva Engineer", "engineer-pass", Action::kAcceptResult).ok());
  CHECK(p.Failed("Eva Engineer") == "0");

  // The server holds argon2id hashes only; no column holds a password.
  CHECK(p.s.Query(p.db,
                  "SELECT count(*) FROM drillcal_auth.users WHERE password_hash LIKE "
                  "'$argon2id$v=19$%'") == "3");
  CHECK(p.s.Query(p.db,
                  "SELECT count(*) FROM drillcal_auth.users u WHERE "
                  "position('engineer-pass' IN u::text) > 0") == "0");

  // Three wrong passwords lock for 30 s; the lock ends on the server's (here: the test's) clock.
  for (int i = 0; i < 2; ++i)
    CHECK(pc.SignIn("Otto Operator", "wrong-pass-x", Action::kSignRobotWrite).status ==
          SignInStatus::kWrongPassword);
  auto third = pc.SignIn("Otto Operator", "wrong-pass-x", Action::kSignRobotWrite);
  CHECK(third.status == SignInStatus::kWrongPassword);
  CHECK(third.locked_for_s == 30);
  CHECK(third.message ==
        "Wrong password for Otto Operator: locked for 30 s after 3 wrong "
        "passwords.");
  *p.now += 3;
  auto locked = pc.SignIn("Otto Operator", "operator-pass", Action::kSignRobotWrite);
  CHECK(locked.status == SignInStatus::kLocked);
  CHECK(locked.locked_for_s == 27);
  CHECK(locked.message == "Otto Operator is locked for 27 s more after 3 wrong passwords.");
  *p.now += 30;
  auto fourth = pc.SignIn("Otto Operator", "wrong-pass-x", Action::kSignRobotWrite);
  CHECK(fourth.status == SignInStatus::kWrongPassword);
  CHECK(fourth.locked_for_s == 60);  // doubled
  // An administrator's new password ends the lockout.
  REQUIRE(pc.SetPassword(kAdmin, "Otto Operator", "operator-pass-2").ok());
  CHECK(pc.SignIn("Otto Operator", "operator-pass-2", Action::kSignRobotWrite).ok());
}

TEST_CASE("two PCs share one count of wrong passwords also when they try at the same moment") {
  Plant p;
  PlantUsers pc1 = p.Pc();
  PlantUsers pc2 = p.Pc();
  CHECK(pc1.SignIn("Eva Engineer", "wrong-pass-1", Action::kResolve).status ==
        SignInStatus::kWrongPassword);
  CHECK(pc1.SignIn("Eva Engineer", "wrong-pass-2", Action::kResolve).status ==
        SignInStatus::kWrongPassword);
  auto third = pc2.SignIn("Eva Engineer", "wrong-pass-3", Action::kResolve);
  CHECK(third.status == SignInStatus::kWrongPassword);
  CHECK(third.locked_for_s == 30);  // PC 2's first try was the third wrong password
  CHECK(pc1.SignIn("Eva Engineer", "engineer-pass", Action::kResolve).status ==
        SignInStatus::kLocked);

  // Four wrong passwords from each PC at once: the row lock serialises them, so exactly three are
  // checked (the third starts the lock) and the other five are refused as locked.
  std::atomic<int> wrong{0}, refused_locked{0}, other{0};
  auto attack = [&](PlantUsers users) {
    for (int i = 0; i < 4; ++i) {
      const auto r = users.SignIn("Otto Operator", "wrong-pass-y", Action::kSignRobotWrite);
      if (r.status == SignInStatus::kWrongPassword) {
        ++wrong;
      } else if (r.status == SignInStatus::kLocked) {
        ++refused_locked;
      } else {
        ++other;
      }
    }
  };
  std::thread a(attack, p.Pc());
  std::thread b(attack, p.Pc());
  a.join();
  b.join();
  CHECK(other == 0);
  CHECK(wrong == 3);
  CHECK(refused_locked == 5);
  CHECK(p.Failed("Otto Operator") == "3");
}

TEST_CASE("plant user administration refuses a name twice in any case and the last administrator") {
  Plant p;
  PlantUsers pc = p.Pc();
  auto first = pc.AddFirstAdministrator("Second Admin", "second-admin-pass");
  REQUIRE_FALSE(first.ok());
  CHECK(first.error().code == ErrorCode::kRefused);
  CHECK_THAT(first.error().message, Catch::Contains("has users already"));

  auto twice = pc.AddUser(kAdmin, "EVA ENGINEER", Role::kOperator, "another-pass");
  REQUIRE_FALSE(twice.ok());
  CHECK(twice.error().code == ErrorCode::kRefused);
  CHECK(twice.error().message == "There is a user 'Eva Engineer' already.");
  // The database refuses it too, whoever writes (the unique index on lower(name)).
  CHECK_FALSE(p.s.Sql(p.db,
                      "INSERT INTO drillcal_auth.users (name, role, password_hash) VALUES ('eva "
                      "engineer', 'operator', '$argon2id$x')")
                  .empty());

  auto by_engineer =
      pc.AddUser({"Eva Engineer", "engineer-pass"}, "New One", Role::kOperator, "new-one-pass");
  REQUIRE_FALSE(by_engineer.ok());
  CHECK(by_engineer.error().code == ErrorCode::kRefused);
  CHECK_THAT(by_engineer.error().message, Catch::Contains("only an administrator"));
  auto wrong_admin = pc.RemoveUser({kAdmin.name, "not-the-password"}, "Otto Operator");
  REQUIRE_FALSE(wrong_admin.ok());
  CHECK(wrong_admin.error().code == ErrorCode::kRefused);

  auto last = pc.RemoveUser(kAdmin, "Ada Admin");
  REQUIRE_FALSE(last.ok());
  CHECK(last.error().code == ErrorCode::kRefused);
  CHECK(last.error().message == "'Ada Admin' is the last administrator: add another one first.");
  REQUIRE(pc.AddUser(kAdmin, "Bert Admin", Role::kAdministrator, "bert-admin-pass").ok());
  REQUIRE(pc.RemoveUser({"Bert Admin", "bert-admin-pass"}, "Ada Admin").ok());
  CHECK(pc.RemoveUser({"Bert Admin", "bert-admin-pass"}, "Bert Admin").error().code ==
        ErrorCode::kRefused);
  CHECK(pc.RemoveUser({"Bert Admin", "bert-admin-pass"}, "Nobody").error().code ==
        ErrorCode::kNotFound);
  REQUIRE(pc.RemoveUser({"Bert Admin", "bert-admin-pass"}, "Otto Operator").ok());
  auto list = pc.List();
  REQUIRE(list.ok());
  CHECK(list->size() == 2);
  CHECK(pc.AddUser({"Bert Admin", "bert-admin-pass"}, "Short", Role::kOperator, "short")
            .error()
            .code == ErrorCode::kInvalidArgument);
  CHECK(pc.AddUser({"Bert Admin", "bert-admin-pass"}, " Blank", Role::kOperator, "long-enough")
            .error()
            .code == ErrorCode::kInvalidArgument);
  // The file store's words, and refused before the administrator's password is looked at.
  CHECK(pc.AddUser({"Bert Admin", "wrong-pass"}, "Blank ", Role::kOperator, "short")
            .error()
            .message == "A user's name may not begin or end with a blank.");
  CHECK(
      pc.AddUser({"Bert Admin", "wrong-pass"}, "Short", Role::kOperator, "short").error().message ==
      "A password needs at least 8 characters.");
  CHECK(p.Failed("Bert Admin") == "0");
}

TEST_CASE("the reviewers' role cannot read the password hashes and a writer's login signs in") {
  Plant p;
  const std::string reviewer = p.db + "_rita";
  const std::string writer = p.db + "_cell3";
  REQUIRE(p.s.Sql(p.db, "CREATE ROLE " + reviewer + " LOGIN IN ROLE drillcal_reviewer").empty());
  REQUIRE(p.s.Sql(p.db, "CREATE ROLE " + writer + " LOGIN IN ROLE drillcal_writer").empty());
  auto check_reviewer = [&] {
    auto c = PgConnection::Connect(p.s.Uri(p.db, reviewer));
    REQUIRE(c.ok());
    CHECK((*c)->Exec("SELECT count(*) FROM drillcal.schema_version").ok());  // reads the library
    for (const char* sql : {"SELECT password_hash FROM drillcal_auth.users",
                            "SELECT count(*) FROM drillcal_auth.users"}) {
      INFO(sql);
      auto r = (*c)->Exec(sql);
      REQUIRE_FALSE(r.ok());
      CHECK(r.error().code == ErrorCode::kRefused);
      CHECK_THAT(r.error().message, Catch::Contains("permission denied"));
    }
  };
  check_reviewer();
  // `library migrate` again (the grants on every table of schema drillcal) changes nothing.
  {
    auto c = PgConnection::Connect(p.uri);
    REQUIRE(c.ok());
    REQUIRE(GrantRoles(**c).ok());
  }
  check_reviewer();
  auto as_reviewer =
      p.Pc(p.s.Uri(p.db, reviewer)).SignIn("Eva Engineer", "engineer-pass", Action::kAcceptResult);
  CHECK_FALSE(as_reviewer.ok());
  CHECK_THAT(as_reviewer.message,
             Catch::StartsWith("plant user database: ") && Catch::Contains("no privilege"));

  PlantUsers cell = p.Pc(p.s.Uri(p.db, writer));
  CHECK(cell.SignIn("Eva Engineer", "engineer-pass", Action::kAcceptResult).ok());
  CHECK(cell.SignIn("Eva Engineer", "wrong-password", Action::kAcceptResult).status ==
        SignInStatus::kWrongPassword);
  CHECK(p.Failed("Eva Engineer") == "1");
}

TEST_CASE("a stopped plant user database refuses every sign-in by name and never hangs") {
  const int port = test::FreePort();
  PlantUsers nowhere("postgresql://u@127.0.0.1:" + std::to_string(port) + "/x?connect_timeout=3");
  auto r = nowhere.SignIn("Eva Engineer", "engineer-pass", Action::kAcceptResult);
  CHECK(r.status == SignInStatus::kStoreUnreachable);
  CHECK_THAT(r.message, Catch::StartsWith("plant user database at 127.0.0.1:" +
                                          std::to_string(port) + " unreachable: ") &&
                            Catch::EndsWith("; nobody can sign in until it answers."));
  CHECK(nowhere.List().error().code == ErrorCode::kTimeout);
  CHECK(nowhere.AddFirstAdministrator("Ada Admin", "admin-password-1").error().code ==
        ErrorCode::kTimeout);

  Plant p;
  PlantUsers pc = p.Pc();
  p.s.Stop();
  auto down = pc.SignIn("Eva Engineer", "engineer-pass", Action::kAcceptResult);
  auto admin = pc.AddUser(kAdmin, "New One", Role::kOperator, "new-one-pass");
  REQUIRE(p.s.Start().empty());
  CHECK(down.status == SignInStatus::kStoreUnreachable);
  CHECK_THAT(down.message, Catch::Contains(" unreachable: ") &&
                               Catch::Contains("nobody can sign in until it answers"));
  CHECK_FALSE(admin.ok());
  CHECK(admin.error().code == ErrorCode::kTimeout);
  // Back up: the same PC signs in again; nothing was counted while it was down.
  CHECK(pc.SignIn("Eva Engineer", "engineer-pass", Action::kAcceptResult).ok());

  // A bad URI is bad input, not a fallback to the PC's file.
  PlantUsers bad("postgresql://[::1");
  auto b = bad.SignIn("Eva Engineer", "engineer-pass", Action::kAcceptResult);
  CHECK(b.status == SignInStatus::kStoreDamaged);
  CHECK_THAT(b.message, Catch::Contains("bad database URI"));
  // The settings' choice: a plant URI gives the plant's users, none the PC's file.
  CHECK_THAT(OpenUserDirectory(p.uri, "/tmp/x.json")->Where(),
             Catch::StartsWith("plant user database at "));
  CHECK(OpenUserDirectory("", "/tmp/x.json")->Where() == "/tmp/x.json");
}

TEST_CASE("migration 3 adds the users to a version 2 library and keeps its sessions") {
  PgTestServer& s = test::Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir;
  test::MakeSession(dir.File("s.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  auto doc = ReadSessionDocument(dir.File("s.drillcal"));
  REQUIRE(doc.ok());
  auto c = PgConnection::Connect(s.Uri(db));
  REQUIRE(c.ok());
  // A version 2 library with a session, as an older drillcal left it. Migration 3 only adds a
  // schema of its own beside the library's, so a published library without it and without its
  // version row is exactly what version 2 wrote.
  REQUIRE(ApplyMigrations(**c).ok());
  REQUIRE(PublishSession(**c, *doc, "pc").ok());
  REQUIRE(s.Sql(db,
                "DROP SCHEMA drillcal_auth CASCADE; DELETE FROM drillcal.schema_version WHERE "
                "version = 3")
              .empty());
  auto v2 = StoredPlantSchemaVersion(**c);
  REQUIRE(v2.ok());
  REQUIRE(*v2 == 2);

  PlantUsers users(s.Uri(db));
  auto before = users.SignIn("Ada Admin", "admin-password-1", Action::kManageUsers);
  CHECK(before.status == SignInStatus::kNoUsers);
  CHECK_THAT(before.message, Catch::Contains("no users table yet (schema version 2)") &&
                                 Catch::Contains("library migrate"));

  auto m = ApplyMigrations(**c);
  REQUIRE(m.ok());
  CHECK(m->from_version == 2);
  CHECK(m->to_version == 3);
  CHECK(s.Query(db, "SELECT count(*) FROM drillcal.sessions") == "1");
  CHECK(s.Query(db, "SELECT content_hash FROM drillcal.sessions") == doc->content_hash);
  auto again = PublishSession(**c, *doc, "pc");
  REQUIRE(again.ok());
  CHECK(*again == PublishOutcome::kUnchanged);
  REQUIRE(users.AddFirstAdministrator("Ada Admin", "admin-password-1").ok());
  CHECK(users.SignIn("Ada Admin", "admin-password-1", Action::kManageUsers).ok());
}

}  // namespace
}  // namespace drillcal::plant
