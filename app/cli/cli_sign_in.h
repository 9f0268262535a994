#pragma once

// Passwords and sign-ins on the command line (docs/ROLES.md): a password is read from the terminal
// without echo or, when stdin is not a terminal, as one line from stdin; never from the command
// line. The user store decides (core/auth); the CLI only reads and reports.
#include "core/auth/roles.h"
#include "core/common/result.h"

#include <optional>
#include <string>

namespace drillcal::cli {

// One line from stdin; on a terminal the prompt goes to stderr and nothing is echoed. nullopt when
// stdin has no line.
std::optional<std::string> ReadSecret(const std::string& prompt);

// Where the CLI's sign-ins look for users: the plant database `db` (a libpq URI, as the GUI's
// "plant database" users setting) when it is not empty, else the users file `file` (empty: the
// default store).
struct UsersOptions {
  std::string file;
  std::string db;
};

// Signs `name` in for `action` against the users `users` name, with the password read by
// ReadSecret. Errors: no password on stdin, no users (kNotFound), a damaged store (kCorrupt) - bad
// input, exit 2 -; an unreachable plant database (kTimeout, exit 3); an unknown user, a wrong
// password, a locked user, a role that may not do `action` (kRefused, exit 1), each with the
// store's message.
Result<auth::SignedInUser> SignInWithPassword(const UsersOptions& users, const std::string& name,
                                              auth::Action action);

}  // namespace drillcal::cli
