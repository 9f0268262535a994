#pragma once

// Queries on an open current-schema session database, shared by SessionWriter, SessionReader and
// the integrity check (core/session internal; callers outside use those classes).

#include "core/common/result.h"
#include "core/session/session_types.h"
#include "core/session/sqlite_db.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::session {

// Session row and meta table as stored.
struct StoredSession {
  std::string uuid;
  SessionMetadata metadata;  // planned_steps filled (never empty), created_utc set
};

// Reads the session row.
Result<StoredSession> LoadSession(SqliteDb& db);

// Measurements in id order, optionally of one step and/or one kind (payload parsed).
Result<std::vector<MeasurementRecord>> LoadMeasurements(SqliteDb& db,
                                                        std::optional<Step> step = std::nullopt,
                                                        const std::string& kind = "");

// PNG bytes of one measurement (empty when it has no image); kNotFound for an unknown id.
Result<std::vector<std::uint8_t>> LoadImage(SqliteDb& db, std::int64_t measurement_id);

// Results in id order, optionally of one step, with their input ids.
Result<std::vector<ResultRecord>> LoadResults(SqliteDb& db,
                                              std::optional<Step> step = std::nullopt);

// Audit log in order.
Result<std::vector<AuditRecord>> LoadAudit(SqliteDb& db);

// Step markers in order.
Result<std::vector<StepEvent>> LoadStepEvents(SqliteDb& db);

// Resume point from the planned steps and the step markers.
Result<ResumePoint> ComputeResume(SqliteDb& db);

// Counts of rows per table ("measurement" -> 12 ...).
struct SessionCounts {
  std::int64_t measurements = 0, images = 0, results = 0, audit_entries = 0, step_events = 0;
};
Result<SessionCounts> CountRows(SqliteDb& db);

// Empty when the database passes PRAGMA integrity_check, foreign_key_check, has every
// current-schema table and every stored record parses; otherwise the problems, one sentence each.
Result<std::vector<std::string>> FindDamage(SqliteDb& db);

// Verdict of a stored verdict name; error for an unknown one.
Result<Verdict> ParseVerdict(const std::string& name);

}  // namespace drillcal::session
