// drillcal-cli headcheck: the shift check of the measuring head (a plate capture at the taught
// plate pose and the laser zero readings) against the calibration in use, on the virtual cell or
// on a real cell's devices, stored in the sessions folder and trended per cell
// (core/workflow/head_check.h, docs/UNCERTAINTY.md "Head check").
#ifdef DRILLCAL_HAVE_DEVICES

#include "app/cli/cli_io.h"
#include "app/cli/cli_numbers.h"
#include "app/cli/command.h"
#include "app/cli/device_cli.h"
#include "core/common/format.h"
#include "core/sim/virtual_cell_config.h"
#include "core/workflow/head_check.h"
#include "core/workflow/sim_cell_io.h"
#include "devices/cell/cell_devices.h"
#include "devices/cell/device_cell_io.h"
#include "devices/cell/virtual_cell_host.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>

namespace drillcal::cli {
namespace {

struct HeadcheckArgs {
  std::string calibration, sessions, scenario, operator_name = "operator";
  std::optional<std::uint64_t> seed;
  // A real cell: its configuration file and the three devices.
  std::string cell_config, robot, camera, laser;
  bool allow_motion = false, trend_only = false, json = false, verbose = false;
};

std::string Flags(const ChartPoint& p) {
  std::string out;
  for (const RuleFlag& f : p.flags)
    out += Format("%srule %d: %s", out.empty() ? "" : "; ", f.rule, f.reason.c_str());
  return out;
}

nlohmann::json TrendJson(const workflow::HeadCheckTrend& t) {
  nlohmann::json series = nlohmann::json::array();
  for (const workflow::HeadCheckSeries& s : t.series) {
    nlohmann::json points = nlohmann::json::array();
    for (std::size_t i = 0; i < s.chart.points.size(); ++i) {
      const ChartPoint& p = s.chart.points[i];
      nlohmann::json flags = nlohmann::json::array();
      for (const RuleFlag& f : p.flags) flags.push_back({{"rule", f.rule}, {"reason", f.reason}});
      points.push_back({{"file", t.checks[i].path},
                        {"checked_utc", t.checks[i].checked_utc},
                        {"value", p.value},
                        {"z", p.z},
                        {"in_baseline", p.in_baseline},
                        {"flags", flags}});
    }
    nlohmann::json j = {{"key", s.key}, {"title", s.title}, {"points", points}};
    if (s.chart.limits) {
      const ControlLimits& l = *s.chart.limits;
      j["limits"] = {{"baseline_count", l.baseline_count},
                     {"centre", l.centre},
                     {"sigma", l.sigma},
                     {"lower", l.lower},
                     {"upper", l.upper}};
    } else {
      j["limits"] = nullptr;
      j["note"] = s.chart.note;
    }
    series.push_back(j);
  }
  nlohmann::json incomplete = nlohmann::json::array();
  for (const auto& c : t.incomplete)
    incomplete.push_back({{"file", c.path}, {"checked_utc", c.checked_utc}, {"error", c.error}});
  return {{"checks", t.checks.size()}, {"series", series}, {"incomplete", incomplete}};
}

void PrintTrend(const std::string& cell, const workflow::HeadCheckTrend& t, bool latest_only) {
  std::printf("trend of cell \"%s\": %zu head check%s", cell.c_str(), t.checks.size(),
              t.checks.size() == 1 ? "" : "s");
  if (!t.incomplete.empty()) std::printf(" (and %zu that did not finish)", t.incomplete.size());
  std::printf("\n");
  for (const workflow::HeadCheckSeries& s : t.series) {
    if (!s.chart.limits) {
      std::printf("  %-60s %s\n", s.title.c_str(), s.chart.note.c_str());
    } else {
      const ControlLimits& l = *s.chart.limits;
      std::printf("  %-60s centre %.6g, limits %.6g .. %.6g (mean +/- 3 sigma of the first %d)\n",
                  s.title.c_str(), l.centre, l.lower, l.upper, l.baseline_count);
    }
    for (std::size_t i = latest_only && !s.chart.points.empty() ? s.chart.points.size() - 1 : 0;
         i < s.chart.points.size(); ++i) {
      const ChartPoint& p = s.chart.points[i];
      if (latest_only && p.flags.empty()) continue;
      std::printf("    %s %.6g%s%s\n", t.checks[i].checked_utc.c_str(), p.value,
                  p.flags.empty() ? "" : "  ", Flags(p).c_str());
    }
  }
  for (const auto& c : t.incomplete)
    std::printf("  did not finish: %s (%s): %s\n", c.checked_utc.c_str(), c.path.c_str(),
                c.error.c_str());
}

Result<workflow::HeadCheckTrend> Trend(const std::string& folder, const std::string& cell) {
  auto checks = workflow::ListHeadChecks(folder, cell);
  if (!checks) return checks.error();
  return workflow::TrendOfHeadChecks(*checks);
}

Result<sim::VirtualCellConfig> Scenario(const std::string& path) {
  if (path.empty()) return sim::VirtualCellConfig::Default();
  return sim::LoadScenarioFile(path);
}

int RunHeadcheck(const HeadcheckArgs& a) {
  const bool real = !a.cell_config.empty();
  if (real && (a.robot.empty() || a.camera.empty() || a.laser.empty()))
    return ReportError(
        MakeError(ErrorCode::kInvalidArgument,
                  "headcheck: a real cell needs --robot, --camera and --laser with --cell-config"));
  if (!real && (!a.robot.empty() || !a.camera.empty() || !a.laser.empty()))
    return ReportError(MakeError(ErrorCode::kInvalidArgument,
                                 "headcheck: --robot, --camera and --laser need --cell-config (a "
                                 "real cell); without it the check runs on the virtual cell"));
  if (real && !a.scenario.empty())
    return ReportError(MakeError(ErrorCode::kInvalidArgument,
                                 "headcheck: --scenario is the virtual cell's; a real cell is "
                                 "given by --cell-config"));
  if (a.calibration.empty() && a.sessions.empty())
    return ReportError(MakeError(
        ErrorCode::kInvalidArgument,
        "headcheck: name the calibration in use (--calibration FILE) or the sessions folder "
        "(--sessions DIR, its newest calibration of the cell)"));
  const std::string folder = !a.sessions.empty()
                                 ? a.sessions
                                 : std::filesystem::absolute(a.calibration).parent_path().string();

  std::optional<sim::VirtualCellConfig> vc;
  std::uint64_t seed = 0;
  if (!real) {
    auto s = Scenario(a.scenario);
    if (!s) return ReportError(s.error());
    vc = *s;
    // A fresh noise seed: the same seed as the calibration's run would repeat its first capture.
    seed = a.seed ? *a.seed : std::random_device{}();
    vc->noise.seed = seed;
  }
  return WithEventLoop([&]() -> int {
    Result<std::unique_ptr<devices::CellDevices>> cell =
        real ? devices::CellDevices::OpenReal({a.robot, a.camera, a.laser, a.cell_config},
                                              BaseAcceptanceLimits{})
             : devices::CellDevices::OpenVirtual(*vc);
    if (!cell) return ReportError(cell.error());
    const workflow::CellConfig cfg = (*cell)->config();
    const std::string cell_name =
        real && !(*cell)->cell_name().empty() ? (*cell)->cell_name() : cfg.cell_name;
    if (a.trend_only) {
      auto t = Trend(folder, cell_name);
      if (!t) return ReportError(t.error());
      if (a.json)
        PrintJson(TrendJson(*t));
      else
        PrintTrend(cell_name, *t, false);
      return kExitOk;
    }
    // The calibration in use.
    std::string cal_path = a.calibration;
    if (cal_path.empty()) {
      auto found = workflow::NewestCalibrationSession(folder, cell_name);
      if (!found) return ReportError(found.error());
      cal_path = *found;
    }
    auto ref = workflow::HeadCheckReferenceFromSession(cal_path, cfg);
    if (!ref) return ReportError(ref.error());
    if (real) {
      // Every device must answer before anything moves.
      const devices::ContactReport contact = (*cell)->Contact();
      if (contact.first_error) return ReportError(*contact.first_error);
      if (!a.allow_motion)
        return ReportError(MakeError(
            ErrorCode::kRefused,
            "headcheck: the robot would move to the taught plate pose; check that the way is "
            "clear and the plate is in place, then run again with --allow-motion"));
    }
    auto io = (*cell)->MakeIo(
        [&](const devices::MotionProposal& p, const std::string& why) {
          if (a.verbose || real) std::cerr << "move: " << why << "\n" << p.Describe() << "\n";
          return true;
        },
        [&](const workflow::OperatorRequest& r) { return (*cell)->ActAsOperator(r); });
    std::unique_ptr<workflow::CellIo> clocked;
    workflow::CellIo* use = io.get();
    if (!real) {
      clocked = std::make_unique<workflow::VirtualClockCellIo>(*io, (*cell)->host()->cell());
      use = clocked.get();
    }
    workflow::HeadCheckRequest req;
    req.folder = folder;
    req.cell = cell_name;
    req.operator_name = a.operator_name;
    req.device_config = (*cell)->SessionDeviceConfig();
    auto run = workflow::RunHeadCheck(*use, cfg, *ref, req);
    if (!run) return ReportError(run.error());
    auto trend = Trend(folder, cell_name);
    if (!trend) return ReportError(trend.error());
    const workflow::HeadCheckResult& r = run->result;
    if (a.json) {
      nlohmann::json j = workflow::HeadCheckResultToJson(r);
      j["file"] = run->path;
      j["calibration"] = cal_path;
      j["cell"] = cell_name;
      if (!real) j["virtual_cell_seed"] = seed;
      j["trend"] = TrendJson(*trend);
      PrintJson(j);
    } else {
      std::printf("head check of cell \"%s\" against the calibration in %s\n", cell_name.c_str(),
                  cal_path.c_str());
      if (!real)
        std::printf("virtual cell, noise seed %llu\n", static_cast<unsigned long long>(seed));
      for (const workflow::QuantityDrift& q : r.quantities)
        std::printf("  %-10s %s\n", workflow::DriftVerdictName(q.verdict), q.reason.c_str());
      std::printf("verdict: %s\n%s\n", workflow::DriftVerdictName(r.verdict), r.summary.c_str());
      std::printf("cell time: %.1f s (%s)\nstored in %s\n", r.duration_s,
                  r.clock == "modelled" ? "the virtual cell's modelled time" : "measured wall time",
                  run->path.c_str());
      PrintTrend(cell_name, *trend, true);
    }
    return r.verdict == workflow::DriftVerdict::kWithin ? kExitOk : kExitFailure;
  });
}

void Setup(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<HeadcheckArgs>();
  CLI::App* hc = app.add_subcommand(
      "headcheck",
      "Shift check of the measuring head: a plate capture at the taught plate pose and the laser "
      "zero, compared with the calibration in use (exit 0 within, 1 drift, 2 bad input, 3 device)");
  hc->add_option("--calibration", a->calibration,
                 "the session whose head calibration is in use (default: the newest of the cell "
                 "in --sessions)");
  hc->add_option("--sessions", a->sessions,
                 "the sessions folder the check is stored in and trended from (default: the "
                 "folder of --calibration)");
  hc->add_option("--scenario", a->scenario,
                 "virtual cell: JSON scenario (a changed head, e.g. {\"head\": "
                 "{\"camera_rotation_deg\": 0.45}}, is a drifted head)");
  hc->add_option("--seed", a->seed, "virtual cell: noise seed (default: a random one, printed)");
  hc->add_option("--cell-config", a->cell_config,
                 "real cell: its configuration file (docs/CELL_CONFIG.md)");
  hc->add_option("--robot", a->robot, "real cell: KUKAVARPROXY HOST:PORT");
  hc->add_option("--camera", a->camera, "real cell: camera URI (docs/DEVICES.md)");
  hc->add_option("--laser", a->laser, "real cell: Keyence DL-EN1 HOST:PORT");
  hc->add_flag("--allow-motion", a->allow_motion,
               "real cell: the robot may move to the taught plate pose");
  hc->add_option("--operator", a->operator_name, "who runs the check (stored)");
  hc->add_flag("--trend", a->trend_only,
               "print the cell's stored checks and their control "
               "chart only (measures nothing)");
  hc->add_flag("--json", a->json, "print the result (and trend) as JSON");
  hc->add_flag("--verbose", a->verbose, "print every motion on stderr");
  hc->callback([a, &exit_code] { exit_code = RunHeadcheck(*a); });
}

const bool kRegistered = RegisterCommand(42, &Setup);

}  // namespace
}  // namespace drillcal::cli

#endif  // DRILLCAL_HAVE_DEVICES
