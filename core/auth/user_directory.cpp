#include "core/auth/user_directory.h"

#include "core/auth/password_hash.h"
#include "core/auth/user_store.h"
#include "core/common/format.h"
#include "core/common/text.h"

#include <algorithm>
#include <chrono>

namespace drillcal::auth {

std::int64_t SystemNow() {
  return std::chrono::duration_cast<std::chrono::seconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::int64_t LockSeconds(const LockoutPolicy& policy, int failed_attempts) {
  const int over = failed_attempts - policy.free_failures;
  if (over < 0) return 0;
  std::int64_t lock_s = policy.first_lock_s;
  for (int i = 0; i < over && lock_s < policy.max_lock_s; ++i) lock_s *= 2;
  return std::min(lock_s, policy.max_lock_s);
}

std::string LockedMessage(const std::string& name, std::int64_t locked_for_s, int failed_attempts) {
  return Format(DRILLCAL_TEXT("%s is locked for %lld s more after %d wrong passwords."),
                name.c_str(), static_cast<long long>(locked_for_s), failed_attempts);
}

std::string WrongPasswordMessage(const LockoutPolicy& policy, const std::string& name,
                                 int failed_attempts, std::int64_t lock_s) {
  if (lock_s > 0)
    return Format(DRILLCAL_TEXT("Wrong password for %s: locked for %lld s after %d wrong "
                                "passwords."),
                  name.c_str(), static_cast<long long>(lock_s), failed_attempts);
  const int left = policy.free_failures - failed_attempts;
  return Format(left == 1 ? DRILLCAL_TEXT("Wrong password for %s (%d try left before a "
                                          "lockout).")
                          : DRILLCAL_TEXT("Wrong password for %s (%d tries left before a "
                                          "lockout)."),
                name.c_str(), left);
}

std::string RoleTooLowMessage(const SignedInUser& who, Action action) {
  const Role need = RequiredRole(action);
  return Format(need == Role::kAdministrator
                    ? DRILLCAL_TEXT("%s is an %s: only an %s may %s.")
                    : DRILLCAL_TEXT("%s is an %s: only an %s or an administrator may %s."),
                who.name.c_str(), RoleName(who.role), RoleName(need), ActionText(action));
}

Error AdministratorRefusal(const SignInResult& r) {
  const ErrorCode code = r.status == SignInStatus::kStoreDamaged       ? ErrorCode::kCorrupt
                         : r.status == SignInStatus::kNoUsers          ? ErrorCode::kNotFound
                         : r.status == SignInStatus::kStoreUnreachable ? ErrorCode::kTimeout
                                                                       : ErrorCode::kRefused;
  return MakeError(code, r.message);
}

Status NewUserProblem(const std::string& name, const std::string& password) {
  if (std::string p = UserNameProblem(name); !p.empty())
    return MakeError(ErrorCode::kInvalidArgument, p);
  if (std::string p = PasswordProblem(password); !p.empty())
    return MakeError(ErrorCode::kInvalidArgument, p);
  return Ok{};
}

}  // namespace drillcal::auth
