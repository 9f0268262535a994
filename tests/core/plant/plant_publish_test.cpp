// The plant library against a real PostgreSQL 15 server in a temporary folder: migrations,
// idempotent publishing, the reviewers' read-only role, the publish queue while the server is
// stopped or killed in the middle of a transaction, and two queues publishing the same sessions.

#include "core/codec/json_codec.h"
#include "core/geometry/pose.h"
#include "core/plant/pg_connection.h"
#include "core/plant/plant_library.h"
#include "core/plant/plant_schema.h"
#include "core/plant/publish_queue.h"
#include "core/plant/publisher.h"
#include "core/plant/session_document.h"
#include "core/session/session_reader.h"
#include "tests/core/plant/pg_test_server.h"
#include "tests/core/plant/plant_test_sessions.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace drillcal::plant {
namespace {

using test::PgTestServer;

using test::Server;

long Count(const PgTestServer& s, const std::string& db, const std::string& table,
           const std::string& where = "") {
  const std::string v = s.Query(db, "SELECT count(*) FROM drillcal." + table + where);
  REQUIRE_FALSE(v.empty());
  return std::stol(v);
}

std::unique_ptr<PgConnection> Connect(const std::string& uri) {
  auto c = PgConnection::Connect(uri);
  INFO((c ? std::string() : c.error().message));
  REQUIRE(c.ok());
  return std::move(*c);
}

// Every table holds exactly the rows of `doc` for its session.
void CheckComplete(const PgTestServer& s, const std::string& db, const SessionDocument& doc) {
  const std::string where = " WHERE session_uuid = '" + doc.uuid + "'";
  CHECK(Count(s, db, "sessions", " WHERE uuid = '" + doc.uuid + "'") == 1);
  CHECK(s.Query(db, "SELECT content_hash FROM drillcal.sessions WHERE uuid = '" + doc.uuid + "'") ==
        doc.content_hash);
  for (const char* t :
       {"steps", "step_events", "measurements", "images", "results", "frames", "holes", "audit"}) {
    INFO(t);
    CHECK(Count(s, db, t, where) == static_cast<long>(doc.content.at("counts").at(t).get<int>()));
  }
}

TEST_CASE("migrations build the schema in order once and a re-run changes nothing") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  REQUIRE_FALSE(db.empty());
  auto c = Connect(s.Uri(db));
  // Every connection bounds the server's waits (a lock a vanished publisher holds).
  CHECK(c->Exec("SHOW lock_timeout")->Text(0, 0) == "30s");
  CHECK(c->Exec("SHOW idle_in_transaction_session_timeout")->Text(0, 0) == "1min");
  auto none = StoredPlantSchemaVersion(*c);
  REQUIRE(none.ok());
  CHECK(*none == 0);
  CHECK(CheckPlantSchema(*c).error().code == ErrorCode::kNotFound);

  auto first = ApplyMigrations(*c, 1);
  REQUIRE(first.ok());
  CHECK(first->from_version == 0);
  CHECK(first->to_version == 1);
  CHECK(CheckPlantSchema(*c).error().code == ErrorCode::kUnsupported);
  auto rest = ApplyMigrations(*c);
  REQUIRE(rest.ok());
  CHECK(rest->from_version == 1);
  CHECK(rest->to_version == CurrentPlantSchemaVersion());
  CHECK(rest->notes.empty());  // the superuser may create the roles
  auto again = ApplyMigrations(*c);
  REQUIRE(again.ok());
  CHECK(again->from_version == again->to_version);
  CHECK(Count(s, db, "schema_version") == static_cast<long>(Migrations().size()));
  CHECK(CheckPlantSchema(*c).ok());
  CHECK(s.Query(db,
                "SELECT count(*) FROM pg_roles WHERE rolname IN ('drillcal_reviewer', "
                "'drillcal_writer')") == "2");

  // A library written by a newer drillcal is refused, naming both versions.
  REQUIRE(s.Sql(db, "INSERT INTO drillcal.schema_version (version, description) VALUES (99, 'x')")
              .empty());
  auto newer = ApplyMigrations(*c);
  REQUIRE_FALSE(newer.ok());
  CHECK(newer.error().code == ErrorCode::kUnsupported);
  CHECK_THAT(newer.error().message, Catch::Contains("99") && Catch::Contains("update drillcal"));
}

TEST_CASE("the content hash is of the session's content and not of where the file lies") {
  test::TempFolder dir;
  test::MakeSession(dir.File("a.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  std::filesystem::copy_file(dir.File("a.drillcal"), dir.File("copy.drillcal"));
  auto a = ReadSessionDocument(dir.File("a.drillcal"));
  auto b = ReadSessionDocument(dir.File("copy.drillcal"));
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a->content_hash.size() == 64);
  CHECK(a->content_hash == b->content_hash);
  CHECK(a->content.at("counts").at("images") == 0);
  PublishOptions with;
  with.include_images = true;
  auto img = ReadSessionDocument(dir.File("a.drillcal"), with);
  REQUIRE(img.ok());
  CHECK(img->content.at("counts").at("images").get<int>() > 0);
  CHECK(img->content_hash != a->content_hash);
  test::Resolve(dir.File("a.drillcal"), BaseMethod::kDirect);
  auto grown = ReadSessionDocument(dir.File("a.drillcal"));
  REQUIRE(grown.ok());
  CHECK(grown->content_hash != a->content_hash);
  CHECK(Sha256Hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");

  auto bad = ReadSessionDocument(dir.File("missing.drillcal"));
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error().message, Catch::Contains("missing.drillcal"));
}

TEST_CASE("a session is published whole and unchanged again and replaced once grown") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir;
  const std::string file = dir.File("s.drillcal");
  test::MakeSession(file, "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  auto c = Connect(s.Uri(db));
  PublishOptions with_images;
  with_images.include_images = true;
  auto doc = ReadSessionDocument(file, with_images);
  REQUIRE(doc.ok());

  auto first = PublishSession(*c, *doc, "pc-1");
  REQUIRE(first.ok());
  CHECK(*first == PublishOutcome::kInserted);
  CheckComplete(s, db, *doc);
  CHECK(Count(s, db, "images") > 0);
  // The PNG bytes arrive unchanged.
  auto reader = session::SessionReader::Open(file);
  REQUIRE(reader.ok());
  const std::string mid = doc->content.at("images").at(0).at("measurement_id").dump();
  auto png = (*reader)->Image(std::stoll(mid));
  REQUIRE(png.ok());
  CHECK(s.Query(db, "SELECT length(png) FROM drillcal.images WHERE measurement_id = " + mid) ==
        std::to_string(png->size()));

  auto again = PublishSession(*c, *doc, "pc-1");
  REQUIRE(again.ok());
  CHECK(*again == PublishOutcome::kUnchanged);
  CHECK(Count(s, db, "sessions") == 1);
  CHECK(s.Query(db, "SELECT revision FROM drillcal.sessions") == "1");

  test::Resolve(file, BaseMethod::kDirect);
  auto grown = ReadSessionDocument(file);
  REQUIRE(grown.ok());
  auto replaced = PublishSession(*c, *grown, "pc-1");
  REQUIRE(replaced.ok());
  CHECK(*replaced == PublishOutcome::kReplaced);
  CHECK(Count(s, db, "sessions") == 1);
  CHECK(s.Query(db, "SELECT revision FROM drillcal.sessions") == "2");
  CheckComplete(s, db, *grown);  // also: the images of the first copy are gone with it
  CHECK(Count(s, db, "frames") == 2);

  // The older copy again (a stale file on another PC): refused, the newer copy stays whole.
  auto stale = PublishSession(*c, *doc, "pc-2");
  REQUIRE_FALSE(stale.ok());
  CHECK(stale.error().code == ErrorCode::kRefused);
  CHECK(stale.error().message.find("holds a newer copy of this session") != std::string::npos);
  CHECK(s.Query(db, "SELECT revision FROM drillcal.sessions") == "2");
  CheckComplete(s, db, *grown);
  CHECK(Count(s, db, "frames") == 2);
}

TEST_CASE("the library lists with a folder's filters and trends the frames the review shows") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir;
  test::MakeSession(dir.File("1.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  test::MakeSession(dir.File("2.drillcal"), "Cell 3", "WING-1", "2026-03-02T08:00:00.000Z",
                    BaseMethod::kDirect);
  test::MakeSession(dir.File("3.drillcal"), "Cell 7", "FLAP-2", "2026-03-03T08:00:00.000Z");
  test::Resolve(dir.File("1.drillcal"), BaseMethod::kDirect);  // newest of 1: direct
  auto c = Connect(s.Uri(db));
  for (const char* f : {"1.drillcal", "2.drillcal", "3.drillcal"}) {
    auto doc = ReadSessionDocument(dir.File(f));
    REQUIRE(doc.ok());
    REQUIRE(PublishSession(*c, *doc, "pc").ok());
  }
  auto all = ListLibrary(*c);
  REQUIRE(all.ok());
  REQUIRE(all->size() == 3);
  CHECK(all->front().cell == "Cell 7");  // newest first
  CHECK(all->front().started_utc == "2026-03-03T08:00:00.000Z");
  session::SessionFilter f;
  f.cell = "cell 3";
  auto cell3 = ListLibrary(*c, f);
  REQUIRE(cell3.ok());
  CHECK(cell3->size() == 2);
  f = {};
  f.from_date = "2026-03-02";
  f.to_date = "2026-03-02";
  auto day = ListLibrary(*c, f);
  REQUIRE(day.ok());
  REQUIRE(day->size() == 1);
  CHECK(day->front().started_utc == "2026-03-02T08:00:00.000Z");
  f = {};
  f.from_date = "yesterday";
  CHECK(ListLibrary(*c, f).error().code == ErrorCode::kInvalidArgument);

  // Trend of Cell 3, any method: per session its newest result, as the review's LoadStoredFrame.
  auto trend = LibraryTrend(*c, "Cell 3");
  REQUIRE(trend.ok());
  REQUIRE(trend->size() == 2);
  for (size_t i = 0; i < 2; ++i) {
    const std::string file = dir.File(i == 0 ? "1.drillcal" : "2.drillcal");
    auto r = session::SessionReader::Open(file);
    REQUIRE(r.ok());
    auto newest = (*r)->LatestResult(session::Step::kBaseDetection);
    REQUIRE(newest.ok());
    auto sum = codec::FromJson<BaseDetectionSummary>(newest->summary, "summary");
    REQUIRE(sum.ok());
    const XyzAbc want = XyzAbcFromRigid(sum->actual_from_nominal);
    const auto& p = (*trend)[i];
    CHECK(p.result_id == newest->id);
    CHECK(p.method == "direct");
    CHECK(p.frame.x == Approx(want.x).margin(1e-12));
    CHECK(p.frame.y == Approx(want.y).margin(1e-12));
    CHECK(p.frame.z == Approx(want.z).margin(1e-12));
    CHECK(p.frame.a == Approx(want.a).margin(1e-12));
    CHECK(p.frame.b == Approx(want.b).margin(1e-12));
    CHECK(p.frame.c == Approx(want.c).margin(1e-12));
    REQUIRE(p.sigma.has_value());
    CHECK((*p.sigma)[0] == Approx(std::sqrt((*sum->covariance)(0, 0))));
  }
  CHECK((*trend)[0].started_utc < (*trend)[1].started_utc);
  auto lsq = LibraryTrend(*c, "Cell 3", "", BaseMethod::kLeastSquares);
  REQUIRE(lsq.ok());
  REQUIRE(lsq->size() == 1);  // session 2 has no lsq result
  CHECK(lsq->front().method == "lsq");
}

TEST_CASE("a reviewer's read-only role reads the library but cannot insert") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir;
  test::MakeSession(dir.File("s.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  auto doc = ReadSessionDocument(dir.File("s.drillcal"));
  REQUIRE(doc.ok());
  {
    auto admin = Connect(s.Uri(db));
    REQUIRE(PublishSession(*admin, *doc, "pc").ok());
  }
  const std::string role = db + "_alice";
  REQUIRE(s.Sql(db, "CREATE ROLE " + role + " LOGIN IN ROLE drillcal_reviewer").empty());
  auto alice = Connect(s.Uri(db, role));
  auto list = ListLibrary(*alice);
  REQUIRE(list.ok());
  CHECK(list->size() == 1);
  auto insert = alice->Exec(
      "INSERT INTO drillcal.audit (session_uuid, id, at_utc, who, what, details) VALUES ($1, 99, "
      "now(), 'x', 'y', '{}')",
      {doc->uuid});
  REQUIRE_FALSE(insert.ok());
  CHECK(insert.error().code == ErrorCode::kRefused);
  CHECK_THAT(insert.error().message, Catch::Contains("permission denied"));
  test::Resolve(dir.File("s.drillcal"), BaseMethod::kDirect);
  auto grown = ReadSessionDocument(dir.File("s.drillcal"));
  REQUIRE(grown.ok());
  auto publish = PublishSession(*alice, *grown, "pc");
  REQUIRE_FALSE(publish.ok());
  CHECK(publish.error().code == ErrorCode::kRefused);
  CHECK(Count(s, db, "results") == 1);  // nothing of the refused publish
}

TEST_CASE("sessions queued while the server is stopped arrive exactly once after the restart") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir;
  for (int i = 1; i <= 3; ++i) {
    test::MakeSession(dir.File(std::to_string(i) + ".drillcal"), "Cell 3", "WING-1",
                      "2026-03-0" + std::to_string(i) + "T08:00:00.000Z");
  }
  auto q = PublishQueue::Open(dir.File(kQueueFileName));
  REQUIRE(q.ok());
  for (int i = 1; i <= 3; ++i) REQUIRE((*q)->Add(dir.File(std::to_string(i) + ".drillcal")).ok());

  s.Stop();
  auto down = (*q)->Drain(s.Uri(db));
  REQUIRE(down.ok());
  REQUIRE(down->server_error.has_value());
  CHECK(down->failed == 3);
  CHECK(down->remaining == 3);
  CHECK_THAT(down->message,
             Catch::StartsWith("server 127.0.0.1:" + std::to_string(s.port()) + " unreachable: ") &&
                 Catch::EndsWith(", 3 sessions queued"));
  auto pending = (*q)->Pending();
  REQUIRE(pending.ok());
  REQUIRE(pending->size() == 3);
  CHECK(pending->front().attempts == 1);
  CHECK_THAT(pending->front().last_error, Catch::Contains("unreachable"));
  // Within the back-off nothing is tried (and no attempt is counted).
  auto soon = (*q)->Drain(s.Uri(db));
  REQUIRE(soon.ok());
  CHECK_FALSE(soon->server_error.has_value());
  CHECK(soon->remaining == 3);
  CHECK((*q)->Pending()->front().attempts == 1);
  // Once the back-off is over the next drain tries again.
  DrainOptions later;
  later.now_utc = UtcAfter(BackoffSeconds(1) + 1);
  auto still = (*q)->Drain(s.Uri(db), later);
  REQUIRE(still.ok());
  CHECK(still->failed == 3);
  CHECK((*q)->Pending()->front().attempts == 2);

  REQUIRE(s.Start().empty());
  DrainOptions now;
  now.force = true;
  auto up = (*q)->Drain(s.Uri(db), now);
  REQUIRE(up.ok());
  CHECK_FALSE(up->server_error.has_value());
  CHECK(up->inserted == 3);
  CHECK(up->remaining == 0);
  CHECK(up->message == "3 sessions published (3 new, 0 replaced, 0 unchanged), 0 sessions queued");
  CHECK(Count(s, db, "sessions") == 3);
  // Queued again (the operator publishes twice): unchanged, still 3.
  for (int i = 1; i <= 3; ++i) REQUIRE((*q)->Add(dir.File(std::to_string(i) + ".drillcal")).ok());
  auto twice = (*q)->Drain(s.Uri(db), now);
  REQUIRE(twice.ok());
  CHECK(twice->unchanged == 3);
  CHECK(Count(s, db, "sessions") == 3);
}

TEST_CASE("a server killed in the middle of a publish leaves nothing half and the retry is whole") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir;
  const std::string file = dir.File("s.drillcal");
  test::MakeSession(file, "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  auto q = PublishQueue::Open(dir.File(kQueueFileName));
  REQUIRE(q.ok());
  REQUIRE((*q)->Add(file).ok());
  // Migrate first, so the kill hits the session's own transaction.
  {
    auto c = Connect(s.Uri(db));
    REQUIRE(ApplyMigrations(*c).ok());
  }
  for (const char* stage : {"results", "commit"}) {
    INFO(stage);
    DrainOptions kill;
    kill.force = true;
    std::vector<std::string> seen;
    kill.hook = [&](const std::string& at) {
      seen.push_back(at);
      if (at == stage) s.KillHard();  // the session row and measurements are written by now
    };
    auto crashed = (*q)->Drain(s.Uri(db), kill);
    REQUIRE(crashed.ok());
    CHECK(seen.size() >= 3);
    REQUIRE(crashed->server_error.has_value());
    CHECK_THAT(crashed->server_error->message, Catch::Contains("connection lost"));
    CHECK(crashed->remaining == 1);
    CHECK_FALSE(s.running());
    REQUIRE(s.Start().empty());  // crash recovery
    CHECK(Count(s, db, "sessions") == 0);
    CHECK(Count(s, db, "measurements") == 0);
  }
  DrainOptions retry;
  retry.force = true;
  auto whole = (*q)->Drain(s.Uri(db), retry);
  REQUIRE(whole.ok());
  CHECK(whole->inserted == 1);
  CHECK(whole->remaining == 0);
  auto doc = ReadSessionDocument(file);
  REQUIRE(doc.ok());
  CheckComplete(s, db, *doc);

  // Killed while replacing a grown copy (after its old rows were deleted): the old copy is whole.
  test::Resolve(file, BaseMethod::kDirect);
  REQUIRE((*q)->Add(file).ok());
  DrainOptions kill;
  kill.force = true;
  bool replacing = false;
  kill.hook = [&](const std::string& at) {
    replacing = replacing || at == "replace";
    if (at == "results") s.KillHard();
  };
  auto crashed = (*q)->Drain(s.Uri(db), kill);
  REQUIRE(crashed.ok());
  CHECK(replacing);
  REQUIRE(crashed->server_error.has_value());
  REQUIRE(s.Start().empty());
  CheckComplete(s, db, *doc);
  CHECK(s.Query(db, "SELECT revision FROM drillcal.sessions") == "1");
  auto again = (*q)->Drain(s.Uri(db), retry);
  REQUIRE(again.ok());
  CHECK(again->replaced == 1);
  auto grown = ReadSessionDocument(file);
  REQUIRE(grown.ok());
  CheckComplete(s, db, *grown);
  CHECK(Count(s, db, "sessions") == 1);
  CHECK(s.Query(db, "SELECT revision FROM drillcal.sessions") == "2");
}

TEST_CASE("N sessions published twice from two queues at once are N sessions") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir;
  constexpr int kN = 6;
  std::vector<std::string> files;
  for (int i = 0; i < kN; ++i) {
    files.push_back(dir.File("s" + std::to_string(i) + ".drillcal"));
    test::MakeSession(files.back(), i % 2 ? "Cell 3" : "Cell 7", "WING-1",
                      "2026-03-0" + std::to_string(i + 1) + "T08:00:00.000Z");
  }
  std::vector<std::unique_ptr<PublishQueue>> queues;
  for (const char* name : {"q1.sqlite", "q2.sqlite"}) {
    auto q = PublishQueue::Open(dir.File(name));
    REQUIRE(q.ok());
    for (const auto& f : files) REQUIRE((*q)->Add(f).ok());
    queues.push_back(std::move(*q));
  }
  std::vector<Result<DrainReport>> reports(2, MakeError(ErrorCode::kInternal, "not run"));
  {
    std::vector<std::thread> t;
    for (int k = 0; k < 2; ++k) {
      t.emplace_back([&, k] { reports[k] = queues[k]->Drain(s.Uri(db)); });
    }
    for (auto& x : t) x.join();
  }
  int inserted = 0, unchanged = 0;
  for (const auto& r : reports) {
    INFO((r ? r->message : r.error().message));
    REQUIRE(r.ok());
    CHECK_FALSE(r->server_error.has_value());
    CHECK(r->remaining == 0);
    CHECK(r->failed == 0);
    inserted += r->inserted;
    unchanged += r->unchanged;
  }
  CHECK(inserted == kN);
  CHECK(unchanged == kN);
  CHECK(Count(s, db, "sessions") == kN);
  CHECK(Count(s, db, "results") == kN);
}

TEST_CASE("a bad URI and a stopped server and a refused login are clear errors and never hang") {
  auto bad = PgConnection::Connect("postgresql://[::1");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().code == ErrorCode::kInvalidArgument);
  CHECK_THAT(bad.error().message, Catch::StartsWith("bad database URI: "));
  auto secret = PgConnection::Connect("postgresql://u:s3cret@[::1");
  REQUIRE_FALSE(secret.ok());
  CHECK_THAT(secret.error().message, !Catch::Contains("s3cret") && Catch::Contains("u:***@"));
  auto option = PgConnection::Connect("hots=db.plant");
  REQUIRE_FALSE(option.ok());
  CHECK(option.error().code == ErrorCode::kInvalidArgument);
  CHECK_THAT(option.error().message, Catch::Contains("hots"));
  CHECK(PgConnection::Connect("").error().code == ErrorCode::kInvalidArgument);

  const int port = test::FreePort();
  auto down = PgConnection::Connect("postgresql://u@127.0.0.1:" + std::to_string(port) + "/x");
  REQUIRE_FALSE(down.ok());
  CHECK(IsUnreachable(down.error()));
  CHECK_THAT(down.error().message,
             Catch::StartsWith("server 127.0.0.1:" + std::to_string(port) + " unreachable: "));

  PgTestServer& s = Server();
  auto nodb = PgConnection::Connect(s.Uri("no_such_database"));
  REQUIRE_FALSE(nodb.ok());
  CHECK(nodb.error().code == ErrorCode::kRefused);
  CHECK_THAT(nodb.error().message, Catch::Contains("no_such_database"));
  // A refused login is not queued for ever: Drain returns it and the queue is unchanged.
  test::TempFolder dir;
  test::MakeSession(dir.File("s.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  auto q = PublishQueue::Open(dir.File(kQueueFileName));
  REQUIRE(q.ok());
  REQUIRE((*q)->Add(dir.File("s.drillcal")).ok());
  auto refused = (*q)->Drain(s.Uri("no_such_database"));
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().code == ErrorCode::kRefused);
  CHECK((*q)->Pending()->size() == 1);
  // A queue file that is not one.
  const std::string junk = dir.File("junk.sqlite");
  { std::ofstream(junk) << "not a database at all, just some text that is long enough"; }
  auto notq = PublishQueue::Open(junk);
  REQUIRE_FALSE(notq.ok());
  CHECK_THAT(notq.error().message, Catch::Contains("junk.sqlite"));
}

}  // namespace
}  // namespace drillcal::plant
