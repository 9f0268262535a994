#include "ui/app_settings.h"

#include "core/plant/library_session_file.h"

#include "i18n/language.h"
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>
#include <QStandardPaths>

#include <cmath>
#include <vector>

namespace drillcal::ui {
const std::vector<ToleranceField>& ToleranceFields() {
  static const std::vector<ToleranceField> fields = {
      {"rms_green_mm", QT_TRANSLATE_NOOP("AppSettings", "Fit RMS, green below"), "mm",
       &BaseAcceptanceLimits::rms_green_mm},
      {"rms_red_mm", QT_TRANSLATE_NOOP("AppSettings", "Fit RMS, red above"), "mm",
       &BaseAcceptanceLimits::rms_red_mm},
      {"max_green_mm", QT_TRANSLATE_NOOP("AppSettings", "Largest residual, green below"), "mm",
       &BaseAcceptanceLimits::max_green_mm},
      {"max_red_mm", QT_TRANSLATE_NOOP("AppSettings", "Largest residual, red above"), "mm",
       &BaseAcceptanceLimits::max_red_mm},
      {"distance_green_mm", QT_TRANSLATE_NOOP("AppSettings", "Hole distance error, green below"),
       "mm", &BaseAcceptanceLimits::distance_green_mm},
      {"distance_red_mm", QT_TRANSLATE_NOOP("AppSettings", "Hole distance error, red above"), "mm",
       &BaseAcceptanceLimits::distance_red_mm},
      {"target_sigma_green_mm",
       QT_TRANSLATE_NOOP("AppSettings", "Predicted target error, green below"), "mm",
       &BaseAcceptanceLimits::target_sigma_green_mm},
      {"target_sigma_red_mm", QT_TRANSLATE_NOOP("AppSettings", "Predicted target error, red above"),
       "mm", &BaseAcceptanceLimits::target_sigma_red_mm},
      {"plausible_translation_mm",
       QT_TRANSLATE_NOOP("AppSettings", "Plausible frame translation, red above"), "mm",
       &BaseAcceptanceLimits::plausible_translation_mm},
      {"plausible_rotation_deg",
       QT_TRANSLATE_NOOP("AppSettings", "Plausible frame rotation, red above"), "deg",
       &BaseAcceptanceLimits::plausible_rotation_deg},
  };
  return fields;
}

bool IsVirtualAddress(const QString& address) {
  return address.trimmed().compare(QLatin1String(kVirtualAddress), Qt::CaseInsensitive) == 0;
}

bool UsesVirtualCell(const AppSettings& s) {
  return IsVirtualAddress(s.robot_address) || IsVirtualAddress(s.camera_address) ||
         IsVirtualAddress(s.laser_address);
}

QString PlantUriProblem(const QString& uri) {
  if (uri.trimmed().isEmpty()) return {};
  const Status s = plant::CheckPlantUri(uri.trimmed().toStdString());
  if (s.ok()) return {};
  return QCoreApplication::translate("AppSettings", "Plant database URI: %1.")
      .arg(i18n::CoreText(s.error().message));
}

QString AppSettings::Validate() const {
  if (cell_name.trimmed().isEmpty())
    return QCoreApplication::translate("AppSettings",
                                       "The cell name is empty; give the cell a name.");
  const std::pair<const char*, const QString*> devices[] = {
      {QT_TRANSLATE_NOOP("AppSettings", "robot"), &robot_address},
      {QT_TRANSLATE_NOOP("AppSettings", "camera"), &camera_address},
      {QT_TRANSLATE_NOOP("AppSettings", "laser"), &laser_address}};
  for (const auto& [name, address] : devices)
    if (address->trimmed().isEmpty())
      return QCoreApplication::translate("AppSettings",
                                         "The %1 address is empty; enter HOST:PORT or \"virtual\".")
          .arg(QCoreApplication::translate("AppSettings", name));
  const int virtual_devices = (IsVirtualAddress(robot_address) ? 1 : 0) +
                              (IsVirtualAddress(camera_address) ? 1 : 0) +
                              (IsVirtualAddress(laser_address) ? 1 : 0);
  if (virtual_devices != 0 && virtual_devices != 3)
    return QCoreApplication::translate(
        "AppSettings",
        "Robot, camera and laser must be all \"virtual\" (the simulated cell) or all real "
        "device addresses; mixing them is not supported.");
  if (virtual_devices == 0) {
    // One address for two devices is a typing or wiring mistake (the laser answering for the
    // camera looked green until step 3): refused here, not at the next session.
    const auto host_port = [](QString a) {
      a = a.trimmed();
      const int scheme = a.indexOf(QStringLiteral("://"));
      return scheme >= 0 ? a.mid(scheme + 3) : a;
    };
    const QString r = host_port(robot_address), c = host_port(camera_address),
                  l = host_port(laser_address);
    if (r == c || r == l || c == l)
      return QCoreApplication::translate(
                 "AppSettings",
                 "Two devices have the same address (robot %1, camera %2, laser %3): "
                 "each device needs its own.")
          .arg(r, c, l);
  }
  if (const QString p = PlantUriProblem(plant_database_uri); !p.isEmpty()) return p;
  if (users_source != QLatin1String(kUsersFromFile) &&
      users_source != QLatin1String(kUsersFromPlant))
    return QCoreApplication::translate("AppSettings",
                                       "The users are in \"%1\": that is neither the users file "
                                       "(file) nor the plant database (plant).")
        .arg(users_source);
  if (users_source == QLatin1String(kUsersFromPlant) && plant_database_uri.trimmed().isEmpty())
    return QCoreApplication::translate("AppSettings",
                                       "The users are in the plant database, but no plant "
                                       "database URI is set.");
  if (!i18n::IsKnownLanguage(language))
    return QCoreApplication::translate("AppSettings",
                                       "The language \"%1\" is not one drillcal speaks (en, de).")
        .arg(language);
  if (live_max_fps < 0 || live_max_fps > kMaxLiveFps)
    return QCoreApplication::translate(
               "AppSettings",
               "The live view rate must be 0 (the camera's rate) to %1 frames per second.")
        .arg(kMaxLiveFps);
  for (const ToleranceField& f : ToleranceFields()) {
    const double v = limits.*(f.member);
    if (!std::isfinite(v) || !(v > 0))
      return QCoreApplication::translate("AppSettings",
                                         "The tolerance \"%1\" must be a positive number of %2.")
          .arg(QCoreApplication::translate("AppSettings", f.label), QLatin1String(f.unit));
  }
  const std::pair<double, double> pairs[] = {
      {limits.rms_green_mm, limits.rms_red_mm},
      {limits.max_green_mm, limits.max_red_mm},
      {limits.distance_green_mm, limits.distance_red_mm},
      {limits.target_sigma_green_mm, limits.target_sigma_red_mm}};
  const char* names[] = {QT_TRANSLATE_NOOP("AppSettings", "fit RMS"),
                         QT_TRANSLATE_NOOP("AppSettings", "largest residual"),
                         QT_TRANSLATE_NOOP("AppSettings", "hole distance"),
                         QT_TRANSLATE_NOOP("AppSettings", "predicted target error")};
  for (int i = 0; i < 4; ++i)
    if (!(pairs[i].first < pairs[i].second))
      return QCoreApplication::translate("AppSettings",
                                         "The %1 green limit must be smaller than its red limit.")
          .arg(QCoreApplication::translate("AppSettings", names[i]));
  return {};
}

AppSettings LoadSettings(QSettings& store, QStringList* warnings) {
  AppSettings s;
  auto text = [&](const char* key, QString& out) {
    if (store.contains(QLatin1String(key))) out = store.value(QLatin1String(key)).toString();
  };
  text("cell/name", s.cell_name);
  text("devices/robot", s.robot_address);
  text("devices/camera", s.camera_address);
  text("devices/laser", s.laser_address);
  text("cell/config_file", s.cell_config_file);
  text("cell/virtual_scenario", s.virtual_scenario_file);
  text("cell/virtual_zones", s.virtual_zones_file);
  text("sessions/directory", s.session_directory);
  text("auth/users_file", s.users_file);
  text("auth/users_source", s.users_source);
  text("plant/database_uri", s.plant_database_uri);
  text("ui/language", s.language);
  if (const QString p = PlantUriProblem(s.plant_database_uri); !p.isEmpty()) {
    // Only this setting is dropped (the rest of the cell's settings stay).
    if (warnings)
      warnings->append(p + QCoreApplication::translate(
                               "AppSettings", " The plant library is off until it is set again."));
    s.plant_database_uri.clear();
  }
  s.plant_publish_images = store.value(QStringLiteral("plant/publish_images"), false).toBool();
  if (store.contains(QStringLiteral("camera/live_max_fps"))) {
    bool ok = false;
    const int fps = store.value(QStringLiteral("camera/live_max_fps")).toInt(&ok);
    if (ok && fps >= 0 && fps <= kMaxLiveFps) {
      s.live_max_fps = fps;
    } else if (warnings) {
      warnings->append(
          QCoreApplication::translate("AppSettings",
                                      "Stored live view rate \"%1\" is not a whole number of "
                                      "frames per second from 0 to %2; using %3.")
              .arg(store.value(QStringLiteral("camera/live_max_fps")).toString())
              .arg(kMaxLiveFps)
              .arg(s.live_max_fps));
    }
  }
  for (const ToleranceField& f : ToleranceFields()) {
    const QString key = QStringLiteral("tolerances/") + QLatin1String(f.key);
    if (!store.contains(key)) continue;
    bool ok = false;
    const double v = store.value(key).toDouble(&ok);
    if (ok && std::isfinite(v) && v > 0) {
      s.limits.*(f.member) = v;
    } else if (warnings) {
      warnings->append(
          QCoreApplication::translate(
              "AppSettings",
              "Stored tolerance \"%1\" (%2) is not a positive number; using the default %3.")
              .arg(QCoreApplication::translate("AppSettings", f.label), store.value(key).toString())
              .arg(s.limits.*(f.member)));
    }
  }
  // Where the users are is checked on its own: an unknown source, or the plant without a URI, is
  // kept as it is, so sign-in refuses and says why (never a fallback to the users file).
  AppSettings rest = s;
  rest.users_source = QString::fromLatin1(kUsersFromFile);
  const QString problem = rest.Validate();
  if (!problem.isEmpty()) {
    if (warnings)
      warnings->append(
          QCoreApplication::translate("AppSettings",
                                      "Stored settings are inconsistent (%1); using the defaults.")
              .arg(problem));
    AppSettings defaults;
    defaults.users_source = s.users_source;
    return defaults;
  }
  if (const QString users = s.Validate(); !users.isEmpty() && warnings)
    warnings->append(
        users + QCoreApplication::translate(
                    "AppSettings", " Nobody can sign in until it is set again in the settings."));
  return s;
}

void SaveSettings(const AppSettings& s, QSettings& store) {
  store.setValue(QStringLiteral("cell/name"), s.cell_name);
  store.setValue(QStringLiteral("devices/robot"), s.robot_address);
  store.setValue(QStringLiteral("devices/camera"), s.camera_address);
  store.setValue(QStringLiteral("devices/laser"), s.laser_address);
  store.setValue(QStringLiteral("cell/config_file"), s.cell_config_file);
  store.setValue(QStringLiteral("cell/virtual_scenario"), s.virtual_scenario_file);
  store.setValue(QStringLiteral("cell/virtual_zones"), s.virtual_zones_file);
  store.setValue(QStringLiteral("sessions/directory"), s.session_directory);
  store.setValue(QStringLiteral("auth/users_file"), s.users_file);
  store.setValue(QStringLiteral("auth/users_source"), s.users_source);
  store.setValue(QStringLiteral("plant/database_uri"), s.plant_database_uri);
  store.setValue(QStringLiteral("plant/publish_images"), s.plant_publish_images);
  store.setValue(QStringLiteral("ui/language"), s.language);
  store.setValue(QStringLiteral("camera/live_max_fps"), s.live_max_fps);
  for (const ToleranceField& f : ToleranceFields())
    store.setValue(QStringLiteral("tolerances/") + QLatin1String(f.key), s.limits.*(f.member));
  store.sync();
}

}  // namespace drillcal::ui

namespace drillcal::ui {

std::vector<ToleranceChange> ToleranceChanges(const BaseAcceptanceLimits& before,
                                              const BaseAcceptanceLimits& after) {
  std::vector<ToleranceChange> out;
  for (const ToleranceField& f : ToleranceFields()) {
    const double a = before.*(f.member), b = after.*(f.member);
    if (a != b) out.push_back({&f, a, b});
  }
  return out;
}

QString DescribeToleranceChanges(const std::vector<ToleranceChange>& changes) {
  QStringList parts;
  for (const auto& c : changes)
    parts << QStringLiteral("%1 %2 -> %3 %4")
                 .arg(QLatin1String(c.field->label))
                 .arg(c.old_value, 0, 'f', 3)
                 .arg(c.new_value, 0, 'f', 3)
                 .arg(QLatin1String(c.field->unit));
  return parts.join(QStringLiteral("; "));
}

bool AppendToleranceLog(const QString& path, const auth::SignedInUser& who,
                        const std::vector<ToleranceChange>& changes, QString* error) {
  QDir().mkpath(QFileInfo(path).absolutePath());
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Text)) {
    if (error) *error = QStringLiteral("%1: %2").arg(path, f.errorString());
    return false;
  }
  QJsonArray list;
  for (const auto& c : changes)
    list.append(QJsonObject{{QStringLiteral("tolerance"), QLatin1String(c.field->key)},
                            {QStringLiteral("old"), c.old_value},
                            {QStringLiteral("new"), c.new_value},
                            {QStringLiteral("unit"), QLatin1String(c.field->unit)}});
  const QJsonObject entry{
      {QStringLiteral("at_utc"), QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)},
      {QStringLiteral("who"), QString::fromStdString(auth::AuditName(who))},
      {QStringLiteral("signed_by"), QString::fromStdString(who.name)},
      {QStringLiteral("role"), QLatin1String(auth::RoleName(who.role))},
      {QStringLiteral("changes"), list}};
  const QByteArray line = QJsonDocument(entry).toJson(QJsonDocument::Compact) + '\n';
  if (f.write(line) != line.size() || !f.flush()) {
    if (error) *error = QStringLiteral("%1: %2").arg(path, f.errorString());
    return false;
  }
  return true;
}

QString ToleranceLogPath() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/tolerance_changes.jsonl");
}

}  // namespace drillcal::ui
