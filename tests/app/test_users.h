#pragma once
// A user store for the CLI tests (docs/ROLES.md): an administrator, an engineer and an operator in
// a users file of the test's own (the commands get it with --users FILE).

#include "core/auth/user_store.h"

#include <catch2/catch.hpp>

#include <string>

namespace drillcal::testing {

inline constexpr const char* kTestEngineer = "E. Engineer";
inline constexpr const char* kTestEngineerPassword = "engineer-pw-1";
inline constexpr const char* kTestOperator = "O. Perator";
inline constexpr const char* kTestOperatorPassword = "operator-pw-1";

// Writes the users file `path` with "A. Dmin" (administrator), kTestEngineer and kTestOperator.
inline void MakeTestUsers(const std::string& path) {
  auth::UserStore store(path);
  const auth::Credentials admin{"A. Dmin", "admin-pw-1"};
  REQUIRE(store.AddFirstAdministrator(admin.name, admin.password).ok());
  REQUIRE(store.AddUser(admin, kTestEngineer, auth::Role::kEngineer, kTestEngineerPassword).ok());
  REQUIRE(store.AddUser(admin, kTestOperator, auth::Role::kOperator, kTestOperatorPassword).ok());
}

}  // namespace drillcal::testing
