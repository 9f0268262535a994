#pragma once

#include "core/common/result.h"
#include "core/session/sqlite_db.h"

#include <memory>
#include <string>

namespace drillcal::session {

// Migrates the open database `db` from schema `from_version` to the current one in a single
// transaction, and records the migration in its audit log. Only ever called on a copy.
Status MigrateDatabase(SqliteDb& db, int from_version, const std::string& who);

// Default path of the migrated copy of `source`: "<dir>/<stem>.v<current>.drillcal".
std::string DefaultMigratedCopyPath(const std::string& source);

// Copies an older session `source` (opened read-only, never modified) to `dest` (must not exist)
// and migrates the copy; the copy appears complete or not at all.
Status MigrateSessionCopy(const std::string& source, const std::string& dest,
                          const std::string& who);

// A migrated private in-memory copy of an older session (open read-only), for reading it without
// touching the file.
Result<std::unique_ptr<SqliteDb>> MigratedMemoryCopy(SqliteDb& source, int from_version);

}  // namespace drillcal::session
