#include "app/cli/cli_sign_in.h"

#include "core/auth/user_directory.h"
#include "core/plant/plant_users.h"

#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

namespace drillcal::cli {

std::optional<std::string> ReadSecret(const std::string& prompt) {
  const bool tty = ::isatty(STDIN_FILENO) != 0;
  termios saved{};
  if (tty) {
    std::fprintf(stderr, "%s", prompt.c_str());
    std::fflush(stderr);
    if (::tcgetattr(STDIN_FILENO, &saved) == 0) {
      termios quiet = saved;
      quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
      ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &quiet);
    }
  }
  std::string line;
  const bool got = static_cast<bool>(std::getline(std::cin, line));
  if (tty) {
    ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &saved);
    std::fprintf(stderr, "\n");
  }
  if (!got) return std::nullopt;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

Result<auth::SignedInUser> SignInWithPassword(const UsersOptions& users, const std::string& name,
                                              auth::Action action) {
  if (!users.db.empty() && !users.file.empty())
    return MakeError(ErrorCode::kInvalidArgument, "give --users FILE or --users-db URI, not both.");
  const std::unique_ptr<auth::UserDirectory> store = plant::OpenUserDirectory(users.db, users.file);
  const std::optional<std::string> password = ReadSecret("Password of " + name + ": ");
  if (!password)
    return MakeError(ErrorCode::kInvalidArgument, "No password on stdin for " + name +
                                                      " (one line; never on the command line).");
  const auth::SignInResult r = store->SignIn(name, *password, action);
  if (r.ok()) return *r.user;
  const ErrorCode code = r.status == auth::SignInStatus::kStoreDamaged       ? ErrorCode::kCorrupt
                         : r.status == auth::SignInStatus::kNoUsers          ? ErrorCode::kNotFound
                         : r.status == auth::SignInStatus::kStoreUnreachable ? ErrorCode::kTimeout
                                                                             : ErrorCode::kRefused;
  return MakeError(code, r.message);
}

}  // namespace drillcal::cli
