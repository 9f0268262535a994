// drillcal-cli simulate / sim serve: the whole procedure headless on the virtual cell, through the
// protocol clients and simulators; and the virtual cell's servers for other programs.
#ifdef DRILLCAL_HAVE_DEVICES

#include "app/cli/cli_io.h"
#include "app/cli/cli_numbers.h"
#include "app/cli/command.h"
#include "app/cli/device_cli.h"
#include "core/codec/json_codec.h"
#include "core/session/file_util.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "core/sim/virtual_cell_config.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/open_session.h"
#include "core/workflow/session_recording.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"
#include "core/workflow/simulation_report.h"
#include "core/workflow/zones.h"
#include "devices/camera/camera_uri.h"
#include "devices/camera/open_camera.h"
#include "devices/cell/cell_devices.h"
#include "devices/cell/device_cell_io.h"
#include "devices/cell/virtual_cell_host.h"
#include "devices/laser/keyence_laser.h"
#include "devices/robot/kuka_robot.h"

#include <QTimer>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace drillcal::cli {
namespace {

struct SimulateArgs {
  std::string scenario, save, zones, operator_name = "simulation";
  bool json = false, verbose = false;
};

Result<sim::VirtualCellConfig> Scenario(const std::string& path) {
  if (path.empty()) return sim::VirtualCellConfig::Default();
  return sim::LoadScenarioFile(path);
}

int RunSimulate(const SimulateArgs& a) {
  auto vc = Scenario(a.scenario);
  if (!vc) return ReportError(vc.error());
  return WithEventLoop([&]() -> int {
    auto cell = devices::CellDevices::OpenVirtual(*vc);
    if (!cell) return ReportError(cell.error());
    workflow::CellConfig cfg = (*cell)->config();
    if (!a.zones.empty()) {
      auto zoned = workflow::WithZonesFile(cfg, a.zones);
      if (!zoned) return ReportError(zoned.error());
      cfg = std::move(*zoned);
    }
    // The virtual cell is its own operator: motions are confirmed automatically (this command only
    // ever drives the virtual cell it creates), gauge blocks are placed through DRILLCAL_SIM_GAUGE.
    auto io = (*cell)->MakeIo(
        [&](const devices::MotionProposal& p, const std::string& why) {
          if (a.verbose) std::cerr << "move: " << why << "\n" << p.Describe() << "\n";
          return true;
        },
        [&](const workflow::OperatorRequest& r) { return (*cell)->ActAsOperator(r); });

    // The cell's clock is the virtual cell's modelled time of its moves, images and laser
    // readings (not the wall time the simulators take).
    drillcal::sim::VirtualCell& vcell = (*cell)->host()->cell();
    workflow::VirtualClockCellIo clocked(*io, vcell);

    std::function<void(const std::string&)> progress;
    if (a.verbose) progress = [](const std::string& s) { std::cerr << "simulate: " << s << "\n"; };
    // Always a session: --save's file, else a temporary one removed afterwards, so the cycle
    // times printed are the ones a session stores.
    const bool temporary = a.save.empty();
    const std::string path = temporary ? (std::filesystem::temp_directory_path() /
                                          ("drillcal-simulate-" + session::NewUuid() + ".drillcal"))
                                             .string()
                                       : a.save;
    struct RemoveTemporary {
      const std::string& path;
      bool active;
      ~RemoveTemporary() {
        if (active) session::RemoveWithSideFiles(path);
      }
    } remove_temporary{path, temporary};
    // The GUI's session plan without its export step (simulate exports nothing).
    workflow::NewSession n{cfg.cell_name, cfg.workpiece_name, a.operator_name,
                           (*cell)->SessionDeviceConfig()};
    n.planned_steps.pop_back();
    auto opened = workflow::OpenSession::Create(path, n, cfg);
    if (!opened) return ReportError(opened.error());
    std::unique_ptr<workflow::OpenSession> session = std::move(*opened);
    workflow::UseCellClock(session->runner().sink(), clocked);
    // The same SessionRunner as the GUI's worker: the same started/completed events, options and
    // limits in the session file.
    auto run = session->runner().RunAll(clocked, progress);
    if (auto s = session->Close(); !s) return ReportError(s.error());
    if (!run) return ReportError(run.error());
    auto stored = session::SessionReader::ReadAll(path);
    if (!stored) return ReportError(stored.error());
    const workflow::SessionTimes times = workflow::StoredSessionTimes(stored->audit);
    for (const auto& z : run->zones) {
      if (z.base.frames.empty())
        return ReportError(MakeError(
            ErrorCode::kInvalidArgument,
            "no compensation frame of zone '" + z.name + "' could be solved from its datum holes"));
    }
    if (run->zones.empty() && run->base.frames.empty()) {
      // Degenerate datum holes (collinear, coincident): the measurements are stored, but there is
      // no frame to report; a bad input, not a device failure (exit 2).
      std::string why;
      for (const auto& [method, e] : run->base.errors)
        why += std::string(why.empty() ? "" : "; ") + BaseMethodName(method) + ": " + e;
      return ReportError(
          MakeError(ErrorCode::kInvalidArgument,
                    "no compensation frame could be solved from the datum holes (" + why + ")"));
    }
    const auto report = workflow::SimulationReportJson(*run, cfg, vcell, &times);
    if (a.json) {
      PrintJson(report);
    } else {
      std::cout << workflow::SimulationReportText(report);
      if (!a.save.empty()) std::cout << "\nsession saved to " << a.save << "\n";
    }
    return kExitOk;
  });
}

std::atomic<int> g_stop_signal{0};
extern "C" void OnStopSignal(int sig) { g_stop_signal.store(sig); }

struct ServeArgs {
  int kuka = 0, laser = 0, insight = 0;
  std::string scenario;
};

int RunServe(const ServeArgs& a) {
  auto vc = Scenario(a.scenario);
  if (!vc) return ReportError(vc.error());
  return WithEventLoop([&]() -> int {
    devices::VirtualCellHost host(*vc);
    devices::sim::SimulatorPorts want;
    want.kuka = static_cast<uint16_t>(a.kuka);
    want.laser = static_cast<uint16_t>(a.laser);
    want.insight = static_cast<uint16_t>(a.insight);
    auto ports = host.Start(want);
    if (!ports) return ReportError(ports.error());
    std::printf("kuka 127.0.0.1:%u\nlaser 127.0.0.1:%u\ninsight 127.0.0.1:%u\n", ports->kuka,
                ports->laser, ports->insight);
    std::printf("virtual cell running (gauge block: write %s); stop with Ctrl-C\n",
                devices::kSimGaugeVariable);
    std::fflush(stdout);
    std::signal(SIGINT, OnStopSignal);
    std::signal(SIGTERM, OnStopSignal);
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&]() {
      if (g_stop_signal.load() != 0) QCoreApplication::quit();
    });
    poll.start(50);
    QCoreApplication::exec();
    host.Stop();
    std::printf("virtual cell stopped (signal %d)\n", g_stop_signal.load());
    return kExitOk;
  });
}

void Setup(CLI::App& app, int& exit_code) {
  auto sa = std::make_shared<SimulateArgs>();
  CLI::App* sim = app.add_subcommand("simulate",
                                     "Run the whole procedure on the virtual cell through the "
                                     "protocol clients, scored against its truth");
  sim->add_option("--scenario", sa->scenario,
                  "JSON scenario (any field of the virtual cell; default: the embedded one)");
  sim->add_flag("--json", sa->json, "print {steps, frames} as JSON");
  sim->add_option("--save", sa->save, "store the simulated session in this new file");
  sim->add_option("--zones", sa->zones,
                  "JSON file of compensation zones over the scenario's datum holes (the cell "
                  "configuration's \"zones\" list): step 4 zone by zone, one frame per zone");
  sim->add_option("--operator", sa->operator_name, "operator name stored in the session");
  sim->add_flag("--verbose", sa->verbose, "print every step and motion on stderr");
  sim->callback([sa, &exit_code] { exit_code = RunSimulate(*sa); });

  auto va = std::make_shared<ServeArgs>();
  CLI::App* s = app.add_subcommand("sim", "The virtual cell's protocol servers");
  s->require_subcommand(1);
  CLI::App* serve = s->add_subcommand(
      "serve",
      "Serve the virtual cell on 127.0.0.1 until SIGINT/SIGTERM, printing the bound ports");
  serve->add_option("--kuka-port", va->kuka, "KUKAVARPROXY port (0: any free port)")
      ->check(WholeNumberIn(0, 65535));
  serve->add_option("--laser-port", va->laser, "Keyence DL-EN1 port (0: any free port)")
      ->check(WholeNumberIn(0, 65535));
  serve->add_option("--insight-port", va->insight, "In-Sight Native Mode port (0: any free port)")
      ->check(WholeNumberIn(0, 65535));
  serve->add_option("--scenario", va->scenario, "JSON scenario of the virtual cell");
  serve->callback([va, &exit_code] { exit_code = RunServe(*va); });

  auto scenario = std::make_shared<std::string>();
  CLI::App* cc =
      s->add_subcommand("cell-config",
                        "Print the virtual cell's cell configuration (plate, taught poses, datum "
                        "holes) as JSON: a template for a real cell's file");
  cc->add_option("--scenario", *scenario, "JSON scenario of the virtual cell");
  cc->callback([scenario, &exit_code] {
    auto vc = Scenario(*scenario);
    if (!vc) {
      exit_code = ReportError(vc.error());
      return;
    }
    const sim::VirtualCell cell(*vc);
    std::cout << workflow::CellConfigToJson(workflow::CellConfigForVirtualCell(cell)).dump(2)
              << "\n";
    exit_code = kExitOk;
  });
}

const bool kRegistered = RegisterCommand(40, &Setup);

}  // namespace
}  // namespace drillcal::cli

#endif  // DRILLCAL_HAVE_DEVICES
