#pragma once

// The operator's confirmation of a robot write: which controller and base, the value it holds now
// (read first) and the value that replaces it, the change, and the verdict of the frame. "Write
// BASE_DATA[n]" / "Cancel" (the default): Cancel leaves the controller untouched.
#include "core/export/frame_writer.h"

#include <QDialog>

namespace drillcal::ui {

class WriteConfirmDialog : public QDialog {
  Q_OBJECT
 public:
  explicit WriteConfirmDialog(const robot_export::WritePreview& preview, QWidget* parent = nullptr);
  // Asks modally; true only for the write button.
  static bool Ask(const robot_export::WritePreview& preview, QWidget* parent);
};

}  // namespace drillcal::ui
