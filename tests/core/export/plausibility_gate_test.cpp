// The plausibility gate and the verified robot write, against a fake controller and a fake audit
// log.
#include "core/export/plausibility_gate.h"

#include "core/export/frame_writer.h"
#include "core/session/session_audit_sink.h"
#include "core/session/session_reader.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

namespace drillcal::robot_export {
namespace {

struct FakeAudit : AuditSink {
  struct Entry {
    std::string who, what;
    nlohmann::json details;
  };
  std::vector<Entry> entries;
  bool fail = false;
  Status Record(const std::string& who, const std::string& what,
                const nlohmann::json& details) override {
    if (fail) return MakeError(ErrorCode::kIo, "disk full");
    entries.push_back({who, what, details});
    return Ok{};
  }
};

// A controller that stores REAL (float) values, optionally corrupts them or fails.
struct FakeController : FrameWriter {
  enum class Mode { kFloat, kCorrupt, kFail, kTimeout } mode = Mode::kFloat;
  int writes = 0;
  XyzAbc stored;
  std::string Describe() const override { return "fake KRC 127.0.0.1:7000"; }
  Result<XyzAbc> WriteBase(int index, const XyzAbc& base, const std::string& name) override {
    ++writes;
    if (mode == Mode::kFail)
      return MakeError(ErrorCode::kDevice, "write refused by the controller (status 0)");
    if (mode == Mode::kTimeout) return MakeError(ErrorCode::kTimeout, "no reply within 2 s");
    auto f = [](double v) { return static_cast<double>(static_cast<float>(v)); };
    stored = XyzAbc{f(base.x), f(base.y), f(base.z), f(base.a), f(base.b), f(base.c)};
    if (mode == Mode::kCorrupt) stored.y += 0.01;
    return stored;
  }
  int reads = 0;
  Result<XyzAbc> ReadBase(int) override {
    ++reads;
    if (mode == Mode::kTimeout) return MakeError(ErrorCode::kTimeout, "no reply within 2 s");
    return stored;
  }
};

Rigid3 Frame(double x, double a_deg) { return RigidFromXyzAbc(XyzAbc{x, 0, 0, a_deg, 0, 0}); }

TEST_CASE("the plausibility measure and its limits", "[export][gate]") {
  PlausibilityLimits lim;
  CHECK(CheckPlausibility(Frame(49.9, 1.9), lim).within);
  auto far = CheckPlausibility(Frame(50.1, 0), lim);
  CHECK_FALSE(far.within);
  CHECK(far.translation_mm == Approx(50.1));
  CHECK(far.reason.find("50.100 mm exceeds the plausibility limit of 50.000 mm") !=
        std::string::npos);
  auto turned = CheckPlausibility(Frame(0, 2.5), lim);
  CHECK_FALSE(turned.within);
  CHECK(turned.rotation_deg == Approx(2.5));
  CHECK(turned.reason.find("rotation of 2.5000 deg") != std::string::npos);
  auto both = CheckPlausibility(Frame(60, -3), lim);
  CHECK(both.reason.find("mm exceeds") != std::string::npos);
  CHECK(both.reason.find("deg exceeds") != std::string::npos);
  // At a reference point: a 1 deg turn about the base origin moves a point 3 m away by ~52 mm,
  // while a pure rotation about that point has |t| = 52 mm but moves it by 0.
  const Eigen::Vector3d p(3000, 0, 0);
  const Rigid3 about_p =
      MakeRigid(RotationFromKukaAbc(Abc{1, 0, 0}), p - RotationFromKukaAbc(Abc{1, 0, 0}) * p);
  CHECK_FALSE(CheckPlausibility(about_p, lim).within);
  lim.points = {{"datum hole H1", p}};
  auto at_p = CheckPlausibility(about_p, lim);
  CHECK(at_p.within);
  CHECK(at_p.translation_mm < 1e-9);
  CHECK(at_p.at == "datum hole H1");
  // The largest displacement over the points is judged and named: a point 100 mm from the pivot
  // moves by 100 * sin(1 deg) = 1.745 mm (independently: 2 * 100 * sin(0.5 deg)).
  lim.points.push_back({"program hole 2", p + Eigen::Vector3d(0, 100, 0)});
  auto two = CheckPlausibility(about_p, lim);
  CHECK(two.at == "program hole 2");
  CHECK(two.translation_mm == Approx(200 * std::sin(0.5 * M_PI / 180)).epsilon(1e-9));
  lim.max_translation_mm = 1.0;
  auto over = CheckPlausibility(about_p, lim);
  CHECK_FALSE(over.within);
  CHECK(over.reason.find("displacement at program hole 2 of 1.745 mm") != std::string::npos);
  lim.max_translation_mm = 50;
  lim.points.push_back({"bad", Eigen::Vector3d(std::nan(""), 0, 0)});
  CHECK_FALSE(lim.Validate().ok());
  Rigid3 nan = Rigid3::Identity();
  nan.translation().x() = std::nan("");
  CHECK_FALSE(CheckPlausibility(nan, PlausibilityLimits{}).within);
  PlausibilityLimits bad;
  bad.max_rotation_deg = 0;
  CHECK_FALSE(bad.Validate().ok());
}

TEST_CASE("the gate refuses beyond the limits unless an engineer overrides, and records both",
          "[export][gate]") {
  FakeAudit audit;
  const Rigid3 big = Frame(80, 0.5);
  auto refused = ApplyPlausibilityGate(big, {}, std::nullopt, &audit, "export kuka", "op");
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().code == ErrorCode::kRefused);
  CHECK(refused.error().message.find("refused: the correction translation of 80.000 mm") == 0);
  REQUIRE(audit.entries.size() == 1);
  CHECK(audit.entries[0].what == "plausibility gate refused export kuka");
  CHECK(audit.entries[0].details["translation_mm"] == Approx(80));

  auto half =
      ApplyPlausibilityGate(big, {}, Override{"", "fixture moved"}, &audit, "export kuka", "op");
  REQUIRE_FALSE(half.ok());
  CHECK(half.error().message.find("needs both the engineer's name and a reason") !=
        std::string::npos);

  auto overridden =
      ApplyPlausibilityGate(big, {}, Override{"E. Engineer", "fixture re-installed 80 mm along X"},
                            &audit, "export kuka", "op");
  REQUIRE(overridden.ok());
  REQUIRE(audit.entries.size() == 3);
  CHECK(audit.entries[2].who == "E. Engineer");
  CHECK(audit.entries[2].what == "plausibility override for export kuka");
  CHECK(audit.entries[2].details["override_reason"] == "fixture re-installed 80 mm along X");

  // No audit log, or one that fails: an override cannot be recorded, so it is refused.
  CHECK_FALSE(ApplyPlausibilityGate(big, {}, Override{"E", "r"}, nullptr, "x", "op").ok());
  audit.fail = true;
  auto unrecorded = ApplyPlausibilityGate(big, {}, Override{"E", "r"}, &audit, "x", "op");
  REQUIRE_FALSE(unrecorded.ok());
  CHECK(unrecorded.error().message.find("could not be recorded") != std::string::npos);
  // Within the limits: passes without an entry.
  audit.fail = false;
  const auto n = audit.entries.size();
  CHECK(ApplyPlausibilityGate(Frame(1, 0.1), {}, std::nullopt, &audit, "x", "op").ok());
  CHECK(audit.entries.size() == n);
}

TEST_CASE("a robot write is gated, read back, compared and audited", "[export][gate]") {
  FakeController robot;
  FakeAudit audit;
  RobotWriteRequest req;
  req.frame.actual_from_nominal = RigidFromXyzAbc(XyzAbc{1.234567, -0.8, 0.5, 0.3, -0.1, 0.05});
  req.frame.nominal_base =
      RigidFromXyzAbc(XyzAbc{2734.5678901, -512.3456789, -656.0, 0.25, -0.5, 179.75});
  req.frame.base_index = 3;
  req.frame.name = "WING_L";
  req.who = "op";

  SECTION("float storage on the controller is accepted") {
    auto out = WriteBaseToRobot(robot, req, audit);
    REQUIRE(out.ok());
    CHECK(robot.writes == 1);
    CHECK_FALSE(out->overridden);
    CHECK(out->difference.translation_mm > 0);     // float rounding is really there ...
    CHECK(out->difference.translation_mm < 1e-3);  // ... and small
    REQUIRE(audit.entries.size() == 2);
    CHECK(audit.entries[0].what == "writing BASE_DATA[3] to fake KRC 127.0.0.1:7000");
    CHECK(audit.entries[1].what == "BASE_DATA[3] written and verified by read-back");
    CHECK(audit.entries[1].details["read_back"][0] == robot.stored.x);
  }
  SECTION("a read-back that differs is a device error, audited") {
    robot.mode = FakeController::Mode::kCorrupt;
    auto out = WriteBaseToRobot(robot, req, audit);
    REQUIRE_FALSE(out.ok());
    CHECK(out.error().code == ErrorCode::kDevice);
    INFO(out.error().message);
    CHECK(out.error().message.find("BASE_DATA[3] on fake KRC 127.0.0.1:7000 reads back {X ") == 0);
    CHECK(out.error().message.find("do not run the program") != std::string::npos);
    CHECK(audit.entries.back().what == "BASE_DATA[3] read back differs from the value written");
  }
  SECTION("a failing controller is a device error, audited") {
    robot.mode = FakeController::Mode::kFail;
    auto out = WriteBaseToRobot(robot, req, audit);
    REQUIRE_FALSE(out.ok());
    CHECK(out.error().code == ErrorCode::kDevice);
    CHECK(out.error().message.find("status 0") != std::string::npos);
    CHECK(audit.entries.back().what == "write of BASE_DATA[3] failed");
    robot.mode = FakeController::Mode::kTimeout;
    CHECK(WriteBaseToRobot(robot, req, audit).error().code == ErrorCode::kTimeout);
  }
  SECTION("an implausible correction is not written") {
    req.frame.actual_from_nominal = RigidFromXyzAbc(XyzAbc{0, 0, 0, 0, 0, 3});
    auto out = WriteBaseToRobot(robot, req, audit);
    REQUIRE_FALSE(out.ok());
    CHECK(out.error().code == ErrorCode::kRefused);
    CHECK(robot.writes == 0);
    REQUIRE(audit.entries.size() == 1);
    CHECK(audit.entries[0].what.find("plausibility gate refused write BASE_DATA[3]") == 0);
    req.override_decision = Override{"E. Engineer", "new fixture, measured twice"};
    auto forced = WriteBaseToRobot(robot, req, audit);
    REQUIRE(forced.ok());
    CHECK(forced->overridden);
    CHECK(robot.writes == 1);
    CHECK(audit.entries[1].what.find("plausibility override") == 0);
  }
  SECTION("the operator confirms what is written where, old value first; Cancel writes nothing") {
    robot.stored = XyzAbc{10, 20, 30, 1, 2, 3};
    req.frame_acceptance.Raise(Verdict::kAmber, "two-hole frame");
    req.frame_description = "run 2, two-hole";
    std::optional<WritePreview> seen;
    auto cancelled = WriteBaseToRobot(robot, req, audit, [&](const WritePreview& p) {
      seen = p;
      return false;
    });
    REQUIRE_FALSE(cancelled.ok());
    CHECK(cancelled.error().code == ErrorCode::kRefused);
    CHECK(cancelled.error().message.find("cancelled") != std::string::npos);
    CHECK(robot.writes == 0);
    CHECK(robot.reads == 1);
    REQUIRE(seen);
    CHECK(seen->base_index == 3);
    CHECK(seen->target == "fake KRC 127.0.0.1:7000");
    CHECK(seen->current.x == 10);
    CHECK(seen->replacement.x == Approx(XyzAbcFromRigid(req.frame.ExportedFrame()).x));
    CHECK(seen->change.translation_mm > 1000);
    CHECK(seen->verdict.verdict == Verdict::kAmber);  // the frame's verdict, not a fresh green
    CHECK(seen->frame_description == "run 2, two-hole");
    CHECK(audit.entries.back().what.find("cancelled by the operator") != std::string::npos);
    CHECK(audit.entries.back().details["previous"][0] == 10.0);
    auto written = WriteBaseToRobot(robot, req, audit, [](const WritePreview&) { return true; });
    REQUIRE(written.ok());
    CHECK(robot.writes == 1);
    CHECK(written->previous.x == 10);
    CHECK(written->verdict.verdict == Verdict::kAmber);
  }
  SECTION("the export verdict combines the frame's verdict with the gate's") {
    Acceptance green;
    PlausibilityCheck within;
    CHECK(ExportVerdict(green, within, std::nullopt).verdict == Verdict::kGreen);
    Acceptance amber;
    amber.Raise(Verdict::kAmber, "predicted error 0.06 mm at hole T3");
    CHECK(ExportVerdict(amber, within, std::nullopt).verdict == Verdict::kAmber);
    PlausibilityCheck far = CheckPlausibility(Frame(80, 0), {});
    const auto red = ExportVerdict(green, far, Override{"E. Engineer", "new fixture"});
    CHECK(red.verdict == Verdict::kRed);  // an override is recorded, it does not make it green
    REQUIRE(red.reasons.size() == 2);
    CHECK(red.reasons[1].find("overridden by engineer E. Engineer") != std::string::npos);
  }
  SECTION("no write when the audit log cannot record it") {
    audit.fail = true;
    auto out = WriteBaseToRobot(robot, req, audit);
    REQUIRE_FALSE(out.ok());
    CHECK(robot.writes == 0);
  }
  SECTION("invalid requests are refused before the gate") {
    req.frame.base_index = 40;
    CHECK(WriteBaseToRobot(robot, req, audit).error().code == ErrorCode::kInvalidArgument);
    CHECK(robot.writes == 0);
  }
}

TEST_CASE("gate decisions land in a session's audit log", "[export][gate]") {
  const std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                           "/drillcal_gate_" + std::to_string(::getpid()) + ".drillcal";
  std::remove(path.c_str());
  {
    auto w = session::SessionWriter::Create(path, session::SessionMetadata{});
    REQUIRE(w.ok());
    session::SessionAuditSink sink(**w);
    REQUIRE(ApplyPlausibilityGate(Frame(70, 0), {}, Override{"E. Engineer", "checked twice"}, &sink,
                                  "export abb", "op")
                .ok());
  }
  auto r = session::SessionReader::Open(path);
  REQUIRE(r.ok());
  auto audit = (*r)->AuditLog();
  REQUIRE(audit.ok());
  REQUIRE(audit->size() == 2);
  CHECK(audit->back().who == "E. Engineer");
  CHECK(audit->back().step == session::Step::kExport);
  CHECK(audit->back().details["override_reason"] == "checked twice");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace drillcal::robot_export
