#include "devices/sim/device_simulators.h"

#include "devices/camera/open_camera.h"
#include "devices/laser/keyence_laser.h"
#include "devices/robot/krl_value.h"
#include "devices/robot/kuka_robot.h"
#include "devices/robot/kvp_client.h"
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

TEST_CASE("KUKAVARPROXY simulator prints $DATE as a KRC DATE structure") {
  const QDateTime t(QDate(2026, 12, 22), QTime(13, 5, 12, 340));
  CHECK(KukaVarProxyServer::FormatKrlDate(t) ==
        "{DATE: CSEC 34, SEC 12, MIN 5, HOUR 13, DAY 22, MONTH 12, YEAR 2026}");
}

TEST_CASE(
    "DeviceSimulators answer the KRC system variables a KVP tool reads, as a KRC prints them") {
  App();
  DeviceSimulators sims;
  REQUIRE(sims.Start().ok());
  // A plain KUKAVARPROXY client, as a third-party tool uses it.
  KukaVarProxyClient kvp(sims.kuka_endpoint(), KvpClientOptions{2000});
  auto read = [&](const std::string& name) {
    auto r = Await(kvp.Read(name));
    INFO(name << ": " << (r.ok() ? *r : r.error().message));
    REQUIRE(r.ok());
    return *r;
  };
  CHECK(read("$OV_PRO") == "100");
  CHECK(read("$ROBNAME[]") == "\"KR500R2830 MT\"");
  CHECK(read("$MODE_OP") == "#T1");
  CHECK(read("$PRO_STATE1") == "#P_ACTIVE");  // the drillcal helper program runs
  CHECK(read("$PERI_RDY") == "TRUE");
  CHECK(read("$TOOL") == "{FRAME: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0}");
  CHECK(read("$BASE") == "{FRAME: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0}");
  CHECK(read("$AXIS_ACT") ==
        "{E6AXIS: A1 0.0, A2 -90.0, A3 90.0, A4 0.0, A5 0.0, A6 0.0, E1 0.0, E2 0.0, E3 0.0, E4 "
        "0.0, E5 0.0, E6 0.0}");
  CHECK(read("$AXIS_ACT.A2") == "-90.0");
  const std::string pos = read("$POS_ACT");
  CHECK(pos.rfind("{E6POS: X 1000.0, Y 0.0, Z 1000.0, A 0.0, B 90.0, C 0.0, S 2, T 10, E1 0.0",
                  0) == 0);
  CHECK(pos.find("E6 0.0}") != std::string::npos);
  for (const char* name : {"TOOL_DATA[1]", "TOOL_DATA[16]", "BASE_DATA[1]", "BASE_DATA[32]"})
    CHECK(read(name) == "{FRAME: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0}");
  CHECK(read("BASE_NAME[5,]") == "\" \"");
  CHECK(read("TOOL_NAME[16,]") == "\" \"");
  // Beyond the declared arrays nothing is there (empty value, as on a KRC).
  CHECK(Await(kvp.Read("TOOL_DATA[17]")).error().code == ErrorCode::kNotFound);
  CHECK(Await(kvp.Read("BASE_DATA[33]")).error().code == ErrorCode::kNotFound);
  // $DATE is the clock now, every component an INT.
  const QDateTime before = QDateTime::currentDateTime().addSecs(-2);
  const std::string date = read("$DATE");
  const QDateTime after = QDateTime::currentDateTime().addSecs(2);
  auto d = ParseKrlStruct(date);
  REQUIRE(d.ok());
  CHECK(d->type == "DATE");
  std::vector<std::string> names;
  for (const auto& f : d->fields) names.push_back(f.name);
  CHECK(names == std::vector<std::string>{"CSEC", "SEC", "MIN", "HOUR", "DAY", "MONTH", "YEAR"});
  for (const auto& f : d->fields)
    CHECK(f.text.find_first_not_of("0123456789") == std::string::npos);
  const QDateTime seen(QDate(std::stoi(d->Find("YEAR")->text), std::stoi(d->Find("MONTH")->text),
                             std::stoi(d->Find("DAY")->text)),
                       QTime(std::stoi(d->Find("HOUR")->text), std::stoi(d->Find("MIN")->text),
                             std::stoi(d->Find("SEC")->text)));
  CHECK(seen >= before);
  CHECK(seen <= after);
  CHECK(read("$DATE.YEAR") == std::to_string(QDate::currentDate().year()));

  // Read-only system variables refuse writes with the failure tail; nothing changes.
  const std::vector<std::pair<std::string, std::string>> read_only = {
      {"$POS_ACT", "{X 1.0}"},    {"$AXIS_ACT", "{A1 1.0}"}, {"$MODE_OP", "#AUT"},
      {"$PRO_STATE1", "#P_STOP"}, {"$PERI_RDY", "FALSE"},    {"$ROBNAME[]", "\"X\""},
      {"$DATE", "{SEC 1}"},       {"$BASE", "{X 1.0}"},      {"$TOOL", "{X 1.0}"},
      {"$POS_ACT.X", "1.0"},      {"$BASE.X", "1.0"},        {"$DATE.YEAR", "2000"}};
  for (const auto& [name, value] : read_only) {
    auto w = Await(kvp.Write(name, value));
    INFO(name);
    REQUIRE_FALSE(w.ok());
    CHECK(w.error().code == ErrorCode::kDevice);
    CHECK(w.error().message.find("refused the write") != std::string::npos);
  }
  CHECK(read("$MODE_OP") == "#T1");
  CHECK(read("$BASE.X") == "0.0");
  // $OV_PRO is writable, as an INT 0..100.
  auto ov = Await(kvp.Write("$OV_PRO", "50"));
  REQUIRE(ov.ok());
  CHECK(*ov == "50");
  CHECK(read("$OV_PRO") == "50");
  for (const char* bad : {"150", "-1", "abc", "50.5", "{X 1.0}"}) {
    INFO(bad);
    CHECK(Await(kvp.Write("$OV_PRO", bad)).error().code == ErrorCode::kDevice);
  }
  CHECK(read("$OV_PRO") == "50");
  REQUIRE(Await(kvp.Write("$OV_PRO", "+100")).ok());
  CHECK(read("$OV_PRO") == "100");
  // The frames and names of $config.dat are writable.
  REQUIRE(Await(kvp.Write("BASE_NAME[5,]", "\"Palet_base\"")).ok());
  CHECK(read("BASE_NAME[5,]") == "\"Palet_base\"");
  REQUIRE(Await(kvp.Write("TOOL_DATA[16]", "{X 1.5,Y 2.0,Z 244.0,A -90.0,B 0.0,C 180.0}")).ok());
  CHECK(read("TOOL_DATA[16]") == "{FRAME: X 1.5, Y 2.0, Z 244.0, A -90.0, B 0.0, C 180.0}");
  CHECK(kvp.channel().connection_count() == 1);
}

TEST_CASE("DeviceSimulators take the KUKAVARPROXY options: variant, client limit, idle timeout") {
  App();
  DeviceSimulatorOptions options;
  options.kuka.max_clients = 2;
  options.kuka.idle_timeout_ms = 200;
  options.kuka.reply_length = KvpReplyLength::kWithoutTail;
  options.kuka.zero_failure_tail = true;
  options.robot_name = "KR16 R1610";
  DeviceSimulators sims(options);
  REQUIRE(sims.Start().ok());
  KukaVarProxyClient a(sims.kuka_endpoint(), KvpClientOptions{1000});
  KukaVarProxyClient b(sims.kuka_endpoint(), KvpClientOptions{1000});
  KukaVarProxyClient c(sims.kuka_endpoint(), KvpClientOptions{1000});
  REQUIRE(Await(a.Read("$ROBNAME[]")).ok());
  CHECK(*Await(a.Read("$ROBNAME[]")) == "\"KR16 R1610\"");
  REQUIRE(Await(b.Read("PING")).ok());
  auto third = Await(c.Read("PING"));
  REQUIRE_FALSE(third.ok());
  CHECK(third.error().code == ErrorCode::kDevice);
  CHECK(Await(a.Write("$MODE_OP", "#AUT")).error().code == ErrorCode::kDevice);
  // Idle clients are dropped, which frees the slots; every client carries on.
  REQUIRE(WaitUntil([&] { return sims.kuka().open_sessions() == 0; }, 3000));
  CHECK(Await(c.Read("PING")).ok());
  CHECK(Await(a.Read("$OV_PRO")).ok());
}
