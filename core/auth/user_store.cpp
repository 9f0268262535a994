#include "core/auth/user_store.h"

#include "core/auth/password_hash.h"
#include "core/codec/json_fields.h"
#include "core/common/format.h"
#include "core/common/text.h"

#include <fcntl.h>
#include <nlohmann/json.hpp>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace drillcal::auth {
namespace {

constexpr const char* kFormat = "drillcal-users";
constexpr int kVersion = 1;

// One user as stored.
struct UserRecord {
  std::string name;
  Role role = Role::kOperator;
  std::string password_hash;
  int failed_attempts = 0;
  std::int64_t locked_until_unix_s = 0;
};

// The whole file.
struct UsersFile {
  std::string format;
  int version = 0;
  std::vector<UserRecord> users;
};

}  // namespace
}  // namespace drillcal::auth

namespace drillcal::codec {

template <>
struct NamesOf<auth::Role> {
  static constexpr const char* what = "role";
  static inline const std::array<std::pair<auth::Role, const char*>, 3> names = {
      {{auth::Role::kOperator, auth::RoleName(auth::Role::kOperator)},
       {auth::Role::kEngineer, auth::RoleName(auth::Role::kEngineer)},
       {auth::Role::kAdministrator, auth::RoleName(auth::Role::kAdministrator)}}};
};
template <>
struct FieldsOf<auth::UserRecord> {
  using T = auth::UserRecord;
  static constexpr auto fields =
      std::make_tuple(Required("name", &T::name), Required("role", &T::role),
                      Required("password_hash", &T::password_hash),
                      Optional("failed_attempts", &T::failed_attempts),
                      Optional("locked_until_unix_s", &T::locked_until_unix_s));
};
template <>
struct FieldsOf<auth::UsersFile> {
  using T = auth::UsersFile;
  static constexpr auto fields =
      std::make_tuple(Required("format", &T::format), Required("version", &T::version),
                      Required("users", &T::users));
};

}  // namespace drillcal::codec

namespace drillcal::auth {
namespace {

namespace fs = std::filesystem;

std::string NoUsersMessage(const std::string& path) {
  return Format(DRILLCAL_TEXT("No user is set up on this PC (users file %s): nobody can sign in. "
                              "An administrator adds the first user with 'drillcal-cli users add "
                              "--role administrator NAME'."),
                path.c_str());
}

std::string DamagedMessage(const std::string& path, const std::string& why) {
  return Format(DRILLCAL_TEXT("The users file %s is damaged ("), path.c_str()) + why +
         DRILLCAL_TEXT(
             "): nobody can sign in until an administrator restores it from a backup "
             "(docs/ROLES.md).");
}

// What a read found: no file, a file (possibly without users), or a damaged file (Error).
struct Loaded {
  bool exists = false;
  UsersFile file;
};

Result<Loaded> Load(const std::string& path) {
  Loaded out;
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    if (ec) return MakeError(ErrorCode::kCorrupt, DamagedMessage(path, ec.message()));
    return out;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return MakeError(ErrorCode::kCorrupt, DamagedMessage(path, DRILLCAL_TEXT("it cannot be read")));
  std::stringstream buf;
  buf << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(buf.str());
  } catch (const nlohmann::json::exception& e) {
    return MakeError(ErrorCode::kCorrupt,
                     DamagedMessage(path, std::string("not JSON: ") + e.what()));
  }
  try {
    codec::detail::UnknownKeysScope scope(codec::UnknownKeys::kReject);
    codec::detail::Read(j, out.file);
  } catch (const std::exception& e) {
    return MakeError(ErrorCode::kCorrupt, DamagedMessage(path, e.what()));
  }
  if (out.file.format != kFormat)
    return MakeError(ErrorCode::kCorrupt, DamagedMessage(path, "'format' is '" + out.file.format +
                                                                   "', not '" + kFormat + "'"));
  if (out.file.version != kVersion)
    return MakeError(ErrorCode::kCorrupt,
                     DamagedMessage(path, "version " + std::to_string(out.file.version) +
                                              " is not the version 1 this drillcal reads"));
  for (std::size_t i = 0; i < out.file.users.size(); ++i) {
    const UserRecord& u = out.file.users[i];
    const std::string at = "user " + std::to_string(i + 1);
    if (const std::string p = UserNameProblem(u.name); !p.empty())
      return MakeError(ErrorCode::kCorrupt, DamagedMessage(path, at + ": " + p));
    if (!LooksLikeArgon2id(u.password_hash))
      return MakeError(
          ErrorCode::kCorrupt,
          DamagedMessage(path, at + " ('" + u.name + "'): the password hash is not argon2id"));
    if (u.failed_attempts < 0 || u.locked_until_unix_s < 0)
      return MakeError(ErrorCode::kCorrupt,
                       DamagedMessage(path, at + " ('" + u.name + "'): a negative lockout count"));
    for (std::size_t k = 0; k < i; ++k)
      if (out.file.users[k].name == u.name)
        return MakeError(ErrorCode::kCorrupt,
                         DamagedMessage(path, "user '" + u.name + "' is there twice"));
  }
  out.exists = true;
  return out;
}

// Writes the whole file (a temporary file renamed over it, owner-only permissions).
Status Save(const std::string& path, const UsersFile& file) {
  std::error_code ec;
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  if (ec)
    return MakeError(
        ErrorCode::kIo,
        Format(DRILLCAL_TEXT("Cannot create the folder of the users file %s: "), path.c_str()) +
            ec.message() + ".");
  const std::string tmp = path + ".tmp";
  const std::string text = codec::detail::Write(file).dump(2) + "\n";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0)
    return MakeError(ErrorCode::kIo,
                     Format(DRILLCAL_TEXT("Cannot write the users file %s: "), tmp.c_str()) +
                         std::strerror(errno) + ".");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      return MakeError(
          ErrorCode::kIo,
          Format(DRILLCAL_TEXT("Cannot write the users file %s: "), tmp.c_str()) + why + ".");
    }
    done += static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) {
    ::unlink(tmp.c_str());
    return MakeError(ErrorCode::kIo,
                     Format(DRILLCAL_TEXT("Cannot write the users file %s to disk."), tmp.c_str()));
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    ::unlink(tmp.c_str());
    return MakeError(ErrorCode::kIo,
                     Format(DRILLCAL_TEXT("Cannot replace the users file %s: "), path.c_str()) +
                         ec.message() + ".");
  }
  return Ok{};
}

// An exclusive lock on "<path>.lock" for one read-modify-write (other processes wait).
class FileLock {
 public:
  explicit FileLock(const std::string& path) {
    std::error_code ec;
    const fs::path p(path);
    if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
    fd_ = ::open((path + ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (fd_ >= 0 && ::flock(fd_, LOCK_EX) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  bool ok() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

UserRecord* Find(UsersFile& f, const std::string& name) {
  auto it = std::find_if(f.users.begin(), f.users.end(),
                         [&](const UserRecord& u) { return u.name == name; });
  return it == f.users.end() ? nullptr : &*it;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string DefaultUsersFile() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg != nullptr && *xdg == '/') return std::string(xdg) + "/drillcal/users.json";
  const char* home = std::getenv("HOME");
  return std::string(home != nullptr ? home : ".") + "/.config/drillcal/users.json";
}

std::string UserNameProblem(const std::string& name) {
  if (name.empty()) return DRILLCAL_TEXT("A user's name may not be empty.");
  if (name.size() > 64) return DRILLCAL_TEXT("A user's name may have at most 64 characters.");
  for (unsigned char c : name)
    if (c < 0x20 || c == 0x7f)
      return DRILLCAL_TEXT("A user's name may not contain control characters.");
  if (name.front() == ' ' || name.back() == ' ')
    return DRILLCAL_TEXT("A user's name may not begin or end with a blank.");
  return {};
}

UserStore::UserStore(std::string path, Clock clock, LockoutPolicy policy)
    : path_(std::move(path)), clock_(std::move(clock)), policy_(policy) {}

Result<std::vector<UserInfo>> UserStore::List() const {
  auto loaded = Load(path_);
  if (!loaded) return loaded.error();
  if (!loaded->exists) return MakeError(ErrorCode::kNotFound, NoUsersMessage(path_));
  std::vector<UserInfo> out;
  for (const UserRecord& u : loaded->file.users)
    out.push_back({u.name, u.role, u.failed_attempts, u.locked_until_unix_s});
  return out;
}

SignInResult UserStore::SignIn(const std::string& name, const std::string& password,
                               Action action) {
  SignInResult r;
  FileLock lock(path_);
  auto loaded = Load(path_);
  if (!loaded) {
    r.status = SignInStatus::kStoreDamaged;
    r.message = loaded.error().message;
    return r;
  }
  if (!loaded->exists || loaded->file.users.empty()) {
    r.status = SignInStatus::kNoUsers;
    r.message = NoUsersMessage(path_);
    return r;
  }
  UsersFile& file = loaded->file;
  UserRecord* u = Find(file, name);
  if (u == nullptr) {
    r.status = SignInStatus::kUnknownUser;
    r.message = Format(DRILLCAL_TEXT("There is no user '%s' on this PC."), name.c_str());
    return r;
  }
  const std::int64_t now = clock_();
  if (u->locked_until_unix_s > now) {
    r.status = SignInStatus::kLocked;
    r.locked_for_s = u->locked_until_unix_s - now;
    r.message = LockedMessage(u->name, r.locked_for_s, u->failed_attempts);
    return r;
  }
  if (!VerifyPassword(u->password_hash, password)) {
    ++u->failed_attempts;
    r.status = SignInStatus::kWrongPassword;
    const std::int64_t lock_s = LockSeconds(policy_, u->failed_attempts);
    if (lock_s > 0) {
      u->locked_until_unix_s = now + lock_s;
      r.locked_for_s = lock_s;
    }
    r.message = WrongPasswordMessage(policy_, u->name, u->failed_attempts, lock_s);
    if (Status s = Save(path_, file); !s) {
      r.status = SignInStatus::kStoreWriteFailed;
      r.message =
          DRILLCAL_TEXT("Refused: the wrong password could not be recorded. ") + s.error().message;
    }
    return r;
  }
  const SignedInUser who{u->name, u->role};
  if (u->failed_attempts != 0 || u->locked_until_unix_s != 0) {
    u->failed_attempts = 0;
    u->locked_until_unix_s = 0;
    if (Status s = Save(path_, file); !s) {
      r.status = SignInStatus::kStoreWriteFailed;
      r.message = DRILLCAL_TEXT("Refused: the sign-in could not be recorded. ") + s.error().message;
      return r;
    }
  }
  if (!Allows(who.role, action)) {
    r.status = SignInStatus::kRoleTooLow;
    r.message = RoleTooLowMessage(who, action);
    return r;
  }
  r.status = SignInStatus::kOk;
  r.user = who;
  return r;
}

Status UserStore::AddFirstAdministrator(const std::string& name, const std::string& password) {
  if (Status s = NewUserProblem(name, password); !s) return s;
  FileLock lock(path_);
  auto loaded = Load(path_);
  if (!loaded) return loaded.error();
  if (loaded->exists && !loaded->file.users.empty())
    return MakeError(ErrorCode::kRefused,
                     Format(DRILLCAL_TEXT("The users file %s has users already: only an "
                                          "administrator adds users (--admin NAME)."),
                            path_.c_str()));
  auto hash = HashPassword(password);
  if (!hash) return hash.error();
  UsersFile file;
  file.format = kFormat;
  file.version = kVersion;
  file.users.push_back({name, Role::kAdministrator, *hash, 0, 0});
  return Save(path_, file);
}

Status UserStore::SignInAdministrator(const Credentials& admin) {
  SignInResult r = SignIn(admin.name, admin.password, Action::kManageUsers);
  if (r.ok()) return Ok{};
  return AdministratorRefusal(r);
}

Result<std::string> UserStore::HashByAdministrator(const Credentials& admin,
                                                   const std::string& password) {
  if (std::string p = PasswordProblem(password); !p.empty())
    return MakeError(ErrorCode::kInvalidArgument, p);
  if (Status s = SignInAdministrator(admin); !s) return s.error();
  return HashPassword(password);
}

Status UserStore::AddUser(const Credentials& admin, const std::string& name, Role role,
                          const std::string& password) {
  if (Status s = NewUserProblem(name, password); !s) return s;
  if (Status s = SignInAdministrator(admin); !s) return s;
  auto hash = HashPassword(password);
  if (!hash) return hash.error();
  FileLock lock(path_);
  auto loaded = Load(path_);
  if (!loaded) return loaded.error();
  for (const UserRecord& u : loaded->file.users)
    if (Lower(u.name) == Lower(name))
      return MakeError(ErrorCode::kRefused,
                       Format(DRILLCAL_TEXT("There is a user '%s' already."), u.name.c_str()));
  loaded->file.users.push_back({name, role, *hash, 0, 0});
  return Save(path_, loaded->file);
}

Status UserStore::RemoveUser(const Credentials& admin, const std::string& name) {
  if (Status s = SignInAdministrator(admin); !s) return s;
  FileLock lock(path_);
  auto loaded = Load(path_);
  if (!loaded) return loaded.error();
  UsersFile& f = loaded->file;
  UserRecord* u = Find(f, name);
  if (u == nullptr)
    return MakeError(ErrorCode::kNotFound,
                     Format(DRILLCAL_TEXT("There is no user '%s'."), name.c_str()));
  const auto admins = std::count_if(f.users.begin(), f.users.end(), [](const UserRecord& x) {
    return x.role == Role::kAdministrator;
  });
  if (u->role == Role::kAdministrator && admins <= 1)
    return MakeError(ErrorCode::kRefused,
                     Format(DRILLCAL_TEXT("'%s' is the last administrator: add another one first."),
                            name.c_str()));
  f.users.erase(f.users.begin() + (u - f.users.data()));
  return Save(path_, f);
}

Status UserStore::SetPassword(const Credentials& admin, const std::string& name,
                              const std::string& password) {
  auto hash = HashByAdministrator(admin, password);
  if (!hash) return hash.error();
  FileLock lock(path_);
  auto loaded = Load(path_);
  if (!loaded) return loaded.error();
  UserRecord* u = Find(loaded->file, name);
  if (u == nullptr)
    return MakeError(ErrorCode::kNotFound,
                     Format(DRILLCAL_TEXT("There is no user '%s'."), name.c_str()));
  u->password_hash = *hash;
  u->failed_attempts = 0;
  u->locked_until_unix_s = 0;
  return Save(path_, loaded->file);
}

}  // namespace drillcal::auth
