#pragma once

#include "core/common/result.h"
#include "core/session/sqlite_db.h"

#include <cstdint>
#include <memory>
#include <string>

namespace drillcal::session {

// SQLite application id of a drillcal session file ("DCSF"), PRAGMA application_id.
inline constexpr std::int32_t kApplicationId = 0x44435346;

// Schema version written by this build (PRAGMA user_version) and the oldest it can migrate.
inline constexpr int kSchemaVersion = 2;
inline constexpr int kOldestSchemaVersion = 1;

// File name extension of session files.
inline constexpr const char* kSessionExtension = ".drillcal";

// DDL of the current schema (tables, indices, append-only triggers), without PRAGMAs.
const char* CurrentSchemaSql();

// DDL of schema v1 (drillcal 0.0.x), kept to document the history and to write v1 fixtures.
const char* SchemaV1Sql();

// What the cheap, read-only look at a file found.
struct FileProbe {
  std::int64_t size_bytes = 0;
  int schema_version = 0;  // PRAGMA user_version
  bool has_wal = false;    // a -wal journal lies next to the file (open elsewhere or interrupted)
  bool recovered_copy = false;  // read through a recovered private copy (see OpenSessionReadOnly)
};

// The cheap part of the probe: existence, size, SQLite header and size against the page count.
Result<FileProbe> ProbeHeader(const std::string& path);

// A read-only view of a session file that never modifies it or its journals.
struct ReadOnlySession {
  std::unique_ptr<SqliteDb> db;
  FileProbe probe;
};

// Probes `path` (as ProbeSessionFile) and returns a read-only connection to it. When the file
// cannot be read in place without a write (a hot rollback journal left by a writer killed while
// switching journal modes, or a WAL journal needing recovery where the -shm index is not
// writable), the file and its journals are copied to a private temporary folder, recovered there
// and read from memory (probe.recovered_copy).
Result<ReadOnlySession> OpenSessionReadOnly(const std::string& path);

// Checks that `path` is a drillcal session this build can read, without modifying it: the SQLite
// header, the size against the header's page count, the application id and the schema version.
// Errors: kIo (missing, unreadable), kCorrupt (truncated, damaged header), kParse (not a session),
// kUnsupported (written by a newer drillcal).
Result<FileProbe> ProbeSessionFile(const std::string& path);

// Runs PRAGMA integrity_check; kCorrupt naming the first problems when the database is damaged.
Status CheckSqliteIntegrity(SqliteDb& db);

// Applies connection settings for writing: WAL journal, synchronous=FULL, foreign keys.
Status ConfigureForWriting(SqliteDb& db);

// Tables every current-schema session has; used by the integrity check.
const char* const* RequiredTables();

}  // namespace drillcal::session
