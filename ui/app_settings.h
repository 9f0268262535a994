#pragma once

#include "core/auth/roles.h"
#include "core/basedetect/acceptance.h"

#include <QString>
#include <QStringList>

#include <vector>

class QSettings;

namespace drillcal::ui {

// The highest live_max_fps the settings accept.
inline constexpr int kMaxLiveFps = 240;

// The values of AppSettings::users_source.
inline constexpr const char* kUsersFromFile = "file";
inline constexpr const char* kUsersFromPlant = "plant";

// Device address meaning "the simulator of the virtual cell".
inline constexpr const char* kVirtualAddress = "virtual";

// The cell configuration the operator application starts with (stored with QSettings; each
// session stores the limits it ran with).
struct AppSettings {
  QString cell_name = QStringLiteral("Virtual cell");
  // Device addresses: "virtual" for the simulator, otherwise HOST:PORT (robot: KUKAVARPROXY,
  // laser: Keyence DL-EN1) or a camera URI; parsed by devices/ when a session starts.
  QString robot_address = QString::fromLatin1(kVirtualAddress);
  QString camera_address = QString::fromLatin1(kVirtualAddress);
  QString laser_address = QString::fromLatin1(kVirtualAddress);
  // JSON cell configuration (CellConfig: plate, taught poses, head mounting, datum and program
  // holes); required for a real cell, ignored by the virtual cell (which has its own).
  QString cell_config_file;
  // The virtual cell's scenario (docs/SCENARIO.md, as `drillcal-cli simulate --scenario`): its
  // datum holes, errors and noise; empty: the default virtual cell. Ignored by a real cell.
  QString virtual_scenario_file;
  // The virtual cell's compensation zones (docs/CELL_CONFIG.md, "Zones"; as `drillcal-cli simulate
  // --zones`): a JSON file of zones over the scenario's datum holes, put on the virtual cell's
  // configuration; empty: no zones. Stored as cell/virtual_zones. Ignored by a real cell (its cell
  // configuration file holds its zones).
  QString virtual_zones_file;
  QString session_directory;  // empty: the default data location
  // The PC's user store for sign-in and sign-off (docs/ROLES.md); empty: the default,
  // ~/.config/drillcal/users.json. Stored as auth/users_file.
  QString users_file;
  // Where the users are (docs/ROLES.md): kUsersFromFile (users_file) or kUsersFromPlant (the
  // plant database of plant_database_uri, docs/PLANT_LIBRARY.md "Users"; never a fallback to the
  // file). Stored as auth/users_source.
  QString users_source = QString::fromLatin1("file");
  // The live view's highest frame rate between steps (each frame rendered, sent and searched for
  // holes costs CPU); 0: as fast as the camera delivers. Stored as camera/live_max_fps.
  int live_max_fps = 15;
  BaseAcceptanceLimits limits;  // green/amber/red limits of the base-detection gate, mm and deg
  // The plant library (docs/PLANT_LIBRARY.md): the one setting that points this PC at the plant's
  // PostgreSQL server, a libpq URI ("postgresql://cell3_pc@db.plant/drillcal"; the password in
  // ~/.pgpass, never here). Empty: no plant library (sessions are not published, the review reads
  // folders only). Stored as plant/database_uri. plant/publish_images: publish the images too.
  QString plant_database_uri;
  bool plant_publish_images = false;
  // The interface language ("en", "de"; i18n/language.h). Stored as ui/language; it takes effect
  // at the next start (the screens are built in one language).
  QString language = QStringLiteral("en");

  // Empty when every field is usable, else one sentence naming the first bad field.
  QString Validate() const;
};

// One tolerance of BaseAcceptanceLimits: settings key, label for the dialog, unit, member.
struct ToleranceField {
  const char* key;    // "rms_green_mm"
  const char* label;  // "Fit RMS, green below"
  const char* unit;   // "mm" or "deg"
  double BaseAcceptanceLimits::*member;
};
// Every tolerance the settings store, in dialog order.
const std::vector<ToleranceField>& ToleranceFields();

// One tolerance changed in the settings: which, old and new value.
struct ToleranceChange {
  const ToleranceField* field = nullptr;
  double old_value = 0, new_value = 0;
};
// The tolerances that differ between `before` and `after`.
std::vector<ToleranceChange> ToleranceChanges(const BaseAcceptanceLimits& before,
                                              const BaseAcceptanceLimits& after);
// "Fit RMS, green below 0.050 -> 0.040 mm; ..." for the audit log and messages.
QString DescribeToleranceChanges(const std::vector<ToleranceChange>& changes);
// Appends the change (time, who signed it - auth::AuditName "Eva Engineer (engineer)" as "who",
// the name and role as "signed_by" and "role" -, old -> new per tolerance) as one JSON line to the
// PC's tolerance log `path` (created when missing); false with `error` set when it cannot be
// written.
bool AppendToleranceLog(const QString& path, const auth::SignedInUser& who,
                        const std::vector<ToleranceChange>& changes, QString* error);
// The PC's tolerance log: AppDataLocation/tolerance_changes.jsonl.
QString ToleranceLogPath();

// True for the simulator address ("virtual", any case, surrounding blanks ignored).
bool IsVirtualAddress(const QString& address);
// True when at least one device of the cell is simulated.
bool UsesVirtualCell(const AppSettings& settings);

// Empty for an empty or usable plant database URI, else one sentence (a bad URI, a password in
// it: the settings file is plain text, the password belongs in ~/.pgpass).
QString PlantUriProblem(const QString& uri);

// Reads the settings; a stored value that is missing keeps its default, one that is unreadable
// or invalid keeps its default and adds a sentence to `warnings` (when given).
AppSettings LoadSettings(QSettings& store, QStringList* warnings = nullptr);
// Writes every field.
void SaveSettings(const AppSettings& settings, QSettings& store);

}  // namespace drillcal::ui
