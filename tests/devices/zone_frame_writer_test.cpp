// A zoned part's bases written to the KUKAVARPROXY simulator (issue 15, item 6): one BASE_DATA[n]
// per zone, each written, read back from the controller and compared; two zones on one base are
// refused before the controller is touched.
#include "core/export/zone_export.h"
#include "devices/robot/kuka_frame_writer.h"
#include "devices/sim/device_simulators.h"
#include "tests/devices/frame_writer_fixture.h"

#include <QCoreApplication>
#include <catch2/catch.hpp>

using namespace drillcal;

using test::App;
using test::MemoryAudit;

TEST_CASE("every zone's BASE_DATA[n] is written to the controller and read back from it") {
  App();
  devices::sim::DeviceSimulators sims;
  auto ports = sims.Start();
  REQUIRE(ports.ok());
  devices::KukaRobot robot(sims.kuka_endpoint());
  devices::KukaFrameWriter writer(robot);
  MemoryAudit audit;
  std::vector<robot_export::ZoneWrite> zones;
  const char* names[3] = {"inboard", "mid", "outboard"};
  for (int k = 0; k < 3; ++k) {
    robot_export::ZoneWrite z;
    z.zone = names[k];
    z.request.frame.actual_from_nominal =
        RigidFromXyzAbc({0.2 + 0.1 * k, -0.1, 0.05 * k, 0.002, -0.001 * k, 0.003});
    z.request.frame.nominal_base = RigidFromXyzAbc({1800.0, 1000.0 - 1000.0 * k, 520, 90, 180, 0});
    z.request.frame.base_index = 5 + k;
    z.request.frame.name = names[k];
    z.request.who = "tester";
    zones.push_back(z);
  }
  auto out = robot_export::WriteZoneBasesToRobot(writer, zones, audit);
  if (!out) FAIL(out.error().message);
  REQUIRE(out->size() == 3);
  for (int k = 0; k < 3; ++k) {
    INFO(names[k]);
    CHECK((*out)[k].difference.translation_mm < 1e-3);
    const XyzAbc want = XyzAbcFromRigid(zones[k].request.frame.ExportedFrame());
    // What the controller holds now, read in a request of its own.
    auto held = writer.ReadBase(5 + k);
    REQUIRE(held.ok());
    CHECK(held->x == Approx(want.x).margin(1e-3));
    CHECK(held->y == Approx(want.y).margin(1e-3));
    CHECK(held->z == Approx(want.z).margin(1e-3));
    const auto name = sims.kuka().Variable("BASE_NAME[" + std::to_string(5 + k) + ",]");
    REQUIRE(name.has_value());
    CHECK(name->find(names[k]) != std::string::npos);
  }
  // Two zones on one base: refused, the controller untouched.
  std::vector<robot_export::ZoneWrite> clash = zones;
  clash[2].request.frame.base_index = 8;
  clash[0].request.frame.base_index = 8;
  const auto before = sims.kuka().Variable("BASE_DATA[8]");
  auto refused = robot_export::WriteZoneBasesToRobot(writer, clash, audit);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().message.find("are both base 8") != std::string::npos);
  CHECK(sims.kuka().Variable("BASE_DATA[8]") == before);
}
