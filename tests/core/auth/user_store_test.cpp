// The user store of core/auth: argon2id hashes, sign-in with roles, the persisted lockout (an
// injected clock, no sleeps), a damaged file, user administration.
#include "core/auth/user_store.h"

#include "core/auth/password_hash.h"
#include "core/auth/roles.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>

namespace drillcal::auth {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary folder, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() /
           ("drillcal_auth_" + std::to_string(rd()) + "_" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string File(const char* name) const { return (path / name).string(); }
};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteAll(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// A store with administrator "Ada Admin", engineer "Eva Engineer" and operator "Otto Operator",
// on a clock the test moves by hand.
struct Fixture {
  TempDir dir;
  std::shared_ptr<std::int64_t> now = std::make_shared<std::int64_t>(1'700'000'000);
  std::string path = dir.File("users.json");
  UserStore store{path, [t = now] { return *t; }};
  const Credentials admin{"Ada Admin", "admin-password-1"};
  Fixture() {
    REQUIRE(store.AddFirstAdministrator(admin.name, admin.password).ok());
    REQUIRE(store.AddUser(admin, "Eva Engineer", Role::kEngineer, "engineer-pass").ok());
    REQUIRE(store.AddUser(admin, "Otto Operator", Role::kOperator, "operator-pass").ok());
  }
};

}  // namespace

TEST_CASE("an argon2id hash never equals the password and verifies only it") {
  auto h1 = HashPassword("correct horse");
  auto h2 = HashPassword("correct horse");
  REQUIRE(h1.ok());
  REQUIRE(h2.ok());
  CHECK(*h1 != "correct horse");
  CHECK(h1->find("correct horse") == std::string::npos);
  CHECK(h1->rfind("$argon2id$", 0) == 0);
  CHECK(*h1 != *h2);  // salted
  CHECK(VerifyPassword(*h1, "correct horse"));
  CHECK(VerifyPassword(*h2, "correct horse"));
  CHECK_FALSE(VerifyPassword(*h1, "correct hors"));
  CHECK_FALSE(VerifyPassword(*h1, ""));
  CHECK_FALSE(VerifyPassword("not a hash", "correct horse"));
  CHECK_FALSE(VerifyPassword("$argon2id$garbage", "correct horse"));
}

TEST_CASE("the role rules: engineers override, anybody signs a write, admins manage") {
  for (Action a :
       {Action::kAcceptResult, Action::kOverrideHeadCheck, Action::kOverridePlausibilityGate,
        Action::kResolve, Action::kChangeTolerances}) {
    CHECK(RequiredRole(a) == Role::kEngineer);
    CHECK_FALSE(Allows(Role::kOperator, a));
    CHECK(Allows(Role::kEngineer, a));
    CHECK(Allows(Role::kAdministrator, a));
  }
  CHECK(Allows(Role::kOperator, Action::kSignRobotWrite));
  CHECK_FALSE(Allows(Role::kEngineer, Action::kManageUsers));
  CHECK(Allows(Role::kAdministrator, Action::kManageUsers));
  CHECK(ParseRole("engineer") == Role::kEngineer);
  CHECK_FALSE(ParseRole("Engineer").has_value());
  CHECK(AuditName({"Eva Engineer", Role::kEngineer}) == "Eva Engineer (engineer)");
}

TEST_CASE("the store holds hashes only and signs in by role") {
  Fixture f;
  const std::string text = ReadAll(f.path);
  CHECK(text.find("engineer-pass") == std::string::npos);
  CHECK(text.find("operator-pass") == std::string::npos);
  CHECK(text.find("admin-password-1") == std::string::npos);
  CHECK(text.find("$argon2id$") != std::string::npos);
  CHECK((fs::status(f.path).permissions() & fs::perms::others_read) == fs::perms::none);

  SignInResult ok = f.store.SignIn("Eva Engineer", "engineer-pass", Action::kAcceptResult);
  REQUIRE(ok.ok());
  CHECK(ok.user->name == "Eva Engineer");
  CHECK(ok.user->role == Role::kEngineer);

  SignInResult low = f.store.SignIn("Otto Operator", "operator-pass", Action::kAcceptResult);
  CHECK(low.status == SignInStatus::kRoleTooLow);
  CHECK(low.message ==
        "Otto Operator is an operator: only an engineer or an administrator may accept a result "
        "that is not green.");
  CHECK(f.store.SignIn("Otto Operator", "operator-pass", Action::kSignRobotWrite).ok());

  SignInResult unknown = f.store.SignIn("Mallory", "whatever1", Action::kSignRobotWrite);
  CHECK(unknown.status == SignInStatus::kUnknownUser);
  CHECK(unknown.message.find("no user 'Mallory'") != std::string::npos);

  SignInResult wrong = f.store.SignIn("Eva Engineer", "engineer-pas", Action::kAcceptResult);
  CHECK(wrong.status == SignInStatus::kWrongPassword);
  CHECK(wrong.message.find("engineer-pas") == std::string::npos);  // never the password

  auto list = f.store.List();
  REQUIRE(list.ok());
  REQUIRE(list->size() == 3);
  CHECK((*list)[0].role == Role::kAdministrator);
  CHECK((*list)[1].failed_attempts == 1);
}

TEST_CASE("three wrong passwords lock a user, longer each time, across a restart") {
  Fixture f;
  auto sign = [&](const char* pw) { return f.store.SignIn("Eva Engineer", pw, Action::kResolve); };
  CHECK(sign("wrong-1").status == SignInStatus::kWrongPassword);
  CHECK(sign("wrong-2").status == SignInStatus::kWrongPassword);
  SignInResult third = sign("wrong-3");
  CHECK(third.status == SignInStatus::kWrongPassword);
  CHECK(third.locked_for_s == 30);
  CHECK(third.message.find("locked for 30 s") != std::string::npos);

  // Locked: even the right password is refused, without counting.
  *f.now += 10;
  SignInResult locked = sign("engineer-pass");
  CHECK(locked.status == SignInStatus::kLocked);
  CHECK(locked.locked_for_s == 20);
  CHECK(locked.message == "Eva Engineer is locked for 20 s more after 3 wrong passwords.");

  // A restart (a new store object on the same file) keeps the lockout.
  UserStore again(f.path, [t = f.now] { return *t; });
  CHECK(again.SignIn("Eva Engineer", "engineer-pass", Action::kResolve).status ==
        SignInStatus::kLocked);

  // After the lock another wrong password locks for twice as long.
  *f.now += 20;
  SignInResult fourth = again.SignIn("Eva Engineer", "wrong-4", Action::kResolve);
  CHECK(fourth.status == SignInStatus::kWrongPassword);
  CHECK(fourth.locked_for_s == 60);
  *f.now += 59;
  CHECK(sign("engineer-pass").status == SignInStatus::kLocked);
  *f.now += 1;
  // The right password after the lock: signed in, the count starts again.
  CHECK(sign("engineer-pass").ok());
  CHECK(sign("wrong-5").locked_for_s == 0);
  // Other users are not affected by Eva's lockout.
  CHECK(f.store.SignIn("Otto Operator", "operator-pass", Action::kSignRobotWrite).ok());
}

TEST_CASE("no users file or a damaged one lets nobody sign in") {
  TempDir dir;
  const std::string path = dir.File("users.json");
  UserStore store(path, [] { return std::int64_t{1'700'000'000}; });
  SignInResult none = store.SignIn("Ada Admin", "admin-password-1", Action::kSignRobotWrite);
  CHECK(none.status == SignInStatus::kNoUsers);
  CHECK(none.message.find("drillcal-cli users add --role administrator NAME") != std::string::npos);
  CHECK(store.List().error().code == ErrorCode::kNotFound);
  CHECK_FALSE(fs::exists(path));  // a refusal creates no store

  REQUIRE(store.AddFirstAdministrator("Ada Admin", "admin-password-1").ok());
  const std::string good = ReadAll(path);
  struct Damage {
    const char* what;
    std::string text;
    const char* says;
  };
  std::string wrong_hash = good;
  wrong_hash.replace(wrong_hash.find("$argon2id$"), 10, "$argon2i$");
  std::string wrong_role = good;
  wrong_role.replace(wrong_role.find("\"administrator\""), 15, "\"boss\"");
  const Damage damages[] = {
      {"cut short", good.substr(0, good.size() / 2), "not JSON"},
      {"empty", "", "not JSON"},
      {"not a users file", R"({"format": "drillcal-session", "version": 1, "users": []})",
       "'format' is 'drillcal-session'"},
      {"a newer version", R"({"format": "drillcal-users", "version": 2, "users": []})",
       "version 2"},
      {"a plain text password", wrong_hash, "not argon2id"},
      {"an unknown role", wrong_role, "unknown role 'boss'"},
      {"an unknown key", R"({"format": "drillcal-users", "version": 1, "users": [], "x": 1})",
       "unknown key 'x'"},
  };
  for (const Damage& d : damages) {
    INFO(d.what);
    WriteAll(path, d.text);
    SignInResult r = store.SignIn("Ada Admin", "admin-password-1", Action::kSignRobotWrite);
    CHECK(r.status == SignInStatus::kStoreDamaged);
    INFO(r.message);
    CHECK(r.message.find("is damaged") != std::string::npos);
    CHECK(r.message.find(d.says) != std::string::npos);
    CHECK(r.message.find("nobody can sign in") != std::string::npos);
    CHECK(store.List().error().code == ErrorCode::kCorrupt);
    // Nor can anyone take it over as a "first administrator".
    CHECK_FALSE(store.AddFirstAdministrator("Mallory", "mallory-pass").ok());
  }
}

TEST_CASE("only an administrator adds, removes users and sets passwords") {
  Fixture f;
  const Credentials eva{"Eva Engineer", "engineer-pass"};
  // The first administrator exists: no second bootstrap.
  Status again = f.store.AddFirstAdministrator("Mallory", "mallory-pass");
  CHECK(again.error().code == ErrorCode::kRefused);
  // An engineer may not add users.
  Status by_eva = f.store.AddUser(eva, "Mallory", Role::kAdministrator, "mallory-pass");
  CHECK(by_eva.error().code == ErrorCode::kRefused);
  CHECK(by_eva.error().message.find("only an administrator") != std::string::npos);
  // A wrong administrator password is refused (and counts).
  Status wrong =
      f.store.AddUser({"Ada Admin", "nope-nope"}, "Mallory", Role::kOperator, "x-x-x-x-x");
  CHECK(wrong.error().code == ErrorCode::kRefused);
  // Bad names and passwords.
  CHECK(f.store.AddUser(f.admin, "", Role::kOperator, "long-enough").error().code ==
        ErrorCode::kInvalidArgument);
  CHECK(f.store.AddUser(f.admin, "Ulf", Role::kOperator, "short").error().message ==
        "A password needs at least 8 characters.");
  CHECK(f.store.AddUser(f.admin, "eva engineer", Role::kOperator, "long-enough").error().code ==
        ErrorCode::kRefused);  // the same name in other case
  // The administrator sets Eva's password: the old one no longer works.
  REQUIRE(f.store.SetPassword(f.admin, "Eva Engineer", "new-engineer-pass").ok());
  CHECK(f.store.SignIn("Eva Engineer", "engineer-pass", Action::kResolve).status ==
        SignInStatus::kWrongPassword);
  CHECK(f.store.SignIn("Eva Engineer", "new-engineer-pass", Action::kResolve).ok());
  // The last administrator cannot be removed; an engineer can be.
  CHECK(f.store.RemoveUser(f.admin, "Ada Admin").error().code == ErrorCode::kRefused);
  REQUIRE(f.store.RemoveUser(f.admin, "Eva Engineer").ok());
  CHECK(f.store.SignIn("Eva Engineer", "new-engineer-pass", Action::kResolve).status ==
        SignInStatus::kUnknownUser);
  CHECK(f.store.RemoveUser(f.admin, "Eva Engineer").error().code == ErrorCode::kNotFound);
}

TEST_CASE("a new user's name and password are checked by one rule, the name first") {
  CHECK(NewUserProblem("Ulf User", "long-enough").ok());
  const Status both = NewUserProblem("", "short");
  CHECK(both.error().code == ErrorCode::kInvalidArgument);
  CHECK(both.error().message == "A user's name may not be empty.");
  CHECK(NewUserProblem(" Ulf", "long-enough").error().message ==
        "A user's name may not begin or end with a blank.");
  CHECK(NewUserProblem("Ulf\tUser", "long-enough").error().message ==
        "A user's name may not contain control characters.");
  CHECK(NewUserProblem(std::string(65, 'u'), "long-enough").error().message ==
        "A user's name may have at most 64 characters.");
  const Status password = NewUserProblem("Ulf", "short");
  CHECK(password.error().code == ErrorCode::kInvalidArgument);
  CHECK(password.error().message == "A password needs at least 8 characters.");
  CHECK(NewUserProblem("Ulf", "long\nenough").error().message ==
        "A password may not contain control characters.");

  // The file store answers with it: a bad first administrator writes no file, and a bad new user
  // is refused before the administrator's password is looked at (a wrong one is not counted).
  TempDir dir;
  UserStore empty(dir.File("users.json"));
  CHECK(empty.AddFirstAdministrator("Ulf ", "long-enough").error().message ==
        "A user's name may not begin or end with a blank.");
  CHECK_FALSE(fs::exists(dir.File("users.json")));
  Fixture f;
  CHECK(f.store.AddUser({"Ada Admin", "nope-nope"}, "Ulf", Role::kOperator, "short")
            .error()
            .message == "A password needs at least 8 characters.");
  auto list = f.store.List();
  REQUIRE(list.ok());
  REQUIRE_FALSE(list->empty());
  CHECK(list->front().name == "Ada Admin");
  CHECK(list->front().failed_attempts == 0);
}

}  // namespace drillcal::auth
