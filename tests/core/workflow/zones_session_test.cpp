// Step 4 zone by zone inside a recorded session (issue 15 item 6): the session runner measures
// every zone, stores one base run per zone (its result options name the zone, its inputs are its
// own holes), a resumed session has each zone's run back with its base index, each zone's frame is
// an export candidate of its own base, and a re-solve of one zone stays in that zone.
#include "core/session/measurement_kinds.h"
#include "core/session/session_reader.h"
#include "core/workflow/open_session.h"
#include "core/workflow/session_recording.h"
#include "core/workflow/session_restore.h"
#include "core/workflow/session_runner.h"
#include "tests/core/workflow/bent_cell.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

std::string TempSession(const std::string& name) {
  const std::string path =
      "/tmp/drillcal_zones_" + name + "_" + std::to_string(::getpid()) + ".drillcal";
  std::remove(path.c_str());
  return path;
}

NewSession Request(const CellConfig& cfg) {
  NewSession r;
  r.cell = cfg.cell_name;
  r.workpiece = "WING-SKIN";
  r.operator_name = "zone test";
  return r;
}

// Ids of the zone's hole observations (first captures and repeats) in `holes`.
std::set<std::int64_t> HoleIds(const BaseStepResult& b) {
  std::set<std::int64_t> ids;
  for (const DatumMeasurement& d : b.holes) {
    ids.insert(d.measurement_id);
    for (const DatumRepeat& r : d.repeats) ids.insert(r.measurement_id);
  }
  return ids;
}

}  // namespace

TEST_CASE("A zoned session stores one base run per zone and a resumed session has them back") {
  BentCell b(0.4);
  const std::string path = TempSession("store");
  PhysicalCellIo io(*b.cell);
  auto s = OpenSession::Create(path, Request(b.cfg), b.cfg);
  if (!s) FAIL(s.error().message);
  SessionRunner& runner = (*s)->runner();

  // Step 4 as one frame is refused on a zoned cell, before anything moves.
  REQUIRE(runner.RunPosition(io).ok());
  REQUIRE(runner.RunDirection(io).ok());
  REQUIRE(runner.RunLaser(io).ok());
  const XyzAbc before = b.cell->ReportedPose();
  auto whole = runner.RunBase(io, BaseChoice::kThreeHole);
  REQUIRE_FALSE(whole.ok());
  CHECK(whole.error().message.find("3 compensation zones") != std::string::npos);
  CHECK(b.cell->ReportedPose().ToArray() == before.ToArray());

  auto zones = runner.RunZones(io);
  if (!zones) FAIL(zones.error().message);
  REQUIRE(zones->size() == 3);
  const CalibrationSession& state = (*s)->state();
  REQUIRE(state.base_runs().size() == 3);
  std::map<int, Rigid3> frames;
  for (int z = 0; z < 3; ++z) {
    const BaseRun& run = state.base_runs()[z];
    INFO("zone " << z);
    CHECK(run.zone == z);
    CHECK(run.zone_name == b.cfg.zones[z].name);
    CHECK(run.base_index == b.cfg.zones[z].base_index);
    CHECK(run.result.holes.size() == 4);
    CHECK(run.program_holes.size() == b.cfg.zones[z].program_holes.size());
    REQUIRE(run.result.frames.count(BaseMethod::kLeastSquares));
    frames[z] = run.result.frames.at(BaseMethod::kLeastSquares).actual_from_nominal;
  }
  // Each zone's frame is a candidate of its own base, named by its zone.
  const auto newest = state.NewestZoneRuns();
  REQUIRE(newest.size() == 3);
  for (int z = 0; z < 3; ++z) {
    REQUIRE(newest[z] != nullptr);
    auto c = state.Candidate({newest[z]->number, BaseMethod::kLeastSquares});
    REQUIRE(c.has_value());
    CHECK(c->base_index == b.cfg.zones[z].base_index);
    CHECK(c->zone == b.cfg.zones[z].name);
    CHECK(c->Describe().find("zone '" + b.cfg.zones[z].name + "'") != std::string::npos);
    auto rq = state.RobotWriteRequestFor(path, c->ref, std::nullopt, "zone test");
    REQUIRE(rq.ok());
    CHECK(rq->frame.base_index == b.cfg.zones[z].base_index);
  }

  // A re-solve of zone 1 (one hole excluded) stays in zone 1 with its base.
  const std::string excluded = b.cfg.zones[1].datum_hole_ids[2];
  auto derived = runner.ExcludeHole(2, excluded, "burr seen on the edge");
  if (!derived) FAIL(derived.error().message);
  CHECK(derived->zone == 1);
  CHECK(derived->base_index == b.cfg.zones[1].base_index);
  CHECK(derived->result.excluded.count(excluded) == 1);
  CHECK(state.NewestZoneRuns()[1]->number == 4);
  REQUIRE((*s)->Close().ok());

  // The stored results: each zone's inputs hold its own holes and none of another zone's.
  {
    auto reader = session::SessionReader::Open(path);
    REQUIRE(reader.ok());
    auto results = (*reader)->Results(session::Step::kBaseDetection);
    REQUIRE(results.ok());
    auto restored = RestoreSession(**reader);
    if (!restored) FAIL(restored.error().message);
    REQUIRE(restored->zone_runs.size() == 3);
    CHECK_FALSE(restored->base.has_value());
    for (const auto& r : *results) {
      auto zone = StoredZoneOf(r.options, "result");
      REQUIRE(zone.ok());
      REQUIRE(zone->has_value());
      const int z = (*zone)->index;
      const std::set<std::int64_t> inputs(r.input_ids.begin(), r.input_ids.end());
      for (int k = 0; k < 3; ++k) {
        for (std::int64_t id : HoleIds(state.base_runs()[k].result)) {
          INFO("result " << r.id << " of zone " << z << ", hole observation " << id << " of zone "
                         << k);
          CHECK(inputs.count(id) == (k == z ? 1u : 0u));
        }
      }
    }
    for (int z = 0; z < 3; ++z) {
      const RestoredZoneRun& zr = restored->zone_runs[z];
      CHECK(zr.zone == z);
      CHECK(zr.name == b.cfg.zones[z].name);
      CHECK(zr.base.holes.size() == 4);
    }
    // Zone 1's newest is the re-solve without the excluded hole.
    CHECK(restored->zone_runs[1].base.excluded.count(excluded) == 1);
  }

  // Resumed: every zone's run back, exportable to its own base, the frames as stored.
  auto resumed = OpenSession::Resume(path, b.cfg, "zone test");
  if (!resumed) FAIL(resumed.error().message);
  const CalibrationSession& again = (*resumed)->state();
  REQUIRE(again.base_runs().size() == 3);
  for (int z = 0; z < 3; ++z) {
    const BaseRun& run = again.base_runs()[z];
    INFO("zone " << z);
    CHECK(run.zone == z);
    CHECK(run.base_index == b.cfg.zones[z].base_index);
    const Rigid3 f = run.result.frames.at(BaseMethod::kLeastSquares).actual_from_nominal;
    if (z != 1) CHECK((f.matrix() - frames[z].matrix()).norm() < 1e-9);
    CHECK(again.Candidate({run.number, BaseMethod::kLeastSquares}).has_value());
  }
  REQUIRE((*resumed)->Close().ok());
  std::remove(path.c_str());
}

TEST_CASE("The whole procedure on a zoned cell runs step 4 zone by zone") {
  BentCell b(0.4, 977);
  PhysicalCellIo io(*b.cell);
  std::vector<std::string> said;
  auto run = RunWholeProcedure(io, b.cfg, nullptr, "zone test",
                               [&](const std::string& line) { said.push_back(line); });
  if (!run) FAIL(run.error().message);
  REQUIRE(run->zones.size() == 3);
  CHECK(run->base.frames.empty());
  CHECK(said.back() == "5/5 base detection, zone by zone");
  for (int z = 0; z < 3; ++z) {
    CHECK(run->zones[z].index == z);
    CHECK(run->zones[z].name == b.cfg.zones[z].name);
    CHECK(run->zones[z].base.frames.count(BaseMethod::kLeastSquares) == 1);
  }
}

TEST_CASE("A zone's outline is the hull of its holes in their plane, in order") {
  // Four corners and one inside, on a tilted plane: the outline is the four corners, in order.
  const Eigen::Vector3d o(1000, 200, 500), u = Eigen::Vector3d(1, 0, 0.2).normalized(),
                                           v = Eigen::Vector3d(0, 1, -0.1).normalized();
  const std::vector<Eigen::Vector3d> pts = {o, o + 900 * u, o + 50 * u + 40 * v,
                                            o + 900 * u + 400 * v, o + 400 * v};
  const auto hull = ZoneOutline(pts);
  REQUIRE(hull.size() == 4);
  for (const auto& p : hull) CHECK((p - pts[2]).norm() > 1.0);  // the inner point is not on it
  // Consecutive corners are neighbours (no diagonal): each edge is 900 or 400 mm long.
  for (std::size_t i = 0; i < 4; ++i) {
    const double len = (hull[(i + 1) % 4] - hull[i]).norm();
    CHECK((std::abs(len - 900) < 1e-6 || std::abs(len - 400) < 1e-6));
  }
  // Too few points or a line: the points themselves.
  CHECK(ZoneOutline({o, o + u}).size() == 2);
  CHECK(ZoneOutline({o, o + u, o + 2 * u}).size() == 3);
}
