#pragma once
// The plant library's background publishing wired to the wizard (docs/PLANT_LIBRARY.md, "The
// queue"): every session the wizard closes and every head-check session it stores is queued
// with the window's publisher, which retries in the background; the session folder's queue of
// earlier runs is worked from the start, and a session still open when the wizard goes (the
// application quits) is queued for the next start.

#include <QObject>
#include <QString>

namespace drillcal::ui {
class MainWindow;
class Wizard;
}  // namespace drillcal::ui

namespace drillcal::gui {

class PlantPublishing : public QObject {
 public:
  // Wires `window`'s publisher to `wizard`'s controller and works the session folder's queue now.
  // A child of `wizard`: it goes with the wizard (after the wizard's worker closed the session),
  // and then queues the session that was still open.
  PlantPublishing(ui::MainWindow& window, ui::Wizard& wizard);
  ~PlantPublishing() override;

  // The session file open in the wizard now (empty: none).
  const QString& openSession() const { return open_; }

 private:
  ui::MainWindow& window_;
  QString open_;
};

}  // namespace drillcal::gui
