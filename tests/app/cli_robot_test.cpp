// drillcal-cli robot move against the virtual cell (`sim serve`): a move longer than the KRL
// helper's step limit is split as the GUI splits it, every step is shown before the operator is
// asked, and the robot arrives; numeric device options say "not a number"; the scenario examples of
// docs/SCENARIO.md are accepted by the CLI.
#include "core/geometry/pose.h"
#include "tests/app/run_process.h"
#include "tests/app/scenario_doc.h"
#include "tests/app/sim_server.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <regex>
#include <string>

using drillcal::testing::CountLines;
using drillcal::testing::RunProgram;
using drillcal::testing::RunProgramWithInput;
using drillcal::testing::SimServer;
using drillcal::testing::TempFile;

namespace {

// $POS_ACT through `robot get` ("{E6POS: X 1234.5, Y ..., ...}").
drillcal::XyzAbc ReadPose(const std::string& kuka) {
  const auto r = RunProgram("drillcal-cli", {"robot", "get", "$POS_ACT", "--kuka", kuka});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  drillcal::XyzAbc p;
  double* v[6] = {&p.x, &p.y, &p.z, &p.a, &p.b, &p.c};
  const char* keys = "XYZABC";
  for (int i = 0; i < 6; ++i) {
    std::smatch m;
    const std::regex re(std::string("(?:^|[^A-Za-z0-9_])") + keys[i] + "\\s+([-+0-9.eE]+)");
    REQUIRE(std::regex_search(r.out, m, re));
    *v[i] = std::stod(m[1]);
  }
  return p;
}

std::string PoseArg(const drillcal::XyzAbc& p) {
  char buf[200];
  std::snprintf(buf, sizeof(buf), "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", p.x, p.y, p.z, p.a, p.b, p.c);
  return buf;
}

double Distance(const drillcal::XyzAbc& a, const drillcal::XyzAbc& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

}  // namespace

TEST_CASE(
    "robot move splits a 721 mm move into steps the KRL helper accepts, shows them all, and "
    "arrives") {
  SimServer sim;
  REQUIRE_FALSE(sim.kuka().empty());
  const drillcal::XyzAbc start = ReadPose(sim.kuka());
  drillcal::XyzAbc target = start;
  target.x -= 600.0;
  target.y += 400.0;
  REQUIRE(Distance(start, target) == Approx(721.11).margin(0.01));

  SECTION("the operator says no: nothing moves") {
    const auto r = RunProgramWithInput(
        "drillcal-cli", {"robot", "move", "--to", PoseArg(target), "--kuka", sim.kuka()}, "no\n");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("motion cancelled by the operator") != std::string::npos);
    CHECK(Distance(ReadPose(sim.kuka()), start) < 1e-3);
  }

  SECTION("the operator confirms: two steps of 360.6 mm, both shown, then the target is reached") {
    const auto r = RunProgramWithInput(
        "drillcal-cli",
        {"robot", "move", "--to", PoseArg(target), "--kuka", sim.kuka(), "--velocity", "250"},
        "yes\n");
    INFO("stdout: " << r.out << "\nstderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    // Shown before the question: the number of steps, the largest step and every target.
    const auto ask = r.out.find("Type yes");
    REQUIRE(ask != std::string::npos);
    const std::string shown = r.out.substr(0, ask);
    CHECK(shown.find("in 2 straight steps of at most 400 mm") != std::string::npos);
    CHECK(shown.find("2 target(s)") != std::string::npos);
    CHECK(shown.find("largest step 360.6 mm") != std::string::npos);
    CHECK(shown.find("\n  1: ") != std::string::npos);
    CHECK(shown.find("\n  2: ") != std::string::npos);
    CHECK(r.out.find("step 1 of 2 reached") != std::string::npos);
    CHECK(r.out.find("step 2 of 2 reached") != std::string::npos);
    CHECK(Distance(ReadPose(sim.kuka()), target) < 1e-3);
  }

  SECTION("--max-step 250 gives three steps") {
    const auto r = RunProgramWithInput("drillcal-cli",
                                       {"robot", "move", "--to", PoseArg(target), "--kuka",
                                        sim.kuka(), "--velocity", "250", "--max-step", "250"},
                                       "yes\n");
    INFO("stdout: " << r.out << "\nstderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("3 target(s)") != std::string::npos);
    CHECK(r.out.find("step 3 of 3 reached") != std::string::npos);
    CHECK(Distance(ReadPose(sim.kuka()), target) < 1e-3);
  }
}

TEST_CASE(
    "device commands: a numeric option given text says it is not a number (one line, exit 2)") {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"sim", "serve", "--kuka-port", "abc"},
        std::vector<std::string>{"robot", "get", "$POS_ACT", "--kuka", "127.0.0.1:1",
                                 "--timeout-ms", "soon"},
        std::vector<std::string>{"robot", "move", "--to", "0,0,0,0,0,0", "--kuka", "127.0.0.1:1",
                                 "--velocity", "fast"},
        std::vector<std::string>{"laser", "read", "--keyence", "127.0.0.1:1", "--sensor", "one"},
        std::vector<std::string>{"laser", "read", "--keyence", "127.0.0.1:1", "--baud", "quick"}}) {
    const auto r = RunProgram("drillcal-cli", args);
    INFO(args[0] << " " << args[1] << " " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(CountLines(r.err) == 1);
    CHECK(r.err.find("is not a") != std::string::npos);
    CHECK(r.err.find("range") == std::string::npos);
  }
  const auto port = RunProgram("drillcal-cli", {"sim", "serve", "--kuka-port", "abc"});
  CHECK(port.err.find("--kuka-port: 'abc' is not a whole number") != std::string::npos);
  const auto high = RunProgram("drillcal-cli", {"sim", "serve", "--kuka-port", "70000"});
  CHECK(high.exit_code == 2);
  CHECK(high.err.find("--kuka-port: 70000 is outside 0..65535") != std::string::npos);
}

TEST_CASE("the scenario examples of docs/SCENARIO.md are accepted by sim cell-config") {
  const auto blocks = drillcal::testing::JsonBlocks(drillcal::testing::ReadScenarioDoc());
  REQUIRE(blocks.size() >= 2);
  for (const auto& b : blocks) {
    const std::string file = TempFile(b, ".json");
    const auto r = RunProgram("drillcal-cli", {"sim", "cell-config", "--scenario", file});
    INFO(b << "\n" << r.err);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("nominal_base") != std::string::npos);
    std::remove(file.c_str());
  }
}
