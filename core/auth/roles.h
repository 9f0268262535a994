#pragma once

// The roles of drillcal's users and which action needs which role (docs/ROLES.md). The one place
// of these rules: the GUI and the CLI ask here, they never decide themselves.

#include <optional>
#include <string>
#include <string_view>

namespace drillcal::auth {

// A user's role; each role may do everything the roles below it may.
enum class Role { kOperator, kEngineer, kAdministrator };

// "operator", "engineer", "administrator".
const char* RoleName(Role role);
// The role of a name as RoleName writes it (nullopt for anything else).
std::optional<Role> ParseRole(std::string_view name);

// What a signed-in person does.
enum class Action {
  kAcceptResult,              // accept a step verdict that is not green (amber or red)
  kOverrideHeadCheck,         // run base detection although the head check found a drift
  kOverridePlausibilityGate,  // write or export a correction beyond the plausibility limits
  kResolve,                   // re-solve a stored base detection, change its check holes
  kChangeTolerances,          // change the green/amber/red tolerances
  kSignRobotWrite,            // the electronic sign-off of a frame written to the robot
  kManageUsers,               // add or remove users, set passwords
};

// The lowest role allowed to do `action`.
Role RequiredRole(Action action);
// True when `role` may do `action`.
bool Allows(Role role, Action action);
// What the action is, for messages: "accept a result that is not green".
const char* ActionText(Action action);

// Someone whose password was verified.
struct SignedInUser {
  std::string name;
  Role role = Role::kOperator;
};

// The form of a signed-in user in audit entries: "Eva Engineer (engineer)".
std::string AuditName(const SignedInUser& user);

}  // namespace drillcal::auth
