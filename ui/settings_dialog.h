#pragma once

#include "ui/app_settings.h"

#include <QDialog>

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
class SettingsDialog : public QDialog {
  Q_OBJECT
 public:
  explicit SettingsDialog(const AppSettings& settings, QWidget* parent = nullptr);

  // The values as edited (valid when the dialog was accepted).
  AppSettings settings() const;
  // Empty when OK is enabled, else why not.
  QString problem() const;
  // The tolerances changed against the settings the dialog opened with (old -> new), and who
  // changed them ("Changed by", required when any changed).
  std::vector<ToleranceChange> toleranceChanges() const;
  QString changedBy() const;
  // The plant library's URI field (tests).
  QLineEdit* plantUriEdit() const { return plant_uri_; }
  // The virtual cell's scenario and zones file fields (tests).
  QLineEdit* virtualScenarioEdit() const { return scenario_; }
  QLineEdit* virtualZonesEdit() const { return zones_; }
  QComboBox* languageBox() const { return language_; }

 public slots:
  // Puts the defaults into the fields (not saved until OK).
  void restoreDefaults();

 private:
  void load(const AppSettings& s);
  void revalidate();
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
  QComboBox* language_ = nullptr;
  std::vector<QDoubleSpinBox*> tolerances_;
  QLineEdit* changed_by_ = nullptr;
  AppSettings initial_;
  QLabel* problem_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace drillcal::ui
