#pragma once

// A small schematic of the set-up of one wizard step, drawn with QPainter: the measuring head
// (spindle, camera, laser) over the calibration plate, the gauge block, the workpiece with its
// datum holes, or the robot controller receiving the frame.
#include "ui/main_window.h"

#include <QWidget>

namespace drillcal::ui {

class SetupPicture : public QWidget {
  Q_OBJECT
 public:
  explicit SetupPicture(WizardStep step, QWidget* parent = nullptr);
  QSize sizeHint() const override { return {280, 124}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  WizardStep step_;
};

}  // namespace drillcal::ui
