// drillcal-cli users add|list|passwd|remove as a process (docs/ROLES.md): the first administrator
// of a new store, every further change by an administrator whose password is read from stdin,
// passwords never on the command line or in any output, a damaged file refused with its name.
#include "core/auth/user_store.h"
#include "tests/app/run_process.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using drillcal::testing::ProcessResult;
using drillcal::testing::ReadAll;
using drillcal::testing::RunProgramWithInput;

struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() /
           ("drillcal_cli_users_" + std::to_string(rd()) + "_" + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

ProcessResult Users(const std::vector<std::string>& args, const std::string& file,
                    const std::string& input = "") {
  std::vector<std::string> a = {"users"};
  a.insert(a.end(), args.begin(), args.end());
  a.push_back("--users");
  a.push_back(file);
  return RunProgramWithInput("drillcal-cli", a, input);
}

}  // namespace

TEST_CASE("drillcal-cli users: the first administrator, changes only by an administrator") {
  TempDir dir;
  const std::string file = (dir.path / "users.json").string();
  // No store: nobody, and the message says how to begin.
  ProcessResult none = Users({"list"}, file);
  CHECK(none.exit_code == 2);
  CHECK(none.err.find("users add --role administrator NAME") != std::string::npos);
  // The first user must be an administrator.
  CHECK(Users({"add", "Eva Engineer", "--role", "engineer"}, file, "engineer-pw-1\n").exit_code ==
        2);
  ProcessResult first =
      Users({"add", "Ada Admin", "--role", "administrator"}, file, "admin-pw-1\n");
  INFO(first.err);
  REQUIRE(first.exit_code == 0);
  CHECK(first.out.find("added Ada Admin (administrator)") != std::string::npos);
  // A second "first administrator" is refused: changes need --admin and its password.
  CHECK(Users({"add", "Mallory", "--role", "administrator"}, file, "mallory-pw-1\n").exit_code ==
        2);
  ProcessResult wrong = Users({"add", "Mallory", "--role", "administrator", "--admin", "Ada Admin"},
                              file, "not-the-password\nmallory-pw-1\n");
  CHECK(wrong.exit_code == 1);
  CHECK(wrong.err.find("Wrong password for Ada Admin") != std::string::npos);
  ProcessResult eva = Users({"add", "Eva Engineer", "--role", "engineer", "--admin", "Ada Admin"},
                            file, "admin-pw-1\nengineer-pw-1\n");
  REQUIRE(eva.exit_code == 0);
  // An engineer is no administrator.
  ProcessResult by_eva = Users({"add", "Otto", "--role", "operator", "--admin", "Eva Engineer"},
                               file, "engineer-pw-1\noperator-pw-1\n");
  CHECK(by_eva.exit_code == 1);
  CHECK(by_eva.err.find("only an administrator may manage users") != std::string::npos);
  CHECK(Users({"add", "Otto", "--role", "boss", "--admin", "Ada Admin"}, file, "admin-pw-1\n")
            .exit_code == 2);
  // The list: names, roles, the wrong passwords; never a hash or a password.
  ProcessResult list = Users({"list"}, file);
  REQUIRE(list.exit_code == 0);
  CHECK(list.out.find("Eva Engineer") != std::string::npos);
  CHECK(list.out.find("engineer") != std::string::npos);
  const std::string text = ReadAll(file);
  for (const ProcessResult* r : {&first, &wrong, &eva, &by_eva, &list}) {
    for (const char* secret : {"admin-pw-1", "engineer-pw-1", "mallory-pw-1", "argon2id"}) {
      CHECK(r->out.find(secret) == std::string::npos);
      CHECK(r->err.find(secret) == std::string::npos);
    }
  }
  CHECK(text.find("engineer-pw-1") == std::string::npos);
  CHECK(text.find("$argon2id$") != std::string::npos);
  // passwd by the administrator; then Eva signs in with the new password only.
  REQUIRE(
      Users({"passwd", "Eva Engineer", "--admin", "Ada Admin"}, file, "admin-pw-1\nengineer-pw-2\n")
          .exit_code == 0);
  drillcal::auth::UserStore store(file);
  CHECK(store.SignIn("Eva Engineer", "engineer-pw-2", drillcal::auth::Action::kResolve).ok());
  CHECK_FALSE(store.SignIn("Eva Engineer", "engineer-pw-1", drillcal::auth::Action::kResolve).ok());
  // remove: never the last administrator.
  CHECK(Users({"remove", "Ada Admin", "--admin", "Ada Admin"}, file, "admin-pw-1\n").exit_code ==
        1);
  CHECK(Users({"remove", "Eva Engineer", "--admin", "Ada Admin"}, file, "admin-pw-1\n").exit_code ==
        0);
  // A damaged file: its name and the problem, exit 2, nobody signs in.
  std::ofstream(file, std::ios::trunc) << "{\"format\": \"drillcal-users\", ";
  ProcessResult damaged = Users({"list"}, file);
  CHECK(damaged.exit_code == 2);
  CHECK(damaged.err.find(file + " is damaged") != std::string::npos);
  CHECK(Users({"add", "Mallory", "--role", "administrator"}, file, "mallory-pw-1\n").exit_code ==
        2);
}
