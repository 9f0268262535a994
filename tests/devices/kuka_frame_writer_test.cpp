// The export's verified robot write on the KUKAVARPROXY simulator: gate, write, read back, audit.
#include "devices/robot/kuka_frame_writer.h"

#include "devices/sim/device_simulators.h"
#include "tests/devices/frame_writer_fixture.h"

#include <QCoreApplication>
#include <catch2/catch.hpp>

using namespace drillcal;

using test::App;
using test::MemoryAudit;

TEST_CASE(
    "KukaFrameWriter writes C * BASE_nominal into BASE_DATA[n], reads it back, and the gate "
    "refuses implausible frames") {
  App();
  devices::sim::DeviceSimulators sims;
  auto ports = sims.Start();
  REQUIRE(ports.ok());
  devices::KukaRobot robot(sims.kuka_endpoint());
  devices::KukaFrameWriter writer(robot);
  MemoryAudit audit;

  robot_export::RobotWriteRequest req;
  req.frame.actual_from_nominal = RigidFromXyzAbc({1.25, -0.5, 0.75, 0.02, -0.01, 0.005});
  req.frame.nominal_base = RigidFromXyzAbc({2700.0, -500.0, -656.0, 0.0, 0.0, 0.0});
  req.frame.base_index = 3;
  req.frame.name = "wing_left";
  req.who = "tester";
  auto out = robot_export::WriteBaseToRobot(writer, req, audit);
  if (!out) FAIL(out.error().message);
  CHECK(out->difference.translation_mm < 1e-3);
  const XyzAbc expected = XyzAbcFromRigid(req.frame.actual_from_nominal * *req.frame.nominal_base);
  CHECK(out->read_back.x == Approx(expected.x).margin(1e-3));
  CHECK(out->read_back.a == Approx(expected.a).margin(1e-5));
  const auto stored = sims.kuka().Variable("BASE_DATA[3]");
  REQUIRE(stored.has_value());
  CHECK(stored->find("2701.5") != std::string::npos);
  const auto name = sims.kuka().Variable("BASE_NAME[3,]");
  REQUIRE(name.has_value());
  CHECK(name->find("wing_left") != std::string::npos);
  CHECK_FALSE(audit.entries.empty());

  // 80 mm is beyond the 50 mm plausibility limit: refused, nothing written.
  robot_export::RobotWriteRequest far = req;
  far.frame.actual_from_nominal = RigidFromXyzAbc({80.0, 0, 0, 0, 0, 0});
  far.frame.base_index = 4;
  const auto before = sims.kuka().Variable("BASE_DATA[4]");
  auto refused = robot_export::WriteBaseToRobot(writer, far, audit);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().code == ErrorCode::kRefused);
  CHECK(sims.kuka().Variable("BASE_DATA[4]") == before);

  // A dead controller is a device error within the timeout, never a hang.
  sims.Stop();
  auto dead = robot_export::WriteBaseToRobot(writer, req, audit);
  REQUIRE_FALSE(dead.ok());
  CHECK((dead.error().code == ErrorCode::kDevice || dead.error().code == ErrorCode::kTimeout));
}
