// drillcal-cli robot: read and write KRL variables of a KUKA controller through KUKAVARPROXY, and
// move the robot to a pose after the operator confirmed it.
#ifdef DRILLCAL_HAVE_DEVICES
#include "app/cli/cli_io.h"
#include "app/cli/cli_numbers.h"
#include "app/cli/command.h"
#include "app/cli/device_cli.h"
#include "devices/cell/device_cell_io.h"
#include "devices/robot/krl_value.h"
#include "devices/robot/kuka_robot.h"
#include "devices/robot/motion_handshake.h"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace drillcal::cli {
namespace {

struct RobotArgs {
  std::string kuka;
  std::string var, value;
  int timeout_ms = 2000;
  std::string to;
  double velocity_mm_s = 20.0;
  int motion_timeout_s = 120;
  double max_step_mm = devices::DeviceCellIoOptions{}.max_step_mm;  // the GUI's step length
};

Result<devices::HostPort> Endpoint(const RobotArgs& a) {
  return devices::ParseHostPort(a.kuka, 7000);
}

devices::KukaRobotOptions Options(const RobotArgs& a) {
  devices::KukaRobotOptions o;
  o.timeout_ms = a.timeout_ms;
  o.motion_timeout_ms = a.motion_timeout_s * 1000;
  return o;
}

int RunGet(const RobotArgs& a) {
  auto ep = Endpoint(a);
  if (!ep) return ReportError(ep.error());
  return WithEventLoop([&] {
    devices::KukaRobot robot(*ep, Options(a));
    auto v = robot.ReadVariable(a.var, a.timeout_ms).Wait(SafetyMs(a.timeout_ms));
    if (!v) return ReportDeviceError(v.error(), ErrorSource::kRobot);
    std::cout << *v << "\n";
    return kExitOk;
  });
}

int RunSet(const RobotArgs& a) {
  // The motion handshake is not a variable to set: a motion goes through `robot move`, which
  // shows it, asks, splits it and withdraws what it gives up on.
  if (devices::IsHandshakeVariable(a.var)) {
    PrintError("robot set: " + a.var +
               " belongs to the motion helper's handshake and cannot be set; move the robot with "
               "`drillcal-cli robot move --to X,Y,Z,A,B,C` (it shows the motion and asks first)");
    return kExitBadInput;
  }
  auto ep = Endpoint(a);
  if (!ep) return ReportError(ep.error());
  return WithEventLoop([&] {
    devices::KukaRobot robot(*ep, Options(a));
    auto v = robot.WriteVariable(a.var, a.value, a.timeout_ms).Wait(SafetyMs(a.timeout_ms));
    if (!v) return ReportDeviceError(v.error(), ErrorSource::kRobot);
    std::cout << *v << "\n";
    return kExitOk;
  });
}

Result<XyzAbc> ParsePose(const std::string& text) {
  std::string t = text;
  for (char& c : t) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(t);
  std::array<double, 6> v{};
  for (double& x : v) {
    if (!(in >> x)) break;
  }
  std::string rest;
  if (in.fail() || (in >> rest)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "--to needs six numbers X,Y,Z,A,B,C (mm, deg), got '" + text + "'");
  }
  return XyzAbc::FromArray(v);
}

std::string MmText(double mm) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.0f mm", mm);
  return buf;
}

int RunMove(const RobotArgs& a) {
  auto ep = Endpoint(a);
  if (!ep) return ReportError(ep.error());
  auto target = ParsePose(a.to);
  if (!target) return ReportError(target.error());
  return WithEventLoop([&] {
    devices::KukaRobot robot(*ep, Options(a));
    auto start = robot.ReadPose(a.timeout_ms).Wait(SafetyMs(a.timeout_ms));
    if (!start) return ReportDeviceError(start.error(), ErrorSource::kRobot);
    // The KRL helper refuses a straight move longer than its step limit, so a long move is split
    // into straight steps exactly as the GUI's DeviceCellIo::MoveTo does, and every step is shown
    // before the operator is asked.
    const std::vector<XyzAbc> steps =
        devices::DeviceCellIo::SplitMove(*start, *target, a.max_step_mm);
    auto proposal =
        robot.ProposeMotion(steps, a.velocity_mm_s, a.timeout_ms).Wait(SafetyMs(a.timeout_ms));
    if (!proposal) return ReportDeviceError(proposal.error(), ErrorSource::kRobot);
    std::cout << "The robot will move LIN"
              << (steps.size() > 1 ? " in " + std::to_string(steps.size()) +
                                         " straight steps of at most " + MmText(a.max_step_mm) +
                                         " (the KRL helper refuses longer ones), stopping after "
                                         "each"
                                   : "")
              << ":\n"
              << proposal->Describe() << "\n"
              << "Type yes and Enter to start the motion (anything else cancels): " << std::flush;
    std::string answer;
    std::getline(std::cin, answer);
    if (answer != "yes") {
      robot.CancelProposal();
      PrintError("motion cancelled by the operator; the robot did not move.");
      return kExitFailure;
    }
    const auto approval = devices::MotionApproval::ConfirmedByOperator(*proposal);
    const int bound = a.motion_timeout_s * 1000 + 2 * a.timeout_ms;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      auto reached = robot.MoveApproved(approval, i, a.timeout_ms).Wait(SafetyMs(bound));
      if (!reached) {
        if (i > 0) std::cout << "stopped after step " << i << " of " << steps.size() << "\n";
        return ReportDeviceError(reached.error(), ErrorSource::kRobot);
      }
      if (steps.size() > 1)
        std::cout << "step " << i + 1 << " of " << steps.size() << " reached\n" << std::flush;
      if (i + 1 == steps.size()) std::cout << "reached " << FormatXyzAbc(*reached, 3) << "\n";
    }
    return kExitOk;
  });
}

void AddCommon(CLI::App* sub, RobotArgs& a) {
  sub->add_option("--kuka", a.kuka, "KUKAVARPROXY address HOST[:PORT] (port 7000 by default)")
      ->required();
  sub->add_option("--timeout-ms", a.timeout_ms, "longest wait for the controller per command, ms")
      ->check(WholeNumberIn(1, 600000, "ms"))
      ->capture_default_str();
}

void Setup(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RobotArgs>();
  CLI::App* robot = app.add_subcommand(
      "robot", "KUKA robot through KUKAVARPROXY: variables, frames, confirmed motion");
  robot->require_subcommand(1);
  CLI::App* get = robot->add_subcommand(
      "get", "Print a KRL variable's value string (e.g. $POS_ACT, BASE_DATA[3])");
  get->add_option("VAR", args->var, "KRL variable")->required();
  AddCommon(get, *args);
  get->callback([args, &exit_code] { exit_code = RunGet(*args); });
  CLI::App* set = robot->add_subcommand(
      "set", "Write a KRL variable, read it back and compare; prints the value read back");
  set->add_option("VAR", args->var, "KRL variable")->required();
  set->add_option("VALUE", args->value,
                  "value in KRL syntax, e.g. \"{X 1.0,Y 2.0,Z 3.0,A 0.0,B 0.0,C 0.0}\"")
      ->required();
  AddCommon(set, *args);
  set->callback([args, &exit_code] { exit_code = RunSet(*args); });
  CLI::App* move = robot->add_subcommand("move",
                                         "Show a LIN motion to a pose, ask the operator to "
                                         "confirm, then move (needs DRILLCAL_MOVE running)");
  move->add_option("--to", args->to,
                   "target X,Y,Z,A,B,C of the TCP in the program's base (mm, deg)")
      ->required();
  move->add_option("--velocity", args->velocity_mm_s, "path velocity, mm/s")
      ->check(NumberIn(0.1, 250.0, "mm/s"))
      ->capture_default_str();
  move->add_option("--motion-timeout-s", args->motion_timeout_s,
                   "longest wait for the end of the motion, s")
      ->check(WholeNumberIn(1, 3600, "s"))
      ->capture_default_str();
  move->add_option("--max-step", args->max_step_mm,
                   "longer moves are split into straight steps of at most this, mm (the KRL "
                   "helper refuses longer ones)")
      ->check(NumberIn(1.0, devices::MoveLimits{}.max_step_mm, "mm"))
      ->capture_default_str();
  AddCommon(move, *args);
  move->callback([args, &exit_code] { exit_code = RunMove(*args); });
}

const bool kRegistered = RegisterCommand(50, &Setup);

}  // namespace
}  // namespace drillcal::cli
#endif
