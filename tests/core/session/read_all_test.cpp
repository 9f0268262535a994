// SessionReader::ReadAll: every table of a session in one value, the same as the table readers.
#include "core/session/schema.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "tests/core/session/session_test_util.h"
#include "tests/core/session/synthetic_session.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

namespace drillcal::session {
namespace {

// A closed session with measurements (some with images), a result, an audit entry and a completed
// step.
void WriteSession(const std::string& path) {
  SessionMetadata meta;
  meta.cell = "Cell 3";
  meta.workpiece = "WP-17";
  meta.operator_name = "A. Technician";
  auto w = SessionWriter::Create(path, meta);
  REQUIRE(w.ok());
  const auto ids = test::StoreBaseDetection(**w, test::MakeSyntheticBase());
  REQUIRE((*w)->MarkStepCompleted(Step::kPositionCalibration, "op").ok());
  Acceptance acc;
  acc.Raise(Verdict::kAmber, "rms above its limit");
  REQUIRE((*w)->AddResult(Step::kBaseDetection, "lsq", {{"method", "lsq"}}, {{"rms_mm", 0.01}}, acc,
                          ids, "engineer")
              .ok());
  REQUIRE((*w)->Audit("engineer", Step::kBaseDetection, "looked at it").ok());
}

std::vector<std::int64_t> Ids(const auto& records) {
  std::vector<std::int64_t> out;
  for (const auto& r : records) out.push_back(r.id);
  return out;
}

}  // namespace

TEST_CASE("ReadAll holds exactly what the table readers return", "[session]") {
  test::TempDir dir;
  const std::string path = dir.File("s.drillcal");
  WriteSession(path);
  const auto before = test::SnapshotDir(dir.path());

  auto all = SessionReader::ReadAll(path);
  REQUIRE(all.ok());
  auto r = SessionReader::Open(path);
  REQUIRE(r.ok());
  CHECK(all->path == path);
  CHECK(all->stored_schema_version == kSchemaVersion);
  CHECK(all->stored_schema_version == (*r)->stored_schema_version());
  auto s = (*r)->Session();
  REQUIRE(s.ok());
  CHECK(all->session.uuid == s->uuid);
  CHECK(all->session.metadata.cell == "Cell 3");
  CHECK(all->session.metadata.workpiece == "WP-17");
  CHECK(all->session.metadata.operator_name == "A. Technician");
  auto ms = (*r)->Measurements();
  REQUIRE(ms.ok());
  REQUIRE(all->measurements.size() == ms->size());
  CHECK(Ids(all->measurements) == Ids(*ms));
  for (std::size_t i = 0; i < ms->size(); ++i) {
    CHECK(all->measurements[i].kind == (*ms)[i].kind);
    CHECK(all->measurements[i].payload == (*ms)[i].payload);
    CHECK(all->measurements[i].image_bytes == (*ms)[i].image_bytes);
  }
  auto results = (*r)->Results();
  REQUIRE(results.ok());
  REQUIRE(all->results.size() == 1);
  CHECK(Ids(all->results) == Ids(*results));
  CHECK(all->results[0].verdict == Verdict::kAmber);
  CHECK(all->results[0].summary == (*results)[0].summary);
  auto audit = (*r)->AuditLog();
  REQUIRE(audit.ok());
  CHECK(Ids(all->audit) == Ids(*audit));
  CHECK(all->audit.back().what == "looked at it");
  auto events = (*r)->StepEvents();
  REQUIRE(events.ok());
  CHECK(Ids(all->step_events) == Ids(*events));
  REQUIRE(all->step_events.size() == 1);
  CHECK(all->step_events[0].completed);
  auto resume = (*r)->Resume();
  REQUIRE(resume.ok());
  CHECK(all->resume.complete == resume->complete);
  CHECK(all->resume.step == resume->step);
  CHECK(all->resume.message == resume->message);
  CHECK(test::SnapshotDir(dir.path()) == before);  // read-only
}

TEST_CASE("ReadAll of an older schema reads through the migrated copy", "[session]") {
  auto all =
      SessionReader::ReadAll(std::string(DRILLCAL_SESSION_FIXTURE_DIR) + "/session_v1.drillcal");
  REQUIRE(all.ok());
  CHECK(all->stored_schema_version == 1);
  CHECK_FALSE(all->session.uuid.empty());
  CHECK_FALSE(all->measurements.empty());
  CHECK_FALSE(all->results.empty());
}

TEST_CASE("ReadAll reports a file it cannot open as Open does, a damaged table as corrupt",
          "[session]") {
  test::TempDir dir;
  SECTION("no such file") {
    const std::string path = dir.File("missing.drillcal");
    auto all = SessionReader::ReadAll(path);
    auto open = SessionReader::Open(path);
    REQUIRE_FALSE(all.ok());
    REQUIRE_FALSE(open.ok());
    CHECK(all.error().code == open.error().code);
    CHECK(all.error().message == open.error().message);
  }
  SECTION("a stored payload that is not JSON") {
    const std::string path = dir.File("s.drillcal");
    WriteSession(path);
    REQUIRE(
        test::ExecOnFile(path,
                         "PRAGMA ignore_check_constraints = ON; DROP TRIGGER measurement_no_update;"
                         "UPDATE measurement SET payload_json = '{not json' WHERE id = 2;")
            .ok());
    REQUIRE(SessionReader::Open(path).ok());  // the session row is fine
    auto all = SessionReader::ReadAll(path);
    REQUIRE_FALSE(all.ok());
    INFO(all.error().message);
    CHECK(all.error().code == ErrorCode::kCorrupt);
    CHECK(all.error().message.find("'" + path + "' cannot be read: ") == 0);
    CHECK(all.error().message.find("measurement 2 is not valid JSON") != std::string::npos);
  }
}

}  // namespace drillcal::session
