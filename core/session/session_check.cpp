#include "core/session/session_check.h"

#include "core/session/schema.h"
#include "core/session/session_reader.h"

namespace drillcal::session {

Result<CheckReport> CheckSession(const std::string& path) {
  auto reader = SessionReader::Open(path);
  if (!reader) return reader.error();
  const SessionReader& r = **reader;
  auto damage = r.Damage();
  if (!damage)
    return MakeError(ErrorCode::kCorrupt, "'" + path + "' is damaged: " + damage.error().message);
  if (!damage->empty()) {
    std::string msg = "'" + path + "' is damaged: " + damage->front();
    if (damage->size() > 1)
      msg += " (and " + std::to_string(damage->size() - 1) + " more problems)";
    return MakeError(ErrorCode::kCorrupt, msg);
  }
  // Every stored record must parse: a row a reader cannot interpret is damage too.
  CheckReport report;
  report.path = path;
  report.schema_version = r.stored_schema_version();
  report.needs_migration = report.schema_version < kSchemaVersion;
  report.has_wal = r.has_wal();
  report.recovered_copy = r.recovered_copy();
  auto counts = r.Counts();
  if (!counts) return counts.error();
  report.counts = *counts;
  auto resume = r.Resume();
  if (!resume) return resume.error();
  report.resume = *resume;
  if (report.has_wal) {
    report.notes.push_back(
        "a -wal journal lies next to the file: the session is open in another program or was "
        "interrupted; "
        "keep the -wal file with the session (it holds the latest measurements) when copying it");
  }
  if (r.recovered_copy()) {
    report.notes.push_back(
        "the session was interrupted while its journal was being switched; the check read a "
        "recovered private "
        "copy, the file itself is unchanged (continuing the session completes the recovery in the "
        "file)");
  }
  if (report.needs_migration) {
    report.notes.push_back(
        "older session schema v" + std::to_string(report.schema_version) +
        ": continuing or re-solving it works on a migrated copy; this file stays as it is");
  }
  report.message = "intact, schema v" + std::to_string(report.schema_version) + ", " +
                   std::to_string(report.counts.measurements) + " measurements, " +
                   std::to_string(report.counts.results) + " results; " + report.resume.message;
  return report;
}

}  // namespace drillcal::session
