#pragma once

// The PC's user store (docs/ROLES.md): one JSON file (default ~/.config/drillcal/users.json) with
// every user's name, role and argon2id password hash, and the count of wrong passwords since the
// last right one with the lockout it caused (kept in the file, so a restart does not reset it).
// Every call reads the file afresh (the CLI and the GUI may both change it; a lock file serialises
// their changes). A missing file or one without users lets nobody sign in (the first
// administrator is added with AddFirstAdministrator); a damaged file lets nobody sign in and says
// so. Passwords are never stored, returned or put into a message.

#include "core/auth/roles.h"
#include "core/common/result.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::auth {

// Seconds since 1970-01-01 UTC; tests inject their own.
using Clock = std::function<std::int64_t()>;
// The system clock.
std::int64_t SystemNow();

// After `free_failures` wrong passwords in a row a user is locked for `first_lock_s`, doubling
// with every further wrong password (each tried after the lock ended) up to `max_lock_s`.
struct LockoutPolicy {
  int free_failures = 3;
  std::int64_t first_lock_s = 30;
  std::int64_t max_lock_s = 3600;
};

// The default store: $XDG_CONFIG_HOME/drillcal/users.json, else $HOME/.config/drillcal/users.json.
std::string DefaultUsersFile();

// A user as listed (no hash).
struct UserInfo {
  std::string name;
  Role role = Role::kOperator;
  int failed_attempts = 0;               // wrong passwords since the last right one
  std::int64_t locked_until_unix_s = 0;  // 0: not locked
};

// How a sign-in ended.
enum class SignInStatus {
  kOk,
  kNoUsers,           // no file, or no user in it
  kStoreDamaged,      // the file cannot be read or is not a users file
  kStoreWriteFailed,  // the attempt could not be recorded: refused
  kUnknownUser,
  kWrongPassword,
  kLocked,
  kRoleTooLow,
};

struct SignInResult {
  SignInStatus status = SignInStatus::kStoreDamaged;
  std::optional<SignedInUser> user;  // kOk
  std::string message;               // one sentence for the person at the screen ("" when kOk)
  std::int64_t locked_for_s = 0;     // kLocked, or kWrongPassword that started a lockout
  bool ok() const { return status == SignInStatus::kOk; }
};

// A name and a password typed by someone.
struct Credentials {
  std::string name;
  std::string password;
};

class UserStore {
 public:
  explicit UserStore(std::string path, Clock clock = SystemNow, LockoutPolicy policy = {});

  const std::string& path() const { return path_; }

  // Every user, in the file's order; kNotFound when there is no file, kCorrupt when it is damaged.
  Result<std::vector<UserInfo>> List() const;
  // Verifies `password` for `name` and that the user's role may do `action`. A wrong password
  // counts towards the lockout; a locked user is refused without looking at the password.
  SignInResult SignIn(const std::string& name, const std::string& password, Action action);

  // The first user of a store without users: an administrator; refused when the store has users
  // (or is damaged).
  Status AddFirstAdministrator(const std::string& name, const std::string& password);
  // By a signed-in administrator `admin`: adds a user, removes one (never the last
  // administrator), sets a user's password (and ends its lockout).
  Status AddUser(const Credentials& admin, const std::string& name, Role role,
                 const std::string& password);
  Status RemoveUser(const Credentials& admin, const std::string& name);
  Status SetPassword(const Credentials& admin, const std::string& name,
                     const std::string& password);

 private:
  Status SignInAdministrator(const Credentials& admin);
  // A new password checked, the administrator signed in, then its hash (AddUser, SetPassword).
  Result<std::string> HashByAdministrator(const Credentials& admin, const std::string& password);

  std::string path_;
  Clock clock_;
  LockoutPolicy policy_;
};

// Empty when `name` may be a user's name (1 to 64 characters, no control characters, no blanks
// at either end), else why not.
std::string UserNameProblem(const std::string& name);

}  // namespace drillcal::auth
