#pragma once

// The PC's user store (docs/ROLES.md): one JSON file (default ~/.config/drillcal/users.json) with
// every user's name, role and argon2id password hash, and the count of wrong passwords since the
// last right one with the lockout it caused (kept in the file, so a restart does not reset it).
// Every call reads the file afresh (the CLI and the GUI may both change it; a lock file serialises
// their changes). A missing file or one without users lets nobody sign in (the first
// administrator is added with AddFirstAdministrator); a damaged file lets nobody sign in and says
// so. Passwords are never stored, returned or put into a message.

#include "core/auth/user_directory.h"
#include "core/common/result.h"

#include <string>
#include <vector>

namespace drillcal::auth {

// The default store: $XDG_CONFIG_HOME/drillcal/users.json, else $HOME/.config/drillcal/users.json.
std::string DefaultUsersFile();

// The PC's users file as a UserDirectory.
class UserStore : public UserDirectory {
 public:
  explicit UserStore(std::string path, Clock clock = SystemNow, LockoutPolicy policy = {});

  const std::string& path() const { return path_; }
  // The file's path.
  std::string Where() const override { return path_; }

  // Every user, in the file's order; kNotFound when there is no file, kCorrupt when it is damaged.
  Result<std::vector<UserInfo>> List() const override;
  // Verifies `password` for `name` and that the user's role may do `action`. A wrong password
  // counts towards the lockout; a locked user is refused without looking at the password.
  SignInResult SignIn(const std::string& name, const std::string& password, Action action) override;

  // The first user of a store without users: an administrator; refused when the store has users
  // (or is damaged).
  Status AddFirstAdministrator(const std::string& name, const std::string& password) override;
  // By a signed-in administrator `admin`: adds a user, removes one (never the last
  // administrator), sets a user's password (and ends its lockout).
  Status AddUser(const Credentials& admin, const std::string& name, Role role,
                 const std::string& password) override;
  Status RemoveUser(const Credentials& admin, const std::string& name) override;
  Status SetPassword(const Credentials& admin, const std::string& name,
                     const std::string& password) override;

 private:
  Status SignInAdministrator(const Credentials& admin);
  // A new password checked, the administrator signed in, then its hash (SetPassword).
  Result<std::string> HashByAdministrator(const Credentials& admin, const std::string& password);

  std::string path_;
  Clock clock_;
  LockoutPolicy policy_;
};

// Empty when `name` may be a user's name (1 to 64 characters, no control characters, no blanks
// at either end), else why not.
std::string UserNameProblem(const std::string& name);

}  // namespace drillcal::auth
