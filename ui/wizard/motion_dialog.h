#pragma once

// The operator's confirmation of a robot motion: target pose(s) X Y Z A B C, velocity and why,
// "Move" / "Cancel"; on the virtual cell also "confirm every motion of this step automatically".
#include "ui/wizard/workflow_types.h"

#include <QDialog>

#include <memory>

class QCheckBox;
class QMessageBox;

namespace drillcal::ui {

class MotionDialog : public QDialog {
  Q_OBJECT
 public:
  explicit MotionDialog(const MotionRequest& request, QWidget* parent = nullptr);
  // The operator's answer after exec() (Move with or without the step-wide confirmation).
  MotionAnswer answer() const;
  // Asks modally and returns the answer (Cancel or closing the dialog: move = false).
  static MotionAnswer Ask(const MotionRequest& request, QWidget* parent);

 private:
  QCheckBox* rest_ = nullptr;
};

// The message box that asks the operator to do something by hand (OK / Cancel).
std::unique_ptr<QMessageBox> MakeOperatorBox(const workflow::OperatorRequest& request,
                                             bool virtual_cell, QWidget* parent);
// Asks the operator to do something by hand (place or remove a gauge block); true on OK.
bool AskOperatorAction(const workflow::OperatorRequest& request, bool virtual_cell,
                       QWidget* parent);

}  // namespace drillcal::ui
