// Session library: list and search the sessions of a folder.
#include "core/session/session_library.h"
#include "core/session/session_writer.h"
#include "tests/core/session/session_test_util.h"

#include <catch2/catch.hpp>

#include <filesystem>

namespace drillcal::session {
namespace {

void Make(const std::string& path, const std::string& cell, const std::string& workpiece,
          const std::string& op, const std::string& created, std::optional<Verdict> verdict) {
  SessionMetadata m;
  m.cell = cell;
  m.workpiece = workpiece;
  m.operator_name = op;
  m.created_utc = created;
  auto w = SessionWriter::Create(path, m);
  REQUIRE(w.ok());
  if (verdict) {
    Acceptance a;
    a.verdict = *verdict;
    REQUIRE((*w)->AddResult(Step::kBaseDetection, "lsq", {}, {}, a).ok());
  }
}

std::vector<std::string> Names(const std::vector<SessionListing>& list) {
  std::vector<std::string> out;
  for (const auto& l : list) out.push_back(std::filesystem::path(l.path).filename().string());
  return out;
}

TEST_CASE(
    "sessions are listed newest first and filtered by date, cell, workpiece, operator, verdict",
    "[session][library]") {
  test::TempDir dir;
  Make(dir.File("a.drillcal"), "Cell 3 / KR500", "WING-L-0042", "Anna", "2024-05-01T08:00:00.000Z",
       Verdict::kGreen);
  Make(dir.File("b.drillcal"), "Cell 3 / KR500", "WING-R-0043", "Ben", "2024-05-02T09:30:00.000Z",
       Verdict::kRed);
  Make(dir.File("c.drillcal"), "Cell 7 / KR1000", "FUSELAGE-7", "Anna", "2024-06-15T14:00:00.000Z",
       std::nullopt);
  Make(dir.File("d.drillcal"), "cell 7 / kr1000", "wing-l-0050", "Chen", "2024-06-16T07:45:00.000Z",
       Verdict::kAmber);
  test::WriteBytes(dir.File("broken.drillcal"), "not a session");
  test::WriteBytes(dir.File("notes.txt"), "ignored: wrong extension");
  std::filesystem::create_directory(dir.File("archive"));
  Make(dir.File("archive/old.drillcal"), "Cell 3 / KR500", "WING-L-0001", "Anna",
       "2023-01-01T00:00:00.000Z", Verdict::kGreen);

  auto all = ListSessions(dir.path());
  REQUIRE(all.ok());
  CHECK(Names(*all) == std::vector<std::string>{"d.drillcal", "c.drillcal", "b.drillcal",
                                                "a.drillcal", "broken.drillcal"});
  const SessionListing& broken = all->back();
  CHECK_FALSE(broken.readable);
  CHECK(broken.error.find("not an SQLite database") != std::string::npos);
  const SessionListing& d = all->front();
  CHECK(d.verdict == Verdict::kAmber);
  CHECK(d.verdict_result_id == 1);
  CHECK(d.operator_name == "Chen");
  CHECK(d.resume.step == Step::kPositionCalibration);
  CHECK((*all)[1].verdict == std::nullopt);

  auto query = [&](SessionFilter f) {
    auto r = ListSessions(dir.path(), f);
    REQUIRE(r.ok());
    return Names(*r);
  };
  SessionFilter f;
  f.cell = "cell 3";
  CHECK(query(f) ==
        std::vector<std::string>{"b.drillcal", "a.drillcal"});  // case-insensitive, no broken file
  f = {};
  f.workpiece = "WING-L";
  CHECK(query(f) == std::vector<std::string>{"d.drillcal", "a.drillcal"});
  f = {};
  f.operator_name = "anna";
  CHECK(query(f) == std::vector<std::string>{"c.drillcal", "a.drillcal"});
  f = {};
  f.verdict = Verdict::kGreen;
  CHECK(query(f) == std::vector<std::string>{"a.drillcal"});
  f = {};
  f.from_date = "2024-05-02";
  f.to_date = "2024-06-15";  // the whole day
  CHECK(query(f) == std::vector<std::string>{"c.drillcal", "b.drillcal"});
  f = {};
  f.from_date = "2024-06-16T07:00:00Z";
  CHECK(query(f) == std::vector<std::string>{"d.drillcal"});
  f = {};
  f.operator_name = "Anna";
  f.recursive = true;
  CHECK(query(f) == std::vector<std::string>{"c.drillcal", "a.drillcal", "old.drillcal"});
  f = {};
  f.cell = "Cell 9";
  CHECK(query(f).empty());
}

TEST_CASE("bad library queries are refused", "[session][library]") {
  test::TempDir dir;
  SessionFilter f;
  f.from_date = "01.05.2024";
  auto r = ListSessions(dir.path(), f);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kInvalidArgument);
  CHECK(r.error().message.find("YYYY-MM-DD") != std::string::npos);
  auto missing = ListSessions(dir.File("nope"));
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().message.find("is not a folder") != std::string::npos);
  auto empty = ListSessions(dir.path());
  REQUIRE(empty.ok());
  CHECK(empty->empty());
}

}  // namespace
}  // namespace drillcal::session
