// Schema migration: a real schema v1 file (checked in, written by make_v1_fixture) is read through
// an in-memory migration and continued through a migrated COPY; the original never changes.
#include "core/session/migration.h"

#include "core/codec/json_codec.h"
#include "core/session/measurement_kinds.h"
#include "core/session/schema.h"
#include "core/session/session_check.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "tests/core/session/session_test_util.h"
#include "tests/core/session/synthetic_session.h"

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>

namespace drillcal::session {
namespace {

const std::string kFixture = std::string(DRILLCAL_SESSION_FIXTURE_DIR) + "/session_v1.drillcal";

void CheckV1Content(const SessionReader& r) {
  CHECK(r.stored_schema_version() == 1);
  auto s = r.Session();
  REQUIRE(s.ok());
  CHECK(s->metadata.cell == "Cell 1 / KR500 (v1)");
  CHECK(s->metadata.workpiece == "FUSELAGE-7");
  CHECK(s->metadata.operator_name == "B. Veteran");
  CHECK(s->metadata.software_version == "0.0.9");
  CHECK(s->metadata.created_utc == "2023-11-02T08:15:00.000Z");
  CHECK(s->metadata.device_config["robot"]["host"] == "10.0.0.5");
  CHECK(s->metadata.planned_steps == AllSteps());
  auto ms = r.Measurements();
  REQUIRE(ms.ok());
  REQUIRE(ms->size() == 7);
  const test::SyntheticBase truth = test::MakeSyntheticBase();
  auto captures = r.Measurements(Step::kBaseDetection, kinds::kHoleObservation);
  REQUIRE(captures.ok());
  REQUIRE(captures->size() == truth.captures.size());
  for (std::size_t i = 0; i < captures->size(); ++i) {
    auto c = codec::FromJson<HoleCapture>((*captures)[i].payload);
    REQUIRE(c.ok());
    CHECK(c->hole_id == truth.captures[i].hole_id);
    CHECK(c->observation.pixel == truth.captures[i].observation.pixel);  // exact doubles
    CHECK(c->observation.laser_mm == truth.captures[i].observation.laser_mm);
    auto png = r.Image((*captures)[i].id);
    REQUIRE(png.ok());
    const cv::Mat img = cv::imdecode(*png, cv::IMREAD_UNCHANGED);
    REQUIRE_FALSE(img.empty());
    CHECK(img.at<std::uint8_t>(3, 3) == 40 + static_cast<int>(i));
  }
  // The v1 head calibration has no approach axis: it reads as +Z.
  auto cal = r.Measurements(Step::kBaseDetection, kinds::kHeadCalibration);
  REQUIRE(cal.ok());
  REQUIRE(cal->size() == 1);
  CHECK_FALSE(cal->front().payload["calibration"].contains("approach_axis"));
  auto snap = codec::FromJson<HeadCalibrationSnapshot>(cal->front().payload);
  REQUIRE(snap.ok());
  CHECK(snap->calibration.approach_axis == ToolApproachAxis::kZ);
  CHECK(snap->calibration.px_per_mm == truth.calibration.px_per_mm);
  auto results = r.Results();
  REQUIRE(results.ok());
  REQUIRE(results->size() == 1);
  const ResultRecord& res = results->front();
  CHECK(res.method == "lsq");
  CHECK(res.verdict == Verdict::kGreen);
  CHECK(res.created_by == "unknown (schema v1)");
  CHECK(res.reasons.empty());
  // v1 recorded no inputs: the migration links the measurements of the step taken before the
  // result.
  CHECK(res.input_ids == std::vector<std::int64_t>{2, 3, 4, 5, 6, 7});
  auto summary = codec::FromJson<BaseDetectionSummary>(res.summary);
  REQUIRE(summary.ok());
  CHECK(CompareFrames(summary->actual_from_nominal, truth.truth).translation_mm == 0.0);
  auto audit = r.AuditLog();
  REQUIRE(audit.ok());
  REQUIRE(audit->size() == 3);  // two v1 entries + the migration
  CHECK((*audit)[0].what == "session created");
  CHECK((*audit)[1].what == "laser zeroed");
  CHECK((*audit)[2].what == "migrated from session schema v1 to v2");
  CHECK_FALSE((*audit)[0].step.has_value());
  auto events = r.StepEvents();
  REQUIRE(events.ok());
  REQUIRE(events->size() == 1);
  CHECK(events->front().step == Step::kLaserZeroing);
  CHECK(events->front().completed);
  auto resume = r.Resume();
  REQUIRE(resume.ok());
  CHECK(resume->step == Step::kPositionCalibration);
}

TEST_CASE("the checked-in v1 fixture reads through an in-memory migration without changing",
          "[session][migration]") {
  REQUIRE(std::filesystem::exists(kFixture));
  const auto before = test::SnapshotDir(DRILLCAL_SESSION_FIXTURE_DIR);
  {
    auto r = SessionReader::Open(kFixture);
    REQUIRE(r.ok());
    CheckV1Content(**r);
    auto check = CheckSession(kFixture);
    REQUIRE(check.ok());
    CHECK(check->schema_version == 1);
    CHECK(check->needs_migration);
    CHECK(check->counts.measurements == 7);
  }
  CHECK(test::SnapshotDir(DRILLCAL_SESSION_FIXTURE_DIR) == before);  // same bytes, no side files
}

TEST_CASE("the v1 writer of the tests still produces what the fixture holds",
          "[session][migration]") {
  test::TempDir dir;
  const std::string fresh = dir.File("fresh_v1.drillcal");
  REQUIRE(test::WriteV1Session(fresh, test::MakeSyntheticBase()).ok());
  auto r = SessionReader::Open(fresh);
  REQUIRE(r.ok());
  CheckV1Content(**r);
}

TEST_CASE("continuing a v1 session migrates a copy and never the original",
          "[session][migration]") {
  test::TempDir dir;
  const std::string original = dir.File("old.drillcal");
  std::filesystem::copy_file(kFixture, original);
  const auto hash = test::HashFile(original);

  SECTION("refused when migration is not wanted") {
    OpenOptions no;
    no.migrate_older = false;
    auto w = SessionWriter::Open(original, no);
    REQUIRE_FALSE(w.ok());
    CHECK(w.error().code == ErrorCode::kUnsupported);
    CHECK(w.error().message.find("older session schema v1") != std::string::npos);
    CHECK(test::SnapshotDir(dir.path()).size() == 1);
  }

  SECTION("default: <stem>.v2.drillcal next to it") {
    auto w = SessionWriter::Open(original);
    REQUIRE(w.ok());
    const std::string copy = dir.File("old.v2.drillcal");
    CHECK((*w)->path() == copy);
    CHECK((*w)->migrated_from() == original);
    CHECK((*w)->migrated_from_version() == 1);
    auto id = (*w)->AddMeasurement(Step::kPositionCalibration, "note",
                                   {{"text", "continued after migration"}});
    REQUIRE(id.ok());
    CHECK(*id == 8);
    w->reset();
    CHECK(test::HashFile(original) == hash);
    auto check = CheckSession(copy);
    REQUIRE(check.ok());
    CHECK(check->schema_version == kSchemaVersion);
    CHECK_FALSE(check->needs_migration);
    CHECK(check->counts.measurements == 8);
    auto r = SessionReader::Open(copy);
    REQUIRE(r.ok());
    auto audit = (*r)->AuditLog();
    REQUIRE(audit.ok());
    CHECK(audit->back().what == "migrated from session schema v1 to v2");
    // A second attempt does not overwrite the copy.
    auto again = SessionWriter::Open(original);
    REQUIRE_FALSE(again.ok());
    CHECK(again.error().message.find("already exists") != std::string::npos);
    CHECK(test::HashFile(original) == hash);
    // Only the original and the copy are in the folder.
    const auto files = test::SnapshotDir(dir.path());
    CHECK(files.size() == 2);
  }

  SECTION("to an explicit path") {
    OpenOptions opt;
    opt.migrated_copy_path = dir.File("elsewhere.drillcal");
    opt.who = "engineer";
    auto w = SessionWriter::Open(original, opt);
    REQUIRE(w.ok());
    CHECK((*w)->path() == opt.migrated_copy_path);
    w->reset();
    auto r = SessionReader::Open(opt.migrated_copy_path);
    REQUIRE(r.ok());
    CHECK((*r)->AuditLog()->back().who == "engineer");
    CHECK(test::HashFile(original) == hash);
  }
}

TEST_CASE("migration of a v1 file with a broken row fails cleanly", "[session][migration]") {
  test::TempDir dir;
  const std::string original = dir.File("bad.drillcal");
  REQUIRE(test::WriteV1Session(original, test::MakeSyntheticBase()).ok());
  // A step name v2 does not know: the copy cannot be made consistent.
  REQUIRE(
      test::ExecOnFile(original,
                       "INSERT INTO measurement(step, kind, taken_at, data) VALUES ('calibrate', "
                       "'x', 't', '{}')")
          .ok());
  const auto hash = test::HashFile(original);
  auto w = SessionWriter::Open(original);
  REQUIRE_FALSE(w.ok());
  CHECK(w.error().message.find("migrating session schema v1 to v2 failed") != std::string::npos);
  CHECK(test::HashFile(original) == hash);
  CHECK(test::SnapshotDir(dir.path()).size() == 1);  // no half-written copy left behind
  auto r = SessionReader::Open(original);
  REQUIRE_FALSE(r.ok());
}

}  // namespace
}  // namespace drillcal::session
