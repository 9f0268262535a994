// The electronic sign-off of a robot write as the audit log keeps it (workflow::sign_off.h): the
// verified user's name and role, the base, the value written and the one it replaced, the target,
// the verdict and a gate override; for "write every zone" one entry naming every zone.
#include "core/workflow/sign_off.h"

#include "core/session/session_reader.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

std::string TempSession() {
  const std::string path = "/tmp/drillcal_sign_off_" + std::to_string(::getpid()) + ".drillcal";
  std::remove(path.c_str());
  return path;
}

robot_export::WritePreview Preview(int index, double x) {
  robot_export::WritePreview p;
  p.target = "KUKA KR 500 at 10.0.0.5:7000";
  p.base_index = index;
  p.name = "drillcal_base" + std::to_string(index);
  p.current = XyzAbc{1, 2, 3, 0, 0, 0};
  p.replacement = XyzAbc{x, 20.5, -3.25, 0.125, -0.0625, 90};
  p.verdict.verdict = Verdict::kAmber;
  p.gate_overridden = true;
  p.frame_description = "run 1, lsq (three-hole)";
  return p;
}

}  // namespace

TEST_CASE("core/sign_off records who signed what was written where") {
  const std::string path = TempSession();
  session::SessionMetadata meta;
  meta.cell = "CELL-7";
  meta.workpiece = "WING";
  meta.operator_name = "O. Perator";
  auto w = session::SessionWriter::Create(path, meta);
  REQUIRE(w);
  const auth::SignedInUser eva{"Eva Engineer", auth::Role::kEngineer};

  REQUIRE(RecordRobotWriteSignOff(**w, eva, Preview(3, 1000.5)));
  ZoneWriteLine a, b;
  a.zone = "front";
  a.preview = Preview(2, 100);
  b.zone = "rear";
  b.preview = Preview(4, 200);
  b.preview.gate_overridden = false;
  REQUIRE(RecordZoneWriteSignOff(**w, eva, {a, b}));
  w->reset();

  auto r = session::SessionReader::Open(path);
  REQUIRE(r);
  auto log = (*r)->AuditLog();
  REQUIRE(log);
  REQUIRE(log->size() >= 2);
  const session::AuditRecord& one = (*log)[log->size() - 2];
  CHECK(one.who == "Eva Engineer (engineer)");
  REQUIRE(one.step.has_value());
  CHECK(*one.step == session::Step::kExport);
  CHECK(one.what ==
        "electronic sign-off by Eva Engineer (engineer): writing BASE_DATA[3] = {X 1000.500, "
        "Y 20.500, Z -3.250, A 0.1250, B -0.0625, C 90.0000} to KUKA KR 500 at 10.0.0.5:7000");
  CHECK(one.details.at("signed_by") == "Eva Engineer");
  CHECK(one.details.at("role") == "engineer");
  CHECK(one.details.at("base_index") == 3);
  CHECK(one.details.at("base_name") == "drillcal_base3");
  CHECK(one.details.at("verdict") == "amber");
  CHECK(one.details.at("gate_overridden") == true);
  CHECK(one.details.at("previous").at(0).get<double>() == 1.0);
  CHECK(one.details.at("value").at(0).get<double>() == 1000.5);

  const session::AuditRecord& zones = log->back();
  CHECK(zones.who == "Eva Engineer (engineer)");
  CHECK(zones.what ==
        "electronic sign-off by Eva Engineer (engineer): writing every zone's base: zone 'front' "
        "BASE_DATA[2] = {X 100.000, Y 20.500, Z -3.250, A 0.1250, B -0.0625, C 90.0000}; zone "
        "'rear' BASE_DATA[4] = {X 200.000, Y 20.500, Z -3.250, A 0.1250, B -0.0625, C 90.0000} to "
        "KUKA KR 500 at 10.0.0.5:7000");
  REQUIRE(zones.details.at("zones").size() == 2);
  CHECK(zones.details.at("zones").at(1).at("zone") == "rear");
  CHECK(zones.details.at("zones").at(1).at("base_index") == 4);
  CHECK(zones.details.at("zones").at(1).at("gate_overridden") == false);
  CHECK(zones.details.at("zones").at(0).at("frame") == "run 1, lsq (three-hole)");
  CHECK(zones.details.at("role") == "engineer");
  std::remove(path.c_str());
}
