#pragma once

// Where drillcal's users live, as one interface (docs/ROLES.md): the PC's users file
// (auth::UserStore) or the plant database (plant::PlantUsers, docs/PLANT_LIBRARY.md). Callers sign
// in and administer users through UserDirectory and do not care which store it is; each store
// keeps the same rules (argon2id hashes, the lockout after wrong passwords, names unique regardless
// of letter case, never the last administrator removed). Passwords are never stored, returned or
// put into a message.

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
  kStoreUnreachable,  // the plant user database did not answer: nobody can sign in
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

// A store of users: every call asks the store afresh (other PCs and processes change it too).
class UserDirectory {
 public:
  virtual ~UserDirectory() = default;

  // Where the users are, for messages: the users file's path, or "plant user database at H:P".
  virtual std::string Where() const = 0;
  // Every user; kNotFound when the store does not exist yet, another error when it cannot be read.
  virtual Result<std::vector<UserInfo>> List() const = 0;
  // Verifies `password` for `name` and that the user's role may do `action`. A wrong password
  // counts towards the lockout; a locked user is refused without looking at the password.
  virtual SignInResult SignIn(const std::string& name, const std::string& password,
                              Action action) = 0;
  // The first user of a store without users: an administrator; refused when it has users.
  virtual Status AddFirstAdministrator(const std::string& name, const std::string& password) = 0;
  // By a signed-in administrator `admin`: adds a user (names unique regardless of case), removes
  // one (never the last administrator), sets a user's password (and ends its lockout).
  virtual Status AddUser(const Credentials& admin, const std::string& name, Role role,
                         const std::string& password) = 0;
  virtual Status RemoveUser(const Credentials& admin, const std::string& name) = 0;
  virtual Status SetPassword(const Credentials& admin, const std::string& name,
                             const std::string& password) = 0;
};

// The lock that `failed_attempts` wrong passwords in a row start under `policy`, in s (0: none).
std::int64_t LockSeconds(const LockoutPolicy& policy, int failed_attempts);
// "X is locked for 27 s more after 3 wrong passwords."
std::string LockedMessage(const std::string& name, std::int64_t locked_for_s, int failed_attempts);
// "Wrong password for X (2 tries left before a lockout)." or "...: locked for 30 s after 3 ...".
std::string WrongPasswordMessage(const LockoutPolicy& policy, const std::string& name,
                                 int failed_attempts, std::int64_t lock_s);
// "X is an operator: only an engineer or an administrator may accept a result that is not green."
std::string RoleTooLowMessage(const SignedInUser& who, Action action);
// The error an administrator's failed sign-in is for the administration calls.
Error AdministratorRefusal(const SignInResult& r);
// Ok when `name` may be a new user's name (UserNameProblem) and `password` a password
// (PasswordProblem), else kInvalidArgument with the name's problem first: what every store checks
// before it adds a user.
Status NewUserProblem(const std::string& name, const std::string& password);

}  // namespace drillcal::auth
