#include "devices/robot/kuka_robot.h"

#include "devices/robot/krl_value.h"
#include "devices/robot/motion_handshake.h"
#include "devices/sim/krl_motion_simulator.h"
#include "devices/sim/kvp_server.h"
#include "tests/devices/test_util.h"

#include <QElapsedTimer>
#include <QTimer>
#include <catch2/catch.hpp>

#include <cmath>

using namespace drillcal;
using namespace drillcal::devices;
using namespace drillcal::devices::sim;
using namespace drillcal::devices::test;

namespace {

struct Cell {
  KukaVarProxyServer server;
  std::unique_ptr<KrlMotionSimulator> motion;
  std::unique_ptr<KukaRobot> robot;
  explicit Cell(KukaRobotOptions o = {}, KrlMotionSimulator::Options m = {}) {
    App();
    auto port = server.Listen();
    REQUIRE(port.ok());
    m.initial_pose = XyzAbc{1000.0, 0.0, 1000.0, 0.0, 90.0, 0.0};
    motion = std::make_unique<KrlMotionSimulator>(&server, m);
    server.SetVariable("BASE_DATA[3]", "{FRAME: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0}");
    if (o.timeout_ms == KukaRobotOptions{}.timeout_ms) o.timeout_ms = 1000;
    robot = std::make_unique<KukaRobot>(HostPort{"127.0.0.1", *port}, o);
  }
};

double Dist(const XyzAbc& a, const XyzAbc& b) {
  return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
}

}  // namespace

TEST_CASE("KukaRobot reads the TCP pose from $POS_ACT") {
  Cell cell;
  auto pose = Await(cell.robot->ReadPose());
  REQUIRE(pose.ok());
  CHECK(pose->x == 1000.0);
  CHECK(pose->b == 90.0);
}

TEST_CASE("KukaRobot writes BASE_DATA[n] and verifies the read-back within single precision") {
  Cell cell;
  const XyzAbc frame{2712.345678, -505.0001, -644.125, 0.3, -0.05, 179.99};
  auto back = Await(cell.robot->WriteBaseData(3, frame));
  REQUIRE(back.ok());
  const auto in = frame.ToArray(), out = back->ToArray();
  for (int k = 0; k < 6; ++k) CHECK(SameKrlReal(in[k], out[k], k >= 3));
  // The controller prints its own digits (single precision); the verification tolerates that.
  const std::string stored = *cell.server.Variable("BASE_DATA[3]");
  CHECK(stored.rfind("{FRAME: X 2712.3457", 0) == 0);
  CHECK(stored.find("C 179.990005") != std::string::npos);
}

TEST_CASE("KukaRobot reports a frame that reads back differently as a mismatch") {
  Cell cell;
  // Another program overwrites the base right after drillcal's write.
  cell.server.AddWriteHook([&](const std::string& name, const std::string&) {
    if (name == "BASE_DATA[3]")
      cell.server.SetVariable(name, "{FRAME: X 1.0, Y 2.0, Z 3.0, A 0.0, B 0.0, C 0.0}");
  });
  auto back = Await(cell.robot->WriteBaseData(3, {1.0, 2.0, 3.5, 0, 0, 0}));
  REQUIRE_FALSE(back.ok());
  CHECK(back.error().code == ErrorCode::kDevice);
  CHECK(back.error().message.find("BASE_DATA[3]") != std::string::npos);
  CHECK(back.error().message.find("component Z") != std::string::npos);
  CHECK(back.error().message.find("NOT confirmed") != std::string::npos);
}

TEST_CASE("KukaRobot refuses invalid frames and base numbers before touching the controller") {
  Cell cell;
  CHECK(Await(cell.robot->WriteBaseData(0, {})).error().code == ErrorCode::kInvalidArgument);
  CHECK(Await(cell.robot->WriteBaseData(33, {})).error().code == ErrorCode::kInvalidArgument);
  CHECK(Await(cell.robot->WriteFrame("BASE_DATA[3]", {std::nan(""), 0, 0, 0, 0, 0})).error().code ==
        ErrorCode::kInvalidArgument);
  CHECK(cell.server.writes() == 0);
  auto undeclared = Await(cell.robot->WriteFrame("BASE_DATA[40]", {1, 2, 3, 0, 0, 0}));
  REQUIRE_FALSE(undeclared.ok());
  CHECK(undeclared.error().code == ErrorCode::kDevice);
}

TEST_CASE("KukaRobot WriteVariable writes and reads back scalars") {
  Cell cell;
  auto v = Await(cell.robot->WriteVariable("DRILLCAL_VEL", "0.1"));
  REQUIRE(v.ok());
  CHECK(*v == "0.100000001");
  auto i = Await(cell.robot->WriteVariable("DRILLCAL_ERR", "7"));
  REQUIRE(i.ok());
  CHECK(*i == "7");
}

TEST_CASE("Motion: a confirmed proposal moves the robot through the KRL handshake, step by step") {
  Cell cell;
  const std::vector<XyzAbc> targets = {{1010.0, 5.0, 990.0, 0.0, 90.0, 0.0},
                                       {1020.0, -5.0, 985.5, 1.0, 89.0, 0.5}};
  auto proposal = Await(cell.robot->ProposeMotion(targets, 50.0));
  REQUIRE(proposal.ok());
  CHECK(proposal->start.x == 1000.0);
  CHECK(proposal->Describe().find("2 target(s) at 50.0 mm/s") != std::string::npos);
  CHECK(proposal->Describe().find("X 1020.00 Y -5.00 Z 985.50") != std::string::npos);
  CHECK(proposal->LargestStepMm() == Approx(std::sqrt(100.0 + 25.0 + 100.0)));
  const MotionApproval ok = MotionApproval::ConfirmedByOperator(*proposal);
  // Steps must run in order.
  CHECK(Await(cell.robot->MoveApproved(ok, 1)).error().code == ErrorCode::kRefused);
  auto first = Await(cell.robot->MoveApproved(ok, 0));
  REQUIRE(first.ok());
  CHECK(Dist(*first, targets[0]) < 1e-3);
  CHECK(Dist(cell.motion->pose(), targets[0]) < 1e-3);
  CHECK(*cell.server.Variable("DRILLCAL_VEL") == "0.0500000007");
  CHECK(*cell.server.Variable("DRILLCAL_REQ") == "1");
  CHECK(*cell.server.Variable("DRILLCAL_DONE") == "1");
  // A step cannot be repeated.
  CHECK(Await(cell.robot->MoveApproved(ok, 0)).error().code == ErrorCode::kRefused);
  auto second = Await(cell.robot->MoveApproved(ok, 1));
  REQUIRE(second.ok());
  CHECK(Dist(*second, targets[1]) < 1e-3);
  CHECK(cell.motion->completed_requests() == 2);
  // The approval is used up.
  auto again = Await(cell.robot->MoveApproved(ok, 1));
  REQUIRE_FALSE(again.ok());
  CHECK(again.error().code == ErrorCode::kRefused);
  CHECK(cell.motion->completed_requests() == 2);
}

TEST_CASE(
    "Motion: approvals of other proposals, other robots, changed targets or expired ones never "
    "move") {
  Cell cell;
  Cell other;
  const std::vector<XyzAbc> t = {{1010.0, 0.0, 1000.0, 0.0, 90.0, 0.0}};
  auto p1 = Await(cell.robot->ProposeMotion(t, 20.0));
  REQUIRE(p1.ok());
  const MotionApproval a1 = MotionApproval::ConfirmedByOperator(*p1);
  auto p2 = Await(cell.robot->ProposeMotion(t, 20.0));  // replaces p1
  REQUIRE(p2.ok());
  CHECK(Await(cell.robot->MoveApproved(a1, 0)).error().code == ErrorCode::kRefused);
  auto po = Await(other.robot->ProposeMotion(t, 20.0));
  REQUIRE(po.ok());
  CHECK(Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*po), 0)).error().code ==
        ErrorCode::kRefused);
  MotionProposal edited = *p2;
  edited.targets[0].z += 100.0;  // not what was shown
  CHECK(Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(edited), 0))
            .error()
            .code == ErrorCode::kRefused);
  cell.robot->CancelProposal();
  CHECK(Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*p2), 0)).error().code ==
        ErrorCode::kRefused);
  CHECK(cell.motion->completed_requests() == 0);
  CHECK(*cell.server.Variable("DRILLCAL_REQ") == "0");

  KukaRobotOptions quick;
  quick.gate.approval_validity_ms = 0;
  Cell expiring(quick);
  auto pe = Await(expiring.robot->ProposeMotion(t, 20.0));
  REQUIRE(pe.ok());
  auto e = Await(expiring.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*pe), 0));
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().message.find("expired") != std::string::npos);
}

TEST_CASE(
    "Motion: refused when the robot moved since the target was shown, or the velocity is not "
    "allowed") {
  Cell cell;
  const std::vector<XyzAbc> t = {{1010.0, 0.0, 1000.0, 0.0, 90.0, 0.0}};
  auto p = Await(cell.robot->ProposeMotion(t, 20.0));
  REQUIRE(p.ok());
  cell.motion->SetPose({1000.0, 30.0, 1000.0, 0.0, 90.0, 0.0});  // jogged by hand
  auto r = Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*p), 0));
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kRefused);
  CHECK(r.error().message.find("30.0 mm away") != std::string::npos);
  CHECK(cell.motion->completed_requests() == 0);
  CHECK(Await(cell.robot->ProposeMotion(t, 0.0)).error().code == ErrorCode::kInvalidArgument);
  CHECK(Await(cell.robot->ProposeMotion(t, 1000.0)).error().code == ErrorCode::kInvalidArgument);
  CHECK(Await(cell.robot->ProposeMotion({}, 10.0)).error().code == ErrorCode::kInvalidArgument);
  CHECK(Await(cell.robot->ProposeMotion({{0, 0, std::nan(""), 0, 0, 0}}, 10.0)).error().code ==
        ErrorCode::kInvalidArgument);
}

TEST_CASE("Motion: the KRL program's own limits are reported with the error code's meaning") {
  KrlMotionSimulator::Options m;
  m.limits.max_step_mm = 5.0;
  m.limits.max_velocity_m_s = 0.02;
  KukaRobotOptions o;
  o.gate.max_velocity_mm_s = 100.0;
  Cell cell(o, m);
  auto far = Await(cell.robot->ProposeMotion({{1010.0, 0.0, 1000.0, 0.0, 90.0, 0.0}}, 10.0));
  REQUIRE(far.ok());
  auto r = Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*far), 0));
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kDevice);
  CHECK(r.error().message.find("error 1") != std::string::npos);
  auto fast = Await(cell.robot->ProposeMotion({{1001.0, 0.0, 1000.0, 0.0, 90.0, 0.0}}, 50.0));
  REQUIRE(fast.ok());
  auto v = Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*fast), 0));
  REQUIRE_FALSE(v.ok());
  CHECK(v.error().message.find("error 2") != std::string::npos);
  CHECK(cell.motion->pose().x == 1000.0);  // never moved
}

TEST_CASE("Motion: a stopped helper is noticed within seconds and a withdrawn request never runs") {
  KukaRobotOptions o;
  o.manual_ack_timeout_ms = 500;  // T1: the time the operator has to press Start
  o.poll_interval_ms = 20;
  Cell cell(o);
  cell.motion->SetRunning(false);  // e.g. the T1 enabling switch released
  const std::vector<XyzAbc> t = {{1005.0, 0.0, 1000.0, 0.0, 90.0, 0.0}};
  auto p = Await(cell.robot->ProposeMotion(t, 20.0));
  REQUIRE(p.ok());
  qint64 ms = 0;
  auto r = AwaitTimed(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*p), 0), ms);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kTimeout);
  INFO(r.error().message);
  CHECK(r.error().message.find("did not take motion request 1") != std::string::npos);
  CHECK(r.error().message.find("withdrawn") != std::string::npos);
  CHECK(ms <= 500 + 1000 + kTimeoutSlackMs);  // seconds, not the 120 s motion timeout
  CHECK(cell.server.Variable(kMoveCancelVar) == "1");
  // The program runs again: it sees the withdrawn request, drops it (error 4) and does not move.
  cell.motion->SetRunning(true);
  REQUIRE(WaitUntil([&] { return cell.motion->completed_requests() == 1; }));
  CHECK(cell.server.Variable(kMoveErrorVar) == "4");
  CHECK(cell.motion->pose().x == 1000.0);
  // Motions work again.
  auto p3 = Await(cell.robot->ProposeMotion(t, 20.0));
  REQUIRE(p3.ok());
  CHECK(Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*p3), 0)).ok());
  CHECK(cell.motion->pose().x == 1005.0);
}

TEST_CASE(
    "Motion: a slow controller near the end of the ack window still says the helper did not "
    "take the request") {
  // Seen once under load: the last read of DRILLCAL_ACK got only the few ms left of the 0.5 s
  // window, timed out, and the operator was told "no reply" instead of "the helper did not take
  // the request". Every reply here takes 80 ms, so the window's last read always has less.
  KukaRobotOptions o;
  o.manual_ack_timeout_ms = 500;
  o.poll_interval_ms = 20;
  o.timeout_ms = 4000;  // one deadline for the ~16 round trips before the request is taken
  Cell cell(o);
  cell.motion->SetRunning(false);
  const std::vector<XyzAbc> t = {{1005.0, 0.0, 1000.0, 0.0, 90.0, 0.0}};
  auto p = Await(cell.robot->ProposeMotion(t, 20.0));
  REQUIRE(p.ok());
  FaultPlan slow;
  slow.kind = FaultKind::kDelay;
  slow.delay_ms = 80;
  cell.server.faults().Set(slow);
  qint64 ms = 0;
  auto r = AwaitTimed(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*p), 0), ms);
  REQUIRE_FALSE(r.ok());
  INFO(r.error().message);
  CHECK(r.error().code == ErrorCode::kTimeout);
  CHECK(r.error().message.find("did not take motion request 1") != std::string::npos);
  CHECK(r.error().message.find("withdrawn") != std::string::npos);
  CHECK(ms <= 4000 + 500 + 1000 + kTimeoutSlackMs);  // still seconds
  cell.server.faults().Clear();
  CHECK(cell.server.Variable(kMoveCancelVar) == "1");
}

TEST_CASE("Motion: a request written around drillcal (no fresh deadline) is dropped, not run") {
  Cell cell;
  // A third-party KVP tool writes a target and bumps the request counter, as `robot set` did.
  QElapsedTimer waited;
  waited.start();
  WaitUntil([&] { return waited.elapsed() > 300; });  // the helper's clock passed the old deadline
  cell.server.SetVariable(kMoveTargetVar,
                          "{E6POS: X 1200.0, Y 0.0, Z 1000.0, A 0.0, B 90.0, C 0.0}");
  cell.server.SetVariable(kMoveVelocityVar, "0.1");
  cell.server.SetVariable(kMoveRequestVar, "96");
  cell.motion->SetRunning(true);  // the write hook fires on client writes; kick the helper loop
  REQUIRE(WaitUntil([&] { return cell.motion->completed_requests() == 1; }));
  CHECK(cell.server.Variable(kMoveErrorVar) == "4");
  CHECK(cell.motion->pose().x == 1000.0);
}

TEST_CASE("Motion: preconditions are checked before a motion is shown and while it runs") {
  KukaRobotOptions o;
  o.poll_interval_ms = 20;
  o.state_poll_every = 1;
  KrlMotionSimulator::Options m;
  m.motion_time_ms = 1500;  // long enough to stop it half-way
  Cell cell(o, m);
  auto ready = Await(cell.robot->CheckReadyToMove());
  REQUIRE(ready.ok());
  CHECK(ready->find("T1 (hold enabling switch) - override 100 %") == 0);
  cell.server.SetVariable("$PERI_RDY", "FALSE");
  auto drives = Await(cell.robot->CheckReadyToMove());
  REQUIRE_FALSE(drives.ok());
  CHECK(drives.error().code == ErrorCode::kRefused);
  CHECK(drives.error().message.find("drives are off") != std::string::npos);
  cell.server.SetVariable("$PERI_RDY", "TRUE");
  cell.server.SetVariable("$OV_PRO", "0");
  CHECK(Await(cell.robot->CheckReadyToMove()).error().message.find("override $OV_PRO is 0") !=
        std::string::npos);
  cell.server.SetVariable("$OV_PRO", "30");
  cell.server.SetVariable("$STOPMESS", "TRUE");
  CHECK(Await(cell.robot->CheckReadyToMove()).error().message.find("stop message") !=
        std::string::npos);
  cell.server.SetVariable("$STOPMESS", "FALSE");
  cell.server.SetVariable("$MODE_OP", "#AUT");
  cell.motion->SetRunning(false);
  CHECK(Await(cell.robot->CheckReadyToMove()).error().message.find("not running") !=
        std::string::npos);
  cell.motion->SetRunning(true);
  // The program stops half-way (T1: Start released): the step ends and the motion is withdrawn;
  // when Start is pressed again the helper abandons it (error 7) instead of finishing it.
  cell.server.SetVariable("$MODE_OP", "#T1");
  const std::vector<XyzAbc> t = {{1005.0, 0.0, 1000.0, 0.0, 90.0, 0.0}};
  auto p = Await(cell.robot->ProposeMotion(t, 20.0));
  REQUIRE(p.ok());
  QTimer::singleShot(400, [&] { cell.motion->SetRunning(false); });
  auto r = Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*p), 0));
  REQUIRE_FALSE(r.ok());
  INFO(r.error().message);
  CHECK(r.error().message.find("program stopped during the motion") != std::string::npos);
  CHECK(r.error().message.find("withdrawn") != std::string::npos);
  cell.motion->SetRunning(true);
  REQUIRE(WaitUntil([&] { return cell.motion->completed_requests() == 1; }));
  CHECK(cell.server.Variable(kMoveErrorVar) == "7");
  CHECK(cell.motion->pose().x == 1000.0);
  // An operating mode change during a motion stops it too.
  auto p2 = Await(cell.robot->ProposeMotion(t, 20.0));
  REQUIRE(p2.ok());
  QTimer::singleShot(400, [&] { cell.server.SetVariable("$MODE_OP", "#T2"); });
  auto r2 = Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*p2), 0));
  REQUIRE_FALSE(r2.ok());
  CHECK(r2.error().message.find("operating mode changed from #T1 to #T2") != std::string::npos);
}

TEST_CASE(
    "Motion: the reached pose comes from the motion model and is checked against the target") {
  Cell cell;
  cell.motion->SetMotionModel([](const XyzAbc&, const XyzAbc& target) {
    XyzAbc r = target;
    r.x += 0.02;  // repeatability
    return KrlMotionSimulator::Outcome{r, 0};
  });
  const std::vector<XyzAbc> t = {{1005.0, 0.0, 1000.0, 0.0, 90.0, 0.0}};
  auto p = Await(cell.robot->ProposeMotion(t, 20.0));
  REQUIRE(p.ok());
  auto r = Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*p), 0));
  REQUIRE(r.ok());
  CHECK(r->x == Approx(1005.02).margin(1e-4));
  cell.motion->SetMotionModel([](const XyzAbc&, const XyzAbc& target) {
    XyzAbc r = target;
    r.y += 3.0;  // stopped somewhere else
    return KrlMotionSimulator::Outcome{r, 0};
  });
  auto p2 = Await(cell.robot->ProposeMotion({{1000.0, 0.0, 1000.0, 0.0, 90.0, 0.0}}, 20.0));
  REQUIRE(p2.ok());
  auto off = Await(cell.robot->MoveApproved(MotionApproval::ConfirmedByOperator(*p2), 0));
  REQUIRE_FALSE(off.ok());
  CHECK(off.error().message.find("3.00 mm from the target") != std::string::npos);
}
