#pragma once
// The plant's users on the plant database (docs/ROLES.md, docs/PLANT_LIBRARY.md "Users"): the
// rules of the PC's users file (auth::UserStore) on table drillcal_auth.users (schema migration
// 3), so every cell PC signs in against one list. Each call connects afresh (bounded by the
// connect timeout) and works in one transaction: a sign-in locks the user's row (SELECT ... FOR
// UPDATE) while it checks the password and counts a wrong one, so two PCs share one count of wrong
// passwords. An unreachable server refuses every sign-in and names the server; there is no
// fallback to another store. Only argon2id hashes reach the server, as statement parameters.

#include "core/auth/user_directory.h"
#include "core/common/result.h"
#include "core/plant/pg_connection.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace drillcal::plant {

// The first schema version that holds the users table.
inline constexpr int kUsersSchemaVersion = 3;

class PlantUsers : public auth::UserDirectory {
 public:
  // `uri`: the plant database (a libpq URI, PgConnection::Connect). `clock`: empty for the
  // server's clock (one clock for the lockouts of every PC); tests inject their own.
  explicit PlantUsers(std::string uri, auth::Clock clock = {}, auth::LockoutPolicy policy = {});

  // "plant user database at db.plant:5432".
  std::string Where() const override;
  // Every user, oldest first; empty when the table has no users yet.
  Result<std::vector<auth::UserInfo>> List() const override;
  auth::SignInResult SignIn(const std::string& name, const std::string& password,
                            auth::Action action) override;
  Status AddFirstAdministrator(const std::string& name, const std::string& password) override;
  Status AddUser(const auth::Credentials& admin, const std::string& name, auth::Role role,
                 const std::string& password) override;
  Status RemoveUser(const auth::Credentials& admin, const std::string& name) override;
  Status SetPassword(const auth::Credentials& admin, const std::string& name,
                     const std::string& password) override;

 private:
  // A connection to a database with the users table, or the error in words for the screen.
  Result<std::unique_ptr<PgConnection>> Open() const;
  // A database error as a sentence naming the plant user database.
  Error Explain(const Error& e) const;
  Status SignInAdministrator(const auth::Credentials& admin);
  // Runs `change` on a connection in one transaction under the users table's lock and commits when
  // it returns Ok. A failure to connect, begin, lock or commit comes back in words (Open, Explain),
  // an error of `change` as it is (it explains its own database errors); either rolls back.
  Status ChangeUsers(const std::function<Status(PgConnection&)>& change) const;
  std::string uri_;
  auth::Clock clock_;
  auth::LockoutPolicy policy_;
};

// The user directory the settings choose: the plant database `plant_uri` when it is not empty,
// else the users file `users_file` (empty: auth::DefaultUsersFile()).
std::unique_ptr<auth::UserDirectory> OpenUserDirectory(const std::string& plant_uri,
                                                       const std::string& users_file);

}  // namespace drillcal::plant
