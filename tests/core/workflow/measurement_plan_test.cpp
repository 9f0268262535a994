// Step 4 with repeats_per_hole (each datum hole captured K times from independent approach moves)
// and the plan predicted before it (PredictBasePlan): every capture is stored as its own hole
// observation, the solver uses their mean, a restored session and a re-measurement keep them, the
// frame is within its prediction, and the plan's prediction is the measured run's budget.
#include "core/codec/json_codec.h"
#include "core/session/measurement_kinds.h"
#include "core/session/session_reader.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/open_session.h"
#include "core/workflow/session_restore.h"
#include "core/workflow/sim_cell_io.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

// A KR 500-like robot in the embedded cell (its repeatability dominates the per-hole error).
sim::VirtualCellConfig Scene(std::uint64_t seed) {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = seed;
  vc.noise.robot_repeatability_mm = 0.08;
  vc.noise.robot_orientation_deg = 0.005;
  vc.noise.laser_noise_mm = 0.02;
  return vc;
}

struct Session {
  Session(std::uint64_t seed, int repeats) : vc(Scene(seed)) {
    cell = std::make_unique<sim::VirtualCell>(vc);
    io = std::make_unique<SimCellIo>(*cell);
    cfg = CellConfigForVirtualCell(*cell);
    cfg.repeats_per_hole = repeats;
    path = "/tmp/drillcal_plan_" + std::to_string(::getpid()) + "_" + std::to_string(repeats) +
           ".drillcal";
    std::remove(path.c_str());
    NewSession request;
    request.cell = cfg.cell_name;
    request.operator_name = "A. Meyer";
    auto s = OpenSession::Create(path, request, cfg);
    REQUIRE(s.ok());
    session = std::move(*s);
    REQUIRE(session->runner().RunAll(*io).ok());
  }
  ~Session() {
    session.reset();
    std::remove(path.c_str());
  }
  std::vector<session::HoleCapture> Observations() const {
    auto reader = session::SessionReader::Open(path);
    REQUIRE(reader.ok());
    auto m =
        (*reader)->Measurements(session::Step::kBaseDetection, session::kinds::kHoleObservation);
    REQUIRE(m.ok());
    std::vector<session::HoleCapture> out;
    for (const auto& rec : *m) {
      auto c = codec::FromJson<session::HoleCapture>(rec.payload, "test");
      REQUIRE(c.ok());
      out.push_back(*c);
    }
    return out;
  }
  const BaseStepResult& Base() const { return session->state().base_runs().back().result; }
  sim::VirtualCellConfig vc;
  std::unique_ptr<sim::VirtualCell> cell;
  std::unique_ptr<SimCellIo> io;
  CellConfig cfg;
  std::string path;
  std::unique_ptr<OpenSession> session;
};

}  // namespace

TEST_CASE("repeats_per_hole 2: two stored observations per hole, the solver uses their mean") {
  Session s(77, 2);
  const BaseStepResult& b = s.Base();
  const auto obs = s.Observations();
  REQUIRE(obs.size() == 2 * s.cfg.datum_holes.size());
  REQUIRE(b.holes.size() == s.cfg.datum_holes.size());
  for (const DatumMeasurement& d : b.holes) {
    CAPTURE(d.id);
    REQUIRE(d.repeats.size() == 1);
    CHECK(d.repeats[0].measurement_id > d.measurement_id);
    // The repeat is a capture of its own (the robot came down again: another pose error), stored
    // as a repeat of the first capture.
    CHECK((d.repeats[0].observation.pixel - d.observation.pixel).norm() > 1e-6);
    int first = 0, repeat = 0;
    for (const auto& o : obs) {
      if (o.hole_id != d.id) continue;
      if (o.repeat_of == 0) ++first;
      if (o.repeat_of == d.measurement_id) ++repeat;
    }
    CHECK(first == 1);
    CHECK(repeat == 1);
    const Eigen::Vector3d mean =
        0.5 * (HoleInBase(d.observation, b.head) + HoleInBase(d.repeats[0].observation, b.head));
    CHECK((d.p_base - mean).norm() < 1e-9);
  }
  // The frame against the truth: every program hole within its predicted 99 % radius (widened by
  // half for a single seed's luck), and the prediction is the K = 2 budget.
  const auto& lsq = b.frames.at(BaseMethod::kLeastSquares);
  const Rigid3 truth = s.cell->TrueActualFromNominal();
  REQUIRE(lsq.target_errors.size() == s.cfg.program_holes.size());
  for (size_t h = 0; h < s.cfg.program_holes.size(); ++h) {
    const Eigen::Vector3d& t = b.options.at(BaseMethod::kLeastSquares).targets_nominal[h];
    const double e = (lsq.actual_from_nominal * t - truth * t).norm();
    CAPTURE(h, e, lsq.target_errors[h].radius99_mm);
    CHECK(e < 1.5 * lsq.target_errors[h].radius99_mm);
  }
  auto plan = PredictBasePlan(s.cfg, b.head, 2);
  REQUIRE(plan.ok());
  double run_u = 0;
  for (const auto& t : lsq.target_errors) run_u = std::max(run_u, t.sigma_norm_mm);
  CHECK(plan->worst_sigma_norm_mm == Approx(run_u).epsilon(0.03));

  SECTION("a restored session keeps every capture of a hole and re-solves the same frame") {
    auto reader = session::SessionReader::Open(s.path);
    REQUIRE(reader.ok());
    auto restored = RestoreSession(**reader);
    REQUIRE(restored.ok());
    REQUIRE(restored->holes.size() == b.holes.size());
    BaseStepResult again;
    again.head = *restored->head;
    again.holes = restored->holes;
    for (size_t i = 0; i < b.holes.size(); ++i) {
      REQUIRE(restored->holes[i].repeats.size() == 1);
      CHECK((restored->holes[i].p_base - b.holes[i].p_base).norm() < 1e-9);
    }
    SolveAllMethods(s.cfg, &again);
    const Rigid3 d = again.frames.at(BaseMethod::kLeastSquares).actual_from_nominal *
                     lsq.actual_from_nominal.inverse();
    CHECK(d.translation().norm() < 1e-6);
  }
  SECTION("re-measuring a hole captures it twice again and supersedes the first capture") {
    const std::string id = b.holes[1].id;
    const std::int64_t old_id = b.holes[1].measurement_id;
    auto run = s.session->runner().RemeasureHole(*s.io, 1, id, "burr on the edge");
    REQUIRE(run.ok());
    const auto after = s.Observations();
    CHECK(after.size() == obs.size() + 2);
    const DatumMeasurement& d = s.Base().holes[1];
    CHECK(d.id == id);
    CHECK(d.supersedes == old_id);
    REQUIRE(d.repeats.size() == 1);
    CHECK(after.back().repeat_of == d.measurement_id);
    CHECK(after[after.size() - 2].supersedes == old_id);
  }
}

TEST_CASE("PredictBasePlan: one capture per hole is the measured run's budget") {
  Session s(78, 1);
  const BaseStepResult& b = s.Base();
  REQUIRE(s.Observations().size() == s.cfg.datum_holes.size());
  for (const DatumMeasurement& d : b.holes) CHECK(d.repeats.empty());
  auto plan = PredictBasePlan(s.cfg, b.head, 1);
  REQUIRE(plan.ok());
  const auto& lsq = b.frames.at(BaseMethod::kLeastSquares);
  REQUIRE(plan->program.size() == lsq.target_errors.size());
  for (size_t h = 0; h < plan->program.size(); ++h) {
    CAPTURE(h);
    CHECK(plan->program[h].sigma_norm_mm ==
          Approx(lsq.target_errors[h].sigma_norm_mm).epsilon(0.03));
  }
  CHECK(plan->tolerance_mm == Approx(0.1));
  CHECK(plan->fit_ids.size() == 3);
  CHECK(plan->check_ids == std::vector<std::string>{"P4"});

  auto options = PredictBasePlanOptions(s.cfg, b.head, 1);
  REQUIRE(options.ok());
  REQUIRE(options->one_more_repeat);
  CHECK(options->one_more_repeat->repeats == 2);
  CHECK(options->one_more_repeat->worst_sigma_norm_mm < options->chosen.worst_sigma_norm_mm);
  REQUIRE(options->more_holes.size() == 1);
  CHECK(options->more_holes[0].added == std::vector<std::string>{"P4"});
  CHECK(options->more_holes[0].prediction.worst_sigma_norm_mm <
        options->chosen.worst_sigma_norm_mm);
  // The tolerance is the cell's: a generous one is met at once, an impossible one never.
  CellConfig loose = s.cfg;
  loose.program_hole_tolerance_mm = 1.0;
  auto met = PredictBasePlanOptions(loose, b.head, 1);
  REQUIRE(met.ok());
  CHECK(met->chosen.meets_tolerance);
  CHECK(met->repeats_to_meet == 1);
  CellConfig tight = s.cfg;
  tight.program_hole_tolerance_mm = 0.005;
  auto never = PredictBasePlanOptions(tight, b.head, 1);
  REQUIRE(never.ok());
  CHECK_FALSE(never->chosen.meets_tolerance);
  CHECK(never->repeats_to_meet == 0);
  CHECK_FALSE(PredictBasePlan(s.cfg, b.head, 0).ok());
  CHECK_FALSE(PredictBasePlan(s.cfg, b.head, kMaxRepeatsPerHole + 1).ok());
}

TEST_CASE("repeats_per_hole and program_hole_tolerance_mm: checked and stored") {
  CellConfig c = CellConfigForVirtualCell(sim::VirtualCell(Scene(1)));
  CHECK(c.repeats_per_hole == 1);
  CHECK(c.program_hole_tolerance_mm == Approx(0.1));
  c.repeats_per_hole = 3;
  c.program_hole_tolerance_mm = 0.05;
  auto back = CellConfigFromJson(CellConfigToJson(c));
  REQUIRE(back.ok());
  CHECK(back->repeats_per_hole == 3);
  CHECK(back->program_hole_tolerance_mm == Approx(0.05));
  auto has = [](const CellConfig& cfg, const std::string& path) {
    for (const auto& p : CheckCellConfig(cfg))
      if (p.path == path) return true;
    return false;
  };
  c.repeats_per_hole = 0;
  CHECK(has(c, "repeats_per_hole"));
  c.repeats_per_hole = kMaxRepeatsPerHole + 1;
  CHECK(has(c, "repeats_per_hole"));
  c.repeats_per_hole = kMaxRepeatsPerHole;
  CHECK_FALSE(has(c, "repeats_per_hole"));
  c.program_hole_tolerance_mm = 0;
  CHECK(has(c, "program_hole_tolerance_mm"));
}

TEST_CASE("The plan panel's captures per hole: step 4 measures with them and the audit says so") {
  Session s(31, 1);  // the cell file says 1; RunAll measured one run with it
  REQUIRE(s.Base().holes.front().repeats.empty());
  // Out of range: refused before anything moves or is stored.
  auto bad = s.session->runner().RunBase(*s.io, BaseChoice::kThreeHole, nullptr, 11);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.find("1..10") != std::string::npos);
  const std::size_t runs = s.session->state().base_runs().size();
  CHECK(runs == 1);
  auto two = s.session->runner().RunBase(*s.io, BaseChoice::kThreeHole, nullptr, 2);
  REQUIRE(two.ok());
  CHECK(s.session->state().base_runs().size() == runs + 1);
  for (const DatumMeasurement& d : two->result.holes) CHECK(d.repeats.size() == 1);
  // The choice is in the audit log next to the cell file's value.
  auto reader = session::SessionReader::Open(s.path);
  REQUIRE(reader.ok());
  auto audit = (*reader)->AuditLog();
  REQUIRE(audit.ok());
  int said = 0;
  for (const auto& a : *audit)
    if (a.what.find(
            "captures per datum hole: 2, chosen on the plan panel (the cell file says 1)") !=
        std::string::npos)
      ++said;
  CHECK(said == 1);
  // 0: the cell file's value again.
  auto again = s.session->runner().RunBase(*s.io, BaseChoice::kThreeHole, nullptr, 0);
  REQUIRE(again.ok());
  CHECK(again->result.holes.front().repeats.empty());
}
