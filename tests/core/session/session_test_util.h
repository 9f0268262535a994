#pragma once

// Helpers shared by the session tests: a temporary folder, file fingerprints, raw SQL on a file.

#include "core/common/result.h"
#include "core/session/sqlite_db.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

namespace drillcal::session::test {

// A fresh folder under the system temp dir, removed with its contents on destruction.
class TempDir {
 public:
  TempDir() {
    std::string templ =
        (std::filesystem::temp_directory_path() / "drillcal_session_XXXXXX").string();
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    const char* made = ::mkdtemp(buf.data());
    path_ = made ? made : "";
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string File(const std::string& name) const {
    return (std::filesystem::path(path_) / name).string();
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// All bytes of a file (empty when missing).
inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// 64-bit FNV-1a of a file's bytes (a fingerprint to prove a file was not modified).
inline std::uint64_t HashFile(const std::string& path) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : ReadBytes(path)) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// Name -> (size, hash) of every file in a folder.
inline std::map<std::string, std::pair<std::uintmax_t, std::uint64_t>> SnapshotDir(
    const std::string& dir) {
  std::map<std::string, std::pair<std::uintmax_t, std::uint64_t>> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.is_regular_file())
      out[e.path().filename().string()] = {e.file_size(), HashFile(e.path().string())};
  }
  return out;
}

// Runs `sql` on the database file at `path` (opened with `mode`, closed again): how a test damages
// or fakes a file behind the session code's back.
inline Status ExecOnFile(const std::string& path, const std::string& sql,
                         OpenMode mode = OpenMode::kReadWrite) {
  auto db = SqliteDb::Open(path, mode);
  if (!db) return db.error();
  return (*db)->Exec(sql);
}

}  // namespace drillcal::session::test
