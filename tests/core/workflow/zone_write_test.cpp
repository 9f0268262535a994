// "Write every zone" (issue 15 item 6, workflow::WriteZonesToRobot) on a recorded zoned session of
// the bent 3 m part: refused before anything is read while a zone has no frame, one confirmation of
// every zone with the value the controller holds, every base written and read back, a cancel or a
// plausibility refusal changes nothing, a controller that refuses one zone stops there and the
// message names that zone and the ones written before it.
#include "core/workflow/zone_write.h"

#include "core/session/session_reader.h"
#include "core/workflow/open_session.h"
#include "core/workflow/session_runner.h"
#include "tests/core/workflow/bent_cell.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

// A controller's bases in memory; a write of `fail_index` fails as a device error.
class FakeWriter : public robot_export::FrameWriter {
 public:
  std::string Describe() const override { return "fake controller"; }
  Result<XyzAbc> WriteBase(int index, const XyzAbc& base, const std::string&) override {
    ++writes;
    if (index == fail_index) return MakeError(ErrorCode::kDevice, "write refused (status 0)");
    bases[index] = base;
    return base;
  }
  Result<XyzAbc> ReadBase(int index) override {
    ++reads;
    return bases[index];
  }
  std::map<int, XyzAbc> bases;
  int fail_index = 0, reads = 0, writes = 0;
};

std::string TempSession(const std::string& name) {
  const std::string path =
      "/tmp/drillcal_zone_write_" + name + "_" + std::to_string(::getpid()) + ".drillcal";
  std::remove(path.c_str());
  return path;
}

std::unique_ptr<OpenSession> Open(const CellConfig& cfg, const std::string& path) {
  NewSession r;
  r.cell = cfg.cell_name;
  r.workpiece = "WING-SKIN";
  r.operator_name = "zone writer";
  auto s = OpenSession::Create(path, r, cfg);
  if (!s) FAIL(s.error().message);
  return std::move(*s);
}

void MeasureEveryZone(OpenSession& s, PhysicalCellIo& io) {
  SessionRunner& runner = s.runner();
  REQUIRE(runner.RunPosition(io).ok());
  REQUIRE(runner.RunDirection(io).ok());
  REQUIRE(runner.RunLaser(io).ok());
  auto zones = runner.RunZones(io);
  if (!zones) FAIL(zones.error().message);
}

int CountAudit(const std::string& path, const std::string& what) {
  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto log = (*reader)->AuditLog();
  REQUIRE(log.ok());
  int n = 0;
  for (const auto& a : *log) n += a.what.find(what) != std::string::npos ? 1 : 0;
  return n;
}

const auto kYes = [](const std::vector<ZoneWriteLine>&) { return true; };

}  // namespace

TEST_CASE("core/workflow write every zone: every zone confirmed once, written and read back") {
  BentCell b(0.4);
  const std::string path = TempSession("all");
  PhysicalCellIo io(*b.cell);
  auto s = Open(b.cfg, path);
  FakeWriter robot;

  // No zone measured yet: refused before the controller is asked anything.
  ZoneWriteAttempt early = WriteZonesToRobot(*s, robot, path, std::nullopt, kYes, {});
  REQUIRE_FALSE(early.outcome.ok());
  CHECK(early.outcome.error().message.find("have no current frame yet") != std::string::npos);
  for (const auto& z : b.cfg.zones)
    CHECK(early.outcome.error().message.find("'" + z.name + "'") != std::string::npos);
  CHECK(robot.reads + robot.writes == 0);

  MeasureEveryZone(*s, io);
  // Another session's path: refused, nothing read.
  ZoneWriteAttempt other = WriteZonesToRobot(*s, robot, path + ".other", std::nullopt, kYes, {});
  REQUIRE_FALSE(other.outcome.ok());
  CHECK(other.outcome.error().message.find("belongs to session") != std::string::npos);
  CHECK(robot.reads + robot.writes == 0);

  // The controller holds something in every zone's base: the confirmation shows it.
  for (const auto& z : b.cfg.zones) robot.bases[z.base_index] = XyzAbc{1, 2, 3, 4, 5, 6};
  std::vector<ZoneWriteLine> asked;
  int confirmations = 0;
  ZoneWriteAttempt a = WriteZonesToRobot(
      *s, robot, path, std::nullopt,
      [&](const std::vector<ZoneWriteLine>& zones) {
        ++confirmations;
        asked = zones;
        CHECK(robot.writes == 0);  // asked before anything is written
        return true;
      },
      [] { return Status(Ok{}); });
  if (!a.outcome) FAIL(a.outcome.error().message);
  CHECK(confirmations == 1);
  REQUIRE(asked.size() == b.cfg.zones.size());
  REQUIRE(a.zones.size() == b.cfg.zones.size());
  REQUIRE(a.outcome->size() == b.cfg.zones.size());
  for (std::size_t i = 0; i < asked.size(); ++i) {
    INFO("zone " << b.cfg.zones[i].name);
    CHECK(asked[i].zone == b.cfg.zones[i].name);
    CHECK(asked[i].base_index == b.cfg.zones[i].base_index);
    CHECK(asked[i].preview.current.ToArray() == XyzAbc{1, 2, 3, 4, 5, 6}.ToArray());
    CHECK(a.zones[i].written);
    CHECK(robot.bases[asked[i].base_index].ToArray() == asked[i].preview.replacement.ToArray());
    CHECK(a.zones[i].read_back.ToArray() == asked[i].preview.replacement.ToArray());
  }
  CHECK(robot.writes == static_cast<int>(b.cfg.zones.size()));
  CHECK(CountAudit(path, "written and verified") == static_cast<int>(b.cfg.zones.size()));

  SECTION("a cancel writes no zone") {
    const auto held = robot.bases;
    robot.writes = 0;
    ZoneWriteAttempt c = WriteZonesToRobot(
        *s, robot, path, std::nullopt, [](const std::vector<ZoneWriteLine>&) { return false; }, {});
    REQUIRE_FALSE(c.outcome.ok());
    CHECK(c.cancelled);
    CHECK(robot.writes == 0);
    for (const auto& [index, value] : held) CHECK(robot.bases[index].ToArray() == value.ToArray());
    CHECK(CountAudit(path, "write of every zone cancelled by the operator") == 1);
  }
  SECTION("a controller that refuses the second zone stops there and says what was written") {
    const std::string second = b.cfg.zones[1].name, first = b.cfg.zones[0].name;
    robot.fail_index = b.cfg.zones[1].base_index;
    ZoneWriteAttempt p = WriteZonesToRobot(*s, robot, path, std::nullopt, kYes, {});
    REQUIRE_FALSE(p.outcome.ok());
    CHECK_FALSE(p.cancelled);
    const std::string& m = p.outcome.error().message;
    INFO(m);
    CHECK(m.find("zone '" + second + "' (BASE_DATA[") != std::string::npos);
    CHECK(m.find("the bases of zone '" + first + "' were written before") != std::string::npos);
    REQUIRE(p.zones.size() == b.cfg.zones.size());
    CHECK(p.zones[0].written);
    CHECK_FALSE(p.zones[1].written);
    CHECK_FALSE(p.zones[2].written);
  }
  SECTION("the controller refuses any write now: audited, nothing read") {
    robot.reads = robot.writes = 0;
    ZoneWriteAttempt r = WriteZonesToRobot(*s, robot, path, std::nullopt, kYes, [] {
      return Status(MakeError(ErrorCode::kRefused, "the robot is in EXT (automatic)"));
    });
    REQUIRE_FALSE(r.outcome.ok());
    CHECK(robot.reads + robot.writes == 0);
    CHECK(CountAudit(path, "robot write of every zone refused: the robot is in EXT") == 1);
  }
}

TEST_CASE(
    "core/workflow write every zone: a correction beyond the plausibility limits writes none") {
  BentCell b(0.4);
  b.cfg.limits.plausible_translation_mm = 1e-4;  // every zone's correction is beyond it
  const std::string path = TempSession("gate");
  PhysicalCellIo io(*b.cell);
  auto s = Open(b.cfg, path);
  MeasureEveryZone(*s, io);
  FakeWriter robot;
  bool asked = false;
  ZoneWriteAttempt a = WriteZonesToRobot(*s, robot, path, std::nullopt,
                                         [&](const std::vector<ZoneWriteLine>&) {
                                           asked = true;
                                           return true;
                                         },
                                         {});
  REQUIRE_FALSE(a.outcome.ok());
  CHECK(a.gate_refused);
  CHECK_FALSE(asked);
  CHECK(robot.writes == 0);
  CHECK(a.outcome.error().message.find("zone '" + b.cfg.zones[0].name + "'") != std::string::npos);
  CHECK(a.outcome.error().message.find("no zone's base was written") != std::string::npos);
}
