#include "ui/auth/sign_in.h"

#include "core/auth/user_store.h"
#include "ui/auth/login_dialog.h"

#include "i18n/language.h"

#include <mutex>

namespace drillcal::ui {
namespace {

std::mutex& FileMutex() {
  static std::mutex m;
  return m;
}
QString& FileSetting() {
  static QString path;
  return path;
}

}  // namespace

void SetUsersFile(const QString& path) {
  std::lock_guard<std::mutex> lock(FileMutex());
  FileSetting() = path.trimmed();
}

QString UsersFile() {
  std::lock_guard<std::mutex> lock(FileMutex());
  return FileSetting().isEmpty() ? QString::fromStdString(auth::DefaultUsersFile()) : FileSetting();
}

std::optional<SignedIn> AskSignIn(QWidget* parent, SignInRequest request,
                                  const SignInHandler& handler, QString* last_refusal) {
  auth::UserStore store(UsersFile().toStdString());
  for (int attempt = 0; attempt < 10; ++attempt) {
    const std::optional<SignInAnswer> a =
        handler ? handler(request) : LoginDialog::Ask(parent, request);
    if (!a) break;
    const QString name = a->name.trimmed();
    if (name.isEmpty()) {
      request.refusal = QObject::tr("Type your user name.");
      continue;
    }
    if (request.needs_reason && a->reason.trimmed().isEmpty()) {
      request.refusal = QObject::tr("Say why: the reason is written to the audit log.");
      continue;
    }
    const auth::SignInResult r =
        store.SignIn(name.toStdString(), a->password.toStdString(), request.action);
    if (r.ok()) return SignedIn{*r.user, a->reason.trimmed()};
    request.refusal = i18n::CoreText(r.message);
  }
  if (last_refusal) *last_refusal = request.refusal;
  return std::nullopt;
}

}  // namespace drillcal::ui
