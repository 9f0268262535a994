// drillcal-cli users ... --db URI as a process against a real PostgreSQL 15 server (docs/ROLES.md,
// docs/PLANT_LIBRARY.md "Users"): the first administrator of the plant, changes by an
// administrator, a name twice in another case, and an unreachable server (exit 3, named).
#include "core/plant/pg_connection.h"
#include "core/plant/plant_schema.h"
#include "tests/app/run_process.h"
#include "tests/core/plant/pg_test_server.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace {

using drillcal::testing::ProcessResult;
using drillcal::testing::RunProgramWithInput;

ProcessResult Users(const std::vector<std::string>& args, const std::string& uri,
                    const std::string& input = "") {
  std::vector<std::string> a = {"users"};
  a.insert(a.end(), args.begin(), args.end());
  a.push_back("--db");
  a.push_back(uri);
  return RunProgramWithInput("drillcal-cli", a, input);
}

}  // namespace

TEST_CASE(
    "drillcal-cli users --db: the plant's first administrator and changes by an "
    "administrator") {
  auto& s = drillcal::plant::test::PgTestServer::Shared();
  INFO(s.error());
  REQUIRE(s.ok());
  const std::string db = s.NewDatabase();
  REQUIRE_FALSE(db.empty());
  const std::string uri = s.Uri(db);
  // Before the owner's migrate: refused, and the message says what to run.
  ProcessResult early = Users({"add", "Ada Admin", "--role", "administrator"}, uri, "admin-pw-1\n");
  CHECK(early.exit_code == 2);
  CHECK(early.err.find("library migrate") != std::string::npos);
  {
    auto c = drillcal::plant::PgConnection::Connect(uri);
    REQUIRE(c.ok());
    REQUIRE(drillcal::plant::ApplyMigrations(**c).ok());
  }
  CHECK(Users({"add", "Eva Engineer", "--role", "engineer"}, uri, "engineer-pw-1\n").exit_code ==
        2);  // the first must be an administrator
  ProcessResult first = Users({"add", "Ada Admin", "--role", "administrator"}, uri, "admin-pw-1\n");
  INFO(first.err);
  REQUIRE(first.exit_code == 0);
  CHECK(first.out.find("plant user database at 127.0.0.1:") != std::string::npos);
  ProcessResult eva = Users({"add", "Eva Engineer", "--role", "engineer", "--admin", "Ada Admin"},
                            uri, "admin-pw-1\nengineer-pw-1\n");
  INFO(eva.err);
  CHECK(eva.exit_code == 0);
  ProcessResult twice = Users({"add", "EVA ENGINEER", "--role", "operator", "--admin", "Ada Admin"},
                              uri, "admin-pw-1\nother-pw-12\n");
  CHECK(twice.exit_code == 1);
  CHECK(twice.err.find("There is a user 'Eva Engineer' already.") != std::string::npos);
  ProcessResult last = Users({"remove", "Ada Admin", "--admin", "Ada Admin"}, uri, "admin-pw-1\n");
  CHECK(last.exit_code == 1);
  CHECK(last.err.find("last administrator") != std::string::npos);
  ProcessResult list = Users({"list", "--json"}, uri);
  REQUIRE(list.exit_code == 0);
  CHECK(list.out.find("\"users_database\"") != std::string::npos);
  CHECK(list.out.find("Eva Engineer") != std::string::npos);
  for (const ProcessResult* r : {&early, &first, &eva, &twice, &last, &list}) {
    CHECK(r->out.find("admin-pw-1") == std::string::npos);
    CHECK(r->err.find("admin-pw-1") == std::string::npos);
  }
  CHECK(s.Query(db, "SELECT count(*) FROM drillcal_auth.users") == "2");

  // The plant's engineer signs an export's override with --users-db (docs/ROLES.md): a wrong
  // password counts on the server, the right one names the verified user in the export.
  auto override_by = [&](const std::string& password) {
    return RunProgramWithInput(
        "drillcal-cli",
        {"export", "--format", "kuka", "--frame", "0,0,0,2.5,0,0", "--override",
         "fixture rotated on purpose", "--engineer", "Eva Engineer", "--users-db", uri},
        password);
  };
  ProcessResult wrong = override_by("not-the-password\n");
  CHECK(wrong.exit_code == 1);
  CHECK(wrong.out.empty());
  CHECK(wrong.err.find("Wrong password for Eva Engineer") != std::string::npos);
  CHECK(
      s.Query(db, "SELECT failed_attempts FROM drillcal_auth.users WHERE name = 'Eva Engineer'") ==
      "1");
  ProcessResult signed_export = override_by("engineer-pw-1\n");
  INFO(signed_export.err);
  CHECK(signed_export.exit_code == 0);
  CHECK(signed_export.out.find("plausibility override for export kuka by Eva Engineer "
                               "(engineer): fixture rotated on purpose") != std::string::npos);
  CHECK(signed_export.err.find("engineer-pw-1") == std::string::npos);
  std::vector<std::string> both_stores = {
      "export",     "--format",     "kuka",       "--frame", "0,0,0,2.5,0,0", "--override", "x",
      "--engineer", "Eva Engineer", "--users-db", uri,       "--users",       "/tmp/x.json"};
  CHECK(RunProgramWithInput("drillcal-cli", both_stores, "engineer-pw-1\n").exit_code == 2);

  // Both stores at once is bad input; an unreachable server is a device error naming it.
  std::vector<std::string> both = {"users", "list", "--db", uri, "--users", "/tmp/x.json"};
  CHECK(RunProgramWithInput("drillcal-cli", both, "").exit_code == 2);
  const std::string nowhere =
      "postgresql://u@127.0.0.1:" + std::to_string(drillcal::plant::test::FreePort()) + "/x";
  ProcessResult down = Users({"list"}, nowhere);
  CHECK(down.exit_code == 3);
  CHECK(down.err.find("plant user database at 127.0.0.1:") != std::string::npos);
  CHECK(down.err.find("nobody can sign in until it answers") != std::string::npos);
}
