#include "core/session/migration.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/session/file_util.h"
#include "core/session/schema.h"
#include "core/session/session_types.h"
#include "core/session/session_writer.h"
#include "drillcal/version.h"

#include <filesystem>

namespace drillcal::session {
namespace {

// v1 -> v2: rename the old tables, create the v2 schema, copy every row, drop the old tables.
// What v1 did not record is filled explicitly, never guessed silently:
//   session uuid: a new one (meta 'migrated_from_version' says so); planned steps: all six;
//   result author: "unknown (schema v1)"; reasons: none; inputs: the measurements of the result's
//   step taken no later than the result; audit step: none; step markers: 'completed' at
//   step_done.at.
constexpr const char* kV1ToV2 =
    "ALTER TABLE info RENAME TO v1_info;\n"
    "ALTER TABLE measurement RENAME TO v1_measurement;\n"
    "ALTER TABLE result RENAME TO v1_result;\n"
    "ALTER TABLE audit RENAME TO v1_audit;\n"
    "ALTER TABLE step_done RENAME TO v1_step_done;\n";

constexpr const char* kV1Copy =
    "INSERT INTO session(id, uuid, created_utc, cell, workpiece, operator, software_version, "
    "device_config_json,\n"
    "                    planned_steps_json, notes)\n"
    "SELECT 1, ?1,\n"
    "  coalesce((SELECT value FROM v1_info WHERE key = 'created_utc'), ''),\n"
    "  coalesce((SELECT value FROM v1_info WHERE key = 'cell'), ''),\n"
    "  coalesce((SELECT value FROM v1_info WHERE key = 'workpiece'), ''),\n"
    "  coalesce((SELECT value FROM v1_info WHERE key = 'operator'), ''),\n"
    "  coalesce((SELECT value FROM v1_info WHERE key = 'software_version'), ''),\n"
    "  coalesce((SELECT value FROM v1_info WHERE key = 'device_config' AND json_valid(value)), "
    "'{}'),\n"
    "  ?2, coalesce((SELECT value FROM v1_info WHERE key = 'notes'), '');\n";

constexpr const char* kV1CopyRows =
    "INSERT INTO measurement(id, step, kind, captured_utc, software_version, payload_json, "
    "image_png)\n"
    "SELECT id, step, kind, taken_at, (SELECT software_version FROM session),\n"
    "  CASE WHEN json_valid(data) THEN data ELSE json_object('v1_unparsed_data', data) END, png\n"
    "FROM v1_measurement ORDER BY id;\n"
    "INSERT INTO result(id, step, method, created_utc, created_by, software_version, options_json, "
    "summary_json,\n"
    "                   verdict, reasons_json, derived_from)\n"
    "SELECT id, step, method, created_at, 'unknown (schema v1)', (SELECT software_version FROM "
    "session),\n"
    "  CASE WHEN json_valid(options) THEN options ELSE json_object('v1_unparsed_options', options) "
    "END,\n"
    "  CASE WHEN json_valid(summary) THEN summary ELSE json_object('v1_unparsed_summary', summary) "
    "END,\n"
    "  verdict, '[]', NULL FROM v1_result ORDER BY id;\n"
    "INSERT INTO result_input(result_id, measurement_id)\n"
    "SELECT r.id, m.id FROM v1_result r JOIN v1_measurement m ON m.step = r.step AND m.taken_at <= "
    "r.created_at;\n"
    "INSERT INTO step_event(step, event, at_utc, who)\n"
    "SELECT step, 'completed', at, 'unknown (schema v1)' FROM v1_step_done ORDER BY at, step;\n"
    "INSERT INTO audit(id, at_utc, who, step, what, details_json)\n"
    "SELECT id, at, who, NULL, what, '{}' FROM v1_audit ORDER BY id;\n"
    "DROP TABLE v1_info; DROP TABLE v1_measurement; DROP TABLE v1_result; DROP TABLE v1_audit;\n"
    "DROP TABLE v1_step_done;\n";

Status MigrateV1ToV2(SqliteDb& db) {
  if (auto s = db.Exec(kV1ToV2); !s.ok()) return s;
  if (auto s = db.Exec(CurrentSchemaSql()); !s.ok()) return s;
  auto st = db.Prepare(kV1Copy);
  if (!st) return st.error();
  nlohmann::json planned = nlohmann::json::array();
  for (Step s : AllSteps()) planned.push_back(StepName(s));
  st->Bind(1, NewUuid()).Bind(2, planned.dump());
  if (auto s = st->Run(); !s.ok()) return s;
  return db.Exec(kV1CopyRows);
}

}  // namespace

Status MigrateDatabase(SqliteDb& db, int from_version, const std::string& who) {
  if (from_version < kOldestSchemaVersion || from_version >= kSchemaVersion) {
    return MakeError(ErrorCode::kUnsupported,
                     Format(DRILLCAL_TEXT("no migration from session schema v%d"), from_version));
  }
  SqliteTransaction tx(db);
  if (!tx.begin_status().ok()) return tx.begin_status();
  for (int v = from_version; v < kSchemaVersion; ++v) {
    Status s = Ok{};
    if (v == 1) s = MigrateV1ToV2(db);
    if (!s.ok()) {
      return MakeError(
          s.error().code == ErrorCode::kInvalidArgument ? ErrorCode::kCorrupt : s.error().code,
          Format(DRILLCAL_TEXT("migrating session schema v%d to v%d failed (the original file is "
                               "unchanged): "),
                 v, v + 1) +
              s.error().message);
    }
  }
  auto meta = db.Prepare("INSERT OR REPLACE INTO meta(key, value) VALUES (?1, ?2)");
  if (!meta) return meta.error();
  const std::pair<std::string, std::string> rows[] = {
      {"format", "drillcal-session"},
      {"migrated_from_version", std::to_string(from_version)},
      {"migrated_utc", NowUtc()},
      {"migrated_by_version", kVersion}};
  for (const auto& [k, v] : rows) {
    meta->Reset();
    meta->Bind(1, k).Bind(2, v);
    if (auto s = meta->Run(); !s.ok()) return s;
  }
  auto audit = db.Prepare(
      "INSERT INTO audit(at_utc, who, step, what, details_json) VALUES (?1, ?2, NULL, ?3, ?4)");
  if (!audit) return audit.error();
  nlohmann::json details = {{"from_version", from_version},
                            {"to_version", kSchemaVersion},
                            {"software_version", kVersion}};
  audit->Bind(1, NowUtc())
      .Bind(2, who)
      .Bind(3, "migrated from session schema v" + std::to_string(from_version) + " to v" +
                   std::to_string(kSchemaVersion))
      .Bind(4, details.dump());
  if (auto s = audit->Run(); !s.ok()) return s;
  if (auto s = db.Exec("PRAGMA user_version = " + std::to_string(kSchemaVersion)); !s.ok())
    return s;
  return tx.Commit();
}

std::string DefaultMigratedCopyPath(const std::string& source) {
  std::filesystem::path p(source);
  std::string stem = p.stem().string();
  return (p.parent_path() / (stem + ".v" + std::to_string(kSchemaVersion) + kSessionExtension))
      .string();
}

Status MigrateSessionCopy(const std::string& source, const std::string& dest,
                          const std::string& who) {
  auto src = OpenSessionReadOnly(source);
  if (!src) return src.error();
  if (src->probe.schema_version >= kSchemaVersion) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "'" + source + "' already has the current schema");
  }
  if (auto s = CheckSqliteIntegrity(*src->db); !s.ok()) return s;
  std::error_code ec;
  if (std::filesystem::exists(dest, ec)) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        "a migrated copy '" + dest + "' already exists; open it instead (or remove it)");
  }
  const std::string tmp = dest + ".tmp";
  RemoveWithSideFiles(tmp);
  {
    auto dst = SqliteDb::Open(tmp, OpenMode::kCreate);
    if (!dst) return dst.error();
    Status s = src->db->BackupTo(**dst);
    if (s.ok()) s = ConfigureForWriting(**dst);
    if (s.ok()) s = MigrateDatabase(**dst, src->probe.schema_version, who);
    if (s.ok()) s = LeaveWal(**dst);
    if (!s.ok()) {
      dst->reset();
      RemoveWithSideFiles(tmp);
      return s;
    }
  }
  if (std::filesystem::exists(tmp + "-wal", ec)) {
    RemoveWithSideFiles(tmp);
    return MakeError(ErrorCode::kIo, "could not finish writing the migrated copy '" + dest + "'");
  }
  if (auto s = RenameNoReplace(tmp, dest); !s.ok()) {
    RemoveWithSideFiles(tmp);
    return s;
  }
  return Ok{};
}

Result<std::unique_ptr<SqliteDb>> MigratedMemoryCopy(SqliteDb& source, int from_version) {
  if (auto s = CheckSqliteIntegrity(source); !s.ok()) return s.error();
  auto mem = SqliteDb::Open("", OpenMode::kMemory);
  if (!mem) return mem.error();
  if (auto s = source.BackupTo(**mem); !s.ok()) return s.error();
  if (auto s = MigrateDatabase(**mem, from_version, "drillcal (read-only view)"); !s.ok())
    return s.error();
  return std::move(*mem);
}

}  // namespace drillcal::session
