// Test helper for the kill/resume tests: runs the real MainWindow + wizard on the virtual cell and
// starts a session in the folder given as argument.
//   SESSION_DIR          completes steps 1 and 2 by clicking, prints "after step 2: <session
//   file>",
//                        starts step 3 and keeps running until it is killed.
//   SESSION_DIR holes N  completes steps 1-3, starts step 4 and, when its N-th datum hole is
//                        measured, prints "after hole N: <session file>" and kills itself (SIGKILL:
//                        no close, no destructor), as a crash or power cut in the middle of step 4.
#include "tests/ui/wizard_test_util.h"
#include "ui/start_page.h"
#include "ui/vtk_gl_widget.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/direction_page.h"
#include "ui/wizard/laser_page.h"
#include "ui/wizard/position_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QApplication>
#include <QPushButton>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  using namespace drillcal::ui;
  const int kill_after_holes =
      argc == 4 && std::string(argv[2]) == "holes" ? std::atoi(argv[3]) : 0;
  if (argc != 2 && kill_after_holes <= 0) {
    std::fprintf(stderr, "usage: wizard_session_helper SESSION_DIR [holes N]\n");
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
  if (kill_after_holes > 0) {
    if (!test::ClickAndWait(*wizard.laserPage())) {
      std::fprintf(stderr, "step 3 failed\n");
      return 1;
    }
    int holes = 0;
    QObject::connect(&wizard.controller(), &WorkflowController::datumHoleMeasured, [&] {
      if (++holes < kill_after_holes) return;
      std::printf("after hole %d: %s\n", holes, qPrintable(wizard.controller().sessionPath()));
      std::fflush(stdout);
      ::raise(SIGKILL);
    });
    window.goToStep(WizardStep::kBase);
    wizard.baseDetectionPage()->measureButton()->click();  // killed in here
    return app.exec();
  }
  std::printf("after step 2: %s\n", qPrintable(wizard.controller().sessionPath()));
  std::fflush(stdout);
  window.goToStep(WizardStep::kLaser);
  wizard.laserPage()->measureButton()->click();  // killed somewhere in here
  return app.exec();
}
