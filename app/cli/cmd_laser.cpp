// drillcal-cli laser: read one distance from a Keyence IL sensor (DL-EN1 over TCP, DL-RS1A over
// RS-232C).
#ifdef DRILLCAL_HAVE_DEVICES
#include "app/cli/cli_io.h"
#include "app/cli/cli_numbers.h"
#include "app/cli/command.h"
#include "app/cli/device_cli.h"
#include "devices/laser/keyence_laser.h"

#include <cstdio>
#include <memory>

namespace drillcal::cli {
namespace {

struct LaserArgs {
  std::string keyence;
  std::string serial;
  int baud = 9600;
  int sensor = 1;
  int decimals = 3;
  int timeout_ms = 1000;
};

int RunRead(const LaserArgs& a) {
  if (a.keyence.empty() == a.serial.empty()) {
    return ReportError(
        MakeError(ErrorCode::kInvalidArgument,
                  "give exactly one of --keyence HOST:PORT and --keyence-serial DEVICE"));
  }
  devices::KeyenceLaserOptions o;
  o.sensor_id = a.sensor;
  o.timeout_ms = a.timeout_ms;
  o.format.decimal_places = a.decimals;
  std::optional<devices::HostPort> ep;
  if (!a.keyence.empty()) {
    auto parsed = devices::ParseHostPort(a.keyence, 64000);
    if (!parsed) return ReportError(parsed.error());
    ep = *parsed;
  }
  return WithEventLoop([&] {
    std::unique_ptr<devices::LaserSensor> laser;
    if (ep) {
      laser = std::make_unique<devices::KeyenceDlEn1Laser>(*ep, o);
    } else {
      laser = std::make_unique<devices::KeyenceDlRs1aLaser>(
          devices::SerialPortSettings{a.serial, a.baud}, o);
    }
    auto r = laser->Read(a.timeout_ms).Wait(SafetyMs(a.timeout_ms));
    if (!r) return ReportDeviceError(r.error(), ErrorSource::kLaser);
    auto mm = devices::RequireDistance(*r, laser->label());
    if (!mm) return ReportDeviceError(mm.error(), ErrorSource::kLaser);
    std::printf("%.*f\n", a.decimals, *mm);
    return kExitOk;
  });
}

void Setup(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<LaserArgs>();
  CLI::App* laser = app.add_subcommand("laser", "Keyence IL laser displacement sensor");
  laser->require_subcommand(1);
  CLI::App* read = laser->add_subcommand(
      "read", "Print one distance in mm (exit 3 if out of range or in error)");
  read->add_option("--keyence", args->keyence,
                   "DL-EN1 address HOST[:PORT] (port 64000 by default)");
  read->add_option("--keyence-serial", args->serial, "DL-RS1A serial port, e.g. /dev/ttyUSB0");
  read->add_option("--baud", args->baud, "DL-RS1A baud rate")
      ->check(AnyWholeNumber())
      ->check(CLI::IsMember({2400, 4800, 9600, 19200, 38400}))
      ->capture_default_str();
  read->add_option("--sensor", args->sensor, "amplifier ID (01 = first)")
      ->check(WholeNumberIn(1, 16))
      ->capture_default_str();
  read->add_option("--decimals", args->decimals,
                   "decimals printed; DL-RS1A: also the decimal places set on the amplifier (the "
                   "DL-EN1 reads its own with FR)")
      ->check(WholeNumberIn(0, 6))
      ->capture_default_str();
  read->add_option("--timeout-ms", args->timeout_ms, "longest wait for the reading, ms")
      ->check(WholeNumberIn(1, 600000, "ms"))
      ->capture_default_str();
  read->callback([args, &exit_code] { exit_code = RunRead(*args); });
}

const bool kRegistered = RegisterCommand(52, &Setup);

}  // namespace
}  // namespace drillcal::cli
#endif
