#pragma once

#include "core/common/audit_sink.h"
#include "core/session/session_writer.h"

#include <optional>
#include <string>

namespace drillcal::session {

// Sends audit entries (core/common/audit_sink.h) of the export layer (plausibility gate, robot
// writes) to a session's log.
class SessionAuditSink : public AuditSink {
 public:
  // Entries go to `writer` under `step` (default: the export step).
  explicit SessionAuditSink(SessionWriter& writer, std::optional<Step> step = Step::kExport)
      : writer_(writer), step_(step) {}
  Status Record(const std::string& who, const std::string& what,
                const nlohmann::json& details) override {
    auto id = writer_.Audit(who, step_, what, details);
    if (!id) return id.error();
    return Ok{};
  }

 private:
  SessionWriter& writer_;
  std::optional<Step> step_;
};

}  // namespace drillcal::session
