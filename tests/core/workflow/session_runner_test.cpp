// SessionRunner: the one object through which the GUI worker, `simulate --save` and the tests run
// and record the steps of a session; and `session resolve` of what it stored.
#include "core/workflow/session_runner.h"

#include "core/codec/json_codec.h"
#include "core/session/session_reader.h"
#include "core/session/session_resolve.h"
#include "core/session/session_writer.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/sim_cell_io.h"

#include <catch2/catch.hpp>
#include <unistd.h>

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
