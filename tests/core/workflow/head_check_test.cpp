// The shift check of the measuring head (issue 15 item 5): measured on the virtual cell through
// the calibration steps' own procedure, judged against limits from the measured sigmas, stored as
// head-check session files, trended, and the gate of base detection (refused, overridden and
// audited, passing after recalibration).
#include "core/workflow/head_check.h"

#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/calibration_session.h"
#include "core/workflow/head_check_gate.h"
#include "core/workflow/session_restore.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;
namespace fs = std::filesystem;

namespace {

std::string TempFolder(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("drillcal_headcheck_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

sim::VirtualCellConfig Cell(std::uint64_t seed,
                            const std::function<void(sim::HeadTruth&)>& drift = {}) {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = seed;
  if (drift) drift(vc.head);
  return vc;
}

// Steps 1-3b of a session measured on `cell` through `runner`.
void Calibrate(SessionRunner& runner, CellIo& io) {
  auto p = runner.RunPosition(io);
  if (!p) FAIL(p.error().message);
  auto d = runner.RunDirection(io);
  if (!d) FAIL(d.error().message);
  auto l = runner.RunLaser(io);
  if (!l) FAIL(l.error().message);
}

// The calibration of the default virtual cell (seed 5), measured without a file.
HeadCheckReference Reference() {
  static const HeadCheckReference ref = [] {
    sim::VirtualCell cell(Cell(5));
    const CellConfig cfg = CellConfigForVirtualCell(cell);
    CalibrationSession state("", cfg);
    SessionRunner runner(state, nullptr, "test");
    SimCellIo io(cell);
    Calibrate(runner, io);
    return HeadCheckReferenceOf(cfg, *state.position(), *state.Head());
  }();
  return ref;
}

HeadCheckResult CheckOn(const sim::VirtualCellConfig& vc, double* duration_s = nullptr) {
  sim::VirtualCell cell(vc);
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  SimCellIo io(cell);
  NullSink sink;
  auto m = MeasureHeadCheck(io, cfg, sink);
  if (!m) FAIL(m.error().message);
  if (duration_s != nullptr) *duration_s = m->duration_s;
  return CompareHeadCheck(Reference(), *m, cfg);
}

// A CellIo whose laser stops answering.
class LaserTimesOut : public CellIo {
 public:
  explicit LaserTimesOut(CellIo& io) : io_(io) {}
  Result<XyzAbc> ReadPose() override { return io_.ReadPose(); }
  Status MoveTo(const XyzAbc& t, const std::string& why) override { return io_.MoveTo(t, why); }
  Result<cv::Mat> GrabImage() override { return io_.GrabImage(); }
  Result<double> ReadLaserMm() override {
    return FromDevice(MakeError(ErrorCode::kTimeout, "the laser did not answer within 2000 ms"),
                      ErrorSource::kLaser);
  }
  Status AskOperator(const OperatorRequest& r) override { return io_.AskOperator(r); }

 private:
  CellIo& io_;
};

Result<HeadCheckRun> StoreCheck(const std::string& folder, const sim::VirtualCellConfig& vc,
                                const HeadCheckReference& ref, const std::string& cell_name) {
  sim::VirtualCell cell(vc);
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  SimCellIo io(cell);
  HeadCheckRequest req;
  req.folder = folder;
  req.cell = cell_name;
  req.operator_name = "shift A";
  return RunHeadCheck(io, cfg, ref, req);
}

}  // namespace

TEST_CASE("A head check of an unchanged head takes under a minute and stays within its limits") {
  const HeadCheckReference ref = Reference();
  CHECK(ref.plate_rotation_sigma_deg > 0);
  CHECK(ref.head.uncertainty.Known());
  int drifts = 0;
  for (std::uint64_t seed = 101; seed <= 105; ++seed) {
    double duration = 0;
    const HeadCheckResult r = CheckOn(Cell(seed), &duration);
    CHECK(duration > 0);
    CHECK(duration < 60.0);
    CHECK(r.clock == "modelled");
    REQUIRE(r.quantities.size() == 4);
    for (const QuantityDrift& q : r.quantities) {
      INFO(q.reason);
      CHECK(q.verdict != DriftVerdict::kNotJudged);
      CHECK(q.sigma_calibration > 0);
      CHECK(q.sigma_check > 0);
      CHECK(q.limit == Approx(q.k * std::hypot(q.sigma_calibration, q.sigma_check)));
      if (q.verdict == DriftVerdict::kDrift) ++drifts;
    }
  }
  CHECK(drifts == 0);
}

TEST_CASE("A head check with a perspective lens does not read the robot's depth error as drift") {
  // A kr500-like cell: 250 mm standoff, RP 0.08 mm, 0.005 deg. The robot puts the plate off its
  // depth by its error along the approach axis and its turn over the 215 mm lever to the view, and
  // the scale seen changes by px_per_mm * delta / standoff (0.006 px/mm rms, 16x the plate fit's
  // sigma): both sigmas carry that term, so an unchanged head is not flagged.
  auto perspective = [](std::uint64_t seed) {
    sim::VirtualCellConfig vc = Cell(seed);
    vc.head.camera_standoff_mm = 250.0;
    vc.noise.robot_repeatability_mm = 0.08;
    vc.noise.robot_orientation_deg = 0.005;
    return vc;
  };
  sim::VirtualCell ref_cell(perspective(7));
  const CellConfig ref_cfg = CellConfigForVirtualCell(ref_cell);
  CalibrationSession state("", ref_cfg);
  SessionRunner runner(state, nullptr, "test");
  SimCellIo ref_io(ref_cell);
  Calibrate(runner, ref_io);
  const HeadCheckReference ref = HeadCheckReferenceOf(ref_cfg, *state.position(), *state.Head());
  int drifts = 0;
  double worst = 0;
  for (std::uint64_t seed = 201; seed <= 208; ++seed) {
    sim::VirtualCell cell(perspective(seed));
    const CellConfig cfg = CellConfigForVirtualCell(cell);
    SimCellIo io(cell);
    NullSink sink;
    auto m = MeasureHeadCheck(io, cfg, sink);
    if (!m) FAIL(m.error().message);
    const HeadCheckResult r = CompareHeadCheck(ref, *m, cfg);
    const QuantityDrift* scale = r.Find(kQuantityPixelScale);
    REQUIRE(scale != nullptr);
    INFO(scale->reason);
    worst = std::max(worst, std::abs(scale->drift) / scale->limit);
    for (const QuantityDrift& q : r.quantities) drifts += q.verdict == DriftVerdict::kDrift;
  }
  WARN("perspective lens: worst |d| / limit of the pixel scale over 8 checks " << worst);
  CHECK(drifts == 0);
  CHECK(worst > 0.02);  // the term is not so large that nothing could ever drift
}

TEST_CASE(
    "A head check from the part, after a whole session, takes under a minute of cell "
    "time") {
  sim::VirtualCell cell(Cell(106));
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  SimCellIo io(cell);
  auto run = RunWholeProcedure(io, cfg);  // the robot ends at the last datum hole
  if (!run) FAIL(run.error().message);
  NullSink sink;
  const double before = cell.ClockS();
  auto m = MeasureHeadCheck(io, cfg, sink);
  if (!m) FAIL(m.error().message);
  CHECK(m->duration_s == Approx(cell.ClockS() - before));
  CHECK(m->duration_s < 60.0);
  WARN("head check from the part: " << m->duration_s << " s of modelled cell time");
  const HeadCheckResult r =
      CompareHeadCheck(HeadCheckReferenceOf(cfg, run->position, run->head), *m, cfg);
  CHECK(r.verdict == DriftVerdict::kWithin);
}

TEST_CASE("A head check finds an injected drift of each quantity and names it") {
  struct Case {
    const char* quantity;
    std::function<void(sim::HeadTruth&)> drift;
  };
  const Case cases[] = {
      {kQuantityCameraRotation, [](sim::HeadTruth& h) { h.camera_rotation_deg += 0.1; }},
      {kQuantityLaserZero, [](sim::HeadTruth& h) { h.laser_reference_mm -= 0.1; }},
      {kQuantityPixelScale, [](sim::HeadTruth& h) { h.px_per_mm *= 1.002; }},
      {kQuantitySpindle, [](sim::HeadTruth& h) { h.spindle_from_camera_mm.x() += 0.15; }},
  };
  for (const Case& c : cases) {
    INFO(c.quantity);
    const HeadCheckResult r = CheckOn(Cell(111, c.drift));
    CHECK(r.verdict == DriftVerdict::kDrift);
    const QuantityDrift* q = r.Find(c.quantity);
    REQUIRE(q != nullptr);
    INFO(q->reason);
    CHECK(q->verdict == DriftVerdict::kDrift);
    CHECK(q->reason.find("DRIFT") != std::string::npos);
    CHECK(r.summary.find("Recalibrate the head") != std::string::npos);
  }
  // The camera turned by +0.1 deg: the check says +0.1 deg (the plate turned back in the view).
  const HeadCheckResult rot =
      CheckOn(Cell(112, [](sim::HeadTruth& h) { h.camera_rotation_deg += 0.1; }));
  CHECK(rot.Find(kQuantityCameraRotation)->drift == Approx(0.1).margin(0.02));
  const HeadCheckResult zero =
      CheckOn(Cell(113, [](sim::HeadTruth& h) { h.laser_reference_mm -= 0.1; }));
  CHECK(std::abs(zero.Find(kQuantityLaserZero)->drift) == Approx(0.1).margin(0.02));
}

TEST_CASE("A head check without sigmas or with non-finite values is not judged") {
  sim::VirtualCell cell(Cell(120));
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  SimCellIo io(cell);
  NullSink sink;
  auto m = MeasureHeadCheck(io, cfg, sink);
  REQUIRE(m.ok());
  HeadCheckReference old = Reference();
  old.head.uncertainty = HeadUncertainty{};  // a calibration stored before the budget
  old.plate_rotation_sigma_deg = 0;
  const HeadCheckResult r = CompareHeadCheck(old, *m, cfg);
  CHECK(r.verdict == DriftVerdict::kNotJudged);
  for (const QuantityDrift& q : r.quantities) {
    CHECK(q.verdict == DriftVerdict::kNotJudged);
    CHECK(q.limit == 0);
    CHECK(q.reason.find("carries no uncertainty") != std::string::npos);
  }
  HeadCheckMeasurement bad = *m;
  bad.position.scale.px_per_mm = std::numeric_limits<double>::quiet_NaN();
  const HeadCheckResult n = CompareHeadCheck(Reference(), bad, cfg);
  CHECK(n.Find(kQuantityPixelScale)->verdict == DriftVerdict::kNotJudged);
  CHECK(n.Find(kQuantityPixelScale)->reason.find("not a finite number") != std::string::npos);
  CHECK(n.verdict == DriftVerdict::kNotJudged);
  // Storing a check against such a calibration is refused before anything moves.
  HeadCheckRequest req;
  req.folder = TempFolder("nosigma");
  req.cell = "virtual cell";
  auto run = RunHeadCheck(io, cfg, old, req);
  REQUIRE_FALSE(run.ok());
  CHECK(run.error().message.find("no drift limit can be derived") != std::string::npos);
  CHECK(fs::is_empty(req.folder));
}

TEST_CASE("Every head check is stored as its own session and trended per cell") {
  const std::string folder = TempFolder("store");
  const HeadCheckReference ref = Reference();
  for (std::uint64_t seed : {131, 132, 133}) {
    auto run = StoreCheck(folder, Cell(seed), ref, "virtual cell");
    if (!run) FAIL(run.error().message);
    CHECK(run->result.verdict == DriftVerdict::kWithin);
  }
  auto drifted =
      StoreCheck(folder, Cell(134, [](sim::HeadTruth& h) { h.camera_rotation_deg += 0.1; }), ref,
                 "virtual cell");
  REQUIRE(drifted.ok());
  auto other = StoreCheck(folder, Cell(135), ref, "Cell 7");
  REQUIRE(other.ok());
  // A head check that stops half way (the laser times out) keeps its file and says why.
  {
    sim::VirtualCell cell(Cell(136));
    SimCellIo sim_io(cell);
    LaserTimesOut io(sim_io);
    HeadCheckRequest req;
    req.folder = folder;
    req.cell = "virtual cell";
    auto failed = RunHeadCheck(io, CellConfigForVirtualCell(cell), ref, req);
    REQUIRE_FALSE(failed.ok());
    CHECK(failed.error().code == ErrorCode::kTimeout);
    CHECK(failed.error().source == ErrorSource::kLaser);
    CHECK(failed.error().message.find("what was measured is stored in") != std::string::npos);
  }

  auto checks = ListHeadChecks(folder, "virtual cell");
  REQUIRE(checks.ok());
  REQUIRE(checks->size() == 5);
  for (std::size_t i = 1; i < checks->size(); ++i)
    CHECK((*checks)[i - 1].checked_utc <= (*checks)[i].checked_utc);
  CHECK((*checks)[3].result.verdict == DriftVerdict::kDrift);
  CHECK_FALSE((*checks)[4].complete);
  CHECK((*checks)[4].error.find("did not answer within 2000 ms") != std::string::npos);
  // The stored verdict reads back as it was judged.
  CHECK((*checks)[3].result.summary == drifted->result.summary);
  CHECK((*checks)[3].result.Find(kQuantityCameraRotation)->limit ==
        drifted->result.Find(kQuantityCameraRotation)->limit);

  // The file is a session: its plate image and laser zero restore as steps 1 and 3b.
  auto reader = session::SessionReader::Open(drifted->path);
  REQUIRE(reader.ok());
  auto restored = RestoreSession(**reader);
  REQUIRE(restored.ok());
  CHECK(restored->position.has_value());
  CHECK(restored->zero.has_value());
  CHECK(restored->resume.complete);
  CHECK(IsHeadCheckSession(restored->session.metadata.device_config));
  // A head check is not a calibration to check against.
  auto as_ref = HeadCheckReferenceFromSession(drifted->path, CellConfig{});
  REQUIRE_FALSE(as_ref.ok());
  CHECK(as_ref.error().message.find("is a head check") != std::string::npos);

  auto trend = TrendOfHeadChecks(*checks);
  REQUIRE(trend.ok());
  CHECK(trend->checks.size() == 4);
  CHECK(trend->incomplete.size() == 1);
  REQUIRE(trend->series.size() == 5);
  for (const HeadCheckSeries& s : trend->series) {
    CHECK(s.chart.points.size() == 4);
    CHECK_FALSE(s.chart.limits.has_value());
    CHECK(s.chart.note == "limits not yet established: 4 of the 20 checks they need");
  }
  auto cell7 = ListHeadChecks(folder, "Cell 7");
  REQUIRE(cell7.ok());
  CHECK(cell7->size() == 1);
  auto none = ListHeadChecks(folder + "/missing", "virtual cell");
  REQUIRE_FALSE(none.ok());
  CHECK(none.error().message.find("is not a folder") != std::string::npos);

  // The library lists them with their own verdict and summary (not as sessions without one).
  auto listed = session::ListSessions(folder);
  REQUIRE(listed.ok());
  REQUIRE(listed->size() == 6);
  AnnotateHeadChecks(folder, &*listed);
  int green = 0, red = 0, unfinished = 0;
  for (const session::SessionListing& l : *listed) {
    CHECK(l.kind == "head check");
    CHECK_FALSE(l.summary.empty());
    if (!l.verdict) {
      ++unfinished;
      CHECK(l.summary.find("did not answer within 2000 ms") != std::string::npos);
    } else if (*l.verdict == Verdict::kGreen) {
      ++green;
    } else if (*l.verdict == Verdict::kRed) {
      ++red;
      CHECK(l.summary == drifted->result.summary);
    }
  }
  CHECK(green == 4);
  CHECK(red == 1);
  CHECK(unfinished == 1);

  // Listed again after a file changed: the changed file is read again (the list keeps each file's
  // reading per version of the file, not forever).
  REQUIRE(fs::exists(drifted->path));
  {
    auto w = session::SessionWriter::Open(drifted->path);
    REQUIRE(w.ok());
    nlohmann::json details = {{"head_check", {{"not", "a verdict"}}}};
    REQUIRE((*w)->Audit("test", std::nullopt, "a damaged verdict", details).ok());
    REQUIRE((*w)->Close().ok());
  }
  auto again = ListHeadChecks(folder, "virtual cell");
  REQUIRE(again.ok());
  bool seen = false;
  for (const StoredHeadCheck& c : *again) {
    if (c.path != drifted->path) continue;
    seen = true;
    CHECK_FALSE(c.complete);
  }
  CHECK(seen);
  fs::remove_all(folder);
}

TEST_CASE("The gate's rule: a drifted check newer than the step that measures the quantity") {
  StoredHeadCheck c;
  c.path = "hc.drillcal";
  c.complete = true;
  c.checked_utc = "2026-12-24T06:00:00.000Z";
  c.result.verdict = DriftVerdict::kDrift;
  QuantityDrift rot;
  rot.quantity = kQuantityCameraRotation;
  rot.verdict = DriftVerdict::kDrift;
  rot.reason = "camera rotation: DRIFT";
  QuantityDrift zero;
  zero.quantity = kQuantityLaserZero;
  zero.verdict = DriftVerdict::kWithin;
  c.result.quantities = {rot, zero};
  CalibrationTimes before{"2026-12-23T06:00:00.000Z", "2026-12-23T06:05:00.000Z",
                          "2026-12-23T06:09:00.000Z"};
  auto d = JudgeHeadChecks({c}, before);
  CHECK(d.refused);
  CHECK(d.checks == std::vector<std::string>{"hc.drillcal"});
  CHECK(d.reason.find("camera rotation: DRIFT") != std::string::npos);
  CHECK(d.reason.find("step 2 (direction calibration)") != std::string::npos);
  // Only the laser recalibrated after the check: still refused (the rotation is step 2's).
  CalibrationTimes laser_only = before;
  laser_only.laser_zero_utc = "2026-12-24T07:00:00.000Z";
  CHECK(JudgeHeadChecks({c}, laser_only).refused);
  // Step 2 measured after the check: passes.
  CalibrationTimes recal = before;
  recal.direction_utc = "2026-12-24T07:00:00.000Z";
  CHECK_FALSE(JudgeHeadChecks({c}, recal).refused);
  // Unknown calibration times: every drifted check refuses.
  CHECK(JudgeHeadChecks({c}, CalibrationTimes{}).refused);
  // Within and incomplete checks never refuse.
  StoredHeadCheck ok = c;
  ok.result.verdict = DriftVerdict::kWithin;
  ok.result.quantities[0].verdict = DriftVerdict::kWithin;
  StoredHeadCheck unfinished = c;
  unfinished.complete = false;
  CHECK_FALSE(JudgeHeadChecks({ok, unfinished}, before).refused);
}

TEST_CASE(
    "Base detection with a drifted head is refused, overridden with an audit, and passes "
    "after recalibration") {
  const std::string folder = TempFolder("gate");
  const std::string path = folder + "/calibration.drillcal";
  sim::VirtualCell cell(Cell(141));
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  session::SessionMetadata meta;
  meta.cell = cfg.cell_name;
  meta.operator_name = "gate test";
  auto w = session::SessionWriter::Create(path, meta);
  REQUIRE(w.ok());
  SimCellIo io(cell);
  CalibrationSession state(path, cfg);
  SessionRunner runner(state, w->get(), "gate test");
  Calibrate(runner, io);

  // The calibration as the CLI reads it from the file, then a check of a turned camera.
  auto ref = HeadCheckReferenceFromSession(path, cfg);
  if (!ref) FAIL(ref.error().message);
  CHECK(ref->session_path == path);
  CHECK_FALSE(ref->direction_utc.empty());
  CHECK(ref->head.px_per_mm == Approx(state.Head()->px_per_mm));
  auto found = NewestCalibrationSession(folder, cfg.cell_name);
  REQUIRE(found.ok());
  CHECK(*found == path);
  auto check =
      StoreCheck(folder, Cell(142, [](sim::HeadTruth& h) { h.camera_rotation_deg += 0.1; }), *ref,
                 cfg.cell_name);
  REQUIRE(check.ok());
  REQUIRE(check->result.verdict == DriftVerdict::kDrift);

  auto refused = runner.RunBase(io, BaseChoice::kThreeHole);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().code == ErrorCode::kRefused);
  CHECK(refused.error().message.find("Base detection is refused") != std::string::npos);
  CHECK(refused.error().message.find("camera rotation") != std::string::npos);
  CHECK(refused.error().message.find(check->path) != std::string::npos);
  CHECK(state.base_runs().empty());

  // Recalibrating the laser alone does not clear a camera rotation drift.
  REQUIRE(runner.RunLaser(io).ok());
  CHECK_FALSE(runner.RunBase(io, BaseChoice::kThreeHole).ok());

  // An override needs a name and a reason.
  runner.OverrideHeadCheck(HeadCheckOverride{"E. Engineer", "  "});
  auto no_reason = runner.RunBase(io, BaseChoice::kThreeHole);
  REQUIRE_FALSE(no_reason.ok());
  CHECK(no_reason.error().code == ErrorCode::kInvalidArgument);
  runner.OverrideHeadCheck(HeadCheckOverride{"E. Engineer",
                                             "camera bolt re-torqued, check "
                                             "repeated by hand"});
  auto overridden = runner.RunBase(io, BaseChoice::kThreeHole);
  if (!overridden) FAIL(overridden.error().message);
  runner.OverrideHeadCheck(std::nullopt);

  // Recalibrated (steps 1-3 measured again after the check): base detection starts.
  Calibrate(runner, io);
  auto passes = runner.RunBase(io, BaseChoice::kThreeHole);
  if (!passes) FAIL(passes.error().message);
  REQUIRE((*w)->Close().ok());

  auto all = session::SessionReader::ReadAll(path);
  REQUIRE(all.ok());
  int refusals = 0, overrides = 0;
  for (const session::AuditRecord& a : all->audit) {
    if (a.details.contains("head_check_refused")) ++refusals;
    if (a.details.contains("head_check_override")) {
      ++overrides;
      CHECK(a.who == "E. Engineer");
      CHECK(a.what.find("camera bolt re-torqued") != std::string::npos);
      CHECK(a.details["head_check_override"]["head_checks"][0] == check->path);
    }
  }
  CHECK(refusals == 2);
  CHECK(overrides == 1);
  fs::remove_all(folder);
}
