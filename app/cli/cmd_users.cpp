// drillcal-cli users add|list|passwd|remove: the PC's user store (core/auth, docs/ROLES.md), or
// with --db URI the plant database's users (core/plant/plant_users.*, docs/PLANT_LIBRARY.md).
// Passwords are read from the terminal without echo (asked twice) or, when stdin is not a
// terminal, one per line from stdin; never from the command line.
#include "app/cli/cli_io.h"
#include "app/cli/cli_sign_in.h"
#include "app/cli/command.h"
#include "core/auth/user_store.h"
#include "core/plant/plant_users.h"

#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace drillcal::cli {
namespace {

struct UsersOptions {
  std::string file;  // --users (empty: the default store)
  std::string db;    // --db: the plant database's users instead of a file
  std::string name;  // the user acted on
  std::string role = "operator";
  std::string admin;  // --admin: the administrator who signs the change
  bool json = false;
};

// The store the options name: the plant database (--db) or the users file (--users, default).
Result<std::unique_ptr<auth::UserDirectory>> OpenStore(const UsersOptions& o) {
  if (!o.db.empty() && !o.file.empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     "users: give --users FILE or --db URI, not both.");
  if (!o.db.empty()) {
    if (auto a = plant::ParseServerAddress(o.db); !a) return a.error();
  }
  return plant::OpenUserDirectory(o.db, o.file);
}

// A new password: twice on a terminal (they must match), once from a pipe.
Result<std::string> ReadNewPassword(const std::string& who) {
  auto first = ReadSecret("New password for " + who + ": ");
  if (!first)
    return MakeError(ErrorCode::kInvalidArgument,
                     "No password on stdin for " + who + " (one line; never on the command line).");
  if (::isatty(STDIN_FILENO) != 0) {
    auto again = ReadSecret("The same password again: ");
    if (!again || *again != *first)
      return MakeError(ErrorCode::kInvalidArgument, "The two passwords differ: nothing changed.");
  }
  return *first;
}

Result<auth::Credentials> ReadAdmin(const UsersOptions& o, const char* what) {
  if (o.admin.empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     std::string("Only an administrator may ") + what +
                         ": name yourself with --admin NAME (your password is asked).");
  auto pw = ReadSecret("Password of administrator " + o.admin + ": ");
  if (!pw)
    return MakeError(ErrorCode::kInvalidArgument,
                     "No password on stdin for administrator " + o.admin + ".");
  return auth::Credentials{o.admin, *pw};
}

int RunAdd(const UsersOptions& o) {
  const auto role = auth::ParseRole(o.role);
  if (!role)
    return ReportError(
        MakeError(ErrorCode::kInvalidArgument,
                  "Unknown role '" + o.role + "' (operator, engineer, administrator)."));
  auto opened = OpenStore(o);
  if (!opened) return ReportError(opened.error());
  auth::UserDirectory& store = **opened;
  auto users = store.List();
  // No file yet is a new store; a plant database without the users table is an error (migrate).
  const bool first = !users && users.error().code == ErrorCode::kNotFound && o.db.empty();
  if (!users && !first) return ReportError(users.error());
  if (first || users->empty()) {
    if (*role != auth::Role::kAdministrator)
      return ReportError(
          MakeError(ErrorCode::kInvalidArgument,
                    (o.db.empty() ? "The users file " : "The ") + store.Where() +
                        " has no users yet: the first user must be an administrator (--role "
                        "administrator)."));
    auto pw = ReadNewPassword(o.name);
    if (!pw) return ReportError(pw.error());
    if (Status s = store.AddFirstAdministrator(o.name, *pw); !s) return ReportError(s.error());
  } else {
    auto admin = ReadAdmin(o, "add users");
    if (!admin) return ReportError(admin.error());
    auto pw = ReadNewPassword(o.name);
    if (!pw) return ReportError(pw.error());
    if (Status s = store.AddUser(*admin, o.name, *role, *pw); !s) return ReportError(s.error());
  }
  std::printf("%s: added %s (%s)\n", store.Where().c_str(), o.name.c_str(), auth::RoleName(*role));
  return kExitOk;
}

int RunList(const UsersOptions& o) {
  auto opened = OpenStore(o);
  if (!opened) return ReportError(opened.error());
  auth::UserDirectory& store = **opened;
  auto users = store.List();
  if (!users) return ReportError(users.error());
  const std::int64_t now = auth::SystemNow();
  if (o.json) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& u : *users)
      a.push_back({{"name", u.name},
                   {"role", auth::RoleName(u.role)},
                   {"failed_attempts", u.failed_attempts},
                   {"locked_for_s", std::max<std::int64_t>(0, u.locked_until_unix_s - now)}});
    PrintJson({{o.db.empty() ? "users_file" : "users_database", store.Where()}, {"users", a}});
    return kExitOk;
  }
  std::printf("%s: %zu users\n", store.Where().c_str(), users->size());
  for (const auto& u : *users) {
    std::printf("  %-32s %-13s", u.name.c_str(), auth::RoleName(u.role));
    if (u.locked_until_unix_s > now)
      std::printf("  locked for %lld s", static_cast<long long>(u.locked_until_unix_s - now));
    else if (u.failed_attempts > 0)
      std::printf("  wrong passwords since the last sign-in: %d", u.failed_attempts);
    std::printf("\n");
  }
  return kExitOk;
}

int RunPasswd(const UsersOptions& o) {
  auto opened = OpenStore(o);
  if (!opened) return ReportError(opened.error());
  auth::UserDirectory& store = **opened;
  auto admin = ReadAdmin(o, "set passwords");
  if (!admin) return ReportError(admin.error());
  auto pw = ReadNewPassword(o.name);
  if (!pw) return ReportError(pw.error());
  if (Status s = store.SetPassword(*admin, o.name, *pw); !s) return ReportError(s.error());
  std::printf("%s: new password for %s\n", store.Where().c_str(), o.name.c_str());
  return kExitOk;
}

int RunRemove(const UsersOptions& o) {
  auto opened = OpenStore(o);
  if (!opened) return ReportError(opened.error());
  auth::UserDirectory& store = **opened;
  auto admin = ReadAdmin(o, "remove users");
  if (!admin) return ReportError(admin.error());
  if (Status s = store.RemoveUser(*admin, o.name); !s) return ReportError(s.error());
  std::printf("%s: removed %s\n", store.Where().c_str(), o.name.c_str());
  return kExitOk;
}

void Setup(CLI::App& app, int& exit_code) {
  CLI::App* users = app.add_subcommand(
      "users",
      "The users and roles for sign-in and sign-off: the PC's file or the plant database "
      "(--db) (docs/ROLES.md)");
  users->require_subcommand(1);
  auto o = std::make_shared<UsersOptions>();
  const std::string file_help =
      "users file (default $XDG_CONFIG_HOME or ~/.config: drillcal/users.json)";
  users->add_option("--users", o->file, file_help);
  const std::string db_help =
      "the plant database's users instead of a file (libpq URI, docs/PLANT_LIBRARY.md)";
  users->add_option("--db", o->db, db_help);
  CLI::App* add = users->add_subcommand(
      "add",
      "Add user NAME with its password from stdin (the first user of a new store: --role "
      "administrator, no --admin)");
  add->add_option("NAME", o->name, "the user's name")->required();
  add->add_option("--role", o->role, "operator, engineer or administrator")->required();
  add->add_option("--admin", o->admin, "the administrator making the change (password asked)");
  add->add_option("--users", o->file, file_help);
  add->add_option("--db", o->db, db_help);
  add->callback([o, &exit_code] { exit_code = RunAdd(*o); });
  CLI::App* list = users->add_subcommand("list", "List the users, their roles and lockouts");
  list->add_flag("--json", o->json, "JSON on stdout");
  list->add_option("--users", o->file, file_help);
  list->add_option("--db", o->db, db_help);
  list->callback([o, &exit_code] { exit_code = RunList(*o); });
  CLI::App* passwd = users->add_subcommand(
      "passwd", "Set NAME's password (from stdin) and end its lockout; by an administrator");
  passwd->add_option("NAME", o->name, "the user's name")->required();
  passwd->add_option("--admin", o->admin, "the administrator making the change")->required();
  passwd->add_option("--users", o->file, file_help);
  passwd->add_option("--db", o->db, db_help);
  passwd->callback([o, &exit_code] { exit_code = RunPasswd(*o); });
  CLI::App* remove = users->add_subcommand("remove", "Remove user NAME; by an administrator");
  remove->add_option("NAME", o->name, "the user's name")->required();
  remove->add_option("--admin", o->admin, "the administrator making the change")->required();
  remove->add_option("--users", o->file, file_help);
  remove->add_option("--db", o->db, db_help);
  remove->callback([o, &exit_code] { exit_code = RunRemove(*o); });
}

const bool kRegistered = RegisterCommand(120, &Setup);

}  // namespace
}  // namespace drillcal::cli
