#pragma once
// A thin RAII owner of one PostgreSQL connection (libpq) whose failures are Error values: the plant
// library's only contact with the server (docs/PLANT_LIBRARY.md). Every connection is made with a
// short connect_timeout and TCP keepalives, so an unreachable server is a message, never a hang.

#include "core/common/result.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

struct pg_conn;
struct pg_result;

namespace drillcal::plant {

// Seconds a connection attempt may take when the URI does not say (libpq's connect_timeout).
inline constexpr int kDefaultConnectTimeoutS = 5;

// Where a URI points, for messages: "db.plant:5432/drillcal" (never the password).
struct ServerAddress {
  std::string host = "localhost";  // host name, address or socket folder
  std::string port = "5432";
  std::string dbname;
  std::string user;
  // "host:port".
  std::string Label() const { return host + ":" + port; }
};

// Parses a libpq connection URI or key=value string; kInvalidArgument "bad database URI ...".
Result<ServerAddress> ParseServerAddress(const std::string& uri);

// One query's rows (text format); moves only.
class PgRows {
 public:
  explicit PgRows(pg_result* r);
  PgRows(PgRows&& o) noexcept;
  PgRows& operator=(PgRows&& o) noexcept;
  PgRows(const PgRows&) = delete;
  PgRows& operator=(const PgRows&) = delete;
  ~PgRows();

  int rows() const;
  int columns() const;
  // The text of row r, column c ("" when NULL).
  std::string Text(int r, int c) const;
  bool IsNull(int r, int c) const;
  // Rows affected by an INSERT/UPDATE/DELETE.
  long Affected() const;

 private:
  pg_result* r_ = nullptr;
};

// A statement parameter: text, or SQL NULL.
using PgParam = std::optional<std::string>;

class PgConnection {
 public:
  // Connects to `uri` (see ParseServerAddress); a server that does not answer within the
  // connect_timeout (the URI's, else kDefaultConnectTimeoutS) or refuses is ErrorCode::kTimeout
  // "server H:P unreachable: <libpq's reason>"; a bad URI is kInvalidArgument; a refused login
  // (password, role, database) is kRefused.
  static Result<std::unique_ptr<PgConnection>> Connect(const std::string& uri);
  ~PgConnection();
  PgConnection(const PgConnection&) = delete;
  PgConnection& operator=(const PgConnection&) = delete;

  // Runs one statement with $1.. parameters; an error names the server and the server's message
  // (a lost connection is kTimeout "server H:P connection lost: ...").
  Result<PgRows> Exec(const std::string& sql, const std::vector<PgParam>& params = {});
  // Runs one or more statements without parameters or results.
  Status Run(const std::string& sql);
  // True while the connection is usable.
  bool ok() const;
  // Process id of the server backend serving this connection (tests kill it).
  int BackendPid() const;
  const ServerAddress& address() const { return address_; }

 private:
  PgConnection(pg_conn* c, ServerAddress a) : c_(c), address_(std::move(a)) {}
  Error ErrorOf(const std::string& what, pg_result* r) const;
  pg_conn* c_ = nullptr;
  ServerAddress address_;
};

// True for the errors that mean "the server could not be reached or the connection was lost":
// what the publish queue retries.
bool IsUnreachable(const Error& e);

}  // namespace drillcal::plant
