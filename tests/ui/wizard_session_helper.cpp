// Test helper for the kill/resume test: runs the real MainWindow + wizard on the virtual cell,
// starts a session in the folder given as argument, completes steps 1 and 2 by clicking, prints
// "after step 2: <session file>", starts step 3 and keeps running until it is killed.
#include "tests/ui/wizard_test_util.h"
#include "ui/start_page.h"
#include "ui/vtk_gl_widget.h"
#include "ui/wizard/direction_page.h"
#include "ui/wizard/laser_page.h"
#include "ui/wizard/position_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QApplication>
#include <QPushButton>

#include <cstdio>

int main(int argc, char** argv) {
  using namespace drillcal::ui;
  if (argc != 2) {
    std::fprintf(stderr, "usage: wizard_session_helper SESSION_DIR\n");
    return 2;
  }
  PreInitializeOpenGl(false);
  QApplication app(argc, argv);
  AppSettings settings;
  settings.session_directory = QString::fromLocal8Bit(argv[1]);
  MainWindow window(settings);
  Wizard wizard(window);
  window.resize(1400, 900);
  window.show();
  wizard.controller().setAutoConfirm(true);
  bool ready = false;
  QObject::connect(&wizard, &Wizard::sessionReady, [&] { ready = true; });
  window.startPage()->setRequest({"Virtual cell", "WP-RESUME", "Helper"});
  emit window.startPage()->newSessionRequested(window.startPage()->request());
  if (!test::WaitUntil([&] { return ready; }, 60000)) {
    std::fprintf(stderr, "no session: %s\n", qPrintable(window.startPage()->message()));
    return 1;
  }
  if (!test::ClickAndWait(*wizard.positionPage()) || !test::ClickAndWait(*wizard.directionPage())) {
    std::fprintf(stderr, "steps 1-2 failed\n");
    return 1;
  }
  std::printf("after step 2: %s\n", qPrintable(wizard.controller().sessionPath()));
  std::fflush(stdout);
  window.goToStep(WizardStep::kLaser);
  wizard.laserPage()->measureButton()->click();  // killed somewhere in here
  return app.exec();
}
