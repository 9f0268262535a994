#include "core/plant/plant_users.h"

#include "core/auth/password_hash.h"
#include "core/auth/user_store.h"
#include "core/common/format.h"
#include "core/common/text.h"
#include "core/plant/plant_schema.h"

#include <string>
#include <utility>

namespace drillcal::plant {
namespace {

// One transaction on `db`, rolled back unless committed.
class Transaction {
 public:
  explicit Transaction(PgConnection& db) : db_(db) {}
  ~Transaction() {
    if (open_) (void)db_.Run("ROLLBACK");
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  Status Begin() {
    Status s = db_.Run("BEGIN");
    open_ = s.ok();
    return s;
  }
  Status Commit() {
    open_ = false;
    return db_.Run("COMMIT");
  }

 private:
  PgConnection& db_;
  bool open_ = false;
};

// The users table changes only under this lock (adding, removing, the first administrator), so
// two administrators on two PCs cannot both remove one of the last two administrators. Sign-ins
// (row locks) wait for it too.
constexpr const char* kLockUsers = "LOCK TABLE drillcal_auth.users IN EXCLUSIVE MODE";

std::string Label(const std::string& uri) {
  auto a = ParseServerAddress(uri);
  return a ? a->Label() : std::string("?");
}

}  // namespace

PlantUsers::PlantUsers(std::string uri, auth::Clock clock, auth::LockoutPolicy policy)
    : uri_(std::move(uri)), clock_(std::move(clock)), policy_(policy) {}

std::string PlantUsers::Where() const {
  return Format(DRILLCAL_TEXT("plant user database at %s"), Label(uri_).c_str());
}

Error PlantUsers::Explain(const Error& e) const {
  const std::string label = Label(uri_);
  if (IsUnreachable(e)) {
    // "server H:P unreachable: why" -> why (the server is named once).
    std::string why = e.message;
    const std::string prefix = "server " + label + " unreachable: ";
    if (why.rfind(prefix, 0) == 0) why = why.substr(prefix.size());
    return MakeError(
        ErrorCode::kTimeout,
        Format(DRILLCAL_TEXT("plant user database at %s unreachable: "), label.c_str()) + why +
            DRILLCAL_TEXT("; nobody can sign in until it answers."));
  }
  Error out = e;
  out.message = DRILLCAL_TEXT("plant user database: ") + e.message;
  return out;
}

Result<std::unique_ptr<PgConnection>> PlantUsers::Open() const {
  auto db = PgConnection::Connect(uri_);
  if (!db) return Explain(db.error());
  auto version = StoredPlantSchemaVersion(**db);
  if (!version) return Explain(version.error());
  const std::string label = Label(uri_);
  if (*version < kUsersSchemaVersion) {
    return MakeError(
        ErrorCode::kNotFound,
        Format(DRILLCAL_TEXT("The plant database at %s has no users table yet (schema version "
                             "%d): nobody can sign in until its owner runs 'drillcal-cli library "
                             "migrate'."),
               label.c_str(), *version));
  }
  if (*version > CurrentPlantSchemaVersion()) {
    return MakeError(
        ErrorCode::kUnsupported,
        Format(DRILLCAL_TEXT("The plant database at %s has schema version %d, newer than this "
                             "drillcal's %d: update drillcal."),
               label.c_str(), *version, CurrentPlantSchemaVersion()));
  }
  return db;
}

Result<std::vector<auth::UserInfo>> PlantUsers::List() const {
  auto db = Open();
  if (!db) return db.error();
  auto rows = (*db)->Exec(
      "SELECT name, role, failed_attempts, "
      "coalesce(floor(extract(epoch FROM locked_until_utc)), 0)::bigint "
      "FROM drillcal_auth.users ORDER BY created_utc, name");
  if (!rows) return Explain(rows.error());
  std::vector<auth::UserInfo> out;
  for (int r = 0; r < rows->rows(); ++r) {
    auth::UserInfo u;
    u.name = rows->Text(r, 0);
    u.role = auth::ParseRole(rows->Text(r, 1)).value_or(auth::Role::kOperator);
    u.failed_attempts = std::stoi(rows->Text(r, 2));
    u.locked_until_unix_s = std::stoll(rows->Text(r, 3));
    out.push_back(std::move(u));
  }
  return out;
}

auth::SignInResult PlantUsers::SignIn(const std::string& name, const std::string& password,
                                      auth::Action action) {
  using auth::SignInStatus;
  auth::SignInResult r;
  auto fail = [&r](SignInStatus status, const Error& e) {
    r.status = status;
    r.message = e.message;
    return r;
  };
  auto db = Open();
  if (!db) {
    const Error& e = db.error();
    return fail(IsUnreachable(e)                 ? SignInStatus::kStoreUnreachable
                : e.code == ErrorCode::kNotFound ? SignInStatus::kNoUsers
                                                 : SignInStatus::kStoreDamaged,
                e);
  }
  PgConnection& c = **db;
  auto db_fail = [&](const Error& e, SignInStatus otherwise) {
    return fail(IsUnreachable(e) ? SignInStatus::kStoreUnreachable : otherwise, Explain(e));
  };
  Transaction tx(c);
  if (auto s = tx.Begin(); !s) return db_fail(s.error(), SignInStatus::kStoreDamaged);
  // The row stays locked until the end of the transaction: a second PC's sign-in of the same user
  // waits here and then sees this attempt's count.
  auto row = c.Exec(
      "SELECT name, role, password_hash, failed_attempts, "
      "coalesce(floor(extract(epoch FROM locked_until_utc)), 0)::bigint, "
      "floor(extract(epoch FROM now()))::bigint "
      "FROM drillcal_auth.users WHERE name = $1 FOR UPDATE",
      {name});
  if (!row) return db_fail(row.error(), SignInStatus::kStoreDamaged);
  if (row->rows() == 0) {
    auto any = c.Exec("SELECT count(*) FROM drillcal_auth.users");
    if (!any) return db_fail(any.error(), SignInStatus::kStoreDamaged);
    if (any->Text(0, 0) == "0") {
      r.status = SignInStatus::kNoUsers;
      r.message = Format(DRILLCAL_TEXT("No user is set up in the plant user database at %s: "
                                       "nobody can sign in. An administrator adds the first user "
                                       "with 'drillcal-cli users add --role administrator NAME "
                                       "--db URI'."),
                         Label(uri_).c_str());
      return r;
    }
    r.status = SignInStatus::kUnknownUser;
    r.message =
        Format(DRILLCAL_TEXT("There is no user '%s' in the plant user database."), name.c_str());
    return r;
  }
  const std::string user_name = row->Text(0, 0);
  const auto role = auth::ParseRole(row->Text(0, 1));
  const std::string hash = row->Text(0, 2);
  const int failed = std::stoi(row->Text(0, 3));
  const std::int64_t locked_until = std::stoll(row->Text(0, 4));
  const std::int64_t now = clock_ ? clock_() : std::stoll(row->Text(0, 5));
  if (!role || !auth::LooksLikeArgon2id(hash)) {
    r.status = SignInStatus::kStoreDamaged;
    r.message = Format(DRILLCAL_TEXT("The plant user database holds a damaged row for '%s' (role "
                                     "or password hash): an administrator sets its password "
                                     "again."),
                       user_name.c_str());
    return r;
  }
  if (locked_until > now) {
    r.status = SignInStatus::kLocked;
    r.locked_for_s = locked_until - now;
    r.message = auth::LockedMessage(user_name, r.locked_for_s, failed);
    return r;
  }
  if (!auth::VerifyPassword(hash, password)) {
    const int count = failed + 1;
    const std::int64_t lock_s = auth::LockSeconds(policy_, count);
    r.status = SignInStatus::kWrongPassword;
    r.locked_for_s = lock_s;
    r.message = auth::WrongPasswordMessage(policy_, user_name, count, lock_s);
    auto up = c.Exec(
        "UPDATE drillcal_auth.users SET failed_attempts = $2::integer, "
        "locked_until_utc = CASE WHEN $3::bigint > 0 THEN to_timestamp($4::bigint + $3::bigint) "
        "ELSE locked_until_utc END, changed_utc = now() WHERE name = $1",
        {user_name, std::to_string(count), std::to_string(lock_s), std::to_string(now)});
    Status done = up ? tx.Commit() : Status(up.error());
    if (!done) {
      r.status = IsUnreachable(done.error()) ? SignInStatus::kStoreUnreachable
                                             : SignInStatus::kStoreWriteFailed;
      r.locked_for_s = 0;
      r.message = DRILLCAL_TEXT("Refused: the wrong password could not be recorded. ") +
                  Explain(done.error()).message;
    }
    return r;
  }
  const auth::SignedInUser who{user_name, *role};
  if (failed != 0 || locked_until != 0) {
    auto up = c.Exec(
        "UPDATE drillcal_auth.users SET failed_attempts = 0, locked_until_utc = NULL, "
        "changed_utc = now() WHERE name = $1",
        {user_name});
    Status done = up ? tx.Commit() : Status(up.error());
    if (!done) {
      r.status = IsUnreachable(done.error()) ? SignInStatus::kStoreUnreachable
                                             : SignInStatus::kStoreWriteFailed;
      r.message = DRILLCAL_TEXT("Refused: the sign-in could not be recorded. ") +
                  Explain(done.error()).message;
      return r;
    }
  }
  if (!auth::Allows(who.role, action)) {
    r.status = SignInStatus::kRoleTooLow;
    r.message = auth::RoleTooLowMessage(who, action);
    return r;
  }
  r.status = SignInStatus::kOk;
  r.user = who;
  return r;
}

Status PlantUsers::ChangeUsers(const std::function<Status(PgConnection&)>& change) const {
  auto db = Open();
  if (!db) return db.error();
  PgConnection& c = **db;
  Transaction tx(c);
  if (auto s = tx.Begin(); !s) return Explain(s.error());
  if (auto s = c.Exec(kLockUsers); !s) return Explain(s.error());
  if (Status s = change(c); !s) return s;
  if (auto s = tx.Commit(); !s) return Explain(s.error());
  return Ok{};
}

Status PlantUsers::AddFirstAdministrator(const std::string& name, const std::string& password) {
  if (Status s = auth::NewUserProblem(name, password); !s) return s;
  auto hash = auth::HashPassword(password);
  if (!hash) return hash.error();
  return ChangeUsers([&](PgConnection& c) -> Status {
    auto any = c.Exec("SELECT count(*) FROM drillcal_auth.users");
    if (!any) return Explain(any.error());
    if (any->Text(0, 0) != "0")
      return MakeError(ErrorCode::kRefused,
                       Format(DRILLCAL_TEXT("The plant user database at %s has users already: "
                                            "only an administrator adds users (--admin NAME)."),
                              Label(uri_).c_str()));
    if (auto s = c.Exec("INSERT INTO drillcal_auth.users (name, role, password_hash) "
                        "VALUES ($1, $2, $3)",
                        {name, std::string(auth::RoleName(auth::Role::kAdministrator)), *hash});
        !s)
      return Explain(s.error());
    return Ok{};
  });
}

Status PlantUsers::SignInAdministrator(const auth::Credentials& admin) {
  const auth::SignInResult r = SignIn(admin.name, admin.password, auth::Action::kManageUsers);
  if (r.ok()) return Ok{};
  return auth::AdministratorRefusal(r);
}

Status PlantUsers::AddUser(const auth::Credentials& admin, const std::string& name, auth::Role role,
                           const std::string& password) {
  if (Status s = auth::NewUserProblem(name, password); !s) return s;
  if (Status s = SignInAdministrator(admin); !s) return s;
  auto hash = auth::HashPassword(password);
  if (!hash) return hash.error();
  return ChangeUsers([&](PgConnection& c) -> Status {
    auto same =
        c.Exec("SELECT name FROM drillcal_auth.users WHERE lower(name) = lower($1)", {name});
    if (!same) return Explain(same.error());
    if (same->rows() > 0)
      return MakeError(ErrorCode::kRefused, Format(DRILLCAL_TEXT("There is a user '%s' already."),
                                                   same->Text(0, 0).c_str()));
    if (auto s = c.Exec("INSERT INTO drillcal_auth.users (name, role, password_hash) "
                        "VALUES ($1, $2, $3)",
                        {name, std::string(auth::RoleName(role)), *hash});
        !s)
      return Explain(s.error());
    return Ok{};
  });
}

Status PlantUsers::RemoveUser(const auth::Credentials& admin, const std::string& name) {
  if (Status s = SignInAdministrator(admin); !s) return s;
  return ChangeUsers([&](PgConnection& c) -> Status {
    auto row = c.Exec("SELECT role FROM drillcal_auth.users WHERE name = $1", {name});
    if (!row) return Explain(row.error());
    if (row->rows() == 0)
      return MakeError(ErrorCode::kNotFound,
                       Format(DRILLCAL_TEXT("There is no user '%s'."), name.c_str()));
    if (row->Text(0, 0) == auth::RoleName(auth::Role::kAdministrator)) {
      auto admins = c.Exec("SELECT count(*) FROM drillcal_auth.users WHERE role = $1",
                           {std::string(auth::RoleName(auth::Role::kAdministrator))});
      if (!admins) return Explain(admins.error());
      if (std::stol(admins->Text(0, 0)) <= 1)
        return MakeError(
            ErrorCode::kRefused,
            Format(DRILLCAL_TEXT("'%s' is the last administrator: add another one first."),
                   name.c_str()));
    }
    if (auto s = c.Exec("DELETE FROM drillcal_auth.users WHERE name = $1", {name}); !s)
      return Explain(s.error());
    return Ok{};
  });
}

Status PlantUsers::SetPassword(const auth::Credentials& admin, const std::string& name,
                               const std::string& password) {
  if (std::string p = auth::PasswordProblem(password); !p.empty())
    return MakeError(ErrorCode::kInvalidArgument, p);
  if (Status s = SignInAdministrator(admin); !s) return s;
  auto hash = auth::HashPassword(password);
  if (!hash) return hash.error();
  auto db = Open();
  if (!db) return db.error();
  auto up = (*db)->Exec(
      "UPDATE drillcal_auth.users SET password_hash = $2, failed_attempts = 0, "
      "locked_until_utc = NULL, changed_utc = now() WHERE name = $1",
      {name, *hash});
  if (!up) return Explain(up.error());
  if (up->Affected() == 0)
    return MakeError(ErrorCode::kNotFound,
                     Format(DRILLCAL_TEXT("There is no user '%s'."), name.c_str()));
  return Ok{};
}

std::unique_ptr<auth::UserDirectory> OpenUserDirectory(const std::string& plant_uri,
                                                       const std::string& users_file) {
  if (!plant_uri.empty()) return std::make_unique<PlantUsers>(plant_uri);
  return std::make_unique<auth::UserStore>(users_file.empty() ? auth::DefaultUsersFile()
                                                              : users_file);
}

}  // namespace drillcal::plant
