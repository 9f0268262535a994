// CalibrationSession: one object per session with the step order, what a repeated step makes out
// of date, every base-detection run, and which frames may be exported (only stored ones).
#include "core/workflow/calibration_session.h"

#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

BaseStepResult Frames(std::map<BaseMethod, Verdict> verdicts, double shift_mm) {
  BaseStepResult r;
  for (const auto& [m, v] : verdicts) {
    BaseDetectionSummary s;
    s.method = m;
    s.actual_from_nominal = RigidFromXyzAbc(XyzAbc{shift_mm, 0, 0, 0, 0, 0});
    // Two program holes: the export comment names the worst one's rms radial error and radius.
    TargetError near, far;
    near.sigma_norm_mm = 0.0123;
    near.radius95_mm = 0.0211;
    far.sigma_norm_mm = 0.0209;
    far.radius95_mm = 0.0348;
    s.target_errors = {near, far};
    r.frames[m] = s;
    Acceptance a;
    if (v != Verdict::kGreen) a.Raise(v, "test");
    r.acceptance[m] = a;
  }
  return r;
}

std::map<BaseMethod, std::int64_t> Ids(std::initializer_list<BaseMethod> methods, int first) {
  std::map<BaseMethod, std::int64_t> ids;
  for (BaseMethod m : methods) ids[m] = first++;
  return ids;
}

CellConfig Cfg() {
  CellConfig c;
  c.base_index = 3;
  c.nominal_base = XyzAbc{1000, 0, 500, 90, 0, 180};
  for (int i = 0; i < 4; ++i) {
    Hole h;
    h.id = "P" + std::to_string(i + 1);
    h.p_mm = Eigen::Vector3d(1000 + 100 * i, 50 * i, 500);
    c.datum_holes.push_back(h);
  }
  return c;
}

}  // namespace

TEST_CASE("a new calibration session holds nothing and exports nothing") {
  CalibrationSession s("/tmp/a.drillcal", Cfg());
  CHECK(s.ExportCandidates().empty());
  CHECK_FALSE(s.DefaultExport());
  CHECK_FALSE(s.Head());
  CHECK(s.CanRun(session::Step::kPositionCalibration).ok());
  CHECK(s.CanRun(session::Step::kLaserCalibration).ok());
  const auto dir = s.CanRun(session::Step::kDirectionCalibration);
  REQUIRE_FALSE(dir.ok());
  CHECK(dir.error().message.find("position calibration") != std::string::npos);
  CHECK_FALSE(s.CanRun(session::Step::kBaseDetection).ok());
  CHECK_FALSE(s.CanRun(session::Step::kExport).ok());
  CHECK(s.BaseConfig(BaseChoice::kTwoHole).datum_holes.size() == 2);
  CHECK(s.BaseConfig(BaseChoice::kThreeHole).datum_holes.size() == 4);
}

TEST_CASE("only stored, current frames of the session are exportable, the best is the default") {
  CalibrationSession s("/tmp/b.drillcal", Cfg());
  // Run 1: three-hole, least squares green, direct amber.
  s.AddBaseRun(
      BaseChoice::kThreeHole,
      Frames({{BaseMethod::kLeastSquares, Verdict::kGreen}, {BaseMethod::kDirect, Verdict::kAmber}},
             1.0),
      Ids({BaseMethod::kLeastSquares, BaseMethod::kDirect}, 10), "2026-12-17T09:00:00Z");
  // Run 2: two-hole, amber, newer: it does not replace the better frame of run 1.
  s.AddBaseRun(BaseChoice::kTwoHole, Frames({{BaseMethod::kTwoHole, Verdict::kAmber}}, 2.0),
               Ids({BaseMethod::kTwoHole}, 20), "2026-12-17T09:10:00Z");
  const auto all = s.ExportCandidates();
  REQUIRE(all.size() == 3);
  CHECK(all.front().ref.run == 2);  // newest run first
  auto d = s.DefaultExport();
  REQUIRE(d);
  CHECK(d->ref.run == 1);
  CHECK(d->ref.method == BaseMethod::kLeastSquares);
  CHECK(d->result_id == 10);
  CHECK(d->base_index == 3);
  CHECK(d->session_path == "/tmp/b.drillcal");
  CHECK(d->Describe().find("run 1, lsq (three-hole)") == 0);
  CHECK(d->Describe().find("verdict GREEN") != std::string::npos);
  CHECK(d->Describe().find("predicted error at the 2 program holes up to 0.0209 mm rms radial, "
                           "95 % within 0.0348 mm") != std::string::npos);
  const auto two = s.Candidate({2, BaseMethod::kTwoHole});
  REQUIRE(two);
  CHECK(two->acceptance.verdict == Verdict::kAmber);
  CHECK(two->actual_from_nominal.translation().x() == Approx(2.0));
  CHECK_FALSE(s.Candidate({2, BaseMethod::kLeastSquares}));  // run 2 has none
  CHECK_FALSE(s.Candidate({3, BaseMethod::kTwoHole}));       // no run 3
  CHECK(s.CanRun(session::Step::kExport).ok());
  // A frame that was computed but not stored (no result id) is never exportable.
  s.AddBaseRun(BaseChoice::kThreeHole, Frames({{BaseMethod::kLeastSquares, Verdict::kGreen}}, 0),
               {}, "2026-12-17T09:20:00Z");
  CHECK_FALSE(s.Candidate({3, BaseMethod::kLeastSquares}));
  CHECK(s.ExportCandidates().size() == 3);
}

TEST_CASE("a robot write is built only for a stored frame of this very session") {
  CalibrationSession s("/tmp/w.drillcal", Cfg());
  s.AddBaseRun(BaseChoice::kThreeHole, Frames({{BaseMethod::kLeastSquares, Verdict::kAmber}}, 1.5),
               Ids({BaseMethod::kLeastSquares}, 30), "2026-12-17T09:00:00Z");
  const FrameRef lsq{1, BaseMethod::kLeastSquares};
  auto other = s.RobotWriteRequestFor("/tmp/earlier.drillcal", lsq, std::nullopt, "op");
  REQUIRE_FALSE(other.ok());
  CHECK(other.error().code == ErrorCode::kRefused);
  CHECK_THAT(other.error().message,
             Catch::Contains("belongs to session earlier.drillcal, but the open session is "
                             "w.drillcal"));
  auto missing = s.RobotWriteRequestFor("/tmp/w.drillcal", {1, BaseMethod::kDirect}, {}, "op");
  REQUIRE_FALSE(missing.ok());
  CHECK_THAT(missing.error().message, Catch::Contains("no current stored direct frame of run 1"));
  auto rq = s.RobotWriteRequestFor("/tmp/w.drillcal", lsq, std::nullopt, "op");
  REQUIRE(rq.ok());
  CHECK(rq->frame.actual_from_nominal.translation().x() == Approx(1.5));
  CHECK(rq->frame.base_index == 3);
  CHECK(rq->frame_acceptance.verdict == Verdict::kAmber);
  CHECK(rq->limits.max_translation_mm == s.limits().plausible_translation_mm);
  CHECK(rq->who == "op");
  CHECK_THAT(rq->frame.comment, Catch::StartsWith("drillcal session w.drillcal, run 1, lsq"));
}

TEST_CASE("a red frame is not the default while a better one exists, ties prefer least squares") {
  CalibrationSession s("/tmp/c.drillcal", Cfg());
  s.AddBaseRun(
      BaseChoice::kThreeHole,
      Frames({{BaseMethod::kLeastSquares, Verdict::kRed}, {BaseMethod::kDirect, Verdict::kAmber}},
             1.0),
      Ids({BaseMethod::kLeastSquares, BaseMethod::kDirect}, 1), "t1");
  CHECK(s.DefaultExport()->ref.method == BaseMethod::kDirect);
  s.AddBaseRun(
      BaseChoice::kThreeHole,
      Frames({{BaseMethod::kLeastSquares, Verdict::kAmber}, {BaseMethod::kDirect, Verdict::kAmber}},
             1.0),
      Ids({BaseMethod::kLeastSquares, BaseMethod::kDirect}, 3), "t2");
  const auto d = s.DefaultExport();
  CHECK(d->ref.method == BaseMethod::kLeastSquares);
  CHECK(d->ref.run == 2);
}

TEST_CASE("repeating a calibration step makes the base runs out of date") {
  CalibrationSession s("/tmp/d.drillcal", Cfg());
  s.AddBaseRun(BaseChoice::kThreeHole, Frames({{BaseMethod::kLeastSquares, Verdict::kGreen}}, 1),
               Ids({BaseMethod::kLeastSquares}, 1), "t1");
  REQUIRE(s.DefaultExport());
  s.SetPosition(PositionStepResult{});
  CHECK(s.base_runs().front().outdated);
  CHECK(s.ExportCandidates().empty());
  CHECK_FALSE(s.DefaultExport());
  CHECK_FALSE(s.CanRun(session::Step::kExport).ok());
  CHECK(s.CanRun(session::Step::kDirectionCalibration).ok());
  s.SetDirection(DirectionStepResult{});
  CHECK(s.direction().has_value());
  // Position again: the direction calibration used the old one.
  s.SetPosition(PositionStepResult{});
  CHECK_FALSE(s.direction().has_value());
  // A new run after the change is exportable again.
  s.AddBaseRun(BaseChoice::kTwoHole, Frames({{BaseMethod::kTwoHole, Verdict::kAmber}}, 1),
               Ids({BaseMethod::kTwoHole}, 5), "t2");
  REQUIRE(s.DefaultExport());
  CHECK(s.DefaultExport()->ref.run == 2);
  s.SetLaser(LaserStepResult{}, LaserZeroStepResult{});
  CHECK(s.ExportCandidates().empty());
}

TEST_CASE("a resumed session restores its steps and its stored base detection as run 1") {
  RestoredSession r;
  r.cell_config = Cfg();
  r.position = PositionStepResult{};
  r.base = Frames(
      {{BaseMethod::kLeastSquares, Verdict::kGreen}, {BaseMethod::kDirect, Verdict::kGreen}}, 1);
  r.base_result_ids = Ids({BaseMethod::kLeastSquares, BaseMethod::kDirect}, 7);
  r.base_stored_utc = "2026-12-17T08:00:00Z";
  HeadCalibration head;
  r.head = head;
  const auto s = CalibrationSession::Resumed("/tmp/e.drillcal", r, CellConfig{});
  CHECK(s.cfg().base_index == 3);
  CHECK(s.position().has_value());
  CHECK(s.Head().has_value());  // the stored head calibration
  REQUIRE(s.base_runs().size() == 1);
  CHECK(s.base_runs().front().choice == BaseChoice::kThreeHole);
  const auto d = s.DefaultExport();
  REQUIRE(d);
  CHECK(d->result_id == 7);
  CHECK(d->stored_utc == "2026-12-17T08:00:00Z");
}
