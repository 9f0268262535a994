// Base detection zone by zone on the independent cell's bent 3 m part (issue 15, item 6): each
// zone's frame from its own datum holes, its predicted error from the budget, its actual error at
// its program holes against the physical cell's truth; one rigid frame from the same holes cannot
// follow the bend.
#include "core/session/measurement_kinds.h"
#include "core/workflow/zones.h"
#include "tests/core/workflow/bent_cell.h"

#include "bench/bench_scenes.h"
#include "bench/zone_scene.h"
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

double Worst(const std::vector<bench::HoleScore>& s) {
  double w = 0;
  for (const auto& h : s) w = std::max(w, h.actual_mm);
  return w;
}

}  // namespace

TEST_CASE("zones follow a bent 3 m part that one rigid frame cannot") {
  BentCell b(0.4);
  REQUIRE(CheckCellConfig(b.cfg).empty());
  auto run = bench::RunLongPart(*b.cell, b.cfg);
  if (!run) FAIL(run.error().message);
  REQUIRE(run->zones.size() == 3);
  std::set<std::string> measured;
  double zones_worst = 0;
  for (std::size_t z = 0; z < 3; ++z) {
    const ZoneStepResult& r = run->zones[z];
    INFO("zone " << r.zone.name);
    // Each zone measured its own four holes and nothing else, and solved its frame from them.
    REQUIRE(r.base.holes.size() == 4);
    for (const auto& d : r.base.holes) {
      CHECK(d.id[0] == r.zone.name[0]);
      measured.insert(d.id);
    }
    REQUIRE(r.base.frames.count(BaseMethod::kLeastSquares));
    const BaseDetectionSummary& f = r.base.frames.at(BaseMethod::kLeastSquares);
    CHECK(f.fit_ids.size() == 4);
    REQUIRE(f.target_errors.size() == 9);
    CHECK(r.config.base_index == 2 + static_cast<int>(z));
    // The budget's predicted error per zone at each program hole: of the measurement alone (the
    // budget has no input for the bend left inside a zone, which four corner holes cannot see;
    // docs/UNCERTAINTY.md, "Zones").
    const auto& s = run->zone_scores[z];
    REQUIRE(s.size() == 9);
    for (const auto& h : s) {
      CHECK(h.sigma_mm > 0.005);
      CHECK(h.sigma_mm < 0.05);
      CHECK(h.r99_mm > h.sigma_mm);
    }
    zones_worst = std::max(zones_worst, Worst(s));
  }
  CHECK(measured.size() == 12);
  // The rigid frame over the whole part, from the same 12 measured holes.
  REQUIRE(run->whole_scores.size() == 27);
  const double rigid_worst = Worst(run->whole_scores);
  CHECK(zones_worst < 0.1);
  CHECK(rigid_worst > 0.1);
  CHECK(rigid_worst > 2 * zones_worst);
  // The rigid frame's residuals tell: its residual test rejects the rigid part (the budget knows
  // nothing of the bend), each zone's does not.
  const auto& rigid = run->whole.frames.at(BaseMethod::kLeastSquares);
  REQUIRE(rigid.residual_test);
  CHECK(rigid.residual_test->p_value < 0.01);
  CHECK(rigid.max_mm > 0.05);

  // Exported: one base per zone in every robot format, each read back as the zone's frame.
  auto frames = ZoneFrames(run->zones, "zones test");
  if (!frames) FAIL(frames.error().message);
  for (auto format : {robot_export::ExportFormat::kKuka, robot_export::ExportFormat::kAbb,
                      robot_export::ExportFormat::kFanuc}) {
    INFO(robot_export::ExportFormatName(format));
    auto texts = robot_export::WriteZoneExports(format, *frames);
    if (!texts) FAIL(texts.error().message);
    REQUIRE(texts->size() == 3);
    for (std::size_t z = 0; z < 3; ++z) {
      const Rigid3 want =
          run->zones[z].base.frames.at(BaseMethod::kLeastSquares).actual_from_nominal *
          RigidFromXyzAbc(b.cfg.nominal_base);
      const Rigid3& got = (*texts)[z].read_back.frame;
      CHECK((got.translation() - want.translation()).norm() < 1e-6);
      CHECK((got.linear() - want.linear()).norm() < 1e-8);
      if (format != robot_export::ExportFormat::kAbb)
        CHECK((*texts)[z].read_back.base_index == 2 + static_cast<int>(z));
    }
  }
  // A zone whose frame did not solve has nothing to export.
  std::vector<ZoneStepResult> missing = run->zones;
  missing[1].base.frames.erase(BaseMethod::kLeastSquares);
  missing[1].base.errors[BaseMethod::kLeastSquares] = "too few holes";
  auto none = ZoneFrames(missing);
  REQUIRE_FALSE(none.ok());
  CHECK(none.error().message == "zone 'B' has no lsq frame to export: too few holes");
}

TEST_CASE("a straight part gives the zones and the rigid frame the same accuracy class") {
  BentCell b(0.0, 4712);
  auto run = bench::RunLongPart(*b.cell, b.cfg);
  if (!run) FAIL(run.error().message);
  double zones_worst = 0;
  for (const auto& s : run->zone_scores) zones_worst = std::max(zones_worst, Worst(s));
  CHECK(zones_worst < 0.1);
  CHECK(Worst(run->whole_scores) < 0.1);
  // Without a bend the budget holds: the actual errors inside the predicted 99 % radius.
  int inside = 0, holes = 0;
  for (const auto& s : run->zone_scores)
    for (const auto& h : s) {
      inside += h.actual_mm <= h.r99_mm;
      ++holes;
    }
  CHECK(holes == 27);
  CHECK(inside >= 25);
}

namespace {
// Counts what step 4 reports and records.
struct CountingSink : MeasurementSink {
  std::vector<std::pair<int, int>> progress;
  std::vector<std::string> ids;
  std::map<std::string, int> kinds;
  Result<std::int64_t> Record(session::Step, const std::string& kind, const nlohmann::json&,
                              const cv::Mat&) override {
    ++kinds[kind];
    return static_cast<std::int64_t>(kinds.size() + 100 * kinds[kind]);
  }
  void DatumHoleMeasured(const DatumMeasurement& hole, int done, int planned) override {
    progress.emplace_back(done, planned);
    ids.push_back(hole.id);
  }
};
}  // namespace

TEST_CASE("step 4 zone by zone reports its progress over every zone and records each zone") {
  BentCell b(0.4);
  PhysicalCellIo io(*b.cell);
  CountingSink sink;
  auto r = RunZonedBaseDetection(io, b.cfg, sim::TrueHeadCalibration(b.scene), sink);
  if (!r) FAIL(r.error().message);
  REQUIRE(sink.progress.size() == 12);
  for (int k = 0; k < 12; ++k) {
    CHECK(sink.progress[k].first == k + 1);
    CHECK(sink.progress[k].second == 12);
  }
  CHECK(sink.ids.front() == "A1");
  CHECK(sink.ids.back() == "C4");
  // Each zone records the head calibration it used and its nominal holes, then its holes.
  CHECK(sink.kinds[session::kinds::kHeadCalibration] == 3);
  CHECK(sink.kinds[session::kinds::kNominalHoles] == 3);
  CHECK(sink.kinds[session::kinds::kHoleObservation] == 12);
}

TEST_CASE("step 4 zone by zone refuses a configuration without zones or with broken ones") {
  BentCell b(0.4);
  PhysicalCellIo io(*b.cell);
  NullSink sink;
  HeadCalibration head = sim::TrueHeadCalibration(b.scene);
  CellConfig none = b.cfg;
  none.zones.clear();
  auto r = RunZonedBaseDetection(io, none, head, sink);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kInvalidArgument);
  CHECK(r.error().message.find("defines no zones") != std::string::npos);
  CellConfig broken = b.cfg;
  broken.zones[1].datum_hole_ids[0] = "A1";
  const XyzAbc before = b.cell->ReportedPose();
  r = RunZonedBaseDetection(io, broken, head, sink);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("zones[1].datum_holes[0]: datum hole 'A1' is already in zones[0]") !=
        std::string::npos);
  // Refused before any motion.
  CHECK(b.cell->ReportedPose().ToArray() == before.ToArray());
}
