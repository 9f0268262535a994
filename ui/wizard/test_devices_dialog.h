#pragma once

// "Test devices": what each device of the cell answered when it was read once (the same checks as
// the pre-flight at session start), with what to do where a check failed. Read-only: nothing is
// moved or written.
#include "ui/wizard/workflow_types.h"

#include <QDialog>

class QLabel;
class QPushButton;
class QTableWidget;

namespace drillcal::ui {

class TestDevicesDialog : public QDialog {
  Q_OBJECT
 public:
  explicit TestDevicesDialog(QWidget* parent = nullptr);
  // Shows `report` (replaces the previous one).
  void showReport(const DeviceTestReport& report);
  // Waiting for the devices' answers.
  void setRunning();
  QTableWidget* table() const { return table_; }
  QString summary() const;

 signals:
  // "Test again" pressed.
  void testRequested();

 private:
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPushButton* again_ = nullptr;
};

}  // namespace drillcal::ui
