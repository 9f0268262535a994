#include "app/gui/plant_wiring.h"

#include "core/plant/publish_queue.h"
#include "ui/main_window.h"
#include "ui/plant_publisher.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QDir>

namespace drillcal::gui {

PlantPublishing::PlantPublishing(ui::MainWindow& window, ui::Wizard& wizard)
    : QObject(&wizard), window_(window) {
  ui::PlantPublisher* publisher = window.plantPublisher();
  ui::WorkflowController& controller = wizard.controller();
  publisher->watchQueue(
      QDir(controller.sessionDirectory()).filePath(QString::fromLatin1(plant::kQueueFileName)));
  // A session is closed when the wizard's session path changes away from it (a new session
  // started, another resumed, the session left).
  connect(&controller, &ui::WorkflowController::sessionStateChanged, this,
          [this, publisher](const ui::SessionSnapshot& s) {
            if (s.path == open_) return;
            if (!open_.isEmpty()) publisher->enqueueSession(open_);
            open_ = s.path;
          });
  // A head check is a session file of its own, closed when the check ends.
  connect(&controller, &ui::WorkflowController::headCheckDone, this,
          [publisher](const ui::HeadCheckReport& r) {
            if (!r.path.isEmpty()) publisher->enqueueSession(r.path);
          });
  publisher->publishNow();
}

PlantPublishing::~PlantPublishing() {
  if (!open_.isEmpty()) window_.plantPublisher()->queueForLater(open_);
}

}  // namespace drillcal::gui
