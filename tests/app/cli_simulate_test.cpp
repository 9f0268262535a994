// drillcal-cli simulate and sim serve end to end: the virtual cell through the protocol clients.
#include "core/sim/virtual_cell.h"
#include "core/workflow/cell_config.h"
#include "tests/app/run_process.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <thread>

using drillcal::testing::RunProgram;
using drillcal::testing::TempFile;

TEST_CASE(
    "simulate --json recovers the installation error through the protocol clients, --save stores a "
    "complete session") {
  const std::string session = "/tmp/drillcal_sim_test_" + std::to_string(getpid()) + ".drillcal";
  std::remove(session.c_str());
  const auto r = RunProgram("drillcal-cli", {"simulate", "--json", "--save", session});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j.contains("steps"));
  REQUIRE(j.contains("frames"));
  std::vector<std::string> names;
  for (const auto& s : j["steps"]) names.push_back(s["name"]);
  CHECK(names == std::vector<std::string>{"position_calibration", "direction_calibration",
                                          "laser_calibration", "laser_zeroing", "base_detection"});
  for (const auto& s : j["steps"]) {
    if (!s.contains("estimated")) continue;
    for (const char* k : {"estimated", "truth", "error", "verdict"}) CHECK(s.contains(k));
  }
  for (const char* m : {"direct", "lsq", "two-hole"}) {
    INFO(m);
    REQUIRE(j["frames"].contains(m));
    const auto& f = j["frames"][m];
    for (const char* k : {"x", "y", "z", "a", "b", "c"}) {
      CHECK(f["actual_from_nominal"].contains(k));
      CHECK(f["truth"].contains(k));
    }
    CHECK(f["error_at_holes_mm"].size() == 4);
  }
  for (const char* m : {"direct", "lsq"}) {
    for (const auto& [id, e] : j["frames"][m]["error_at_holes_mm"].items()) {
      INFO(m << " " << id);
      CHECK(e.get<double>() < 0.05);
    }
  }
  const auto& wp = j["frames"]["lsq"]["in_workpiece_frame"];
  CHECK(wp["x"].get<double>() == Approx(12).margin(0.05));
  CHECK(wp["a"].get<double>() == Approx(-0.3).margin(0.01));

  const auto check = RunProgram("drillcal-cli", {"session", "check", session});
  INFO(check.out << check.err);
  CHECK(check.exit_code == 0);
  const auto show = RunProgram("drillcal-cli", {"session", "show", session, "--json"});
  CHECK(show.exit_code == 0);
  CHECK(show.out.find("hole_observation") != std::string::npos);
  std::remove(session.c_str());
}

TEST_CASE("sim cell-config prints the virtual cell's configuration as a usable cell file") {
  auto r = RunProgram("drillcal-cli", {"sim", "cell-config"});
  REQUIRE(r.exit_code == 0);
  const nlohmann::json printed = nlohmann::json::parse(r.out);
  auto cfg = drillcal::workflow::CellConfigFromJson(printed);
  REQUIRE(cfg.ok());
  // The same configuration as the in-process virtual cell's, and a lossless round trip.
  const drillcal::sim::VirtualCell cell(drillcal::sim::VirtualCellConfig::Default());
  CHECK(printed ==
        drillcal::workflow::CellConfigToJson(drillcal::workflow::CellConfigForVirtualCell(cell)));
  CHECK(drillcal::workflow::CellConfigToJson(*cfg) == printed);
  CHECK(cfg->datum_holes.size() >= 3);
  r = RunProgram("drillcal-cli",
                 {"sim", "cell-config", "--scenario", "/nonexistent/scenario.json"});
  CHECK(r.exit_code == 2);
}

TEST_CASE("simulate: a bad scenario file exits 2 with one line") {
  const std::string bad_json = TempFile("{ not json", ".json");
  auto r = RunProgram("drillcal-cli", {"simulate", "--scenario", bad_json});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("not valid JSON") != std::string::npos);
  const std::string unknown = TempFile("{\"head\": {\"px_per_mmm\": 40}}", ".json");
  r = RunProgram("drillcal-cli", {"simulate", "--scenario", unknown});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("unknown key 'px_per_mmm'") != std::string::npos);
  const std::string nonsense = TempFile("{\"noise\": {\"image_noise_grey\": -3}}", ".json");
  r = RunProgram("drillcal-cli", {"simulate", "--scenario", nonsense});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("noise") != std::string::npos);
  r = RunProgram("drillcal-cli", {"simulate", "--scenario", "/nonexistent/scenario.json"});
  CHECK(r.exit_code == 2);
  // Datum holes on one line: direct and least squares cannot be solved and say why; the two-hole
  // method (P1, P2 and the probed normal) still gives a frame, so the run succeeds.
  const std::string line = TempFile(
      R"({"datum_holes": [
           {"id": "P1", "p_mm": [0, 0, 0], "normal": [0, 0, 1], "role": "fit"},
           {"id": "P2", "p_mm": [600, 0, 0], "normal": [0, 0, 1], "role": "fit"},
           {"id": "P3", "p_mm": [300, 0, 0], "normal": [0, 0, 1], "role": "fit"}]})",
      ".json");
  r = RunProgram("drillcal-cli", {"simulate", "--scenario", line});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("lsq: not solved: the fit holes are collinear") != std::string::npos);
  CHECK(r.out.find("direct: not solved") != std::string::npos);
  // Coincident datum holes: refused before anything moves (2), not a camera failure (3).
  const std::string same = TempFile(
      R"({"datum_holes": [
           {"id": "P1", "p_mm": [0, 0, 0], "normal": [0, 0, 1], "role": "fit"},
           {"id": "P2", "p_mm": [0, 0, 0], "normal": [0, 0, 1], "role": "fit"},
           {"id": "P3", "p_mm": [300, 0, 0], "normal": [0, 0, 1], "role": "fit"}]})",
      ".json");
  r = RunProgram("drillcal-cli", {"simulate", "--scenario", same});
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("datum holes 'P1' and 'P2' are 0 mm apart") != std::string::npos);
}

TEST_CASE("sim serve prints its ports, answers the real clients and stops on SIGTERM") {
  int out_pipe[2];
  REQUIRE(pipe(out_pipe) == 0);
  const std::string exe = std::string(DRILLCAL_BIN_DIR) + "/drillcal-cli";
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out_pipe[1], 1);
    close(out_pipe[0]);
    execl(exe.c_str(), exe.c_str(), "sim", "serve", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out_pipe[1]);
  std::string text;
  char buf[256];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (text.find("insight") == std::string::npos ||
         text.find('\n', text.find("insight")) == std::string::npos) {
    REQUIRE(std::chrono::steady_clock::now() < deadline);
    const ssize_t n = read(out_pipe[0], buf, sizeof(buf));
    if (n <= 0) break;
    text.append(buf, static_cast<size_t>(n));
  }
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex("kuka (127\\.0\\.0\\.1:[0-9]+)")));
  const std::string kuka = m[1];
  REQUIRE(std::regex_search(text, m, std::regex("laser (127\\.0\\.0\\.1:[0-9]+)")));
  const std::string laser = m[1];
  auto pose = RunProgram("drillcal-cli", {"robot", "get", "$POS_ACT", "--kuka", kuka});
  INFO(pose.err);
  CHECK(pose.exit_code == 0);
  CHECK(pose.out.find("E6POS") != std::string::npos);
  auto gauge =
      RunProgram("drillcal-cli", {"robot", "set", "DRILLCAL_SIM_GAUGE", "20.0", "--kuka", kuka});
  CHECK(gauge.exit_code == 0);
  auto reading = RunProgram("drillcal-cli", {"laser", "read", "--keyence", laser});
  INFO(reading.err);
  CHECK((reading.exit_code == 0 ||
         reading.exit_code == 3));  // the start pose may see no surface: then a clear device error
  kill(pid, SIGTERM);
  int status = 0;
  const auto stop_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > stop_deadline) {
      kill(pid, SIGKILL);
      FAIL("sim serve did not stop within 10 s of SIGTERM");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  close(out_pipe[0]);
}

TEST_CASE("simulate --zones measures the long part zone by zone, one frame per zone") {
  const std::string dir = std::string(DRILLCAL_SOURCE_DIR) + "/docs/examples/";
  const std::string session = "/tmp/drillcal_sim_zones_" + std::to_string(getpid()) + ".drillcal";
  std::remove(session.c_str());
  const auto r = RunProgram("drillcal-cli",
                            {"simulate", "--json", "--scenario", dir + "long_part_scenario.json",
                             "--zones", dir + "long_part_zones.json", "--save", session});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["frames"].empty());  // no whole-part frame: one per zone
  REQUIRE(j["zones"].size() == 3);
  int k = 0;
  for (const auto& z : j["zones"]) {
    INFO("zone " << z["name"]);
    CHECK(z["name"] == std::string(1, static_cast<char>('A' + k)));
    CHECK(z["base_index"] == 2 + k);
    const auto& f = z["frames"]["lsq"];
    // Each zone's frame from its own four holes, scored at its own nine program holes.
    CHECK(f["error_at_holes_mm"].size() == 4);
    CHECK(f["max_error_at_program_holes_mm"].get<double>() < 0.05);
    CHECK(f["in_workpiece_frame"]["x"].get<double>() == Approx(12).margin(0.05));
    ++k;
  }
  // Every datum hole of every zone measured once, scored against its own truth.
  CHECK(j["steps"].back()["holes"].size() == 12);
  const auto show = RunProgram("drillcal-cli", {"session", "check", session});
  INFO(show.out << show.err);
  CHECK(show.exit_code == 0);
  std::remove(session.c_str());

  // A zones file that breaks a rule: exit 2, the problem named by its path, nothing run.
  const std::string bad = TempFile(
      "[{\"name\": \"A\", \"base_index\": 2, \"datum_holes\": [\"A1\", \"A2\", \"A3\", \"B1\"], "
      "\"program_holes\": [0]}]",
      ".json");
  const auto b = RunProgram(
      "drillcal-cli", {"simulate", "--scenario", dir + "long_part_scenario.json", "--zones", bad});
  CHECK(b.exit_code == 2);
  CHECK(b.err.find("zones") != std::string::npos);
  const auto n = RunProgram("drillcal-cli", {"simulate", "--zones", TempFile("{ nope", ".json")});
  CHECK(n.exit_code == 2);
  CHECK(n.err.find("is not JSON") != std::string::npos);
}
