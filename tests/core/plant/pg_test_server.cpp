#include "tests/core/plant/pg_test_server.h"

#include "core/plant/pg_connection.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <grp.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace drillcal::plant::test {
namespace {

namespace fs = std::filesystem;
using std::chrono::steady_clock;

// Forks `argv` with stdout/stderr appended to `log`, as `uid`/`gid` when uid != 0. With
// `die_with_parent` it gets SIGKILL when this process (the forking thread) ends.
pid_t Spawn(const std::vector<std::string>& argv, unsigned uid, unsigned gid,
            const std::string& log, bool die_with_parent) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd >= 0) {
    dup2(fd, 1);
    dup2(fd, 2);
  }
  const int null = open("/dev/null", O_RDONLY);
  if (null >= 0) dup2(null, 0);
  if (uid != 0) {
    if (setgroups(0, nullptr) != 0 || setgid(gid) != 0 || setuid(uid) != 0) _exit(126);
  }
  if (die_with_parent) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // after setuid: a credential change clears it
    if (getppid() != parent) _exit(125);
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  execv(args[0], args.data());
  _exit(127);
}

std::string Tail(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  std::string s = ss.str();
  return s.size() > 2000 ? s.substr(s.size() - 2000) : s;
}

// The processes whose parent is `pid` (the postmaster's backends and helpers).
std::vector<pid_t> ChildrenOf(pid_t pid) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    int ppid = 0;
    rest >> state >> ppid;
    if (ppid == pid) out.push_back(static_cast<pid_t>(std::stoi(name)));
  }
  return out;
}

// True while `pid` exists and is not a zombie.
bool Alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() && line[close + 2] != 'Z';
}

}  // namespace

int FreePort() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  int port = 0;
  if (bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port = ntohs(a.sin_port);
  }
  close(s);
  return port;
}

PgTestServer& PgTestServer::Shared() {
  static PgTestServer server;
  return server;
}

PgTestServer::PgTestServer() {
  const char* env = std::getenv("DRILLCAL_PG_BINDIR");
  bin_ = env ? env : "/usr/lib/postgresql/15/bin";
  if (access((bin_ + "/initdb").c_str(), X_OK) != 0) {
    error_ = bin_ + "/initdb not found (install postgresql-15, scripts/bootstrap.sh)";
    return;
  }
  char templ[] = "/tmp/drillcal_pg_XXXXXX";
  if (!mkdtemp(templ)) {
    error_ = "cannot create a temporary folder";
    return;
  }
  dir_ = templ;
  if (geteuid() == 0) {
    const passwd* pw = getpwnam("postgres");
    if (!pw) pw = getpwnam("nobody");
    if (!pw) {
      error_ = "running as root and neither user postgres nor nobody exists";
      return;
    }
    run_as_ = pw->pw_uid;
    gid_ = pw->pw_gid;
    if (chown(dir_.c_str(), run_as_, gid_) != 0) {
      error_ = "cannot hand " + dir_ + " to uid " + std::to_string(run_as_);
      return;
    }
  }
  const std::string log = dir_ + "/initdb.log";
  const pid_t pid =
      Spawn({bin_ + "/initdb", "-D", dir_ + "/data", "-A", "trust", "-U", "drillcal_admin", "-E",
             "UTF8", "--no-locale", "-N", "--no-instructions"},
            run_as_, gid_, log, true);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error_ = "initdb failed: " + Tail(log);
    return;
  }
  port_ = FreePort();
  error_ = Start();
}

PgTestServer::~PgTestServer() {
  Stop();
  std::error_code ec;
  if (!dir_.empty()) fs::remove_all(dir_, ec);
}

std::string PgTestServer::Start() {
  if (pid_ > 0) return "";
  const std::string log = dir_ + "/server.log";
  pid_ = Spawn({bin_ + "/postgres", "-D", dir_ + "/data", "-p", std::to_string(port_), "-k", dir_,
                "-c", "listen_addresses=127.0.0.1", "-c", "fsync=off", "-c", "shared_buffers=16MB",
                "-c", "max_connections=40"},
               run_as_, gid_, log, true);
  const std::string ping = "host=127.0.0.1 port=" + std::to_string(port_) +
                           " user=drillcal_admin dbname=postgres connect_timeout=2";
  const auto deadline = steady_clock::now() + std::chrono::seconds(60);
  while (steady_clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = 0;
      return "the postmaster exited at start: " + Tail(log);
    }
    if (auto c = PgConnection::Connect(ping); c.ok()) return "";
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return "the postmaster did not accept connections within 60 s: " + Tail(log);
}

void PgTestServer::Stop() {
  if (pid_ <= 0) return;
  kill(pid_, SIGINT);  // fast shutdown: open transactions are rolled back
  const auto deadline = steady_clock::now() + std::chrono::seconds(30);
  int status = 0;
  while (waitpid(pid_, &status, WNOHANG) == 0) {
    if (steady_clock::now() > deadline) {
      KillHard();
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  pid_ = 0;
}

void PgTestServer::KillHard() {
  if (pid_ <= 0) return;
  const std::vector<pid_t> children = ChildrenOf(pid_);
  kill(pid_, SIGKILL);
  for (pid_t c : children) kill(c, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = 0;
  const auto deadline = steady_clock::now() + std::chrono::seconds(10);
  for (pid_t c : children) {
    while (Alive(c) && steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
}

std::string PgTestServer::Uri(const std::string& db, const std::string& user) const {
  return "postgresql://" + user + "@127.0.0.1:" + std::to_string(port_) + "/" + db +
         "?connect_timeout=3";
}

std::string PgTestServer::NewDatabase() {
  const std::string name = "plant_" + std::to_string(getpid()) + "_" + std::to_string(++databases_);
  const std::string e = Sql("postgres", "CREATE DATABASE " + name);
  return e.empty() ? name : "";
}

std::string PgTestServer::Sql(const std::string& db, const std::string& sql) const {
  auto c = PgConnection::Connect(Uri(db));
  if (!c) return c.error().message;
  auto s = (*c)->Run(sql);
  return s ? "" : s.error().message;
}

std::string PgTestServer::Query(const std::string& db, const std::string& sql) const {
  auto c = PgConnection::Connect(Uri(db));
  if (!c) return "";
  auto r = (*c)->Exec(sql);
  if (!r || r->rows() == 0) return "";
  return r->Text(0, 0);
}

}  // namespace drillcal::plant::test
