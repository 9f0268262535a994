#include "core/session/writer_lock.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/session/session_types.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

namespace drillcal::session {
namespace {

std::string ProgramName() {
  std::ifstream comm("/proc/self/comm");
  std::string name;
  std::getline(comm, name);
  return name.empty() ? std::string("a program") : name;
}

std::string HostName() {
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) return "this computer";
  return host;
}

// What the lock file says about its holder (one line), or "" when it says nothing.
std::string HolderOf(int fd) {
  char text[512] = {};
  const ssize_t n = pread(fd, text, sizeof(text) - 1, 0);
  if (n <= 0) return "";
  std::string s(text, static_cast<std::size_t>(n));
  if (const auto nl = s.find('\n'); nl != std::string::npos) s.resize(nl);
  return s;
}

}  // namespace

std::string WriterLock::LockPathOf(const std::string& session_path) {
  return session_path + ".lock";
}

Result<WriterLock> WriterLock::Acquire(const std::string& session_path) {
  const std::string lock_path = LockPathOf(session_path);
  // The holder removes the file when it finishes: a lock taken on a file that was removed (or
  // replaced) meanwhile guards nothing, so it is taken again on the file the path names now.
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      return MakeError(ErrorCode::kIo,
                       Format(DRILLCAL_TEXT("cannot write session '%s': its lock file '%s' cannot "
                                            "be created ("),
                              session_path.c_str(), lock_path.c_str()) +
                           std::strerror(errno) + ")");
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string holder = HolderOf(fd);
      ::close(fd);
      if (err != EWOULDBLOCK) {
        return MakeError(
            ErrorCode::kIo,
            Format(DRILLCAL_TEXT("cannot lock session '%s' for writing ("), session_path.c_str()) +
                std::strerror(err) + ")");
      }
      return MakeError(
          ErrorCode::kRefused,
          (holder.empty()
               ? Format(DRILLCAL_TEXT("session '%s' is open for writing in another program"),
                        session_path.c_str())
               : Format(DRILLCAL_TEXT("session '%s' is open for writing by %s"),
                        session_path.c_str(), holder.c_str())) +
              "; " + DRILLCAL_TEXT("close it there first (it was not changed)"));
    }
    struct stat held {};
    struct stat named {};
    if (::fstat(fd, &held) != 0 || ::stat(lock_path.c_str(), &named) != 0 ||
        held.st_ino != named.st_ino || held.st_dev != named.st_dev) {
      ::close(fd);
      continue;
    }
    const std::string holder = ProgramName() + " (process " + std::to_string(::getpid()) + " on " +
                               HostName() + ", since " + NowUtc() + ")\n";
    if (::ftruncate(fd, 0) == 0) (void)!::pwrite(fd, holder.data(), holder.size(), 0);
    WriterLock lock;
    lock.fd_ = fd;
    lock.lock_path_ = lock_path;
    return lock;
  }
  return MakeError(ErrorCode::kIo,
                   Format(DRILLCAL_TEXT("cannot lock session '%s' for writing: its lock file keeps "
                                        "being replaced"),
                          session_path.c_str()));
}

WriterLock::~WriterLock() { Release(); }

WriterLock::WriterLock(WriterLock&& other) noexcept
    : fd_(other.fd_), lock_path_(std::move(other.lock_path_)) {
  other.fd_ = -1;
}

WriterLock& WriterLock::operator=(WriterLock&& other) noexcept {
  if (this != &other) {
    Release();
    fd_ = other.fd_;
    lock_path_ = std::move(other.lock_path_);
    other.fd_ = -1;
  }
  return *this;
}

void WriterLock::Release() {
  if (fd_ < 0) return;
  ::unlink(lock_path_.c_str());  // while still held: a waiting writer retries on a new file
  ::close(fd_);
  fd_ = -1;
}

}  // namespace drillcal::session
