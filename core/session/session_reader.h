#pragma once

#include "core/common/result.h"
#include "core/session/schema.h"
#include "core/session/session_store.h"
#include "core/session/session_types.h"
#include "core/session/sqlite_db.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::session {

// Everything a session file holds but the image bytes, read in one go (SessionReader::ReadAll):
// what `drillcal-cli session show` prints and the review's session detail shows.
struct SessionContents {
  std::string path;
  int stored_schema_version = 0;  // as stored (an older file is read through a migrated copy)
  StoredSession session;          // uuid and metadata
  std::vector<MeasurementRecord> measurements;  // capture order
  std::vector<ResultRecord> results;            // order of creation
  std::vector<AuditRecord> audit;
  std::vector<StepEvent> step_events;
  ResumePoint resume;
};

// Read-only view of a session file; never modifies the file or its -wal journal. A file with an
// older schema is migrated into a private in-memory copy, so it reads like a current one.
class SessionReader {
 public:
  // Opens `path` (see ProbeSessionFile for the errors); does not run the full integrity check.
  static Result<std::unique_ptr<SessionReader>> Open(const std::string& path);
  // Opens `path` and reads all its tables (not the images): the errors of Open, or kCorrupt
  // "'<path>' cannot be read: <why>" when a table of the opened file cannot be read.
  static Result<SessionContents> ReadAll(const std::string& path);

  // The file, its schema version as stored and whether it was migrated in memory for reading.
  const std::string& path() const { return path_; }
  int stored_schema_version() const { return probe_.schema_version; }
  bool has_wal() const { return probe_.has_wal; }
  // True when the file had to be recovered in a private copy to be read (see OpenSessionReadOnly).
  bool recovered_copy() const { return probe_.recovered_copy; }

  // Session row: uuid and metadata.
  Result<StoredSession> Session() const { return LoadSession(*db_); }
  // Raw measurements, optionally of one step and/or kind, in capture order.
  Result<std::vector<MeasurementRecord>> Measurements(std::optional<Step> step = std::nullopt,
                                                      const std::string& kind = "") const {
    return LoadMeasurements(*db_, step, kind);
  }
  // PNG bytes of one measurement (empty when it has none).
  Result<std::vector<std::uint8_t>> Image(std::int64_t measurement_id) const {
    return LoadImage(*db_, measurement_id);
  }
  // Results in order of creation, optionally of one step.
  Result<std::vector<ResultRecord>> Results(std::optional<Step> step = std::nullopt) const {
    return LoadResults(*db_, step);
  }
  // Newest result of a step; kNotFound when there is none.
  Result<ResultRecord> LatestResult(Step step) const;
  // Audit log and step markers in order.
  Result<std::vector<AuditRecord>> AuditLog() const { return LoadAudit(*db_); }
  Result<std::vector<StepEvent>> StepEvents() const { return LoadStepEvents(*db_); }
  // Where an interrupted session continues.
  Result<ResumePoint> Resume() const { return ComputeResume(*db_); }
  // Row counts.
  Result<SessionCounts> Counts() const { return CountRows(*db_); }
  // Full integrity check: empty when intact, else one sentence per problem.
  Result<std::vector<std::string>> Damage() const { return FindDamage(*db_); }

 private:
  SessionReader() = default;
  std::unique_ptr<SqliteDb> db_;
  std::string path_;
  FileProbe probe_;
};

}  // namespace drillcal::session
