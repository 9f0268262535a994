#include "devices/sim/device_simulators.h"

#include "devices/camera/open_camera.h"
#include "devices/laser/keyence_laser.h"
#include "devices/robot/kuka_robot.h"
#include "tests/devices/test_util.h"

#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::devices;
using namespace drillcal::devices::sim;
using namespace drillcal::devices::test;

TEST_CASE("DeviceSimulators start on free ports and serve all three real clients") {
  App();
  DeviceSimulators sims;
  auto ports = sims.Start();
  REQUIRE(ports.ok());
  CHECK(ports->kuka != 0);
  CHECK(ports->laser != 0);
  CHECK(ports->insight != 0);
  CHECK(sims.insight_uri() == "insight://127.0.0.1:" + std::to_string(ports->insight));
  // The virtual cell plugs in here.
  sims.laser().SetReadingProvider([](int id) { return LaserReading::Ok(250.125, id); });
  sims.insight().SetImageProvider([] { return cv::Mat(48, 64, CV_8UC1, cv::Scalar(99)); });
  sims.motion().SetPose({500, 100, 800, 180, 0, 180});

  KukaRobot robot(sims.kuka_endpoint());
  KeyenceDlEn1Laser laser(sims.laser_endpoint());
  auto uri = ParseCameraUri(sims.insight_uri());
  REQUIRE(uri.ok());
  auto camera = OpenCamera(*uri);
  REQUIRE(camera.ok());

  auto pose = Await(robot.ReadPose());
  REQUIRE(pose.ok());
  CHECK(pose->x == 500);
  CHECK(std::abs(pose->a) == 180);
  auto base = Await(robot.WriteBaseData(7, {12, -5, -12, -0.3, -0.05, -0.01}));
  REQUIRE(base.ok());
  CHECK(base->x == Approx(12));
  auto reading = Await(laser.Read());
  REQUIRE(reading.ok());
  CHECK(reading->distance_mm == Approx(250.125));
  auto frame = Await((*camera)->Grab());
  REQUIRE(frame.ok());
  CHECK(frame->image.at<uint8_t>(10, 10) == 99);
  // Writes to the controller's own frames are refused like on a real controller.
  CHECK_FALSE(Await(robot.WriteFrame("$BASE", {0, 0, 0, 0, 0, 0})).ok());

  // A second set cannot take the same ports; the first keeps running.
  DeviceSimulators clash;
  auto r = clash.Start(*ports);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("choose another port") != std::string::npos);
  CHECK(clash.ports().kuka == 0);
  CHECK(Await(laser.Read()).ok());
  sims.Stop();
  CHECK_FALSE(Await(laser.Read(300)).ok());
}
