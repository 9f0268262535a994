#include "core/auth/roles.h"

namespace drillcal::auth {

const char* RoleName(Role role) {
  switch (role) {
    case Role::kOperator:
      return "operator";
    case Role::kEngineer:
      return "engineer";
    case Role::kAdministrator:
      return "administrator";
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
      return "accept a result that is not green";
    case Action::kOverrideHeadCheck:
      return "override the head check";
    case Action::kOverridePlausibilityGate:
      return "override the plausibility gate";
    case Action::kResolve:
      return "re-solve a base detection";
    case Action::kChangeTolerances:
      return "change the tolerances";
    case Action::kSignRobotWrite:
      return "sign the writing of a frame to the robot";
    case Action::kManageUsers:
      return "manage users";
  }
  return "do this";
}

std::string AuditName(const SignedInUser& user) {
  return user.name + " (" + RoleName(user.role) + ")";
}

}  // namespace drillcal::auth
