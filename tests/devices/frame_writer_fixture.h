#pragma once

// What the robot frame-writer tests share: an audit log kept in memory and the Qt application
// the protocol clients need.
#include "core/common/audit_sink.h"

#include <QCoreApplication>

#include <string>
#include <vector>

namespace drillcal::test {

struct MemoryAudit : AuditSink {
  std::vector<std::string> entries;
  Status Record(const std::string& who, const std::string& what, const nlohmann::json&) override {
    entries.push_back(who + ": " + what);
    return Ok{};
  }
};

inline QCoreApplication& App() {
  static int argc = 1;
  static char name[] = "test";
  static char* argv[] = {name, nullptr};
  static QCoreApplication app(argc, argv);
  return app;
}

}  // namespace drillcal::test
