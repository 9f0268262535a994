#include "ui/settings_dialog.h"

#include "i18n/language.h"
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStringList>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace drillcal::ui {

SettingsDialog::SettingsDialog(const AppSettings& settings, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Settings - cell configuration"));
  auto* tabs = new QTabWidget(this);

  auto* devices = new QWidget(tabs);
  auto* dform = new QFormLayout(devices);
  cell_ = new QLineEdit(devices);
  dform->addRow(tr("&Cell name:"), cell_);
  robot_ = new QLineEdit(devices);
  robot_->setObjectName(QStringLiteral("RobotAddress"));
  robot_->setPlaceholderText(tr("virtual, or HOST:PORT of KUKAVARPROXY (port 7000)"));
  dform->addRow(tr("&Robot:"), robot_);
  camera_ = new QLineEdit(devices);
  camera_->setPlaceholderText(tr("virtual, or the camera name / HOST"));
  dform->addRow(tr("C&amera:"), camera_);
  laser_ = new QLineEdit(devices);
  laser_->setPlaceholderText(tr("virtual, or HOST:PORT of the DL-EN1 (port 64000)"));
  dform->addRow(tr("&Laser:"), laser_);
  auto* hint =
      new QLabel(tr("Enter <b>virtual</b> to use the simulated device of the virtual cell.<br>"
                    "Robot: HOST:PORT of KUKAVARPROXY (port 7000). Laser: HOST:PORT of the "
                    "Keyence DL-EN1 (port 64000). Camera: the camera's name or address."),
                 devices);
  hint->setWordWrap(true);
  dform->addRow(QString(), hint);
  tabs->addTab(devices, tr("&Devices"));

  auto* files = new QWidget(tabs);
  auto* fform = new QFormLayout(files);
  plate_ = addPath(fform, tr("&Cell configuration file:"), false);
  plate_->setPlaceholderText(
      tr("JSON with plate, taught poses and datum holes; needed for a real cell"));
  scenario_ = addPath(fform, tr("Virtual cell sce&nario:"), false);
  scenario_->setObjectName(QStringLiteral("VirtualScenarioFile"));
  scenario_->setPlaceholderText(
      tr("empty: the default virtual cell; e.g. docs/examples/long_part_scenario.json"));
  zones_ = addPath(fform, tr("Virtual cell &zones:"), false);
  zones_->setObjectName(QStringLiteral("VirtualZonesFile"));
  zones_->setPlaceholderText(
      tr("empty: no zones; e.g. docs/examples/long_part_zones.json (step 4 zone by zone)"));
  sessions_ = addPath(fform, tr("&Session folder:"), true);
  sessions_->setPlaceholderText(tr("empty: the default data folder"));
  tabs->addTab(files, tr("&Files"));

  auto* plant = new QWidget(tabs);
  auto* pform = new QFormLayout(plant);
  plant_uri_ = new QLineEdit(plant);
  plant_uri_->setObjectName(QStringLiteral("PlantDatabaseUri"));
  plant_uri_->setPlaceholderText(
      tr("empty: no plant library; e.g. postgresql://cell3_pc@db.plant/drillcal"));
  pform->addRow(tr("Plant &database URI:"), plant_uri_);
  // The URI's explanation right under it (not under the users' chooser below).
  auto* plant_hint = new QLabel(
      tr("The one setting that points this PC at the plant's PostgreSQL server "
         "(docs/PLANT_LIBRARY.md). Closed sessions are queued and published in the background; "
         "the review can list the library beside a folder. The password belongs in ~/.pgpass, "
         "not here. Reviewers use a login of the read-only role drillcal_reviewer."),
      plant);
  plant_hint->setWordWrap(true);
  pform->addRow(QString(), plant_hint);
  plant_images_ = new QCheckBox(tr("Publish the &images too (about 12 MB per session)"), plant);
  pform->addRow(QString(), plant_images_);
  users_source_ = new QComboBox(plant);
  users_source_->setObjectName(QStringLiteral("UsersSource"));
  users_source_->addItem(tr("This PC's users file"), QString::fromLatin1(kUsersFromFile));
  users_source_->addItem(tr("The plant database (every cell PC's users)"),
                         QString::fromLatin1(kUsersFromPlant));
  const QString users_hint =
      tr("Where sign-in and sign-off look for users and passwords. With the plant database, "
         "nobody can sign in while its server does not answer: there is no fallback to the "
         "PC's file (docs/ROLES.md).");
  users_source_->setToolTip(users_hint);
  pform->addRow(tr("&Users and passwords:"), users_source_);
  auto* users_label = new QLabel(users_hint, plant);
  users_label->setWordWrap(true);
  pform->addRow(QString(), users_label);
  tabs->addTab(plant, tr("&Plant library"));

  auto* tol = new QWidget(tabs);
  auto* tform = new QFormLayout(tol);
  for (const ToleranceField& f : ToleranceFields()) {
    auto* spin = new QDoubleSpinBox(tol);
    const bool deg = QLatin1String(f.unit) == QLatin1String("deg");
    spin->setDecimals(deg ? 3 : 3);
    spin->setRange(0.0, deg ? 45.0 : 1000.0);
    spin->setSingleStep(deg ? 0.1 : 0.01);
    spin->setSuffix(deg ? tr(" deg") : tr(" mm"));
    spin->setMinimumWidth(140);
    tform->addRow(QCoreApplication::translate("AppSettings", f.label) + QLatin1Char(':'), spin);
    tolerances_.push_back(spin);
    connect(spin, &QDoubleSpinBox::valueChanged, this, &SettingsDialog::revalidate);
  }
  auto* tol_hint =
      new QLabel(tr("Changing a tolerance is an engineer's action: OK asks for an engineer's "
                    "sign-in, and the change is recorded with the engineer's name and role and "
                    "every old and new value."),
                 tol);
  tol_hint->setWordWrap(true);
  tform->addRow(QString(), tol_hint);
  tabs->addTab(tol, tr("&Tolerances"));

  auto* lang = new QWidget(tabs);
  auto* lform = new QFormLayout(lang);
  language_ = new QComboBox(lang);
  language_->setObjectName(QStringLiteral("Language"));
  for (const i18n::Language& l : i18n::Languages()) language_->addItem(l.name, l.code);
  lform->addRow(tr("&Language:"), language_);
  auto* lang_hint = new QLabel(tr("The screens, messages and session reports in this language. "
                                  "The change takes effect when drillcal is started again. "
                                  "Session files and exports stay the same in every language."),
                               lang);
  lang_hint->setWordWrap(true);
  lform->addRow(QString(), lang_hint);
  tabs->addTab(lang, tr("L&anguage"));

  problem_ = new QLabel(this);
  problem_->setWordWrap(true);
  problem_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
  buttons_ = new QDialogButtonBox(
      QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons_->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
          &SettingsDialog::restoreDefaults);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(tabs);
  layout->addWidget(problem_);
  layout->addWidget(buttons_);
  for (QLineEdit* e :
       {cell_, robot_, camera_, laser_, plate_, scenario_, zones_, sessions_, plant_uri_})
    connect(e, &QLineEdit::textChanged, this, &SettingsDialog::revalidate);
  connect(users_source_, &QComboBox::currentIndexChanged, this, &SettingsDialog::revalidate);
  setMinimumWidth(720);
  initial_ = settings;
  load(settings);
}

QLineEdit* SettingsDialog::addPath(QFormLayout* form, const QString& label, bool directory) {
  auto* row = new QWidget(form->parentWidget());
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  auto* edit = new QLineEdit(row);
  auto* browse = new QPushButton(tr("Browse..."), row);
  h->addWidget(edit, 1);
  h->addWidget(browse);
  form->addRow(label, row);
  if (auto* l = qobject_cast<QLabel*>(form->labelForField(row))) l->setBuddy(edit);
  connect(browse, &QPushButton::clicked, this, [this, edit, directory] {
    const QString path =
        directory ? QFileDialog::getExistingDirectory(this, tr("Session folder"), edit->text())
                  : QFileDialog::getOpenFileName(this, tr("Cell configuration file"), edit->text(),
                                                 tr("Cell configurations (*.json);;All files (*)"));
    if (!path.isEmpty()) edit->setText(path);
  });
  return edit;
}

void SettingsDialog::load(const AppSettings& s) {
  cell_->setText(s.cell_name);
  robot_->setText(s.robot_address);
  camera_->setText(s.camera_address);
  laser_->setText(s.laser_address);
  plate_->setText(s.cell_config_file);
  scenario_->setText(s.virtual_scenario_file);
  zones_->setText(s.virtual_zones_file);
  sessions_->setText(s.session_directory);
  plant_uri_->setText(s.plant_database_uri);
  plant_images_->setChecked(s.plant_publish_images);
  // An unknown stored value (LoadSettings warned about it) shows as the users file.
  users_source_->setCurrentIndex(std::max(0, users_source_->findData(s.users_source)));
  language_->setCurrentIndex(std::max(0, language_->findData(s.language)));
  const auto& fields = ToleranceFields();
  for (std::size_t i = 0; i < fields.size(); ++i)
    tolerances_[i]->setValue(s.limits.*(fields[i].member));
  revalidate();
}

void SettingsDialog::restoreDefaults() { load(AppSettings{}); }

AppSettings SettingsDialog::settings() const {
  // The settings the dialog has no field for (the users file, the live view's rate) are kept as
  // they were, not reset to their defaults.
  AppSettings s = initial_;
  s.cell_name = cell_->text().trimmed();
  s.robot_address = robot_->text().trimmed();
  s.camera_address = camera_->text().trimmed();
  s.laser_address = laser_->text().trimmed();
  s.cell_config_file = plate_->text().trimmed();
  s.virtual_scenario_file = scenario_->text().trimmed();
  s.virtual_zones_file = zones_->text().trimmed();
  s.session_directory = sessions_->text().trimmed();
  s.plant_database_uri = plant_uri_->text().trimmed();
  s.plant_publish_images = plant_images_->isChecked();
  s.users_source = users_source_->currentData().toString();
  s.language = language_->currentData().toString();
  const auto& fields = ToleranceFields();
  for (std::size_t i = 0; i < fields.size(); ++i)
    s.limits.*(fields[i].member) = tolerances_[i]->value();
  return s;
}

QString SettingsDialog::problem() const { return settings().Validate(); }

std::vector<ToleranceChange> SettingsDialog::toleranceChanges() const {
  return ToleranceChanges(initial_.limits, settings().limits);
}

void SettingsDialog::revalidate() {
  refusal_.clear();  // an edit answers the last refusal
  showProblem();
}

void SettingsDialog::showProblem() {
  const QString p = problem();
  const QString shown = p.isEmpty() ? refusal_ : p;
  problem_->setText(shown);
  problem_->setVisible(!shown.isEmpty());
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(p.isEmpty());
}

void SettingsDialog::accept() {
  if (!problem().isEmpty()) return;
  signer_.reset();
  const std::vector<ToleranceChange> changes = toleranceChanges();
  if (changes.empty()) {
    QDialog::accept();
    return;
  }
  QStringList lines;
  for (const ToleranceChange& c : changes)
    lines << tr("%1: %2 -> %3 %4")
                 .arg(QCoreApplication::translate("AppSettings", c.field->label))
                 .arg(c.old_value, 0, 'f', 3)
                 .arg(c.new_value, 0, 'f', 3)
                 .arg(QLatin1String(c.field->unit))
                 .toHtmlEscaped();
  SignInRequest r;
  r.action = auth::Action::kChangeTolerances;
  r.title = tr("Change the tolerances (engineer)");
  r.text = tr("I change the tolerances of the base detection (used from the next session on):"
              "<br>%1")
               .arg(lines.join(QStringLiteral("<br>")));
  QString last;
  const std::optional<SignedIn> s = AskSignIn(this, r, sign_in_handler_, &last);
  if (!s) {
    refusal_ = last.isEmpty()
                   ? tr("Nothing was applied or saved: changing the tolerances needs an "
                        "engineer's sign-in. Press OK to sign in, or Cancel.")
                   : tr("Nothing was applied or saved: %1 Press OK to sign in again, or Cancel.")
                         .arg(last);
    showProblem();
    return;
  }
  signer_ = s->user;
  QDialog::accept();
}

}  // namespace drillcal::ui
