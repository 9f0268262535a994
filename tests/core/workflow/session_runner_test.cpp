// SessionRunner: the one object through which the GUI worker, `simulate --save` and the tests run
// and record the steps of a session; and `session resolve` of what it stored.
#include "core/workflow/session_runner.h"

#include "core/codec/json_codec.h"
#include "core/session/measurement_kinds.h"
#include "core/session/session_check.h"
#include "core/session/session_reader.h"
#include "core/session/session_resolve.h"
#include "core/session/session_writer.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/open_session.h"
#include "core/workflow/sim_cell_io.h"

#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

std::string TempSession(const std::string& name) {
  const std::string path =
      "/tmp/drillcal_runner_" + name + "_" + std::to_string(::getpid()) + ".drillcal";
  std::remove(path.c_str());
  return path;
}

// A session of the default virtual cell (seed `seed`), every step run and recorded; `cfg_edit`
// changes the configuration first (e.g. the acceptance limits).
std::string RecordSession(const std::string& name, std::uint64_t seed,
                          const std::function<void(CellConfig&)>& cfg_edit = {}) {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = seed;
  sim::VirtualCell cell(vc);
  CellConfig cfg = CellConfigForVirtualCell(cell);
  if (cfg_edit) cfg_edit(cfg);
  const std::string path = TempSession(name);
  session::SessionMetadata meta;
  meta.cell = cfg.cell_name;
  meta.operator_name = "runner test";
  auto w = session::SessionWriter::Create(path, meta);
  REQUIRE(w.ok());
  SimCellIo io(cell);
  auto run = RunWholeProcedure(io, cfg, w->get(), "runner test");
  if (!run) FAIL(run.error().message);
  REQUIRE((*w)->Close().ok());
  return path;
}

}  // namespace

TEST_CASE("A recorded session has each step's start and completion in order") {
  const std::string path = RecordSession("events", 11);
  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto events = (*reader)->StepEvents();
  REQUIRE(events.ok());
  std::vector<std::string> seen;
  for (const auto& e : *events)
    seen.push_back(std::string(session::StepName(e.step)) + (e.completed ? " done" : " started"));
  const std::vector<std::string> expected = {
      "position_calibration started", "position_calibration done", "direction_calibration started",
      "direction_calibration done",   "laser_calibration started", "laser_calibration done",
      "laser_zeroing started",        "laser_zeroing done",        "base_detection started",
      "base_detection done"};
  CHECK(seen == expected);
  std::remove(path.c_str());
}

TEST_CASE("A step out of order is refused before anything is recorded") {
  sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  const std::string path = TempSession("order");
  auto w = session::SessionWriter::Create(path, {});
  REQUIRE(w.ok());
  CalibrationSession state(path, cfg);
  SessionRunner runner(state, w->get(), "runner test");
  SimCellIo io(cell);
  auto r = runner.RunDirection(io);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error().message, Catch::Contains("position"));
  REQUIRE((*w)->Close().ok());
  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  CHECK((*reader)->StepEvents()->empty());
  CHECK((*reader)->Measurements()->empty());
  std::remove(path.c_str());
}

TEST_CASE("Every stored frame re-solved with its stored options and limits gives its verdict") {
  // Tight limits (so that verdicts other than green occur) and a normal uncertainty the
  // two-hole run raises from its plane fit: both must come back from the file, not from defaults.
  for (const bool tight : {false, true}) {
    const std::string path =
        RecordSession(tight ? "resolve_tight" : "resolve", 21, [&](CellConfig& c) {
          if (tight) {
            c.limits.rms_green_mm = 0.001;
            c.limits.max_green_mm = 0.001;
            c.limits.target_sigma_green_mm = 0.001;
          }
        });
    std::vector<session::ResultRecord> stored;
    {
      auto reader = session::SessionReader::Open(path);
      REQUIRE(reader.ok());
      auto results = (*reader)->Results(session::Step::kBaseDetection);
      REQUIRE(results.ok());
      stored = *results;
    }
    REQUIRE(stored.size() == 3);  // direct, least squares, two-hole
    int not_green = 0;
    for (const auto& rec : stored) {
      CAPTURE(tight, rec.method);
      REQUIRE(rec.options.contains("acceptance_limits"));
      std::vector<std::string> notes;
      auto req = session::ResolveRequestFor(rec, &notes);
      if (!req) FAIL(req.error().message);
      CHECK(notes.empty());
      auto out = session::ResolveBaseDetection(path, *req);
      if (!out) FAIL(out.error().message);
      CHECK(out->acceptance.verdict == rec.verdict);
      CHECK(out->acceptance.reasons == rec.reasons);
      auto summary = codec::FromJson<BaseDetectionSummary>(rec.summary);
      REQUIRE(summary.ok());
      const Rigid3 a = summary->actual_from_nominal, b = out->summary.actual_from_nominal;
      CHECK((a.matrix() - b.matrix()).cwiseAbs().maxCoeff() < 1e-9);
      if (rec.verdict != Verdict::kGreen) ++not_green;
    }
    if (tight) CHECK(not_green > 0);
    std::remove(path.c_str());
  }
}

TEST_CASE("Malformed stored limits or check holes stop a re-solve with the result named") {
  session::ResultRecord rec;
  rec.id = 7;
  rec.step = session::Step::kBaseDetection;
  rec.method = "lsq";
  rec.options = codec::ToJson(BaseDetectionOptions{});
  SECTION("limits of the wrong type") {
    rec.options["acceptance_limits"] = "tight";
    auto r = session::ResolveRequestFor(rec);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error().message, Catch::Contains("acceptance limits of result 7"));
  }
  SECTION("a check hole that is not a name") {
    rec.options["check_ids"] = nlohmann::json::array({"P1", 3});
    auto r = session::ResolveRequestFor(rec);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error().message, Catch::Contains("check_ids[1] of result 7"));
  }
  SECTION("a result from before limits were stored gets the defaults and says so") {
    std::vector<std::string> notes;
    auto r = session::ResolveRequestFor(rec, &notes);
    REQUIRE(r.ok());
    REQUIRE(notes.size() == 1);
    CHECK_THAT(notes[0], Catch::Contains("default limits"));
  }
}

namespace {

// Passes every measurement on to the session; after the `kill_after`-th datum hole observation is
// committed the process is killed (SIGKILL: no destructor, no close, as a power cut or crash).
class KillAfterHoles : public MeasurementSink {
 public:
  KillAfterHoles(MeasurementSink& next, int kill_after) : next_(next), kill_after_(kill_after) {}
  Result<std::int64_t> Record(session::Step step, const std::string& kind,
                              const nlohmann::json& payload, const cv::Mat& image) override {
    auto id = next_.Record(step, kind, payload, image);
    if (kind == session::kinds::kHoleObservation && ++holes_ == kill_after_) ::raise(SIGKILL);
    return id;
  }

 private:
  MeasurementSink& next_;
  int kill_after_;
  int holes_ = 0;
};

std::vector<std::int64_t> HoleObservationIds(const std::string& path) {
  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto m = (*reader)->Measurements(session::Step::kBaseDetection, session::kinds::kHoleObservation);
  REQUIRE(m.ok());
  std::vector<std::int64_t> ids;
  for (const auto& rec : *m) ids.push_back(rec.id);
  return ids;
}

// A first process (forked) that records steps 1-3 of a new session at `path` and is killed
// (SIGKILL) in step 4 right after its `kill_after`-th datum hole was committed; true when it died
// that way.
bool RecordUntilKilled(const sim::VirtualCellConfig& vc, const CellConfig& cfg,
                       const std::string& path, int kill_after) {
  NewSession request;
  request.cell = cfg.cell_name;
  request.workpiece = "WP-RESUME";
  request.operator_name = "runner test";
  const pid_t child = ::fork();
  if (child < 0) return false;
  if (child == 0) {
    sim::VirtualCell cell(vc);
    SimCellIo io(cell);
    auto s = OpenSession::Create(path, request, cfg);
    if (!s) ::_exit(10);
    SessionRunner& runner = (*s)->runner();
    if (!runner.RunPosition(io) || !runner.RunDirection(io) || !runner.RunLaser(io)) ::_exit(11);
    KillAfterHoles killer(runner.sink(), kill_after);
    (void)runner.RunBase(io, BaseChoice::kThreeHole, &killer);
    ::_exit(12);  // not reached: killed inside RunBase
  }
  int status = 0;
  return ::waitpid(child, &status, 0) == child && WIFSIGNALED(status) &&
         WTERMSIG(status) == SIGKILL;
}

}  // namespace

TEST_CASE("A step 4 killed after two of four datum holes resumes with those two kept") {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = 23;
  const CellConfig cfg = CellConfigForVirtualCell(sim::VirtualCell(vc));
  REQUIRE(cfg.datum_holes.size() == 4);
  const std::string path = TempSession("resume4");
  // The first process: steps 1-3, then step 4 until it dies after the second hole.
  REQUIRE(RecordUntilKilled(vc, cfg, path, 2));
  const std::vector<std::int64_t> before = HoleObservationIds(path);
  REQUIRE(before.size() == 2);

  // A new process resumes: two holes kept, the other two measured, each hole once.
  sim::VirtualCell cell(vc);
  SimCellIo io(cell);
  auto s = OpenSession::Resume(path, cfg, "test");
  REQUIRE(s.ok());
  CalibrationSession& state = (*s)->state();
  REQUIRE(state.kept_holes().size() == 2);
  CHECK(state.kept_holes()[0].id == cfg.datum_holes[0].id);
  CHECK(state.kept_holes()[1].id == cfg.datum_holes[1].id);
  CHECK(state.kept_holes()[0].normal.has_value());  // the first hole's normal, with its sigma
  CHECK(state.kept_holes()[0].normal_sigma_deg > 0);
  auto run = (*s)->runner().RunBase(io, BaseChoice::kThreeHole);
  REQUIRE(run.ok());
  const std::vector<std::int64_t> after = HoleObservationIds(path);
  CHECK(after.size() == 4);
  CHECK(std::vector<std::int64_t>(after.begin(), after.begin() + 2) == before);
  CHECK(state.kept_holes().empty());  // used by the stored run

  // The stored result's inputs are all four observations (the kept two first), its calibration
  // and nominal holes.
  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto results = (*reader)->Results(session::Step::kBaseDetection);
  REQUIRE(results.ok());
  REQUIRE_FALSE(results->empty());
  const auto& inputs = results->back().input_ids;
  for (const std::int64_t id : after)
    CHECK(std::find(inputs.begin(), inputs.end(), id) != inputs.end());
  auto snaps =
      (*reader)->Measurements(session::Step::kBaseDetection, session::kinds::kHeadCalibration);
  REQUIRE(snaps.ok());
  CHECK(snaps->size() == 1);  // the calibration is not recorded a second time
  CHECK(std::find(inputs.begin(), inputs.end(), snaps->front().id) != inputs.end());
  auto audit = (*reader)->AuditLog();
  REQUIRE(audit.ok());
  bool said = false;
  for (const auto& a : *audit)
    said =
        said || a.what.find("measured before the interruption and are kept") != std::string::npos;
  CHECK(said);
  reader->reset();  // a reader open beside the writer keeps it from switching journal modes

  // The frame is as good as an uninterrupted one: within 0.05 mm of the truth at the holes.
  const auto& frame = run->result.frames.at(BaseMethod::kLeastSquares);
  const Rigid3 truth = cell.TrueActualFromNominal();
  for (const auto& h : cfg.datum_holes) {
    const double e = (frame.actual_from_nominal * h.p_mm - truth * h.p_mm).norm();
    INFO(h.id << " error " << e << " mm");
    CHECK(e < 0.05);
  }
  const Status closed = (*s)->Close();
  INFO((closed.ok() ? std::string() : closed.error().message));
  REQUIRE(closed.ok());
  auto check = session::CheckSession(path);
  REQUIRE(check.ok());
  std::remove(path.c_str());
}

TEST_CASE("A resumed step 4 whose steps 1-3 are run again measures every hole again") {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = 29;
  const CellConfig cfg = CellConfigForVirtualCell(sim::VirtualCell(vc));
  const std::string path = TempSession("resume4_rerun");
  REQUIRE(RecordUntilKilled(vc, cfg, path, 3));
  sim::VirtualCell cell(vc);
  SimCellIo io(cell);
  auto s = OpenSession::Resume(path, cfg, "test");
  REQUIRE(s.ok());
  REQUIRE((*s)->state().kept_holes().size() == 3);
  REQUIRE((*s)->runner().RunLaser(io).ok());  // the head changes: the kept holes are dropped
  CHECK((*s)->state().kept_holes().empty());
  REQUIRE((*s)->runner().RunBase(io, BaseChoice::kThreeHole).ok());
  CHECK(HoleObservationIds(path).size() == 3 + 4);
  REQUIRE((*s)->Close().ok());
  std::remove(path.c_str());
}
