#pragma once

#include "core/common/result.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace drillcal::session {

// How a database file is opened.
enum class OpenMode {
  kReadOnly,   // never writes the file or its -wal journal (SQLite may refresh the -shm index;
               // on a WAL-mode file without -wal/-shm it creates both: use kImmutable there)
  kImmutable,  // read-only, and SQLite assumes nobody changes the file while it is open: no locks,
               // no journal is read or created (for a WAL-mode file at rest without a -wal)
  kReadWrite,  // existing file, read and write
  kCreate,     // read/write, creating the file when missing
  kMemory,     // a private in-memory database (path ignored)
};

class SqliteStatement;

// A thin RAII owner of one SQLite connection whose failures are Error values (no exceptions).
// Not thread-safe: use one connection per thread.
class SqliteDb {
 public:
  // Opens `path` in `mode`; the error message names the file and SQLite's reason.
  static Result<std::unique_ptr<SqliteDb>> Open(const std::string& path, OpenMode mode);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  // Runs one or more statements without results.
  Status Exec(const std::string& sql);
  // Compiles one statement.
  Result<SqliteStatement> Prepare(const std::string& sql);
  // Runs a query that yields one integer (e.g. a PRAGMA); error when it yields no row.
  Result<std::int64_t> QueryInt(const std::string& sql);
  // Runs a query and returns the first column of every row as text.
  Result<std::vector<std::string>> QueryTextColumn(const std::string& sql);
  // Rowid of the last inserted row.
  std::int64_t LastInsertId() const;
  // Copies this whole database (including committed WAL content) into `dest`.
  Status BackupTo(SqliteDb& dest);
  // SQLite's extended result code of the last failure on this connection.
  int LastErrorCode() const;
  // SQLite's message of the last failure on this connection.
  std::string LastMessage() const;
  // The file this connection was opened on ("" for memory).
  const std::string& path() const { return path_; }
  // The underlying handle (for code in core/session only).
  sqlite3* handle() const { return db_; }

 private:
  SqliteDb(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_ = nullptr;
  std::string path_;
};

// One compiled statement; bind parameters are 1-based, columns 0-based.
class SqliteStatement {
 public:
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement& operator=(SqliteStatement&& other) noexcept;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;
  ~SqliteStatement();

  SqliteStatement& Bind(int index, std::int64_t value);
  SqliteStatement& Bind(int index, double value);
  SqliteStatement& Bind(int index, const std::string& value);
  SqliteStatement& BindBlob(int index, const std::vector<std::uint8_t>& bytes);  // empty binds NULL
  SqliteStatement& BindNull(int index);
  // Advances: true when a row is available, false when done, Error on failure.
  Result<bool> Step();
  // Runs a statement without result rows to completion.
  Status Run();
  // Resets for re-execution with new bindings.
  void Reset();

  bool IsNull(int col) const;
  std::int64_t Int(int col) const;
  double Double(int col) const;
  std::string Text(int col) const;
  std::vector<std::uint8_t> Blob(int col) const;
  // Size in bytes of a text or blob column without copying it.
  std::int64_t Bytes(int col) const;

 private:
  friend class SqliteDb;
  SqliteStatement(sqlite3_stmt* stmt, sqlite3* db) : stmt_(stmt), db_(db) {}
  sqlite3_stmt* stmt_ = nullptr;
  sqlite3* db_ = nullptr;
  Status bind_status_ = Ok{};
};

// Commits on Commit(), rolls back when destroyed uncommitted (BEGIN IMMEDIATE).
class SqliteTransaction {
 public:
  // Starts a write transaction; check ok() before use.
  explicit SqliteTransaction(SqliteDb& db);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  // The BEGIN result.
  const Status& begin_status() const { return begin_; }
  // Commits; after a failure the transaction is rolled back.
  Status Commit();

 private:
  SqliteDb& db_;
  Status begin_;
  bool open_ = false;
};

}  // namespace drillcal::session
