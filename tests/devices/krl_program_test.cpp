// The shipped KRL helper program and the client/simulator side of the handshake must agree.
#include "devices/robot/krl_value.h"
#include "devices/robot/motion_handshake.h"
#include "devices/sim/krl_motion_simulator.h"
#include "devices/sim/kvp_server.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <sstream>

using namespace drillcal;
using namespace drillcal::devices;

namespace {

std::string ReadResource(const std::string& name) {
  std::ifstream in(std::string(DRILLCAL_RESOURCES_DIR) + "/krl/" + name);
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Decl {
  std::string type, value;
};

std::map<std::string, Decl> GlobalDecls(const std::string& dat) {
  std::map<std::string, Decl> out;
  const std::regex re(R"(^DECL GLOBAL (\w+) (\w+)=(.*?)\s*$)");
  std::istringstream lines(dat);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_match(line, m, re)) out[m[2]] = Decl{m[1], m[3]};
  }
  return out;
}

double Setting(const std::string& src, const std::string& name) {
  const std::regex re("\\n" + name + R"( = (-?[0-9.]+))");
  std::smatch m;
  REQUIRE(std::regex_search(src, m, re));
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("drillcal_move.dat declares every handshake variable with the type the client expects") {
  const auto decls = GlobalDecls(ReadResource("drillcal_move.dat"));
  REQUIRE(decls.count(kMoveTargetVar));
  CHECK(decls.at(kMoveTargetVar).type == "E6POS");
  CHECK(ParseKrlFrame(decls.at(kMoveTargetVar).value).ok());
  CHECK(decls.at(kMoveVelocityVar).type == "REAL");
  for (const char* v : {kMoveRequestVar, kMoveDoneVar, kMoveErrorVar, kMoveBeatVar,
                        kMoveDeadlineVar, kMoveAckVar, kMoveCancelVar}) {
    INFO(v);
    REQUIRE(decls.count(v));
    CHECK(decls.at(v).type == "INT");
    CHECK(decls.at(v).value == "0");
  }
  CHECK(ReadResource("drillcal_move.dat").find("DEFDAT  DRILLCAL_MOVE PUBLIC") !=
        std::string::npos);
}

TEST_CASE("The simulator starts from the .dat file's initial values") {
  const auto decls = GlobalDecls(ReadResource("drillcal_move.dat"));
  sim::KukaVarProxyServer server;
  sim::KrlMotionSimulator motion(&server);
  for (const auto& [name, d] : decls) {
    INFO(name);
    auto stored = server.Variable(name);
    REQUIRE(stored.has_value());
    CHECK(CompareWrittenValue(d.value, *stored).ok());
  }
}

TEST_CASE(
    "drillcal_move.src implements the handshake in the documented order with the simulator's "
    "limits") {
  const std::string src = ReadResource("drillcal_move.src");
  const size_t wait = src.find("WHILE DRILLCAL_REQ == DRILLCAL_DONE");
  const size_t beat = src.find("DRILLCAL_BEAT = $TIMER[TIMER_NO] / 100", wait);
  const size_t take = src.find("req = DRILLCAL_REQ", wait);
  const size_t ack = src.find("DRILLCAL_ACK = req", take);
  const size_t clear = src.find("DRILLCAL_ERR = 0", take);
  const size_t expired =
      src.find("IF (DRILLCAL_DEADLINE < $TIMER[TIMER_NO] / 100) OR (DRILLCAL_CANCEL == req)");
  const size_t lin = src.find("DO_MOVE(goal)", expired);
  const size_t stop = src.find("WAIT SEC 0 ", src.find("LIN target"));
  const size_t done = src.find("DRILLCAL_DONE = req", lin);
  for (size_t at : {wait, beat, take, ack, clear, expired, lin, stop, done})
    REQUIRE(at != std::string::npos);
  CHECK(wait < beat);  // the heartbeat while waiting
  CHECK(beat < take);
  CHECK(take < ack);
  CHECK(ack < clear);
  CHECK(clear < expired);  // an expired or withdrawn request is dropped before any check
  CHECK(expired < lin);
  CHECK(lin < done);
  CHECK(src.find("INTERRUPT ON 3") < lin);  // a withdrawn running motion is abandoned
  CHECK(src.find("INTERRUPT DECL 3 WHEN DRILLCAL_CANCEL == req DO ABANDON( )") !=
        std::string::npos);
  CHECK(src.find("\nRESUME") > src.find("DEF ABANDON( )"));
  CHECK(src.find("BAS(#TOOL, TOOL_NO)") != std::string::npos);  // $TOOL with its $LOAD
  // Requests made before the program started are discarded.
  CHECK(src.find("DRILLCAL_DONE = DRILLCAL_REQ") < wait);
  // The deadlines' clock keeps running while the program is stopped.
  CHECK(src.find("$TIMER_STOP[TIMER_NO] = FALSE") < wait);
  // The velocity is checked against the program's limit, never clamped.
  CHECK(src.find("(DRILLCAL_VEL <= 0.0) OR (DRILLCAL_VEL > VEL_MAX)") != std::string::npos);
  CHECK(src.find("$VEL.CP = DRILLCAL_VEL") > src.find("DRILLCAL_ERR = 2"));
  const MoveLimits limits;
  CHECK(Setting(src, "VEL_MAX") == limits.max_velocity_m_s);
  CHECK(Setting(src, "STEP_MAX") == limits.max_step_mm);
  CHECK(Setting(src, "ORI_MAX") == limits.max_orientation_step_deg);
  CHECK(Setting(src, "X_MIN") == limits.min_mm[0]);
  CHECK(Setting(src, "Z_MAX") == limits.max_mm[2]);
  // Shipped without a workspace box: every motion is refused until the integrator sets it.
  CHECK_FALSE(limits.box_set);
  CHECK(src.find("\nBOX_SET = FALSE") != std::string::npos);
  for (int code : {1, 2, 3, 4, 5, 6, 7})
    CHECK(src.find("DRILLCAL_ERR = " + std::to_string(code)) != std::string::npos);
  CHECK(MoveErrorMeaning(1).find("error 1") != std::string::npos);
  CHECK(NextMoveRequest(0) == 1);
  CHECK(NextMoveRequest(2147483646) == 1);
}

TEST_CASE("CheckMove mirrors the KRL checks") {
  const MoveLimits l = sim::KrlMotionSimulator::CommissionedLimits();
  const XyzAbc here{0, 0, 0, 0, 0, 0};
  CHECK(CheckMove(here, {10, 0, 0, 0, 0, 0}, 0.05, l) == MoveErrorCode::kNone);
  CHECK(CheckMove(here, {10, 0, 0, 0, 0, 0}, 0.0, l) == MoveErrorCode::kBadVelocity);
  CHECK(CheckMove(here, {10, 0, 0, 0, 0, 0}, 0.3, l) == MoveErrorCode::kBadVelocity);
  CHECK(CheckMove(here, {600, 0, 0, 0, 0, 0}, 0.05, l) == MoveErrorCode::kTooFar);
  MoveLimits box = l;
  box.max_mm[2] = 5;
  CHECK(CheckMove(here, {0, 0, 10, 0, 0, 0}, 0.05, box) == MoveErrorCode::kOutsideLimits);
  CHECK(CheckMove(here, {std::nan(""), 0, 0, 0, 0, 0}, 0.05, l) == MoveErrorCode::kTooFar);
  // A 180 deg wrist flip is not a 0 mm step.
  CHECK(CheckMove(here, {0, 0, 0, 180, 0, 0}, 0.05, l) == MoveErrorCode::kOrientation);
  CHECK(CheckMove(here, {0, 0, 0, 29, 0, 0}, 0.05, l) == MoveErrorCode::kNone);
  CHECK(CheckMove(here, {10, 0, 0, 0, 0, 0}, 0.05, MoveLimits{}) == MoveErrorCode::kBoxNotSet);
  CHECK(IsHandshakeVariable("drillcal_req"));
  CHECK(IsHandshakeVariable("DRILLCAL_TARGET"));
  CHECK_FALSE(IsHandshakeVariable("BASE_DATA[1]"));
}
