#include "ui/auth/sign_in.h"

#include "core/auth/user_store.h"
#include "core/plant/plant_users.h"
#include "ui/auth/login_dialog.h"

#include "i18n/language.h"
#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QtConcurrent/QtConcurrentRun>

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

// The store's answer, verified in a thread of its own while the GUI keeps painting (the camera,
// the device strip): a plant user database that does not answer holds the sign-in up to its
// connect timeout, not the window. Nothing typed or clicked meanwhile is taken (the nested loop
// excludes user input); after 0.4 s a box says what the sign-in waits for.
auth::SignInResult Verify(QWidget* parent, auth::UserDirectory& store, const std::string& name,
                          const std::string& password, auth::Action action) {
  QFuture<auth::SignInResult> answer = QtConcurrent::run(
      [&store, name, password, action] { return store.SignIn(name, password, action); });
  QFutureWatcher<auth::SignInResult> watcher;
  QEventLoop loop;
  QObject::connect(&watcher, &QFutureWatcherBase::finished, &loop, &QEventLoop::quit);
  watcher.setFuture(answer);
  if (!answer.isFinished()) {
    QProgressDialog waiting(
        QObject::tr("Checking the sign-in with %1...").arg(i18n::CoreText(store.Where())),
        QString(), 0, 0, parent);
    waiting.setObjectName(QStringLiteral("SignInWaiting"));
    waiting.setWindowModality(Qt::ApplicationModal);
    waiting.setMinimumDuration(400);
    waiting.setCancelButton(nullptr);
    if (!answer.isFinished()) loop.exec(QEventLoop::ExcludeUserInputEvents);
  }
  return answer.result();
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
        Verify(parent, *store, name.toStdString(), a->password.toStdString(), request.action);
    if (r.ok()) return SignedIn{*r.user, a->reason.trimmed()};
    request.refusal = i18n::CoreText(r.message);
  }
  if (last_refusal) *last_refusal = request.refusal;
  return std::nullopt;
}

}  // namespace drillcal::ui
