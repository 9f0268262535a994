// drillcal-cli library end to end against a real PostgreSQL 15 server in a temporary folder
// (tests/core/plant/pg_test_server.h): publish, publish again, list, trend, the queue while the
// server is stopped, and clear messages and exit codes for bad input.

#include "core/codec/json_codec.h"
#include "core/geometry/pose.h"
#include "core/plant/publish_queue.h"
#include "core/session/session_reader.h"
#include "tests/app/run_process.h"
#include "tests/core/plant/pg_test_server.h"
#include "tests/core/plant/plant_test_sessions.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace drillcal {
namespace {

using plant::test::PgTestServer;
using testing::RunProgram;

using plant::test::Server;

testing::ProcessResult Cli(const std::vector<std::string>& args) {
  auto r = RunProgram("drillcal-cli", args);
  UNSCOPED_INFO("drillcal-cli exit " << r.exit_code << "\nstdout:\n"
                                     << r.out << "stderr:\n"
                                     << r.err);
  return r;
}

TEST_CASE("publish and publish again and list and trend through the command line") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  const std::string uri = s.Uri(db);
  plant::test::TempFolder dir;
  plant::test::MakeSession(dir.File("1.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  plant::test::MakeSession(dir.File("2.drillcal"), "Cell 3", "WING-1", "2026-03-02T08:00:00.000Z");
  plant::test::MakeSession(dir.File("3.drillcal"), "Cell 7", "FLAP-2", "2026-03-03T08:00:00.000Z");

  auto first = Cli({"library", "publish", "--folder", dir.path(), "--db", uri});
  CHECK(first.exit_code == 0);
  CHECK_THAT(first.out,
             Catch::Contains("3 sessions published (3 new, 0 replaced, 0 unchanged), 0 sessions "
                             "queued"));
  auto again = Cli({"library", "publish", dir.File("1.drillcal"), "--db", uri, "--json"});
  CHECK(again.exit_code == 0);
  auto aj = nlohmann::json::parse(again.out);
  CHECK(aj["unchanged"] == 1);
  CHECK(aj["inserted"] == 0);
  CHECK(s.Query(db, "SELECT count(*) FROM drillcal.sessions") == "3");

  auto list = Cli({"library", "list", "--db", uri, "--cell", "cell 3", "--json"});
  REQUIRE(list.exit_code == 0);
  auto lj = nlohmann::json::parse(list.out);
  REQUIRE(lj.size() == 2);
  CHECK(lj[0]["started_utc"] == "2026-03-02T08:00:00.000Z");
  CHECK(lj[1]["started_utc"] == "2026-03-01T08:00:00.000Z");
  // The one setting from the environment when --db is not given.
  ::setenv("DRILLCAL_PLANT_DB", uri.c_str(), 1);
  auto env = Cli({"library", "list", "--json"});
  ::unsetenv("DRILLCAL_PLANT_DB");
  CHECK(env.exit_code == 0);
  CHECK(nlohmann::json::parse(env.out).size() == 3);
  auto since = Cli({"library", "list", "--db", uri, "--since", "2026-03-02"});
  CHECK(since.exit_code == 0);
  CHECK_THAT(since.out, Catch::Contains("Cell 7") && Catch::Contains("2 sessions"));

  auto trend = Cli({"library", "trend", "--db", uri, "--cell", "Cell 3", "--json"});
  REQUIRE(trend.exit_code == 0);
  auto tj = nlohmann::json::parse(trend.out);
  REQUIRE(tj.size() == 2);
  for (size_t i = 0; i < 2; ++i) {
    const XyzAbc want =
        plant::test::NewestFrame(dir.File(std::to_string(i + 1) + ".drillcal")).frame;
    const auto& f = tj[i]["actual_from_nominal"];
    CHECK(f["x_mm"].get<double>() == Approx(want.x).margin(1e-12));
    CHECK(f["y_mm"].get<double>() == Approx(want.y).margin(1e-12));
    CHECK(f["z_mm"].get<double>() == Approx(want.z).margin(1e-12));
    CHECK(f["a_deg"].get<double>() == Approx(want.a).margin(1e-12));
    CHECK(f["b_deg"].get<double>() == Approx(want.b).margin(1e-12));
    CHECK(f["c_deg"].get<double>() == Approx(want.c).margin(1e-12));
    CHECK(tj[i]["sigma"]["tx_mm"].get<double>() > 0);
  }
  // The text is the review's table: mm to 4 decimals, degrees to 6.
  auto text = Cli({"library", "trend", "--db", uri, "--cell", "Cell 3"});
  REQUIRE(text.exit_code == 0);
  char x[32];
  std::snprintf(x, sizeof x, "%.4f", tj[0]["actual_from_nominal"]["x_mm"].get<double>());
  CHECK_THAT(text.out, Catch::Contains(x) && Catch::Contains("2 sessions of Cell 3"));
}

TEST_CASE("a stopped server keeps the sessions queued with exit 3 and they arrive once later") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  const std::string uri = s.Uri(db);
  plant::test::TempFolder dir;
  plant::test::MakeSession(dir.File("1.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  plant::test::MakeSession(dir.File("2.drillcal"), "Cell 3", "WING-1", "2026-03-02T08:00:00.000Z");
  s.Stop();
  auto down = Cli({"library", "publish", "--folder", dir.path(), "--db", uri});
  CHECK(down.exit_code == 3);
  CHECK_THAT(down.err,
             Catch::Contains("server 127.0.0.1:" + std::to_string(s.port()) + " unreachable: ") &&
                 Catch::Contains(", 2 sessions queued"));
  auto queue = Cli({"library", "queue", "--folder", dir.path(), "--json"});
  REQUIRE(queue.exit_code == 0);
  auto qj = nlohmann::json::parse(queue.out);
  REQUIRE(qj.size() == 2);
  CHECK(qj[0]["attempts"] == 1);
  CHECK_THAT(qj[0]["last_error"].get<std::string>(), Catch::Contains("unreachable"));

  REQUIRE(s.Start().empty());
  // The queue alone is retried (the back-off has not expired: the two wait; the new one goes).
  auto retry = Cli({"library", "publish", "--queue", dir.File(plant::kQueueFileName), "--db", uri});
  CHECK(retry.exit_code == 0);
  CHECK_THAT(retry.out,
             Catch::Contains("0 sessions published") && Catch::Contains("2 sessions queued"));
  auto up = Cli({"library", "publish", "--folder", dir.path(), "--db", uri});
  CHECK(up.exit_code == 0);
  CHECK_THAT(up.out, Catch::Contains("2 sessions published (2 new") &&
                         Catch::Contains("0 sessions queued"));
  CHECK(s.Query(db, "SELECT count(*) FROM drillcal.sessions") == "2");
  auto empty = Cli({"library", "queue", "--folder", dir.path()});
  CHECK(empty.exit_code == 0);
  CHECK_THAT(empty.out, Catch::Contains("0 sessions queued"));
}

TEST_CASE("bad input and a reviewer's role give one clear line and a non-zero exit") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  plant::test::TempFolder dir;
  plant::test::MakeSession(dir.File("1.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");

  auto nodb = Cli({"library", "list"});
  CHECK(nodb.exit_code == 2);
  CHECK_THAT(nodb.err, Catch::Contains("--db URI"));
  auto bad = Cli({"library", "list", "--db", "postgresql://u:pw@[::1"});
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("bad database URI") && !Catch::Contains(":pw@"));
  auto method = Cli({"library", "trend", "--db", s.Uri(db), "--cell", "Cell 3", "--method", "x"});
  CHECK(method.exit_code == 2);
  auto empty = Cli({"library", "list", "--db", s.Uri(db)});
  CHECK(empty.exit_code == 2);
  CHECK_THAT(empty.err, Catch::Contains("holds no plant library yet"));

  const std::string junk = dir.File("junk.drillcal");
  { std::ofstream(junk) << "this is no session file"; }
  auto damaged = Cli({"library", "publish", junk, dir.File("1.drillcal"), "--db", s.Uri(db)});
  CHECK(damaged.exit_code == 2);
  CHECK_THAT(damaged.err, Catch::Contains("junk.drillcal: not queued: "));
  CHECK_THAT(damaged.out, Catch::Contains("1 session published (1 new"));

  const std::string role = db + "_bob";
  REQUIRE(s.Sql(db, "CREATE ROLE " + role + " LOGIN IN ROLE drillcal_reviewer").empty());
  plant::test::Resolve(dir.File("1.drillcal"), BaseMethod::kDirect);
  auto reviewer = Cli({"library", "publish", dir.File("1.drillcal"), "--db", s.Uri(db, role)});
  CHECK(reviewer.exit_code == 1);
  CHECK_THAT(reviewer.out, Catch::Contains("permission denied"));
  auto reads = Cli({"library", "list", "--db", s.Uri(db, role)});
  CHECK(reads.exit_code == 0);
  CHECK_THAT(reads.out, Catch::Contains("1 session"));
}

}  // namespace
}  // namespace drillcal
