#pragma once
// Helpers shared by the devices tests.

#include <cstdint>
#include <string>
#include <string_view>

namespace drillcal::devices::test {

// Bytes from hex text with optional spaces: Hex("00 0D") == std::string("\x00\x0D", 2).
inline std::string Hex(std::string_view hex) {
  std::string out;
  int hi = -1;
  for (char c : hex) {
    int v = -1;
    if (c >= '0' && c <= '9') v = c - '0';
    if (c >= 'a' && c <= 'f') v = c - 'a' + 10;
    if (c >= 'A' && c <= 'F') v = c - 'A' + 10;
    if (v < 0) continue;
    if (hi < 0) {
      hi = v;
    } else {
      out.push_back(static_cast<char>(hi << 4 | v));
      hi = -1;
    }
  }
  return out;
}

}  // namespace drillcal::devices::test

#include "devices/common/pending.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <functional>

namespace drillcal::devices::test {

// The QCoreApplication of the test process (created on first use).
inline QCoreApplication& App() {
  static int argc = 1;
  static char name[] = "drillcal-devices-test";
  static char* argv[] = {name, nullptr};
  static QCoreApplication* app = QCoreApplication::instance() ? QCoreApplication::instance()
                                                              : new QCoreApplication(argc, argv);
  return *app;
}

// Slack allowed on top of a configured timeout before a call counts as hanging: generous for a
// loaded 2-core machine, still far below anything a person would call a hang.
inline constexpr int kTimeoutSlackMs = 1500;

// Waits for a Pending with a safety bound (a bug in an adapter fails the test instead of hanging
// it).
template <typename T>
Result<T> Await(const Pending<T>& p, int safety_ms = 30000) {
  App();
  return p.Wait(safety_ms);
}

// Waits for a Pending and reports how long it took.
template <typename T>
Result<T> AwaitTimed(const Pending<T>& p, qint64& elapsed_ms, int safety_ms = 30000) {
  QElapsedTimer t;
  t.start();
  Result<T> r = Await(p, safety_ms);
  elapsed_ms = t.elapsed();
  return r;
}

// Runs the event loop until `done()` is true or `timeout_ms` passes; returns done().
inline bool WaitUntil(const std::function<bool()>& done, int timeout_ms = 10000) {
  App();
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < timeout_ms) {
    QEventLoop loop;
    QTimer::singleShot(5, &loop, &QEventLoop::quit);
    loop.exec();
  }
  return done();
}

}  // namespace drillcal::devices::test
