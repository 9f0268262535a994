#include "core/session/schema.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/session/file_util.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace drillcal::session {
namespace {

// Steps as SQL CHECK lists; must match StepName().
#define DRILLCAL_STEP_LIST                                                               \
  "('position_calibration','direction_calibration','laser_calibration','laser_zeroing'," \
  "'base_detection','export')"

#define DRILLCAL_APPEND_ONLY(table)                            \
  "CREATE TRIGGER " table "_no_update BEFORE UPDATE ON " table \
  " BEGIN SELECT RAISE(ABORT, '" table                         \
  " rows are append-only'); END;\n"                            \
  "CREATE TRIGGER " table "_no_delete BEFORE DELETE ON " table \
  " BEGIN SELECT RAISE(ABORT, '" table " rows are append-only'); END;\n"

constexpr const char* kSchemaV2 =
    "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID;\n"
    "CREATE TABLE session(\n"
    "  id INTEGER PRIMARY KEY CHECK (id = 1),\n"
    "  uuid TEXT NOT NULL,\n"
    "  created_utc TEXT NOT NULL,\n"
    "  cell TEXT NOT NULL,\n"
    "  workpiece TEXT NOT NULL,\n"
    "  operator TEXT NOT NULL,\n"
    "  software_version TEXT NOT NULL,\n"
    "  device_config_json TEXT NOT NULL CHECK (json_valid(device_config_json)),\n"
    "  planned_steps_json TEXT NOT NULL CHECK (json_valid(planned_steps_json)),\n"
    "  notes TEXT NOT NULL DEFAULT '');\n"
    "CREATE TABLE measurement(\n"
    "  id INTEGER PRIMARY KEY AUTOINCREMENT,\n"
    "  step TEXT NOT NULL CHECK (step IN " DRILLCAL_STEP_LIST
    "),\n"
    "  kind TEXT NOT NULL CHECK (length(kind) > 0),\n"
    "  captured_utc TEXT NOT NULL,\n"
    "  software_version TEXT NOT NULL,\n"
    "  payload_json TEXT NOT NULL CHECK (json_valid(payload_json)),\n"
    "  image_png BLOB CHECK (image_png IS NULL OR substr(image_png, 1, 8) = "
    "x'89504E470D0A1A0A'));\n"
    "CREATE INDEX measurement_by_step ON measurement(step, id);\n"
    "CREATE TABLE result(\n"
    "  id INTEGER PRIMARY KEY AUTOINCREMENT,\n"
    "  step TEXT NOT NULL CHECK (step IN " DRILLCAL_STEP_LIST
    "),\n"
    "  method TEXT NOT NULL,\n"
    "  created_utc TEXT NOT NULL,\n"
    "  created_by TEXT NOT NULL,\n"
    "  software_version TEXT NOT NULL,\n"
    "  options_json TEXT NOT NULL CHECK (json_valid(options_json)),\n"
    "  summary_json TEXT NOT NULL CHECK (json_valid(summary_json)),\n"
    "  verdict TEXT NOT NULL CHECK (verdict IN ('green', 'amber', 'red')),\n"
    "  reasons_json TEXT NOT NULL CHECK (json_valid(reasons_json)),\n"
    "  derived_from INTEGER REFERENCES result(id));\n"
    "CREATE INDEX result_by_step ON result(step, id);\n"
    "CREATE TABLE result_input(\n"
    "  result_id INTEGER NOT NULL REFERENCES result(id),\n"
    "  measurement_id INTEGER NOT NULL REFERENCES measurement(id),\n"
    "  PRIMARY KEY (result_id, measurement_id)) WITHOUT ROWID;\n"
    "CREATE TABLE step_event(\n"
    "  id INTEGER PRIMARY KEY AUTOINCREMENT,\n"
    "  step TEXT NOT NULL CHECK (step IN " DRILLCAL_STEP_LIST
    "),\n"
    "  event TEXT NOT NULL CHECK (event IN ('started', 'completed')),\n"
    "  at_utc TEXT NOT NULL,\n"
    "  who TEXT NOT NULL);\n"
    "CREATE TABLE audit(\n"
    "  id INTEGER PRIMARY KEY AUTOINCREMENT,\n"
    "  at_utc TEXT NOT NULL,\n"
    "  who TEXT NOT NULL,\n"
    "  step TEXT CHECK (step IS NULL OR step IN " DRILLCAL_STEP_LIST
    "),\n"
    "  what TEXT NOT NULL CHECK (length(what) > 0),\n"
    "  details_json TEXT NOT NULL CHECK (json_valid(details_json)));\n" DRILLCAL_APPEND_ONLY(
        "session") DRILLCAL_APPEND_ONLY("measurement") DRILLCAL_APPEND_ONLY("result")
        DRILLCAL_APPEND_ONLY("result_input") DRILLCAL_APPEND_ONLY("step_event")
            DRILLCAL_APPEND_ONLY("audit");

// Schema v1 as drillcal 0.0.x wrote it: key/value info, no uuid, no planned steps, a table of
// completed steps, audit without step or details, results without reasons, inputs or author.
constexpr const char* kSchemaV1 =
    "CREATE TABLE info(key TEXT PRIMARY KEY, value TEXT NOT NULL);\n"
    "CREATE TABLE measurement(id INTEGER PRIMARY KEY, step TEXT NOT NULL, kind TEXT NOT NULL,\n"
    "  taken_at TEXT NOT NULL, data TEXT NOT NULL, png BLOB);\n"
    "CREATE TABLE result(id INTEGER PRIMARY KEY, step TEXT NOT NULL, method TEXT NOT NULL,\n"
    "  options TEXT NOT NULL, summary TEXT NOT NULL, verdict TEXT NOT NULL, created_at TEXT NOT "
    "NULL);\n"
    "CREATE TABLE audit(id INTEGER PRIMARY KEY, at TEXT NOT NULL, who TEXT NOT NULL, what TEXT NOT "
    "NULL);\n"
    "CREATE TABLE step_done(step TEXT PRIMARY KEY, at TEXT NOT NULL);\n";

constexpr std::array<const char*, 8> kRequired = {
    "meta", "session", "measurement", "result", "result_input", "step_event", "audit", nullptr};

std::uint32_t BigEndian32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         p[3];
}

}  // namespace

const char* CurrentSchemaSql() { return kSchemaV2; }
const char* SchemaV1Sql() { return kSchemaV1; }
const char* const* RequiredTables() { return kRequired.data(); }

namespace {

// Copies the file and its journals into a private folder, lets SQLite recover them there (roll back
// a hot journal, rebuild the WAL index) and returns an in-memory copy; the original is not touched.
Result<std::unique_ptr<SqliteDb>> RecoveredMemoryCopy(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::temp_directory_path(ec) / ("drillcal-ro-" + NewUuid());
  if (ec || !fs::create_directory(dir, ec)) {
    return MakeError(
        ErrorCode::kIo,
        Format(DRILLCAL_TEXT("cannot create a temporary folder to read '%s' without changing it"),
               path.c_str()));
  }
  struct Cleanup {
    fs::path d;
    ~Cleanup() {
      std::error_code e;
      fs::remove_all(d, e);
    }
  } cleanup{dir};
  const std::string copy = (dir / "session.drillcal").string();
  for (const char* suffix : {"", "-wal", "-journal"}) {
    if (!fs::exists(path + suffix, ec)) continue;
    fs::copy_file(path + suffix, copy + suffix, ec);
    if (ec)
      return MakeError(ErrorCode::kIo, "cannot copy '" + path + suffix + "': " + ec.message());
  }
  auto db = SqliteDb::Open(copy, OpenMode::kReadWrite);
  if (!db) return db.error();
  auto mem = SqliteDb::Open("", OpenMode::kMemory);
  if (!mem) return mem.error();
  if (auto s = (*db)->BackupTo(**mem); !s.ok()) return s.error();
  return std::move(*mem);
}

// True when the database header says WAL journaling (file format bytes 18 and 19 are 2): such a
// file needs a -wal and a -shm next to it to be read in place, and SQLite creates both when they
// are missing (and, read-only, cannot remove them afterwards).
bool WalModeHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 20> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  return in.gcount() == static_cast<std::streamsize>(header.size()) && header[18] == 2 &&
         header[19] == 2;
}

}  // namespace

Result<ReadOnlySession> OpenSessionReadOnly(const std::string& path) {
  ReadOnlySession out;
  auto probe = ProbeHeader(path);
  if (!probe) return probe.error();
  out.probe = *probe;
  std::error_code ec;
  const bool hot_journal = std::filesystem::exists(path + "-journal", ec) &&
                           std::filesystem::file_size(path + "-journal", ec) > 0;
  const bool has_wal = std::filesystem::exists(path + "-wal", ec);
  const bool has_shm = std::filesystem::exists(path + "-shm", ec);
  // Reading must leave the folder as it was: no file created, none removed.
  // - a -wal without its -shm index: SQLite would create the -shm, so read a private copy;
  // - no -wal but WAL journaling in the header (a writer left WAL mode without switching back, or
  //   the file was copied without its journals): the file holds everything, read it immutable;
  // - otherwise read in place (a rollback-journal file, or a -wal with its -shm).
  const bool copy_needed = hot_journal || (has_wal && !has_shm);
  const OpenMode mode =
      !has_wal && WalModeHeader(path) ? OpenMode::kImmutable : OpenMode::kReadOnly;
  Result<std::int64_t> app_id = MakeError(ErrorCode::kInternal, "not read");
  if (!copy_needed) {
    auto db = SqliteDb::Open(path, mode);
    if (!db) return db.error();
    app_id = (*db)->QueryInt("PRAGMA application_id");
    // SQLITE_READONLY: reading in place would need a write (WAL recovery without a writable -shm).
    if (app_id.ok() || ((*db)->LastErrorCode() & 0xff) != 8) out.db = std::move(*db);
  }
  if (!out.db) {
    auto mem = RecoveredMemoryCopy(path);
    if (!mem) return mem.error();
    out.db = std::move(*mem);
    out.probe.recovered_copy = true;
    app_id = out.db->QueryInt("PRAGMA application_id");
  }
  if (!app_id) {
    Error e = app_id.error();
    e.message = "'" + path + "' is damaged or not a database: " + e.message;
    if (e.code != ErrorCode::kIo) e.code = ErrorCode::kCorrupt;
    return e;
  }
  auto version = out.db->QueryInt("PRAGMA user_version");
  if (!version) return version.error();
  if (static_cast<std::int32_t>(*app_id) != kApplicationId) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "0x%08X", static_cast<unsigned>(*app_id));
    return MakeError(ErrorCode::kParse,
                     Format(DRILLCAL_TEXT("'%s' is an SQLite database but not a drillcal session "
                                          "(application id %s)"),
                            path.c_str(), buf));
  }
  out.probe.schema_version = static_cast<int>(*version);
  if (out.probe.schema_version > kSchemaVersion) {
    return MakeError(
        ErrorCode::kUnsupported,
        Format(DRILLCAL_TEXT("'%s' was written by a newer drillcal (session schema "
                             "v%d); this build reads schema v%d to v%d. Open it with "
                             "a newer drillcal; the file was not changed"),
               path.c_str(), out.probe.schema_version, kOldestSchemaVersion, kSchemaVersion));
  }
  if (out.probe.schema_version < kOldestSchemaVersion) {
    return MakeError(ErrorCode::kCorrupt,
                     Format(DRILLCAL_TEXT("'%s' has the drillcal application id but no schema "
                                          "version (%d): damaged"),
                            path.c_str(), out.probe.schema_version));
  }
  return out;
}

Result<FileProbe> ProbeSessionFile(const std::string& path) {
  auto ro = OpenSessionReadOnly(path);
  if (!ro) return ro.error();
  return ro->probe;
}

Result<FileProbe> ProbeHeader(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status))
    return MakeError(ErrorCode::kIo, Format(DRILLCAL_TEXT("no such file: '%s'"), path.c_str()));
  if (!fs::is_regular_file(status))
    return MakeError(ErrorCode::kIo,
                     Format(DRILLCAL_TEXT("'%s' is not a regular file"), path.c_str()));
  FileProbe probe;
  probe.size_bytes = static_cast<std::int64_t>(fs::file_size(path, ec));
  if (ec)
    return MakeError(
        ErrorCode::kIo,
        Format(DRILLCAL_TEXT("cannot read the size of '%s': "), path.c_str()) + ec.message());
  probe.has_wal = fs::exists(path + "-wal", ec);
  const bool has_journal = fs::exists(path + "-journal", ec);
  if (probe.size_bytes == 0) {
    return MakeError(ErrorCode::kParse,
                     Format(DRILLCAL_TEXT("'%s' is empty: not a drillcal session (or its creation "
                                          "was interrupted before anything was stored)"),
                            path.c_str()));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return MakeError(ErrorCode::kIo,
                     Format(DRILLCAL_TEXT("cannot open '%s' for reading"), path.c_str()));
  std::array<unsigned char, 100> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  const auto got = in.gcount();
  static const char kMagic[] = "SQLite format 3";
  const bool magic =
      got >= 16 && std::equal(kMagic, kMagic + 16, reinterpret_cast<const char*>(header.data()));
  if (!magic) {
    return MakeError(
        ErrorCode::kParse,
        Format(DRILLCAL_TEXT("'%s' is not a drillcal session (it is not an SQLite database file)"),
               path.c_str()));
  }
  if (got < 100) {
    return MakeError(ErrorCode::kCorrupt,
                     Format(DRILLCAL_TEXT("'%s' is truncated: %lld bytes, shorter than the "
                                          "100-byte database header"),
                            path.c_str(), static_cast<long long>(got)));
  }
  std::uint32_t page_size = (std::uint32_t(header[16]) << 8) | header[17];
  if (page_size == 1) page_size = 65536;
  if (page_size < 512 || (page_size & (page_size - 1)) != 0) {
    return MakeError(
        ErrorCode::kCorrupt,
        Format(DRILLCAL_TEXT("'%s' is damaged: invalid page size in the header"), path.c_str()));
  }
  const std::uint32_t header_pages = BigEndian32(&header[28]);
  const bool size_valid = BigEndian32(&header[24]) == BigEndian32(&header[92]) && header_pages > 0;
  // With a journal present the main file may legitimately disagree with its header (a checkpoint
  // or transaction interrupted half way); SQLite completes it from the journal, so only judge a
  // file without one.
  if (!probe.has_wal && !has_journal &&
      (probe.size_bytes % page_size != 0 ||
       (size_valid && probe.size_bytes < std::int64_t(header_pages) * page_size))) {
    return MakeError(
        ErrorCode::kCorrupt,
        Format(DRILLCAL_TEXT("'%s' is truncated or damaged: %lld bytes, but its header "
                             "describes %u pages of %u bytes; restore it from a "
                             "backup"),
               path.c_str(), static_cast<long long>(probe.size_bytes),
               static_cast<unsigned>(header_pages), static_cast<unsigned>(page_size)));
  }
  return probe;
}

Status CheckSqliteIntegrity(SqliteDb& db) {
  auto lines = db.QueryTextColumn("PRAGMA integrity_check(5)");
  if (!lines) {
    return MakeError(
        ErrorCode::kCorrupt,
        Format(DRILLCAL_TEXT("'%s' is damaged: "), db.path().c_str()) + lines.error().message);
  }
  if (lines->size() == 1 && (*lines)[0] == "ok") return Ok{};
  // SQLite's own lines stay as it writes them.
  std::string lines_text;
  for (const auto& l : *lines) lines_text += " " + l + ";";
  const std::string msg =
      Format(DRILLCAL_TEXT("'%s' is damaged (integrity check:%s) restore it from a backup"),
             db.path().c_str(), lines_text.c_str());
  return MakeError(ErrorCode::kCorrupt, msg);
}

Status ConfigureForWriting(SqliteDb& db) {
  // WAL: a commit appends to the -wal journal, readers never block the writer; synchronous=FULL
  // syncs the journal at every commit, so a committed measurement survives a power cut.
  auto mode = db.QueryTextColumn("PRAGMA journal_mode=WAL");
  if (!mode) return mode.error();
  if (mode->empty() || (*mode)[0] != "wal") {
    return MakeError(ErrorCode::kIo,
                     Format(DRILLCAL_TEXT("cannot switch '%s' to WAL journaling (file system "
                                          "without shared memory support?)"),
                            db.path().c_str()));
  }
  return db.Exec("PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON;");
}

}  // namespace drillcal::session
