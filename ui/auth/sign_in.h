#pragma once

// Sign-in for the actions that need a role (docs/ROLES.md): the person types a name and a
// password (and, where asked, a reason); core/auth's UserStore verifies them against the PC's
// user store and says whether the role may do the action. The GUI only asks and shows; the name
// recorded in an audit entry is the verified user's (auth::AuditName), never typed text.

#include "core/auth/roles.h"

#include <QString>

#include <functional>
#include <optional>

class QWidget;

namespace drillcal::ui {

// What a sign-in asks for.
struct SignInRequest {
  auth::Action action = auth::Action::kSignRobotWrite;
  QString title;              // the dialog's title ("Accept anyway (engineer)")
  QString text;               // what is signed, in a sentence
  bool needs_reason = false;  // a reason is asked and required too
  QString refusal;            // why the previous attempt was refused (empty the first time)
};

// What the person typed.
struct SignInAnswer {
  QString name;
  QString password;
  QString reason;
};

// Asks once; nullopt when cancelled. The default is LoginDialog; tests answer instead.
using SignInHandler = std::function<std::optional<SignInAnswer>(const SignInRequest& request)>;

// A verified sign-in: who, and the reason given (empty when none was asked).
struct SignedIn {
  auth::SignedInUser user;
  QString reason;
};

// The users file the GUI signs in against (the users_file setting; empty: the default,
// ~/.config/drillcal/users.json). Set by the wizard from the settings, for every screen.
void SetUsersFile(const QString& path);
// The users file in use (never empty).
QString UsersFile();

// Where the users are (AppSettings::users_source, docs/ROLES.md): "file" (the users file above,
// the default) or "plant" (the plant database `plant_uri`). With "plant" and no URI, or any other
// source, every sign-in is refused and says why: never a fallback to the file. Set by the wizard
// from the settings, for every screen.
void SetUsersSource(const QString& source, const QString& plant_uri);
// The source and the plant URI SetUsersSource set ("file" and "" until then).
QString UsersSource();
QString PlantUsersUri();
// Where the sign-in looks, for messages: the users file's path, "plant user database at H:P".
QString UsersLocation();

// Asks (with `handler`, or the dialog when it is empty) until a user whose role may do
// `request.action` signed in, or the person cancels (nullopt; `last_refusal`, when given, holds
// the last refusal). Each refusal is shown with the next question: unknown user, wrong password,
// locked for N s, role too low, no or a damaged users file, an unreachable plant user database.
// At most 10 questions per call. Each answer is verified in a thread of its own: the window keeps
// painting while the store answers (a plant user database up to its connect timeout), user input
// is held meanwhile.
std::optional<SignedIn> AskSignIn(QWidget* parent, SignInRequest request,
                                  const SignInHandler& handler, QString* last_refusal = nullptr);

}  // namespace drillcal::ui
