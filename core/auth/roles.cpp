#include "core/auth/roles.h"

#include "core/common/text.h"

namespace drillcal::auth {

const char* RoleName(Role role) {
  switch (role) {
    case Role::kOperator:
      return DRILLCAL_TEXT("operator");
    case Role::kEngineer:
      return DRILLCAL_TEXT("engineer");
    case Role::kAdministrator:
      return DRILLCAL_TEXT("administrator");
  }
  return "operator";
}

std::optional<Role> ParseRole(std::string_view name) {
  for (Role r : {Role::kOperator, Role::kEngineer, Role::kAdministrator})
    if (name == RoleName(r)) return r;
  return std::nullopt;
}

Role RequiredRole(Action action) {
  switch (action) {
    case Action::kSignRobotWrite:
      return Role::kOperator;
    case Action::kAcceptResult:
    case Action::kOverrideHeadCheck:
    case Action::kOverridePlausibilityGate:
    case Action::kResolve:
    case Action::kChangeTolerances:
      return Role::kEngineer;
    case Action::kManageUsers:
      return Role::kAdministrator;
  }
  return Role::kAdministrator;
}

bool Allows(Role role, Action action) {
  return static_cast<int>(role) >= static_cast<int>(RequiredRole(action));
}

const char* ActionText(Action action) {
  switch (action) {
    case Action::kAcceptResult:
      return DRILLCAL_TEXT("accept a result that is not green");
    case Action::kOverrideHeadCheck:
      return DRILLCAL_TEXT("override the head check");
    case Action::kOverridePlausibilityGate:
      return DRILLCAL_TEXT("override the plausibility gate");
    case Action::kResolve:
      return DRILLCAL_TEXT("re-solve a base detection");
    case Action::kChangeTolerances:
      return DRILLCAL_TEXT("change the tolerances");
    case Action::kSignRobotWrite:
      return DRILLCAL_TEXT("sign the writing of a frame to the robot");
    case Action::kManageUsers:
      return DRILLCAL_TEXT("manage users");
  }
  return DRILLCAL_TEXT("do this");
}

std::string AuditName(const SignedInUser& user) {
  return user.name + " (" + RoleName(user.role) + ")";
}

}  // namespace drillcal::auth
