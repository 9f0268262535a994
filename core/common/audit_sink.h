#pragma once

// Where audit entries go: the export layer's plausibility gate and robot writes record through it,
// core/session's SessionAuditSink writes them to a session's log, tests use a fake. It lives here,
// below both core/export and core/session, so neither includes the other (docs/ARCHITECTURE.md).

#include "core/common/result.h"

#include <nlohmann/json.hpp>

#include <string>

namespace drillcal {

class AuditSink {
 public:
  virtual ~AuditSink() = default;
  // Appends one entry; a failure means the action must not proceed.
  virtual Status Record(const std::string& who, const std::string& what,
                        const nlohmann::json& details) = 0;
};

}  // namespace drillcal
