#pragma once

#include "ui/app_settings.h"
#include "ui/auth/sign_in.h"

#include <QDialog>

#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QFormLayout;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace drillcal::ui {

// Cell configuration dialog: device addresses, plate definition file, session folder and the
// base-detection tolerances. OK stays disabled while a field is invalid (the reason is shown).
// OK with a changed tolerance asks for an engineer's (or administrator's) sign-in for
// auth::Action::kChangeTolerances (docs/ROLES.md); cancelled or refused, the dialog stays open,
// says why and nothing is accepted.
class SettingsDialog : public QDialog {
  Q_OBJECT
 public:
  explicit SettingsDialog(const AppSettings& settings, QWidget* parent = nullptr);

  // The values as edited (valid when the dialog was accepted).
  AppSettings settings() const;
  // Empty when OK is enabled, else why not.
  QString problem() const;
  // The tolerances changed against the settings the dialog opened with (old -> new).
  std::vector<ToleranceChange> toleranceChanges() const;
  // Who signed the tolerance change (set when the dialog was accepted with changed tolerances).
  const std::optional<auth::SignedInUser>& toleranceSigner() const { return signer_; }
  // Why the last OK was refused (the sign-in was cancelled or refused); empty otherwise.
  const QString& refusal() const { return refusal_; }
  // Asks for the sign-in (default: the login dialog). Tests answer instead.
  void setSignInHandler(SignInHandler handler) { sign_in_handler_ = std::move(handler); }
  // The plant library's URI field (tests).
  QLineEdit* plantUriEdit() const { return plant_uri_; }
  // The virtual cell's scenario and zones file fields (tests).
  QLineEdit* virtualScenarioEdit() const { return scenario_; }
  QLineEdit* virtualZonesEdit() const { return zones_; }
  QComboBox* languageBox() const { return language_; }

 public slots:
  // Puts the defaults into the fields (not saved until OK).
  void restoreDefaults();
  // OK: with changed tolerances only after an engineer signed in.
  void accept() override;

 private:
  void load(const AppSettings& s);
  void revalidate();
  void showProblem();
  QLineEdit* addPath(QFormLayout* form, const QString& label, bool directory);

  QLineEdit* cell_ = nullptr;
  QLineEdit* robot_ = nullptr;
  QLineEdit* camera_ = nullptr;
  QLineEdit* laser_ = nullptr;
  QLineEdit* plate_ = nullptr;
  QLineEdit* scenario_ = nullptr;  // the virtual cell's scenario file
  QLineEdit* zones_ = nullptr;     // the virtual cell's zones file
  QLineEdit* sessions_ = nullptr;
  QLineEdit* plant_uri_ = nullptr;
  QCheckBox* plant_images_ = nullptr;
  QComboBox* users_source_ = nullptr;  // where the users are (AppSettings::users_source)
  QComboBox* language_ = nullptr;
  std::vector<QDoubleSpinBox*> tolerances_;
  AppSettings initial_;
  QLabel* problem_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
  SignInHandler sign_in_handler_;
  std::optional<auth::SignedInUser> signer_;
  QString refusal_;
};

}  // namespace drillcal::ui
