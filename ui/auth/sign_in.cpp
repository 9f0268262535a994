#include "ui/auth/sign_in.h"

#include "core/auth/user_store.h"
#include "core/plant/plant_users.h"
#include "ui/auth/login_dialog.h"

#include "i18n/language.h"

#include <memory>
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
// AppSettings::users_source and the plant URI (under FileMutex).
QString& SourceSetting() {
  static QString source = QStringLiteral("file");
  return source;
}
QString& PlantUriSetting() {
  static QString uri;
  return uri;
}

// The store the settings name, or why there is none (`refusal`).
std::unique_ptr<auth::UserDirectory> OpenStore(QString* refusal) {
  QString source, uri;
  {
    std::lock_guard<std::mutex> lock(FileMutex());
    source = SourceSetting();
    uri = PlantUriSetting();
  }
  if (source == QLatin1String("file"))
    return std::make_unique<auth::UserStore>(UsersFile().toStdString());
  if (source == QLatin1String("plant") && !uri.isEmpty())
    return std::make_unique<plant::PlantUsers>(uri.toStdString());
  *refusal = source == QLatin1String("plant")
                 ? QObject::tr(
                       "The settings say the users are in the plant database, but no "
                       "plant database URI is set: nobody can sign in until Settings > "
                       "Plant library names it.")
                 : QObject::tr(
                       "The settings name an unknown place for the users (\"%1\"): "
                       "nobody can sign in until Settings > Plant library says where "
                       "they are.")
                       .arg(source);
  return nullptr;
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

void SetUsersSource(const QString& source, const QString& plant_uri) {
  std::lock_guard<std::mutex> lock(FileMutex());
  SourceSetting() = source.trimmed();
  PlantUriSetting() = plant_uri.trimmed();
}

QString UsersSource() {
  std::lock_guard<std::mutex> lock(FileMutex());
  return SourceSetting();
}

QString PlantUsersUri() {
  std::lock_guard<std::mutex> lock(FileMutex());
  return PlantUriSetting();
}

QString UsersLocation() {
  QString refusal;
  const auto store = OpenStore(&refusal);
  return store ? i18n::CoreText(store->Where()) : refusal;
}

std::optional<SignedIn> AskSignIn(QWidget* parent, SignInRequest request,
                                  const SignInHandler& handler, QString* last_refusal) {
  QString no_store;
  const std::unique_ptr<auth::UserDirectory> store = OpenStore(&no_store);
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
    if (!store) {
      request.refusal = no_store;
      continue;
    }
    const auth::SignInResult r =
        store->SignIn(name.toStdString(), a->password.toStdString(), request.action);
    if (r.ok()) return SignedIn{*r.user, a->reason.trimmed()};
    request.refusal = i18n::CoreText(r.message);
  }
  if (last_refusal) *last_refusal = request.refusal;
  return std::nullopt;
}

}  // namespace drillcal::ui
