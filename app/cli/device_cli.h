#pragma once
// Shared by the device sub-commands (cmd_robot.cpp, cmd_laser.cpp, cmd_camera.cpp): an event loop
// for the asynchronous device calls and the exit code of a device error.
#ifdef DRILLCAL_HAVE_DEVICES

#include "app/cli/cli_io.h"
#include "app/cli/command.h"
#include "devices/common/device_error.h"

#include <QCoreApplication>

#include <functional>

namespace drillcal::cli {

// Runs `body` inside a QCoreApplication (created here unless one exists) and returns its result.
inline int WithEventLoop(const std::function<int()>& body) {
  if (QCoreApplication::instance() != nullptr) return body();
  static int argc = 1;
  static char name[] = "drillcal-cli";
  static char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  return body();
}

// Prints the error of a command that talks to `source` as one stderr line; the exit code is
// ExitCodeFor (a device's failure 3, a refusal 1, bad input 2).
inline int ReportDeviceError(const Error& error, ErrorSource source) {
  return ReportError(FromDevice(error, source));
}

// Upper bound for Pending::Wait on top of a command's own timeout (the adapters resolve at the
// timeout; this only guards against a bug).
inline int SafetyMs(int timeout_ms) { return timeout_ms + 5000; }

}  // namespace drillcal::cli

#endif
