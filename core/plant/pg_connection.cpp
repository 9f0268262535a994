#include "core/plant/pg_connection.h"

#include <libpq-fe.h>

#include <cstring>
#include <string>
#include <utility>

namespace drillcal::plant {
namespace {

// libpq's messages end with a newline and may hold several lines: one line for people.
std::string OneLine(const char* msg) {
  std::string in = msg ? msg : "";
  while (!in.empty() && (in.back() == '\n' || in.back() == ' ')) in.pop_back();
  std::string s;
  for (char ch : in) {
    if (ch == '\n') {
      s += "; ";
    } else {
      s += ch == '\t' ? ' ' : ch;
    }
  }
  return s.empty() ? "no reason given" : s;
}

// `uri` with the password of "scheme://user:password@..." replaced by "***", for messages.
std::string Redacted(const std::string& uri) {
  const auto scheme = uri.find("://");
  if (scheme == std::string::npos) return uri;
  const auto at = uri.find('@', scheme + 3);
  const auto colon = uri.find(':', scheme + 3);
  if (at == std::string::npos || colon == std::string::npos || colon > at) return uri;
  return uri.substr(0, colon + 1) + "***" + uri.substr(at);
}

}  // namespace

Result<ServerAddress> ParseServerAddress(const std::string& uri) {
  if (uri.empty()) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "no database URI given (e.g. postgresql://drillcal@db.plant/drillcal)");
  }
  char* err = nullptr;
  PQconninfoOption* opts = PQconninfoParse(uri.c_str(), &err);
  if (!opts) {
    std::string why = OneLine(err);
    if (err) PQfreemem(err);
    // libpq quotes the URI: never show its password.
    for (auto pos = why.find(uri); !uri.empty() && pos != std::string::npos;
         pos = why.find(uri, pos + 1)) {
      why.replace(pos, uri.size(), Redacted(uri));
    }
    return MakeError(ErrorCode::kInvalidArgument, "bad database URI: " + why);
  }
  ServerAddress a;
  for (PQconninfoOption* o = opts; o->keyword; ++o) {
    if (!o->val || !*o->val) continue;
    const std::string key = o->keyword;
    if (key == "host" || (key == "hostaddr" && a.host == "localhost")) a.host = o->val;
    if (key == "port") a.port = o->val;
    if (key == "dbname") a.dbname = o->val;
    if (key == "user") a.user = o->val;
  }
  PQconninfoFree(opts);
  return a;
}

PgRows::PgRows(pg_result* r) : r_(r) {}
PgRows::PgRows(PgRows&& o) noexcept : r_(std::exchange(o.r_, nullptr)) {}
PgRows& PgRows::operator=(PgRows&& o) noexcept {
  if (this != &o) {
    if (r_) PQclear(r_);
    r_ = std::exchange(o.r_, nullptr);
  }
  return *this;
}
PgRows::~PgRows() {
  if (r_) PQclear(r_);
}
int PgRows::rows() const { return r_ ? PQntuples(r_) : 0; }
int PgRows::columns() const { return r_ ? PQnfields(r_) : 0; }
std::string PgRows::Text(int r, int c) const {
  if (!r_ || r < 0 || r >= rows() || c < 0 || c >= columns() || PQgetisnull(r_, r, c)) return "";
  return std::string(PQgetvalue(r_, r, c), static_cast<size_t>(PQgetlength(r_, r, c)));
}
bool PgRows::IsNull(int r, int c) const { return !r_ || PQgetisnull(r_, r, c); }
long PgRows::Affected() const {
  const char* n = r_ ? PQcmdTuples(r_) : "";
  return (n && *n) ? std::stol(n) : 0;
}

Result<std::unique_ptr<PgConnection>> PgConnection::Connect(const std::string& uri) {
  auto address = ParseServerAddress(uri);
  if (!address) return address.error();
  // Keywords before "dbname" are defaults: what the URI itself says overrides them.
  const std::string timeout = std::to_string(kDefaultConnectTimeoutS);
  const char* keys[] = {"connect_timeout",
                        "application_name",
                        "keepalives",
                        "keepalives_idle",
                        "keepalives_interval",
                        "keepalives_count",
                        "tcp_user_timeout",
                        "dbname",
                        nullptr};
  const char* values[] = {timeout.c_str(), "drillcal",  "1",    "10", "5", "3",
                          "30000",         uri.c_str(), nullptr};
  pg_conn* c = PQconnectdbParams(keys, values, /*expand_dbname=*/1);
  if (!c) return MakeError(ErrorCode::kInternal, "out of memory connecting to the database");
  if (PQstatus(c) != CONNECTION_OK) {
    const std::string why = OneLine(PQerrorMessage(c));
    PQfinish(c);
    // Refused logins (password, missing role or database) are not worth retrying.
    const bool refused = why.find("authentication failed") != std::string::npos ||
                         why.find("does not exist") != std::string::npos ||
                         why.find("no pg_hba.conf entry") != std::string::npos ||
                         why.find("password") != std::string::npos;
    if (refused) {
      return MakeError(ErrorCode::kRefused,
                       "server " + address->Label() + " refused the login: " + why);
    }
    return MakeError(ErrorCode::kTimeout, "server " + address->Label() + " unreachable: " + why);
  }
  // Quiet NOTICEs (CREATE ... IF NOT EXISTS) instead of libpq's default print to stderr.
  PQsetNoticeProcessor(
      c, [](void*, const char*) {}, nullptr);
  std::unique_ptr<PgConnection> conn(new PgConnection(c, *address));
  // A server that is up but stuck (a lock held by a publisher whose PC vanished) is an error
  // after a while, not a hang: the server ends such waits and abandoned transactions itself.
  if (auto s = conn->Run("SET lock_timeout = '30s'; SET statement_timeout = '300s'; "
                         "SET idle_in_transaction_session_timeout = '60s'");
      !s) {
    return s.error();
  }
  return conn;
}

PgConnection::~PgConnection() {
  if (c_) PQfinish(c_);
}

bool PgConnection::ok() const { return c_ && PQstatus(c_) == CONNECTION_OK; }

int PgConnection::BackendPid() const { return c_ ? PQbackendPID(c_) : 0; }

Error PgConnection::ErrorOf(const std::string& what, pg_result* r) const {
  const std::string why = OneLine(r ? PQresultErrorMessage(r) : PQerrorMessage(c_));
  if (!ok()) {
    return MakeError(ErrorCode::kTimeout,
                     "server " + address_.Label() + " connection lost during " + what + ": " + why);
  }
  const char* state = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
  // 42501 insufficient_privilege: a reviewer's read-only role tried to write.
  if (state && std::strcmp(state, "42501") == 0) {
    return MakeError(ErrorCode::kRefused, "server " + address_.Label() + " refused " + what +
                                              " (no privilege for role '" + address_.user +
                                              "'): " + why);
  }
  return MakeError(ErrorCode::kDevice,
                   "server " + address_.Label() + " failed " + what + ": " + why);
}

Result<PgRows> PgConnection::Exec(const std::string& sql, const std::vector<PgParam>& params) {
  std::vector<const char*> values;
  values.reserve(params.size());
  for (const auto& p : params) values.push_back(p ? p->c_str() : nullptr);
  pg_result* r = PQexecParams(c_, sql.c_str(), static_cast<int>(params.size()), nullptr,
                              values.empty() ? nullptr : values.data(), nullptr, nullptr, 0);
  const ExecStatusType st = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK) {
    // The first words of the statement say which one failed.
    std::string what = sql.substr(0, sql.find_first_of("(\n"));
    while (!what.empty() && what.back() == ' ') what.pop_back();
    Error e = ErrorOf("'" + what + "'", r);
    if (r) PQclear(r);
    return e;
  }
  return PgRows(r);
}

Status PgConnection::Run(const std::string& sql) {
  pg_result* r = PQexec(c_, sql.c_str());
  const ExecStatusType st = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK) {
    std::string what = sql.substr(0, sql.find_first_of("(\n;"));
    Error e = ErrorOf("'" + what + "'", r);
    if (r) PQclear(r);
    return e;
  }
  PQclear(r);
  return Ok{};
}

bool IsUnreachable(const Error& e) { return e.code == ErrorCode::kTimeout; }

}  // namespace drillcal::plant
