#pragma once
// A real PostgreSQL 15 server in a temporary folder for the plant library tests: initdb, then the
// postmaster on a free 127.0.0.1 port (and a socket in the folder). As root (initdb refuses root)
// both run as the "postgres" user (else "nobody"), which owns the folder. The postmaster is this
// process's child with a parent-death signal, so a test process that dies takes its server along;
// the destructor stops it and removes the folder, also when a test failed.

#include <string>

namespace drillcal::plant::test {

class PgTestServer {
 public:
  // The one server of this test program, started on first use (REQUIRE(server.ok()) first).
  static PgTestServer& Shared();
  ~PgTestServer();
  PgTestServer(const PgTestServer&) = delete;
  PgTestServer& operator=(const PgTestServer&) = delete;

  // True when initdb and the first start worked; error() says why not.
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  // Starts the postmaster (again) and waits until it accepts connections; "" or the reason.
  std::string Start();
  // Fast shutdown (SIGINT), waits for the postmaster to exit.
  void Stop();
  // SIGKILL to the postmaster and every backend: a crash mid-transaction (Start recovers).
  void KillHard();
  bool running() const { return pid_ > 0; }

  // A fresh, empty database (a new name every call) owned by the superuser; returns its URI.
  std::string NewDatabase();
  // The URI of database `db` as user `user` (trust authentication), connect_timeout 3 s.
  std::string Uri(const std::string& db, const std::string& user = "drillcal_admin") const;
  // Runs SQL as the superuser on database `db`; "" or the error.
  std::string Sql(const std::string& db, const std::string& sql) const;
  // The first column of the first row of a query as the superuser ("" when none / an error).
  std::string Query(const std::string& db, const std::string& sql) const;
  int port() const { return port_; }
  const std::string& dir() const { return dir_; }

 private:
  PgTestServer();
  std::string dir_, bin_;
  int port_ = 0;
  int pid_ = 0;
  unsigned run_as_ = 0;  // uid to run the server as (0: as this process)
  unsigned gid_ = 0;
  int databases_ = 0;
  std::string error_;
};

// A free TCP port on 127.0.0.1 (nothing listens there when this returns).
int FreePort();

}  // namespace drillcal::plant::test
