#pragma once

#include "core/common/result.h"
#include "core/session/session_store.h"
#include "core/session/session_types.h"

#include <string>
#include <vector>

namespace drillcal::session {

// Outcome of a full check of an intact session file.
struct CheckReport {
  std::string path;
  int schema_version = 0;        // as stored
  bool needs_migration = false;  // older schema: opening it for writing migrates a copy
  bool has_wal = false;  // a -wal journal is present (open in another program, or interrupted)
  bool recovered_copy =
      false;  // read through a recovered private copy (interrupted journal switch)
  SessionCounts counts;
  ResumePoint resume;
  std::vector<std::string> notes;  // plain-language remarks (journal present, older schema)
  std::string message;             // one line: "intact, schema v2, 12 measurements; resume at ..."
};

// Full read-only check of a session file: header, application id, schema version, SQLite
// integrity, foreign keys, required tables and stored JSON; never modifies the file. Damage or a
// foreign/newer file is an Error (kCorrupt, kParse, kUnsupported, kIo) whose message says why.
Result<CheckReport> CheckSession(const std::string& path);

}  // namespace drillcal::session
