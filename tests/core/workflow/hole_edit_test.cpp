// Step 4 recovery in core (SessionRunner): re-measure one datum hole, exclude one from the fit and
// include it again, each a new stored run derived from the one before; the hole review ranks an
// outlier first and flags it; refusals leave the session unchanged.
#include "core/session/measurement_kinds.h"
#include "core/session/session_reader.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/hole_review.h"
#include "core/workflow/open_session.h"
#include "core/workflow/sim_cell_io.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

struct Fixture {
  Fixture() {
    vc.noise.seed = 41;
    vc.datum_holes.back().role = HoleRole::kFit;  // P4 in the fit too: four fit holes
    cell = std::make_unique<sim::VirtualCell>(vc);
    io = std::make_unique<SimCellIo>(*cell);
    cfg = CellConfigForVirtualCell(*cell);
    path = "/tmp/drillcal_hole_edit_" + std::to_string(::getpid()) + ".drillcal";
    std::remove(path.c_str());
    NewSession request;
    request.cell = cfg.cell_name;
    request.operator_name = "A. Meyer";
    auto s = OpenSession::Create(path, request, cfg);
    REQUIRE(s.ok());
    session = std::move(*s);
    REQUIRE(session->runner().RunAll(*io).ok());
  }
  ~Fixture() {
    session.reset();
    std::remove(path.c_str());
  }
  std::size_t Count(const char* kind) const {
    auto reader = session::SessionReader::Open(path);
    REQUIRE(reader.ok());
    auto m = (*reader)->Measurements(session::Step::kBaseDetection, kind);
    REQUIRE(m.ok());
    return m->size();
  }
  std::size_t Results() const {
    auto reader = session::SessionReader::Open(path);
    REQUIRE(reader.ok());
    auto r = (*reader)->Results(session::Step::kBaseDetection);
    REQUIRE(r.ok());
    return r->size();
  }
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  std::unique_ptr<sim::VirtualCell> cell;
  std::unique_ptr<SimCellIo> io;
  CellConfig cfg;
  std::string path;
  std::unique_ptr<OpenSession> session;
};

}  // namespace

TEST_CASE_METHOD(Fixture,
                 "Re-measuring a datum hole stores a derived run and keeps the old observation") {
  SessionRunner& runner = session->runner();
  const BaseRun& first = session->state().base_runs().front();
  const std::string id = first.result.holes[1].id;
  const std::int64_t old_id = first.result.holes[1].measurement_id;
  REQUIRE(old_id > 0);
  const std::size_t observations = Count(session::kinds::kHoleObservation);
  const std::size_t results = Results();

  // Refusals: no reason, unknown hole, unknown run; nothing stored.
  CHECK(runner.RemeasureHole(*io, 1, id, "  ").error().message.find("Say why") !=
        std::string::npos);
  CHECK(runner.RemeasureHole(*io, 1, "NOPE", "x").error().message.find("not a datum hole") !=
        std::string::npos);
  CHECK(runner.RemeasureHole(*io, 7, id, "x").error().message.find("no base-detection run 7") !=
        std::string::npos);
  CHECK(Count(session::kinds::kHoleObservation) == observations);
  CHECK(Results() == results);

  auto run = runner.RemeasureHole(*io, 1, id, "chip on the edge");
  REQUIRE(run.ok());
  CHECK(run->number == 2);
  CHECK(run->derived_from == 1);
  CHECK(run->change.find(id + " re-measured by A. Meyer: chip on the edge") == 0);
  CHECK(Count(session::kinds::kHoleObservation) == observations + 1);
  const auto& now = *std::find_if(run->result.holes.begin(), run->result.holes.end(),
                                  [&](const DatumMeasurement& d) { return d.id == id; });
  CHECK(now.supersedes == old_id);
  CHECK(now.measurement_id > old_id);
  // The frame of the re-measured run is as good as the first (both against the truth).
  const Rigid3 truth = cell->TrueActualFromNominal();
  for (const auto& h : cfg.datum_holes) {
    const auto& f = run->result.frames.at(BaseMethod::kLeastSquares);
    CHECK((f.actual_from_nominal * h.p_mm - truth * h.p_mm).norm() < 0.05);
  }
  // Comparison in words.
  const std::string cmp = CompareRuns(session->state().base_runs()[0], *run);
  INFO(cmp);
  CHECK(cmp.find("Run 2 (" + id + " re-measured") == 0);
  CHECK(cmp.find("against run 1") != std::string::npos);

  // A resumed session shows the newest observation per hole, the old one still stored.
  REQUIRE(session->Close().ok());
  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto restored = RestoreSession(**reader);
  REQUIRE(restored.ok());
  REQUIRE(restored->base.has_value());
  auto it = std::find_if(restored->base->holes.begin(), restored->base->holes.end(),
                         [&](const DatumMeasurement& d) { return d.id == id; });
  REQUIRE(it != restored->base->holes.end());
  CHECK(it->supersedes == old_id);
}

TEST_CASE_METHOD(Fixture,
                 "Excluding a fit hole re-solves without it, reversibly, check holes never") {
  SessionRunner& runner = session->runner();
  const BaseRun& first = session->state().base_runs().front();
  REQUIRE(first.result.holes.size() == 4);
  const std::string p1 = first.result.holes[0].id, p3 = first.result.holes[2].id;
  const std::size_t results = Results();

  auto run = runner.ExcludeHole(1, p3, "burr ring on the wall");
  INFO((run.ok() ? std::string() : run.error().message));
  REQUIRE(run.ok());
  CHECK(run->number == 2);
  CHECK(run->result.excluded.at(p3) == "burr ring on the wall");
  for (const auto& [m, f] : run->result.frames) {
    INFO(BaseMethodName(m));
    CHECK(std::find(f.fit_ids.begin(), f.fit_ids.end(), p3) == f.fit_ids.end());
    for (const auto& c : f.check_residuals) CHECK(c.id != p3);
    REQUIRE(f.excluded_residuals.size() == 1);
    CHECK(f.excluded_residuals[0].id == p3);
  }
  CHECK(Results() > results);
  // The review marks it excluded; its residual against the new frame is still shown.
  const auto review = ReviewHoles(*run);
  auto r3 =
      std::find_if(review.begin(), review.end(), [&](const HoleReview& h) { return h.id == p3; });
  REQUIRE(r3 != review.end());
  CHECK(r3->excluded);
  CHECK(r3->has_residual);

  // Refusals: already excluded; a second exclusion would leave two fit holes; no reason.
  CHECK(runner.ExcludeHole(2, p3, "again").error().message.find("already excluded") !=
        std::string::npos);
  const std::size_t before_refusal = Results();
  auto two = runner.ExcludeHole(2, p1, "test");
  REQUIRE_FALSE(two.ok());
  CHECK(two.error().message.find("at least 3") != std::string::npos);
  CHECK(Results() == before_refusal);
  CHECK(session->state().base_runs().size() == 2);

  // Back in: run 3 fits all four again, the same frame as run 1 (same observations).
  auto back = runner.IncludeHole(2, p3, "burr removed");
  REQUIRE(back.ok());
  CHECK(back->result.excluded.empty());
  const auto& a = session->state().base_runs()[0].result.frames.at(BaseMethod::kLeastSquares);
  const auto& b = back->result.frames.at(BaseMethod::kLeastSquares);
  CHECK((a.actual_from_nominal.translation() - b.actual_from_nominal.translation()).norm() < 1e-9);
  CHECK(runner.IncludeHole(3, p3, "x").error().message.find("is not excluded") !=
        std::string::npos);

  // A restored session knows the exclusion of its newest result.
  REQUIRE(runner.ExcludeHole(3, p3, "burr again").ok());
  REQUIRE(session->Close().ok());
  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto restored = RestoreSession(**reader);
  REQUIRE(restored.ok());
  REQUIRE(restored->base.has_value());
  CHECK(restored->base->excluded.count(p3) == 1);
}

TEST_CASE_METHOD(Fixture, "Exclusion refuses a check hole and the two-hole method") {
  CellConfig with_check = cfg;
  with_check.datum_holes.back().role = HoleRole::kCheck;  // as the default virtual cell has it
  NewSession request;
  request.cell = cfg.cell_name;
  request.operator_name = "A. Meyer";
  const std::string p2 = path + ".check";
  std::remove(p2.c_str());
  auto s = OpenSession::Create(p2, request, with_check);
  REQUIRE(s.ok());
  sim::VirtualCell c(vc);
  SimCellIo cio(c);
  REQUIRE((*s)->runner().RunAll(cio).ok());
  const std::string check_id = with_check.datum_holes.back().id;
  auto r = (*s)->runner().ExcludeHole(1, check_id, "x");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("is a check hole") != std::string::npos);
  auto two = (*s)->runner().RunBase(cio, BaseChoice::kTwoHole);
  REQUIRE(two.ok());
  auto t = (*s)->runner().ExcludeHole(two->number, with_check.datum_holes[0].id, "x");
  REQUIRE_FALSE(t.ok());
  CHECK(t.error().message.find("two-hole method uses both") != std::string::npos);
  s->reset();
  std::remove(p2.c_str());
}

TEST_CASE_METHOD(Fixture, "An outlier datum hole is ranked first and flagged with its reason") {
  BaseRun run = session->state().base_runs().front();
  for (const auto& v : ReviewHoles(run)) {
    INFO(v.id << " normalised " << v.normalised);
    CHECK_FALSE(v.flagged);  // measured as budgeted
  }
  // One hole 0.4 mm off along the surface (a burr pulled the detected centre): re-solved, it is
  // the first of the review and flagged.
  const std::string bad = run.result.holes[2].id;
  run.result.holes[2].p_base += Eigen::Vector3d(0.4, 0, 0);
  SolveAllMethods(session->state().BaseConfig(BaseChoice::kThreeHole), &run.result);
  const auto review = ReviewHoles(run);
  REQUIRE_FALSE(review.empty());
  INFO(review.front().id << " " << review.front().normalised << " " << review.front().reason);
  CHECK(review.front().flagged);
  CHECK(review.front().reason.find("3-sigma envelope") != std::string::npos);
  CHECK(review.front().envelope_share > 1.0);
  // With only four holes an outlier drags the fit: the worst-flagged hole is among the four,
  // but the bad one must be flagged.
  auto it =
      std::find_if(review.begin(), review.end(), [&](const HoleReview& h) { return h.id == bad; });
  REQUIRE(it != review.end());
  CHECK(it->flagged);
}

TEST_CASE_METHOD(Fixture, "An exclusion signed by an engineer is stored and audited as theirs") {
  SessionRunner& runner = session->runner();
  const std::string p3 = session->state().base_runs().front().result.holes[2].id;
  REQUIRE(runner.ExcludeHole(1, p3, "burr ring", "Eva Engineer (engineer)").ok());
  REQUIRE(runner.IncludeHole(2, p3, "burr removed", "Eva Engineer (engineer)").ok());
  REQUIRE(runner.ExcludeHole(3, p3, "again").ok());  // no signer given: the session's operator
  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto results = (*reader)->Results(session::Step::kBaseDetection);
  REQUIRE(results.ok());
  std::vector<std::string> authors;
  for (const auto& r : *results)
    if (r.derived_from) authors.push_back(r.created_by);
  // One result per method and run: two runs by the engineer, the last by the operator.
  const auto by_eva = std::count(authors.begin(), authors.end(), "Eva Engineer (engineer)");
  const auto by_meyer = std::count(authors.begin(), authors.end(), "A. Meyer");
  CHECK(by_meyer > 0);
  CHECK(by_eva == 2 * by_meyer);
  CHECK(by_eva + by_meyer == static_cast<std::ptrdiff_t>(authors.size()));
  CHECK(authors.back() == "A. Meyer");
  auto audit = (*reader)->AuditLog();
  REQUIRE(audit.ok());
  int signed_entries = 0;
  for (const auto& a : *audit) {
    if (a.what.find(p3 + " excluded from the fit by Eva Engineer (engineer): burr ring") == 0 ||
        a.what.find(p3 + " included in the fit again by Eva Engineer (engineer): burr removed") ==
            0) {
      ++signed_entries;
      CHECK(a.who == "Eva Engineer (engineer)");
    }
  }
  CHECK(signed_entries == 2);
}
