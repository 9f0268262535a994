#include "core/session/file_util.h"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <random>
#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <unistd.h>
#endif

namespace drillcal::session {

Status RenameNoReplace(const std::string& from, const std::string& to) {
  namespace fs = std::filesystem;
  std::error_code ec;
#if defined(__unix__) || defined(__APPLE__)
  // link() fails with EEXIST instead of replacing the target; the data is then in both names.
  if (::link(from.c_str(), to.c_str()) != 0) {
    if (errno == EEXIST)
      return MakeError(ErrorCode::kInvalidArgument, "'" + to + "' already exists");
    // File systems without hard links: fall back to a checked rename.
    if (fs::exists(to, ec))
      return MakeError(ErrorCode::kInvalidArgument, "'" + to + "' already exists");
    fs::rename(from, to, ec);
    if (ec)
      return MakeError(ErrorCode::kIo,
                       "cannot rename '" + from + "' to '" + to + "': " + ec.message());
  } else {
    fs::remove(from, ec);
  }
  const fs::path dir = fs::absolute(fs::path(to), ec).parent_path();
  const int fd = ::open(dir.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
#else
  if (fs::exists(to, ec))
    return MakeError(ErrorCode::kInvalidArgument, "'" + to + "' already exists");
  fs::rename(from, to, ec);
  if (ec)
    return MakeError(ErrorCode::kIo,
                     "cannot rename '" + from + "' to '" + to + "': " + ec.message());
#endif
  return Ok{};
}

void RemoveWithSideFiles(const std::string& path) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    std::filesystem::remove(path + suffix, ec);
}

std::string NewUuid() {
  std::random_device rd;
  std::mt19937_64 gen((std::uint64_t(rd()) << 32) ^ rd());
  const std::uint64_t hi = (gen() & 0xFFFFFFFFFFFF0FFFull) | 0x0000000000004000ull;
  const std::uint64_t lo = (gen() & 0x3FFFFFFFFFFFFFFFull) | 0x8000000000000000ull;
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%08x-%04x-%04x-%04x-%012llx", unsigned(hi >> 32),
                unsigned((hi >> 16) & 0xFFFF), unsigned(hi & 0xFFFF), unsigned(lo >> 48),
                static_cast<unsigned long long>(lo & 0xFFFFFFFFFFFFull));
  return buf;
}

}  // namespace drillcal::session
