#include "core/session/sqlite_db.h"

#include <sqlite3.h>

#include <utility>

namespace drillcal::session {
namespace {

Error SqlError(sqlite3* db, const std::string& what) {
  const int code = db ? sqlite3_extended_errcode(db) : SQLITE_ERROR;
  const int primary = code & 0xff;
  ErrorCode ec = ErrorCode::kIo;
  if (primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB) ec = ErrorCode::kCorrupt;
  if (primary == SQLITE_CONSTRAINT) ec = ErrorCode::kInvalidArgument;
  if (primary == SQLITE_MISUSE || primary == SQLITE_RANGE) ec = ErrorCode::kInternal;
  const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
  return MakeError(ec, what + ": " + msg);
}

}  // namespace

Result<std::unique_ptr<SqliteDb>> SqliteDb::Open(const std::string& path, OpenMode mode) {
  int flags = SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX;
  std::string uri;
  switch (mode) {
    case OpenMode::kReadOnly:
    case OpenMode::kImmutable:
      flags |= SQLITE_OPEN_READONLY;
      break;
    case OpenMode::kReadWrite:
      flags |= SQLITE_OPEN_READWRITE;
      break;
    case OpenMode::kCreate:
      flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
      break;
    case OpenMode::kMemory:
      flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_MEMORY;
      break;
  }
  if (mode == OpenMode::kMemory) {
    uri = ":memory:";
  } else {
    // A file: URI so that '?' or '#' in a path are not read as URI syntax.
    uri = "file:";
    static const char* kHex = "0123456789ABCDEF";
    for (unsigned char ch : path) {
      if (ch == '?' || ch == '#' || ch == '%' || ch < 0x20) {
        uri += '%';
        uri += kHex[ch >> 4];
        uri += kHex[ch & 15];
      } else {
        uri += static_cast<char>(ch);
      }
    }
    if (mode == OpenMode::kReadOnly) uri += "?mode=ro";
    if (mode == OpenMode::kImmutable) uri += "?mode=ro&immutable=1";
  }
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(uri.c_str(), &db, flags, nullptr);
  if (rc != SQLITE_OK) {
    Error e = SqlError(db, "cannot open '" + path + "'");
    if (rc == SQLITE_CANTOPEN) e.code = ErrorCode::kIo;
    sqlite3_close(db);
    return e;
  }
  sqlite3_extended_result_codes(db, 1);
  sqlite3_busy_timeout(db, 2000);
  return std::unique_ptr<SqliteDb>(new SqliteDb(db, mode == OpenMode::kMemory ? "" : path));
}

SqliteDb::~SqliteDb() {
  if (db_) sqlite3_close_v2(db_);
}

Status SqliteDb::Exec(const std::string& sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    sqlite3_free(err);
    return SqlError(db_, "database statement failed");
  }
  return Ok{};
}

Result<SqliteStatement> SqliteDb::Prepare(const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &stmt, nullptr);
  if (rc != SQLITE_OK || stmt == nullptr) {
    sqlite3_finalize(stmt);
    return SqlError(db_, "cannot prepare a database statement");
  }
  return SqliteStatement(stmt, db_);
}

Result<std::int64_t> SqliteDb::QueryInt(const std::string& sql) {
  auto st = Prepare(sql);
  if (!st) return st.error();
  auto row = st->Step();
  if (!row) return row.error();
  if (!*row) return MakeError(ErrorCode::kInternal, "query returned no row: " + sql);
  return st->Int(0);
}

Result<std::vector<std::string>> SqliteDb::QueryTextColumn(const std::string& sql) {
  auto st = Prepare(sql);
  if (!st) return st.error();
  std::vector<std::string> out;
  while (true) {
    auto row = st->Step();
    if (!row) return row.error();
    if (!*row) break;
    out.push_back(st->Text(0));
  }
  return out;
}

std::int64_t SqliteDb::LastInsertId() const { return sqlite3_last_insert_rowid(db_); }

Status SqliteDb::BackupTo(SqliteDb& dest) {
  sqlite3_backup* b = sqlite3_backup_init(dest.db_, "main", db_, "main");
  if (!b) return SqlError(dest.db_, "cannot start copying '" + path_ + "'");
  const int rc = sqlite3_backup_step(b, -1);
  sqlite3_backup_finish(b);
  if (rc != SQLITE_DONE) {
    const int primary = rc & 0xff;
    return MakeError(primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB ? ErrorCode::kCorrupt
                                                                           : ErrorCode::kIo,
                     "copying '" + path_ + "' failed: " + sqlite3_errstr(rc));
  }
  return Ok{};
}

int SqliteDb::LastErrorCode() const { return sqlite3_extended_errcode(db_); }

std::string SqliteDb::LastMessage() const { return sqlite3_errmsg(db_); }

// --------------------------------------------------------------------------------------------

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : stmt_(std::exchange(other.stmt_, nullptr)),
      db_(other.db_),
      bind_status_(std::move(other.bind_status_)) {}

SqliteStatement& SqliteStatement::operator=(SqliteStatement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(stmt_);
    stmt_ = std::exchange(other.stmt_, nullptr);
    db_ = other.db_;
    bind_status_ = std::move(other.bind_status_);
  }
  return *this;
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(stmt_); }

namespace {
void NoteBind(Status& status, int rc, sqlite3* db) {
  if (rc != SQLITE_OK && status.ok()) status = SqlError(db, "cannot bind a statement parameter");
}
}  // namespace

SqliteStatement& SqliteStatement::Bind(int index, std::int64_t value) {
  NoteBind(bind_status_, sqlite3_bind_int64(stmt_, index, value), db_);
  return *this;
}

SqliteStatement& SqliteStatement::Bind(int index, double value) {
  NoteBind(bind_status_, sqlite3_bind_double(stmt_, index, value), db_);
  return *this;
}

SqliteStatement& SqliteStatement::Bind(int index, const std::string& value) {
  NoteBind(
      bind_status_,
      sqlite3_bind_text64(stmt_, index, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
      db_);
  return *this;
}

SqliteStatement& SqliteStatement::BindBlob(int index, const std::vector<std::uint8_t>& bytes) {
  if (bytes.empty()) return BindNull(index);
  NoteBind(bind_status_,
           sqlite3_bind_blob64(stmt_, index, bytes.data(), bytes.size(), SQLITE_TRANSIENT), db_);
  return *this;
}

SqliteStatement& SqliteStatement::BindNull(int index) {
  NoteBind(bind_status_, sqlite3_bind_null(stmt_, index), db_);
  return *this;
}

Result<bool> SqliteStatement::Step() {
  if (!bind_status_.ok()) return bind_status_.error();
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return SqlError(db_, "database operation failed");
}

Status SqliteStatement::Run() {
  while (true) {
    auto row = Step();
    if (!row) return row.error();
    if (!*row) return Ok{};
  }
}

void SqliteStatement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
  bind_status_ = Ok{};
}

bool SqliteStatement::IsNull(int col) const {
  return sqlite3_column_type(stmt_, col) == SQLITE_NULL;
}
std::int64_t SqliteStatement::Int(int col) const { return sqlite3_column_int64(stmt_, col); }
double SqliteStatement::Double(int col) const { return sqlite3_column_double(stmt_, col); }

std::string SqliteStatement::Text(int col) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
  const int n = sqlite3_column_bytes(stmt_, col);
  return p ? std::string(p, static_cast<std::size_t>(n)) : std::string();
}

std::vector<std::uint8_t> SqliteStatement::Blob(int col) const {
  const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, col));
  const int n = sqlite3_column_bytes(stmt_, col);
  return p ? std::vector<std::uint8_t>(p, p + n) : std::vector<std::uint8_t>();
}

std::int64_t SqliteStatement::Bytes(int col) const { return sqlite3_column_bytes(stmt_, col); }

// --------------------------------------------------------------------------------------------

SqliteTransaction::SqliteTransaction(SqliteDb& db) : db_(db), begin_(db.Exec("BEGIN IMMEDIATE")) {
  open_ = begin_.ok();
}

SqliteTransaction::~SqliteTransaction() {
  if (open_) (void)db_.Exec("ROLLBACK");
}

Status SqliteTransaction::Commit() {
  if (!open_)
    return begin_.ok() ? MakeError(ErrorCode::kInternal, "transaction already finished")
                       : begin_.error();
  Status s = db_.Exec("COMMIT");
  if (!s.ok()) {
    (void)db_.Exec("ROLLBACK");
  }
  open_ = false;
  return s;
}

}  // namespace drillcal::session
