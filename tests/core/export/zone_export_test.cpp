// The export of a zoned part (issue 15, item 6): one BASE_DATA[n] (KUKA), one wobjdata (ABB), one
// UFRAME[n] (Fanuc) per zone, each read back; zones that would overwrite each other are refused
// before anything is written; the robot write of every zone's base, read back.
#include "core/export/zone_export.h"

#include "core/export/kuka_export.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <regex>
#include <set>

using namespace drillcal;
using namespace drillcal::robot_export;
using Catch::Matchers::WithinAbs;

namespace {

// Three zones of a 3 m part: the programmed base of each along robot base y, the correction a pure
// translation per zone (so the corrected base is the programmed one moved by it, whatever the
// rotation convention: C * B = [R_B | t + t_B]).
const XyzAbc kBase[3] = {
    {1800, 1000, 520, 90, 180, 0}, {1800, 0, 520, 90, 180, 0}, {1800, -1000, 520, 90, 180, 0}};
const Eigen::Vector3d kShift[3] = {{0.31, -0.12, 0.05}, {0.22, 0.04, -0.08}, {0.18, 0.21, 0.02}};

std::vector<ZoneFrame> Zones() {
  std::vector<ZoneFrame> z;
  const char* names[3] = {"inboard", "mid", "outboard"};
  for (int k = 0; k < 3; ++k) {
    ZoneFrame f;
    f.zone = names[k];
    Rigid3 c = Rigid3::Identity();
    c.translation() = kShift[k];
    f.request.actual_from_nominal = c;
    f.request.nominal_base = RigidFromXyzAbc(kBase[k]);
    f.request.base_index = 2 + k;
    f.request.name = names[k];
    f.request.comment = "test session, zone " + std::string(names[k]);
    z.push_back(f);
  }
  return z;
}

// A controller's base table as REAL (float32) values, as a KRC stores them; one index can be made
// to refuse writes.
struct FloatController : FrameWriter {
  std::map<int, std::array<float, 6>> bases;
  int refuse_index = 0;
  std::string Describe() const override { return "float controller"; }
  Result<XyzAbc> WriteBase(int index, const XyzAbc& b, const std::string&) override {
    if (index == refuse_index)
      return MakeError(ErrorCode::kDevice, "controller: write of BASE_DATA refused");
    const auto a = b.ToArray();
    std::array<float, 6> f{};
    for (int k = 0; k < 6; ++k) f[k] = static_cast<float>(a[k]);
    bases[index] = f;
    return ReadBase(index);
  }
  Result<XyzAbc> ReadBase(int index) override {
    auto it = bases.find(index);
    if (it == bases.end()) return XyzAbc{0, 0, 0, 0, 0, 0};
    const auto& f = it->second;
    return XyzAbc{f[0], f[1], f[2], f[3], f[4], f[5]};
  }
};

struct MemoryAudit : AuditSink {
  std::vector<std::string> entries;
  Status Record(const std::string& who, const std::string& what, const nlohmann::json&) override {
    entries.push_back(who + ": " + what);
    return Ok{};
  }
};

}  // namespace

TEST_CASE("every zone gets its own KUKA base, read back") {
  auto texts = WriteZoneExports(ExportFormat::kKuka, Zones());
  if (!texts) FAIL(texts.error().message);
  REQUIRE(texts->size() == 3);
  std::string config_dat;
  for (int k = 0; k < 3; ++k) {
    const ZoneExportText& t = (*texts)[k];
    CHECK(t.base_index == 2 + k);
    CHECK(t.read_back.base_index == 2 + k);
    CHECK(t.read_back_mm < 1e-6);
    CHECK(t.read_back_deg < 1e-6);
    config_dat += t.text;
  }
  // Together they are three BASE_DATA lines of a $config.dat, each the programmed base moved by
  // its zone's correction.
  auto bases = ParseKukaBases(config_dat);
  REQUIRE(bases.ok());
  REQUIRE(bases->size() == 3);
  for (int k = 0; k < 3; ++k) {
    const KukaBase& b = (*bases)[k];
    CHECK(b.index == 2 + k);
    CHECK_THAT(b.frame.x, WithinAbs(kBase[k].x + kShift[k].x(), 1e-6));
    CHECK_THAT(b.frame.y, WithinAbs(kBase[k].y + kShift[k].y(), 1e-6));
    CHECK_THAT(b.frame.z, WithinAbs(kBase[k].z + kShift[k].z(), 1e-6));
    // The same orientation as the programmed base (A 90, B 180, C 0 or its equivalent).
    const Eigen::Matrix3d r = RigidFromXyzAbc(b.frame).linear();
    CHECK((r - RigidFromXyzAbc(kBase[k]).linear()).norm() < 1e-8);
  }
  CHECK((*bases)[0].name == "inboard");
}

TEST_CASE("every zone gets its own ABB wobjdata and Fanuc UFRAME, read back") {
  auto abb = WriteZoneExports(ExportFormat::kAbb, Zones());
  if (!abb) FAIL(abb.error().message);
  REQUIRE(abb->size() == 3);
  std::set<std::string> names;
  for (int k = 0; k < 3; ++k) {
    const ZoneExportText& t = (*abb)[k];
    CHECK(std::regex_search(t.text, std::regex("PERS wobjdata " + t.zone + ":=")));
    names.insert(t.read_back.name);
    CHECK(t.read_back.frame.translation().isApprox(
        RigidFromXyzAbc(kBase[k]).translation() + kShift[k], 1e-9));
  }
  CHECK(names == std::set<std::string>{"inboard", "mid", "outboard"});
  auto fanuc = WriteZoneExports(ExportFormat::kFanuc, Zones());
  if (!fanuc) FAIL(fanuc.error().message);
  for (int k = 0; k < 3; ++k) {
    const ZoneExportText& t = (*fanuc)[k];
    CHECK(t.text.find("UFRAME[" + std::to_string(2 + k) + "]=PR[" + std::to_string(2 + k) + "]") !=
          std::string::npos);
    CHECK(t.read_back.base_index == 2 + k);
    CHECK(t.read_back_mm < 1e-6);
    CHECK((t.read_back.frame.translation() - RigidFromXyzAbc(kBase[k]).translation() - kShift[k])
              .norm() < 1e-6);
  }
}

TEST_CASE("zones that would overwrite each other, or do not fit the format, are refused") {
  std::vector<ZoneFrame> z = Zones();
  CHECK(WriteZoneExports(ExportFormat::kKuka, {}).error().message == "no zones to export");
  z[2].request.base_index = 2;
  auto r = WriteZoneExports(ExportFormat::kKuka, z);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kInvalidArgument);
  CHECK(r.error().message.find("zones 'inboard' and 'outboard' are both base 2") !=
        std::string::npos);
  z = Zones();
  z[1].zone = "inboard";
  CHECK(WriteZoneExports(ExportFormat::kAbb, z).error().message ==
        "two zones to export are named 'inboard'");
  z = Zones();
  z[1].request.name = "inboard";
  CHECK(WriteZoneExports(ExportFormat::kAbb, z)
            .error()
            .message.find("two zones would declare wobjdata 'inboard'") != std::string::npos);
  z = Zones();
  z[2].request.base_index = 12;  // UFRAME 1..9
  r = WriteZoneExports(ExportFormat::kFanuc, z);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message == "zone 'outboard': Fanuc user frame number must be 1..9");
  z = Zones();
  z[0].request.pr_index = 3;  // the mid zone's PR
  CHECK(WriteZoneExports(ExportFormat::kFanuc, z).error().message.find("both use PR[3]") !=
        std::string::npos);
  z = Zones();
  z[1].request.actual_from_nominal.translation().x() = std::nan("");
  r = WriteZoneExports(ExportFormat::kKuka, z);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.rfind("zone 'mid': ", 0) == 0);
}

TEST_CASE("every zone's base is written to the controller and read back, or none when refused") {
  FloatController robot;
  MemoryAudit audit;
  std::vector<ZoneWrite> writes;
  for (const ZoneFrame& f : Zones()) {
    ZoneWrite w;
    w.zone = f.zone;
    w.request.frame = f.request;
    w.request.who = "tester";
    writes.push_back(w);
  }
  auto out = WriteZoneBasesToRobot(robot, writes, audit);
  if (!out) FAIL(out.error().message);
  REQUIRE(out->size() == 3);
  for (int k = 0; k < 3; ++k) {
    REQUIRE(robot.bases.count(2 + k));
    CHECK((*out)[k].difference.translation_mm < 1e-3);
    CHECK_THAT((*out)[k].read_back.y, WithinAbs(kBase[k].y + kShift[k].y(), 1e-3));
  }
  CHECK(audit.entries.size() >= 3);

  // Two zones on one base: refused before anything is written.
  FloatController fresh;
  std::vector<ZoneWrite> clash = writes;
  clash[1].request.frame.base_index = 2;
  auto refused = WriteZoneBasesToRobot(fresh, clash, audit);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().message.find("are both base 2") != std::string::npos);
  CHECK(fresh.bases.empty());

  // The controller refuses the third zone's write: the error names it and what was written.
  FloatController partial;
  partial.refuse_index = 4;
  auto stopped = WriteZoneBasesToRobot(partial, writes, audit);
  REQUIRE_FALSE(stopped.ok());
  CHECK(stopped.error().message.rfind("zone 'outboard' (BASE_DATA[4]): ", 0) == 0);
  CHECK(stopped.error().message.find("the bases of zone 'inboard', zone 'mid' were written") !=
        std::string::npos);
  CHECK(partial.bases.size() == 2);
}
