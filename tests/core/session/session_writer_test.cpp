#include "core/session/session_writer.h"

#include "core/session/schema.h"
#include "core/session/session_check.h"
#include "core/session/session_reader.h"
#include "drillcal/version.h"
#include "tests/core/session/session_test_util.h"

#include <catch2/catch.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

namespace drillcal::session {
namespace {

SessionMetadata Meta() {
  SessionMetadata m;
  m.cell = "Cell 3 / KR500";
  m.workpiece = "WING-L-0042";
  m.operator_name = "A. Technician";
  m.device_config = {{"robot", {{"type", "kuka"}, {"host", "192.168.1.10"}, {"port", 7000}}},
                     {"laser", {{"type", "il300"}, {"scale", 0.001}}}};
  return m;
}

TEST_CASE("a new session stores its metadata and starts at the first step", "[session]") {
  test::TempDir dir;
  const std::string path = dir.File("s.drillcal");
  auto w = SessionWriter::Create(path, Meta());
  REQUIRE(w.ok());
  CHECK((*w)->path() == path);
  auto rp = (*w)->Resume();
  REQUIRE(rp.ok());
  CHECK_FALSE(rp->complete);
  REQUIRE(rp->step == Step::kPositionCalibration);
  CHECK(rp->measurements_in_step == 0);
  REQUIRE((*w)->Close().ok());
  // Closed sessions have no side files (rollback journal at rest) and no leftover .tmp.
  CHECK_FALSE(std::filesystem::exists(path + "-wal"));
  CHECK_FALSE(std::filesystem::exists(path + ".tmp"));

  auto r = SessionReader::Open(path);
  REQUIRE(r.ok());
  auto s = (*r)->Session();
  REQUIRE(s.ok());
  CHECK(s->metadata.cell == "Cell 3 / KR500");
  CHECK(s->metadata.workpiece == "WING-L-0042");
  CHECK(s->metadata.operator_name == "A. Technician");
  CHECK(s->metadata.software_version == kVersion);
  CHECK(s->metadata.device_config == Meta().device_config);
  CHECK(s->metadata.planned_steps == AllSteps());
  CHECK(s->uuid.size() == 36);
  CHECK((*r)->stored_schema_version() == kSchemaVersion);
  auto audit = (*r)->AuditLog();
  REQUIRE(audit.ok());
  REQUIRE(audit->size() == 1);
  CHECK((*audit)[0].what == "session created");
  // Reading left no side files either.
  CHECK_FALSE(std::filesystem::exists(path + "-wal"));
  CHECK_FALSE(std::filesystem::exists(path + "-shm"));
}

TEST_CASE("measurements, images, results, audit and markers read back exactly", "[session]") {
  test::TempDir dir;
  const std::string path = dir.File("s.drillcal");
  auto w = SessionWriter::Create(path, Meta());
  REQUIRE(w.ok());
  cv::Mat img(48, 64, CV_16UC1);
  cv::randu(img, 0, 65535);
  const nlohmann::json payload = {
      {"value", 0.1 + 0.2}, {"tiny", 4.9e-324}, {"neg", -1234.5678901234567}};
  auto m1 = (*w)->AddMeasurement(Step::kPositionCalibration, "plate_image", payload, img);
  REQUIRE(m1.ok());
  auto m2 = (*w)->AddMeasurement(Step::kPositionCalibration, "note", {{"text", "ok"}});
  REQUIRE(m2.ok());
  CHECK(*m2 == *m1 + 1);
  REQUIRE((*w)->MarkStepCompleted(Step::kPositionCalibration, "op").ok());
  auto m3 =
      (*w)->AddMeasurement(Step::kDirectionCalibration, "direction_image", {{"move_index", 0}});
  REQUIRE(m3.ok());
  Acceptance acc;
  acc.Raise(Verdict::kAmber, "rms 0.07 mm above 0.05 mm");
  auto r1 = (*w)->AddResult(Step::kPositionCalibration, "plate_scale", {{"all_pairs", true}},
                            {{"px_per_mm", 50.25}}, acc, {*m1, *m2}, "engineer");
  REQUIRE(r1.ok());
  auto a1 = (*w)->Audit("engineer", Step::kPositionCalibration, "accepted amber result",
                        {{"result", *r1}});
  REQUIRE(a1.ok());
  auto rp = (*w)->Resume();
  REQUIRE(rp.ok());
  CHECK(rp->step == Step::kDirectionCalibration);
  CHECK(rp->measurements_in_step == 1);
  CHECK(rp->last_measurement_id == *m3);
  CHECK(rp->message ==
        "resume at direction_calibration (1 measurement already taken in this step)");
  w->reset();

  auto r = SessionReader::Open(path);
  REQUIRE(r.ok());
  auto ms = (*r)->Measurements();
  REQUIRE(ms.ok());
  REQUIRE(ms->size() == 3);
  CHECK((*ms)[0].payload == payload);
  CHECK((*ms)[0].payload["value"].get<double>() == 0.1 + 0.2);  // bit-exact
  CHECK((*ms)[0].kind == "plate_image");
  CHECK((*ms)[0].image_bytes > 0);
  CHECK((*ms)[1].image_bytes == 0);
  auto only_dir = (*r)->Measurements(Step::kDirectionCalibration);
  REQUIRE(only_dir.ok());
  REQUIRE(only_dir->size() == 1);
  CHECK(only_dir->front().id == *m3);
  auto png = (*r)->Image(*m1);
  REQUIRE(png.ok());
  const cv::Mat back = cv::imdecode(*png, cv::IMREAD_UNCHANGED);
  REQUIRE(back.type() == CV_16UC1);
  CHECK(cv::norm(back, img, cv::NORM_INF) == 0);  // lossless
  auto none = (*r)->Image(*m2);
  REQUIRE(none.ok());
  CHECK(none->empty());
  CHECK((*r)->Image(999).error().code == ErrorCode::kNotFound);

  auto results = (*r)->Results();
  REQUIRE(results.ok());
  REQUIRE(results->size() == 1);
  const ResultRecord& res = results->front();
  CHECK(res.id == *r1);
  CHECK(res.method == "plate_scale");
  CHECK(res.verdict == Verdict::kAmber);
  CHECK(res.reasons == acc.reasons);
  CHECK(res.input_ids == std::vector<std::int64_t>{*m1, *m2});
  CHECK(res.created_by == "engineer");
  CHECK(res.summary["px_per_mm"].get<double>() == 50.25);
  auto audit = (*r)->AuditLog();
  REQUIRE(audit.ok());
  REQUIRE(audit->size() == 3);
  CHECK((*audit)[1].what ==
        "stored result " + std::to_string(*r1) + " (plate_scale, amber)");  // automatic
  CHECK((*audit)[1].who == "engineer");
  CHECK(audit->back().step == Step::kPositionCalibration);
  CHECK(audit->back().details["result"] == *r1);
  auto events = (*r)->StepEvents();
  REQUIRE(events.ok());
  REQUIRE(events->size() == 1);
  CHECK(events->front().completed);
  auto check = CheckSession(path);
  REQUIRE(check.ok());
  CHECK(check->counts.measurements == 3);
  CHECK(check->counts.images == 1);
  CHECK(check->resume.step == Step::kDirectionCalibration);
}

TEST_CASE("bad input is refused and nothing is stored", "[session]") {
  test::TempDir dir;
  const std::string path = dir.File("s.drillcal");
  auto w = SessionWriter::Create(path, Meta());
  REQUIRE(w.ok());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto bad_nan =
      (*w)->AddMeasurement(Step::kBaseDetection, "hole_observation", {{"pixel", {1.0, nan}}});
  REQUIRE_FALSE(bad_nan.ok());
  CHECK(bad_nan.error().code == ErrorCode::kInvalidArgument);
  CHECK(bad_nan.error().message.find("payload.pixel[1]") != std::string::npos);
  CHECK_FALSE((*w)->AddMeasurement(Step::kBaseDetection, "x", nlohmann::json::array({1, 2})).ok());
  CHECK_FALSE((*w)->AddMeasurement(Step::kBaseDetection, "", {{"a", 1}}).ok());
  CHECK_FALSE((*w)->AddMeasurement(Step::kBaseDetection, "x", {{"a", 1}},
                                   std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9})
                  .ok());
  CHECK_FALSE((*w)->AddMeasurement(Step::kBaseDetection, "x", {{"a", 1}}, cv::Mat()).ok());
  CHECK_FALSE(
      (*w)->AddMeasurement(Step::kBaseDetection, "x", {{"a", 1}}, cv::Mat(4, 4, CV_32FC1)).ok());
  NewResult r;
  r.method = "lsq";
  r.input_ids = {42};
  auto bad_input = (*w)->AddResult(r);
  REQUIRE_FALSE(bad_input.ok());
  CHECK(bad_input.error().message.find("measurement 42 does not exist") != std::string::npos);
  r.input_ids.clear();
  r.derived_from = 7;
  CHECK_FALSE((*w)->AddResult(r).ok());
  r.derived_from.reset();
  r.method.clear();
  CHECK_FALSE((*w)->AddResult(r).ok());
  CHECK_FALSE((*w)->Audit("me", std::nullopt, "").ok());
  w->reset();
  auto check = CheckSession(path);
  REQUIRE(check.ok());
  CHECK(check->counts.measurements == 0);
  CHECK(check->counts.results == 0);
  CHECK(check->counts.audit_entries == 1);  // refused results left no audit entry either

  SECTION("creating over an existing file is refused and leaves it alone") {
    const auto before = test::HashFile(path);
    auto again = SessionWriter::Create(path, Meta());
    REQUIRE_FALSE(again.ok());
    CHECK(again.error().message.find("already exists") != std::string::npos);
    CHECK(test::HashFile(path) == before);
  }
}

TEST_CASE("stored rows are append-only at the database level", "[session]") {
  test::TempDir dir;
  const std::string path = dir.File("s.drillcal");
  {
    auto w = SessionWriter::Create(path, Meta());
    REQUIRE(w.ok());
    REQUIRE((*w)->AddMeasurement(Step::kLaserZeroing, "laser_zero", {{"reading_mm", 1.5}}).ok());
    REQUIRE((*w)->Audit("op", Step::kLaserZeroing, "zeroed").ok());
    REQUIRE((*w)->MarkStepCompleted(Step::kLaserZeroing, "op").ok());
    REQUIRE((*w)->AddResult(Step::kLaserZeroing, "zero", {}, {{"s_z0_mm", 1.5}}, Acceptance{}, {1})
                .ok());
  }
  auto db = SqliteDb::Open(path, OpenMode::kReadWrite);
  REQUIRE(db.ok());
  for (const char* sql :
       {"UPDATE measurement SET payload_json = '{}'", "DELETE FROM measurement",
        "UPDATE audit SET who = 'someone else'", "DELETE FROM audit",
        "UPDATE session SET cell = 'x'", "DELETE FROM step_event",
        "UPDATE result SET verdict = 'red'", "DELETE FROM result_input", "DELETE FROM session"}) {
    INFO(sql);
    auto s = (*db)->Exec(sql);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().message.find("append-only") != std::string::npos);
  }
  // Inserting stays possible.
  CHECK((*db)
            ->Exec("INSERT INTO audit(at_utc, who, step, what, details_json) VALUES ('t', 'w', "
                   "NULL, 'x', '{}')")
            .ok());
}

TEST_CASE("planned steps decide the resume point and completion", "[session]") {
  test::TempDir dir;
  SessionMetadata meta = Meta();
  meta.planned_steps = {Step::kBaseDetection, Step::kExport};
  auto w = SessionWriter::Create(dir.File("s.drillcal"), meta);
  REQUIRE(w.ok());
  CHECK((*w)->Resume()->step == Step::kBaseDetection);
  REQUIRE((*w)->MarkStepCompleted(Step::kBaseDetection, "op").ok());
  CHECK((*w)->Resume()->step == Step::kExport);
  REQUIRE((*w)->MarkStepCompleted(Step::kExport, "op").ok());
  auto done = (*w)->Resume();
  REQUIRE(done.ok());
  CHECK(done->complete);
  CHECK_FALSE(done->step.has_value());
  // Re-opening a step (re-measure) makes it the resume point again.
  REQUIRE((*w)->MarkStepStarted(Step::kBaseDetection, "engineer").ok());
  CHECK((*w)->Resume()->step == Step::kBaseDetection);
}

TEST_CASE("step names round-trip", "[session]") {
  for (Step s : AllSteps()) CHECK(ParseStep(StepName(s)) == s);
  CHECK_FALSE(ParseStep("Export").has_value());
  CHECK_FALSE(ParseStep("").has_value());
}

}  // namespace
}  // namespace drillcal::session
