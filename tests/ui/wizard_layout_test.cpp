// Every screen after a real session on the virtual cell, at the window sizes the application
// supports (1280x800 and up): no widget clipped (see layout_check.h). Set DRILLCAL_UI_TEST_DUMP=DIR
// to get the screenshots.
#include "tests/ui/layout_check.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/main_window.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/direction_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/laser_page.h"
#include "ui/wizard/position_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <catch2/catch.hpp>

#include <string>

using namespace drillcal;
using namespace drillcal::ui;

TEST_CASE_METHOD(test::WizardWindow, "no screen is clipped at 1280x800, 1600x950 and 1920x1080") {
  wizard.setWriteHandler([](const robot_export::WritePreview&) { return true; });
  REQUIRE(wizard.controller().setAutoConfirm(true));
  wizard.controller().setLiveView(false);
  REQUIRE(test::StartSession(window, wizard));
  REQUIRE(test::Calibrate(wizard));
  window.goToStep(WizardStep::kBase);
  REQUIRE(test::ClickAndWait(*wizard.baseDetectionPage()));
  window.goToStep(WizardStep::kExport);
  REQUIRE(test::ClickAndWait(*wizard.exportPage()));

  for (const QSize size : {QSize(1280, 800), QSize(1600, 950), QSize(1920, 1080)}) {
    window.resize(size);
    for (int i = 0; i < kWizardStepCount; ++i) {
      const auto step = static_cast<WizardStep>(i);
      window.goToStep(step);
      test::Pump(250);
      const std::string where = QStringLiteral("%1 at %2x%3")
                                    .arg(WizardStepSlug(step))
                                    .arg(size.width())
                                    .arg(size.height())
                                    .toStdString();
      INFO(where);
      INFO("window " << window.width() << "x" << window.height() << ", its minimum "
                     << window.minimumSizeHint().width() << "x"
                     << window.minimumSizeHint().height());
      CHECK(window.size() == size);  // no page forces the window larger
      const QStringList clipped = test::ClippedWidgets(&window);
      INFO(clipped.join(QStringLiteral("\n")).toStdString());
      CHECK(clipped.isEmpty());
      test::Dump(window.grab().toImage(), QStringLiteral("layout_%1_%2")
                                              .arg(WizardStepSlug(step))
                                              .arg(size.width())
                                              .toLatin1()
                                              .constData());
    }
  }
}
