// drillcal-cli headcheck end to end: on the virtual cell (an unchanged head within its limits, a
// turned camera and a moved laser zero found, exit 1), every check stored and trended; against a
// real cell's configuration with unreachable devices (exit 3 at once, nothing stored); bad input
// (exit 2, one line).
#include "core/sim/virtual_cell.h"
#include "core/workflow/cell_config.h"
#include "tests/app/run_process.h"

#include <arpa/inet.h>
#include <catch2/catch.hpp>
#include <netinet/in.h>
#include <nlohmann/json.hpp>
#include <sys/socket.h>

#include <chrono>
#include <filesystem>
#include <string>

using drillcal::testing::CountLines;
using drillcal::testing::RunProgram;
using drillcal::testing::TempFile;
namespace fs = std::filesystem;

namespace {

std::string TempFolder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("drillcal_cli_headcheck_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

int HeadCheckFiles(const std::string& folder) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(folder))
    n += e.path().filename().string().rfind("headcheck_", 0) == 0;
  return n;
}

// A calibration of the default virtual cell stored in `folder`.
std::string Calibrate(const std::string& folder) {
  const std::string cal = folder + "/calibration.drillcal";
  const auto r = RunProgram("drillcal-cli", {"simulate", "--save", cal});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return cal;
}

// A port that accepts connections (the kernel completes them) and never answers.
struct SilentPort {
  int fd = -1;
  int port = 0;
  SilentPort() {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a));
    ::listen(fd, 8);
    socklen_t n = sizeof(a);
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
    port = ntohs(a.sin_port);
  }
  ~SilentPort() { ::close(fd); }
  SilentPort(const SilentPort&) = delete;
  SilentPort& operator=(const SilentPort&) = delete;
  std::string Address() const { return "127.0.0.1:" + std::to_string(port); }
};

}  // namespace

TEST_CASE(
    "drillcal-cli headcheck on the virtual cell finds a drifted head and trends every check") {
  const std::string folder = TempFolder("virtual");
  Calibrate(folder);

  const auto ok = RunProgram("drillcal-cli", {"headcheck", "--sessions", folder, "--seed", "7"});
  INFO(ok.out << ok.err);
  CHECK(ok.exit_code == 0);
  CHECK(ok.out.find("verdict: within") != std::string::npos);
  CHECK(ok.out.find("limits not yet established: 1 of the 20 checks they need") !=
        std::string::npos);

  // The camera turned by 0.05 deg since the calibration (default 0.35).
  const std::string turned = TempFile(R"({"head": {"camera_rotation_deg": 0.40}})", ".json");
  const auto rot = RunProgram("drillcal-cli", {"headcheck", "--sessions", folder, "--seed", "8",
                                               "--scenario", turned, "--json"});
  INFO(rot.out << rot.err);
  CHECK(rot.exit_code == 1);
  const nlohmann::json j = nlohmann::json::parse(rot.out);
  CHECK(j["verdict"] == "drift");
  for (const auto& q : j["quantities"]) {
    INFO(q.dump());
    CHECK(q["verdict"] == (q["quantity"] == "camera_rotation" ? "drift" : "within"));
    if (q["quantity"] == "camera_rotation") {
      CHECK(q["drift"].get<double>() == Approx(0.05).margin(0.01));
      CHECK(q["limit"].get<double>() < 0.02);
    }
  }
  CHECK(j["duration_s"].get<double>() < 60.0);
  CHECK(j["clock"] == "modelled");
  CHECK(fs::exists(j["file"].get<std::string>()));

  // The laser's reference moved by 0.1 mm: s_z0 changes by as much.
  const std::string zero = TempFile(R"({"head": {"laser_reference_mm": 299.9}})", ".json");
  const auto z =
      RunProgram("drillcal-cli", {"headcheck", "--sessions", folder, "--scenario", zero});
  INFO(z.out << z.err);
  CHECK(z.exit_code == 1);
  CHECK(z.out.find("laser zero s_z0: DRIFT") != std::string::npos);
  CHECK(z.out.find("Recalibrate the head") != std::string::npos);

  // Every check is stored and read back into the cell's trend.
  CHECK(HeadCheckFiles(folder) == 3);
  const auto trend =
      RunProgram("drillcal-cli", {"headcheck", "--sessions", folder, "--trend", "--json"});
  INFO(trend.out << trend.err);
  REQUIRE(trend.exit_code == 0);
  const nlohmann::json t = nlohmann::json::parse(trend.out);
  CHECK(t["checks"] == 3);
  REQUIRE(t["series"].size() == 5);
  for (const auto& s : t["series"]) {
    CHECK(s["points"].size() == 3);
    CHECK(s["limits"].is_null());
    CHECK(s["note"] == "limits not yet established: 3 of the 20 checks they need");
  }
  // The check files are sessions the library lists.
  const auto list = RunProgram("drillcal-cli", {"session", "list", folder});
  CHECK(list.exit_code == 0);
  CHECK(CountLines(list.out) >= 4);
  fs::remove_all(folder);
  std::remove(turned.c_str());
  std::remove(zero.c_str());
}

TEST_CASE(
    "drillcal-cli headcheck against a real cell's configuration fails at once when its "
    "devices are unreachable") {
  const std::string folder = TempFolder("real");
  const std::string cal = Calibrate(folder);
  const drillcal::sim::VirtualCell cell(drillcal::sim::VirtualCellConfig::Default());
  const std::string cfg = TempFile(
      drillcal::workflow::CellConfigToJson(drillcal::workflow::CellConfigForVirtualCell(cell))
          .dump(2),
      ".json");
  const auto t0 = std::chrono::steady_clock::now();
  const auto r =
      RunProgram("drillcal-cli",
                 {"headcheck", "--calibration", cal, "--cell-config", cfg, "--robot", "127.0.0.1:1",
                  "--camera", "insight://127.0.0.1:1", "--laser", "127.0.0.1:1", "--allow-motion"});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.out << r.err);
  CHECK(r.exit_code == 3);
  CHECK(CountLines(r.err) == 1);
  CHECK(r.err.find("127.0.0.1:1") != std::string::npos);
  CHECK(s < 30.0);
  CHECK(HeadCheckFiles(folder) == 0);  // nothing measured, nothing stored
  fs::remove_all(folder);
  std::remove(cfg.c_str());
}

TEST_CASE("drillcal-cli headcheck against a real cell whose devices never answer times out") {
  const std::string folder = TempFolder("silent");
  const std::string cal = Calibrate(folder);
  const drillcal::sim::VirtualCell cell(drillcal::sim::VirtualCellConfig::Default());
  const std::string cfg = TempFile(
      drillcal::workflow::CellConfigToJson(drillcal::workflow::CellConfigForVirtualCell(cell))
          .dump(2),
      ".json");
  const SilentPort robot, camera, laser;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = RunProgram(
      "drillcal-cli",
      {"headcheck", "--calibration", cal, "--cell-config", cfg, "--robot", robot.Address(),
       "--camera", "insight://" + camera.Address(), "--laser", laser.Address(), "--allow-motion"});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.out << r.err);
  CHECK(r.exit_code == 3);
  CHECK(CountLines(r.err) == 1);
  CHECK(r.err.find("no reply within") != std::string::npos);
  CHECK(s < 60.0);
  CHECK(HeadCheckFiles(folder) == 0);
  fs::remove_all(folder);
  std::remove(cfg.c_str());
}

TEST_CASE("drillcal-cli headcheck refuses bad input with one line and exit 2") {
  const std::string folder = TempFolder("bad");
  auto expect = [](const std::vector<std::string>& args, const std::string& what) {
    const auto r = RunProgram("drillcal-cli", args);
    INFO(r.out << r.err);
    CHECK(r.exit_code == 2);
    CHECK(CountLines(r.err) == 1);
    CHECK(r.err.find(what) != std::string::npos);
  };
  expect({"headcheck"}, "name the calibration in use");
  expect({"headcheck", "--sessions", folder}, "no calibration session of cell");
  expect({"headcheck", "--sessions", folder, "--robot", "127.0.0.1:1"}, "need --cell-config");
  expect({"headcheck", "--calibration", folder + "/missing.drillcal"}, "missing.drillcal");
  const std::string not_session = TempFile("not a session", ".drillcal");
  expect({"headcheck", "--calibration", not_session}, not_session);
  expect({"headcheck", "--sessions", folder, "--seed", "x"}, "--seed");
  fs::remove_all(folder);
  std::remove(not_session.c_str());
}
