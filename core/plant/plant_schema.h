#pragma once
// The plant library's database schema (PostgreSQL 15, schema "drillcal"; docs/PLANT_LIBRARY.md):
// a version table and ordered migrations, each applied in one transaction under an advisory lock,
// so two publishers on a new database never apply one twice and a re-run changes nothing.

#include "core/common/result.h"
#include "core/plant/pg_connection.h"

#include <string>
#include <vector>

namespace drillcal::plant {

// One migration: version n turns a schema at version n-1 into version n.
struct Migration {
  int version = 0;
  const char* description = "";
  const char* sql = "";
};

// Every migration in order (versions 1, 2, ...).
const std::vector<Migration>& Migrations();

// The schema version this build writes and reads (the last migration's).
int CurrentPlantSchemaVersion();

// The database's schema version: 0 when it has no drillcal schema yet.
Result<int> StoredPlantSchemaVersion(PgConnection& db);

// What ApplyMigrations did.
struct MigrationReport {
  int from_version = 0;
  int to_version = 0;
  std::vector<std::string> notes;  // e.g. that the roles could not be created and why
};

// Brings the database to CurrentPlantSchemaVersion(): each missing migration in one transaction
// (all of it or nothing). A database newer than this build is kUnsupported naming both versions.
// Migrations up to `up_to` only when > 0 (tests).
Result<MigrationReport> ApplyMigrations(PgConnection& db, int up_to = 0);

// Runs migration 2's role block again (idempotent): creates the two roles when the connecting user
// may and grants them their privileges on every table; for a DBA who created the roles later.
Status GrantRoles(PgConnection& db);

// Checks that the database holds the schema this build reads (for readers that must not migrate,
// such as a reviewer's read-only role): kNotFound when it has none ("publish once first"),
// kUnsupported when it is of another version.
Status CheckPlantSchema(PgConnection& db);

// The read-only role the migrations grant SELECT on every table, and the writer role.
inline constexpr const char* kReviewerRole = "drillcal_reviewer";
inline constexpr const char* kWriterRole = "drillcal_writer";

}  // namespace drillcal::plant
