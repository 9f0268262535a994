// Reviewing from the plant library: a published session read back into a session file of the
// cache folder (FetchSessionFile) holds what the original holds, with the library's content hash,
// and is read by SessionReader unchanged; the review's connection is read-only even for a writer.

#include "core/codec/json_codec.h"
#include "core/geometry/pose.h"
#include "core/plant/library_session_file.h"
#include "core/plant/pg_connection.h"
#include "core/plant/plant_library.h"
#include "core/plant/publisher.h"
#include "core/plant/session_document.h"
#include "core/session/session_reader.h"
#include "tests/core/plant/pg_test_server.h"
#include "tests/core/plant/plant_test_sessions.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace drillcal::plant {
namespace {

namespace fs = std::filesystem;
using test::PgTestServer;
using test::Server;

std::unique_ptr<PgConnection> Connect(const std::string& uri) {
  auto c = PgConnection::Connect(uri);
  INFO((c ? std::string() : c.error().message));
  REQUIRE(c.ok());
  return std::move(*c);
}

void Publish(PgConnection& c, const std::string& file, bool images = false) {
  PublishOptions o;
  o.include_images = images;
  auto doc = ReadSessionDocument(file, o);
  REQUIRE(doc.ok());
  auto out = PublishSession(c, *doc, "pc");
  INFO((out ? std::string() : out.error().message));
  REQUIRE(out.ok());
}

// Every table of the two files holds the same rows (the images aside).
void CheckSameContents(const std::string& original, const std::string& copy) {
  auto a = session::SessionReader::ReadAll(original);
  auto b = session::SessionReader::ReadAll(copy);
  REQUIRE(a.ok());
  INFO((b ? std::string() : b.error().message));
  REQUIRE(b.ok());
  CHECK(b->session.uuid == a->session.uuid);
  CHECK(b->session.metadata.cell == a->session.metadata.cell);
  CHECK(b->session.metadata.created_utc == a->session.metadata.created_utc);
  CHECK(b->session.metadata.device_config == a->session.metadata.device_config);
  REQUIRE(b->measurements.size() == a->measurements.size());
  for (size_t i = 0; i < a->measurements.size(); ++i) {
    CHECK(b->measurements[i].id == a->measurements[i].id);
    CHECK(b->measurements[i].captured_utc == a->measurements[i].captured_utc);
    CHECK(b->measurements[i].payload == a->measurements[i].payload);
  }
  REQUIRE(b->results.size() == a->results.size());
  for (size_t i = 0; i < a->results.size(); ++i) {
    CHECK(b->results[i].summary == a->results[i].summary);
    CHECK(b->results[i].options == a->results[i].options);
    CHECK(b->results[i].input_ids == a->results[i].input_ids);
    CHECK(b->results[i].derived_from == a->results[i].derived_from);
  }
  REQUIRE(b->audit.size() == a->audit.size());
  for (size_t i = 0; i < a->audit.size(); ++i) {
    CHECK(b->audit[i].what == a->audit[i].what);
    CHECK(b->audit[i].at_utc == a->audit[i].at_utc);
    CHECK(b->audit[i].details == a->audit[i].details);
  }
  CHECK(b->step_events.size() == a->step_events.size());
  CHECK(b->resume.message == a->resume.message);
  auto r = session::SessionReader::Open(copy);
  REQUIRE(r.ok());
  auto damage = (*r)->Damage();
  REQUIRE(damage.ok());
  CHECK(damage->empty());
}

}  // namespace

TEST_CASE("a library session read back into a file has the library's content hash") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir, cache_root;
  const std::string one = dir.File("1.drillcal"), two = dir.File("2.drillcal");
  test::MakeSession(one, "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  test::MakeSession(two, "Cell 7", "FLAP-2", "2026-03-02T08:00:00.000Z", BaseMethod::kDirect);
  test::Resolve(one, BaseMethod::kDirect);  // a derived result with inputs
  {
    auto admin = Connect(s.Uri(db));
    Publish(*admin, one);
    Publish(*admin, two, /*images=*/true);
  }
  const std::string role = db + "_reviewer";
  REQUIRE(s.Sql(db, "CREATE ROLE " + role + " LOGIN IN ROLE drillcal_reviewer").empty());
  auto c = ConnectReadOnly(s.Uri(db, role));
  REQUIRE(c.ok());
  auto cache = LibraryCacheFolder(cache_root.path(), s.Uri(db, role));
  REQUIRE(cache.ok());
  CHECK(cache->find(role) == std::string::npos);  // one folder per database, not per user
  auto list = ListLibrary(**c);
  REQUIRE(list.ok());
  REQUIRE(list->size() == 2);

  for (const auto& l : *list) {
    const bool is_two = l.cell == "Cell 7";
    const std::string original = is_two ? two : one;
    auto f = FetchSessionFile(**c, l.uuid, *cache);
    INFO((f ? std::string() : f.error().message));
    REQUIRE(f.ok());
    CHECK_FALSE(f->from_cache);
    CHECK(f->content_hash == l.content_hash);
    CHECK(fs::path(f->path).parent_path() == fs::path(*cache));
    // Read-only: the review cannot add a result to it.
    CHECK((fs::status(f->path).permissions() & fs::perms::owner_write) == fs::perms::none);
    CheckSameContents(original, f->path);
    // The file's own document (images as published) has the library's hash, except that the
    // image sizes of unpublished images are zero in the file.
    PublishOptions o;
    o.include_images = is_two;
    auto doc = ReadSessionDocument(f->path, o);
    REQUIRE(doc.ok());
    auto reader = session::SessionReader::Open(f->path);
    REQUIRE(reader.ok());
    auto ms = (*reader)->Measurements();
    REQUIRE(ms.ok());
    std::int64_t with_image = 0;
    for (const auto& m : *ms) with_image += m.image_bytes > 0;
    if (is_two) {
      CHECK(f->images_included);
      CHECK(f->images_missing == 0);
      CHECK(doc->content_hash == l.content_hash);
      // The PNG bytes are the original's.
      auto orig = session::SessionReader::Open(original);
      REQUIRE(orig.ok());
      for (const auto& m : *ms) {
        if (m.image_bytes == 0) continue;
        CHECK((*reader)->Image(m.id).value() == (*orig)->Image(m.id).value());
      }
      CHECK(with_image > 0);
    } else {
      CHECK_FALSE(f->images_included);
      CHECK(f->images_missing > 0);
      CHECK(with_image == 0);
      CHECK(doc->content_hash != l.content_hash);
      auto orig = ReadSessionDocument(original);
      REQUIRE(orig.ok());
      CHECK(orig->content_hash == l.content_hash);
    }
    // Again: from the cache, not fetched.
    auto again = FetchSessionFile(**c, l.uuid, *cache);
    REQUIRE(again.ok());
    CHECK(again->from_cache);
    CHECK(again->path == f->path);
  }

  // The trend from the files is the library's trend.
  auto trend = LibraryTrend(**c, "Cell 3");
  REQUIRE(trend.ok());
  REQUIRE(trend->size() == 1);
  const test::StoredFrame newest =
      test::NewestFrame((*cache) + "/" + trend->front().session_uuid + ".drillcal");
  const XyzAbc& want = newest.frame;
  CHECK(trend->front().result_id == newest.result_id);
  CHECK(trend->front().frame.x == Approx(want.x).margin(1e-12));
  CHECK(trend->front().frame.c == Approx(want.c).margin(1e-12));

  // A grown session is fetched again; a session gone from the library leaves the cache.
  test::Resolve(one, BaseMethod::kLeastSquares);
  {
    auto admin = Connect(s.Uri(db));
    Publish(*admin, one);
  }
  auto uuid_one = session::SessionReader::ReadAll(one).value().session.uuid;
  auto grown = FetchSessionFile(**c, uuid_one, *cache);
  REQUIRE(grown.ok());
  CHECK_FALSE(grown->from_cache);
  CheckSameContents(one, grown->path);
  CHECK(PruneSessionCache(*cache, {uuid_one}) == 1);
  CHECK(fs::exists(grown->path));
  CHECK(std::distance(fs::directory_iterator(*cache), fs::directory_iterator()) == 2);
}

TEST_CASE("a library row that does not make the published session is refused and not cached") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir, cache;
  test::MakeSession(dir.File("1.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  auto admin = Connect(s.Uri(db));
  Publish(*admin, dir.File("1.drillcal"));
  const std::string uuid = s.Query(db, "SELECT uuid FROM drillcal.sessions");
  REQUIRE(s.Sql(db, "UPDATE drillcal.audit SET who = 'someone else' WHERE id = 1").empty());
  auto f = FetchSessionFile(*admin, uuid, cache.path());
  REQUIRE_FALSE(f.ok());
  CHECK(f.error().code == ErrorCode::kCorrupt);
  CHECK_THAT(f.error().message, Catch::Contains("content hash"));
  CHECK(fs::is_empty(cache.path()));

  auto unknown = FetchSessionFile(*admin, "00000000-0000-4000-8000-000000000000", cache.path());
  REQUIRE_FALSE(unknown.ok());
  CHECK(unknown.error().code == ErrorCode::kNotFound);
  auto bad = FetchSessionFile(*admin, "x'; DROP TABLE", cache.path());
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().code == ErrorCode::kInvalidArgument);
}

TEST_CASE("the review's connection cannot write even with a writer's login") {
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir;
  test::MakeSession(dir.File("1.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  {
    auto admin = Connect(s.Uri(db));
    Publish(*admin, dir.File("1.drillcal"));
  }
  auto ro = ConnectReadOnly(s.Uri(db));  // the schema's owner
  REQUIRE(ro.ok());
  REQUIRE(ListLibrary(**ro).ok());
  auto del = (*ro)->Exec("DELETE FROM drillcal.audit");
  REQUIRE_FALSE(del.ok());
  CHECK_THAT(del.error().message, Catch::Contains("read-only transaction"));
  CHECK(s.Query(db, "SELECT count(*) FROM drillcal.audit") != "0");

  // An unreachable server: the message names it, without a password, in the connect timeout.
  const int port = test::FreePort();
  auto gone = ConnectReadOnly("postgresql://r:secret@127.0.0.1:" + std::to_string(port) +
                              "/drillcal?connect_timeout=2");
  REQUIRE_FALSE(gone.ok());
  CHECK(IsUnreachable(gone.error()));
  CHECK_THAT(gone.error().message, Catch::Contains("unreachable"));
  CHECK(gone.error().message.find("secret") == std::string::npos);
}

}  // namespace drillcal::plant

namespace drillcal::plant {

TEST_CASE("the library lists a page at a time with the filters and counts applied by the server") {
  PgTestServer& s = test::Server();
  const std::string db = s.NewDatabase();
  test::TempFolder dir;
  auto c = PgConnection::Connect(s.Uri(db));
  REQUIRE(c.ok());
  // Five sessions: three of Cell 3 (March 1, 3, 5), two of Cell 7 (March 2, 4).
  std::vector<std::string> uuids;  // newest first
  for (int day = 1; day <= 5; ++day) {
    const std::string file = dir.File(std::to_string(day) + ".drillcal");
    test::MakeSession(file, day % 2 ? "Cell 3" : "Cell 7", day % 2 ? "WING-1" : "FLAP-2",
                      "2026-03-0" + std::to_string(day) + "T08:00:00.000Z");
    auto doc = ReadSessionDocument(file);
    REQUIRE(doc.ok());
    REQUIRE(PublishSession(**c, *doc, "pc").ok());
    uuids.insert(uuids.begin(), doc->uuid);
  }
  auto page = [&](const session::SessionFilter& f, std::int64_t limit, std::int64_t offset) {
    auto l = ListLibrary(**c, f, LibraryPaging{limit, offset});
    INFO((l ? std::string() : l.error().message));
    REQUIRE(l.ok());
    std::vector<std::string> out;
    for (const auto& x : *l) out.push_back(x.uuid);
    return out;
  };
  // Pages of two, newest first, together the whole listing once.
  CHECK(page({}, 2, 0) == std::vector<std::string>{uuids[0], uuids[1]});
  CHECK(page({}, 2, 2) == std::vector<std::string>{uuids[2], uuids[3]});
  CHECK(page({}, 2, 4) == std::vector<std::string>{uuids[4]});
  CHECK(page({}, 2, 6).empty());
  CHECK(page({}, 0, 0) == uuids);  // no limit: every session
  // The filter is applied before the page: the newest two of Cell 3's three.
  session::SessionFilter cell3;
  cell3.cell = "cell 3";
  CHECK(page(cell3, 2, 0) == std::vector<std::string>{uuids[0], uuids[2]});
  auto n = CountLibrary(**c, cell3);
  REQUIRE(n.ok());
  CHECK(*n == 3);
  auto all = CountLibrary(**c);
  REQUIRE(all.ok());
  CHECK(*all == 5);
  session::SessionFilter early;
  early.to_date = "2026-03-02";
  auto e = CountLibrary(**c, early);
  REQUIRE(e.ok());
  CHECK(*e == 2);
  // The choosers' names without listing every session.
  auto names = ListLibraryNames(**c);
  REQUIRE(names.ok());
  CHECK(names->cells == std::vector<std::string>{"Cell 3", "Cell 7"});
  CHECK(names->workpieces == std::vector<std::string>{"FLAP-2", "WING-1"});
  CHECK(names->operators == std::vector<std::string>{"A. Meyer"});
  CHECK(names->sessions == 5);
  // A bad page or date is said.
  auto bad = ListLibrary(**c, {}, LibraryPaging{-1, 0});
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.find("limit and an offset") != std::string::npos);
  session::SessionFilter bad_date;
  bad_date.from_date = "March";
  CHECK_FALSE(CountLibrary(**c, bad_date).ok());
}

}  // namespace drillcal::plant
