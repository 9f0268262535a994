// Damaged, foreign, truncated and newer files: a clear message, and the file (and its folder) is
// never modified by check, read or an attempt to continue it.
#include "core/session/schema.h"
#include "core/session/session_check.h"
#include "core/session/session_library.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "tests/core/session/session_test_util.h"
#include "tests/core/session/synthetic_session.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <random>

namespace drillcal::session {
namespace {

// A valid, closed session with a few measurements and images.
void WriteGoodSession(const std::string& path) {
  SessionMetadata meta;
  meta.cell = "cell";
  auto w = SessionWriter::Create(path, meta);
  REQUIRE(w.ok());
  test::StoreBaseDetection(**w, test::MakeSyntheticBase());
  for (int i = 0; i < 20; ++i) {
    REQUIRE((*w)->AddMeasurement(Step::kLaserCalibration, "laser_gauge",
                                 {{"gauge_height_mm", i * 1.0},
                                  {"reading_mm", 10.0 - i * 1.04},
                                  {"pad", std::string(900, 'p')}})
                .ok());
  }
}

struct Expectation {
  ErrorCode code;
  std::string fragment;  // part of the message
};

// Every entry point refuses the file with the expected message and leaves the folder unchanged.
void ExpectRefusedUnchanged(const test::TempDir& dir, const std::string& path,
                            const Expectation& e) {
  const auto before = test::SnapshotDir(dir.path());
  auto check = CheckSession(path);
  REQUIRE_FALSE(check.ok());
  INFO(check.error().message);
  CHECK(check.error().code == e.code);
  CHECK(check.error().message.find(e.fragment) != std::string::npos);
  CHECK(check.error().message.find(path) != std::string::npos);  // names the file
  auto w = SessionWriter::Open(path);
  REQUIRE_FALSE(w.ok());
  CHECK(w.error().code == e.code);
  if (e.code != ErrorCode::kCorrupt) {
    // Damage inside a table may still let the reader open it; everything else is refused at once.
    CHECK_FALSE(SessionReader::Open(path).ok());
  }
  // The library lists it with its reason when it cannot read it (it does not run the full check).
  const bool readable = SessionReader::Open(path).ok();
  auto list = ListSessions(dir.path());
  REQUIRE(list.ok());
  for (const auto& l : *list) {
    if (l.path == path) {
      if (!readable) CHECK_FALSE(l.readable);
      CHECK(l.error.empty() == l.readable);
    }
  }
  CHECK(test::SnapshotDir(dir.path()) == before);
}

TEST_CASE("files that are not sessions get a clear message and stay untouched",
          "[session][corrupt]") {
  test::TempDir dir;
  const std::string path = dir.File("x.drillcal");
  SECTION("empty file") {
    test::WriteBytes(path, "");
    ExpectRefusedUnchanged(dir, path, {ErrorCode::kParse, "is empty"});
  }
  SECTION("text file") {
    test::WriteBytes(path, "P1,2000,0,500\nP2,2600,0,500\n");
    ExpectRefusedUnchanged(dir, path, {ErrorCode::kParse, "not an SQLite database"});
  }
  SECTION("random bytes") {
    std::mt19937 rng(3);
    std::string bytes(10000, '\0');
    for (auto& c : bytes) c = static_cast<char>(rng());
    test::WriteBytes(path, bytes);
    ExpectRefusedUnchanged(dir, path, {ErrorCode::kParse, "not an SQLite database"});
  }
  SECTION("a foreign SQLite database") {
    REQUIRE(test::ExecOnFile(path,
                             "CREATE TABLE parts(id INTEGER PRIMARY KEY, name TEXT); INSERT INTO "
                             "parts(name) VALUES ('x');",
                             OpenMode::kCreate)
                .ok());
    ExpectRefusedUnchanged(
        dir, path, {ErrorCode::kParse, "not a drillcal session (application id 0x00000000)"});
  }
  SECTION("a missing file") {
    auto check = CheckSession(dir.File("missing.drillcal"));
    REQUIRE_FALSE(check.ok());
    CHECK(check.error().code == ErrorCode::kIo);
    CHECK(check.error().message.find("no such file") != std::string::npos);
    CHECK(test::SnapshotDir(dir.path()).empty());
  }
  SECTION("a folder") {
    std::filesystem::create_directory(path);
    CHECK(CheckSession(path).error().message.find("not a regular file") != std::string::npos);
  }
}

TEST_CASE("damaged and truncated sessions are reported and never modified", "[session][corrupt]") {
  test::TempDir dir;
  const std::string good = dir.File("good.drillcal.orig");
  WriteGoodSession(good);
  const std::string bytes = test::ReadBytes(good);
  REQUIRE(bytes.size() > 8 * 4096);
  const std::string path = dir.File("s.drillcal");

  SECTION("truncated inside the header") {
    test::WriteBytes(path, bytes.substr(0, 60));
    ExpectRefusedUnchanged(dir, path,
                           {ErrorCode::kCorrupt, "shorter than the 100-byte database header"});
  }
  SECTION("truncated at half, mid-page") {
    test::WriteBytes(path, bytes.substr(0, bytes.size() / 2 + 123));
    ExpectRefusedUnchanged(dir, path, {ErrorCode::kCorrupt, "truncated or damaged"});
  }
  SECTION("truncated at a page boundary") {
    test::WriteBytes(path, bytes.substr(0, 4 * 4096));
    ExpectRefusedUnchanged(dir, path, {ErrorCode::kCorrupt, "truncated or damaged"});
  }
  SECTION("a table page overwritten with garbage") {
    std::int64_t root = 0;
    {
      auto db = SqliteDb::Open(good, OpenMode::kReadOnly);
      REQUIRE(db.ok());
      auto r = (*db)->QueryInt("SELECT rootpage FROM sqlite_schema WHERE name = 'measurement'");
      REQUIRE(r.ok());
      root = *r;
    }
    std::string damaged = bytes;
    for (std::size_t i = 0; i < 4096; ++i)
      damaged[static_cast<std::size_t>(root - 1) * 4096 + i] = static_cast<char>(0xA5);
    test::WriteBytes(path, damaged);
    ExpectRefusedUnchanged(dir, path, {ErrorCode::kCorrupt, "is damaged"});
  }
  SECTION("a required table dropped") {
    test::WriteBytes(path, bytes);
    REQUIRE(
        test::ExecOnFile(
            path, "DROP TRIGGER audit_no_delete; DROP TRIGGER audit_no_update; DROP TABLE audit;")
            .ok());
    ExpectRefusedUnchanged(dir, path, {ErrorCode::kCorrupt, "table 'audit' is missing"});
  }
  SECTION("the session row removed behind the triggers' back") {
    test::WriteBytes(path, bytes);
    REQUIRE(test::ExecOnFile(path, "DROP TRIGGER session_no_delete; DELETE FROM session;").ok());
    ExpectRefusedUnchanged(dir, path, {ErrorCode::kCorrupt, "no session record"});
  }
  SECTION("a stored payload that is not JSON") {
    test::WriteBytes(path, bytes);
    REQUIRE(
        test::ExecOnFile(path,
                         "PRAGMA ignore_check_constraints = ON; DROP TRIGGER measurement_no_update;"
                         "UPDATE measurement SET payload_json = '{not json' WHERE id = 3;")
            .ok());
    ExpectRefusedUnchanged(dir, path, {ErrorCode::kCorrupt, "measurement 3 is not valid JSON"});
  }
}

TEST_CASE("a session written by a newer drillcal is refused and left alone", "[session][corrupt]") {
  test::TempDir dir;
  const std::string path = dir.File("future.drillcal");
  WriteGoodSession(path);
  REQUIRE(test::ExecOnFile(
              path, "PRAGMA user_version = 3; CREATE TABLE hologram(id INTEGER PRIMARY KEY);")
              .ok());
  ExpectRefusedUnchanged(dir, path,
                         {ErrorCode::kUnsupported, "newer drillcal (session schema v3)"});
}

TEST_CASE("a session in use by a writer can be checked concurrently", "[session][corrupt]") {
  test::TempDir dir;
  const std::string path = dir.File("busy.drillcal");
  auto w = SessionWriter::Create(path, SessionMetadata{});
  REQUIRE(w.ok());
  REQUIRE((*w)->AddMeasurement(Step::kPositionCalibration, "note", {{"n", 1}}).ok());
  const auto main_hash = test::HashFile(path);
  const auto wal_hash = test::HashFile(path + "-wal");
  auto check = CheckSession(path);
  REQUIRE(check.ok());
  CHECK(check->has_wal);
  CHECK(check->counts.measurements == 1);
  CHECK(test::HashFile(path) == main_hash);
  CHECK(test::HashFile(path + "-wal") == wal_hash);
  // The writer goes on after the check.
  REQUIRE((*w)->AddMeasurement(Step::kPositionCalibration, "note", {{"n", 2}}).ok());
  CHECK(CheckSession(path)->counts.measurements == 2);
}

}  // namespace
}  // namespace drillcal::session
