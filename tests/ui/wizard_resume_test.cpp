// Kill and resume: a wizard process is killed (SIGKILL) after step 2; a new MainWindow offers the
// interrupted session, resumes it at step 3 with steps 1-2 shown, finishes it, and steps 1-2 were
// not measured again.
#include "core/session/session_check.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/start_page.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/direction_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/laser_page.h"
#include "ui/wizard/position_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QProcess>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <signal.h>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

TEST_CASE("a session killed after step 2 is offered, resumed at step 3 and finished") {
  test::App();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  QProcess helper;
  helper.setProcessChannelMode(QProcess::SeparateChannels);
  helper.start(QStringLiteral(WIZARD_HELPER), {dir.path()});
  REQUIRE(helper.waitForStarted(10000));
  QString path;
  REQUIRE(WaitUntil(
      [&] {
        helper.waitForReadyRead(20);
        while (helper.canReadLine()) {
          const QString line = QString::fromLocal8Bit(helper.readLine()).trimmed();
          if (line.startsWith("after step 2: ")) path = line.mid(14);
        }
        return !path.isEmpty() || helper.state() == QProcess::NotRunning;
      },
      120000));
  INFO(helper.readAllStandardError().toStdString());
  REQUIRE_FALSE(path.isEmpty());
  ::kill(static_cast<pid_t>(helper.processId()), SIGKILL);
  REQUIRE(helper.waitForFinished(10000));
  CHECK(helper.exitStatus() == QProcess::CrashExit);

  const int position_before = CountMeasurements(path, session::Step::kPositionCalibration);
  const int direction_before = CountMeasurements(path, session::Step::kDirectionCalibration);
  REQUIRE(position_before > 0);
  REQUIRE(direction_before > 0);

  MainWindow window(test::TestSettings(dir));
  Wizard wizard(window);
  window.resize(1600, 950);
  window.show();
  // The interrupted session is offered on the start page.
  CHECK(wizard.offerResumableSession() == path);
  REQUIRE(window.startPage()->offersResume());
  wizard.controller().setAutoConfirm(true);
  wizard.setWriteHandler([](const robot_export::WritePreview&) { return true; });
  bool ready = false;
  QObject::connect(&wizard, &Wizard::sessionReady, [&] { ready = true; });
  QPushButton* resume = FindButton(window.startPage(), QStringLiteral("Resume session"));
  REQUIRE(resume != nullptr);
  QTest::mouseClick(resume, Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return ready; }, 60000));
  CHECK(wizard.controller().sessionPath() == path);

  // Resumed at step 3, with the results of steps 1 and 2 on their pages.
  CHECK(window.currentStep() == WizardStep::kLaser);
  REQUIRE(wizard.positionPage()->acceptance().has_value());
  REQUIRE(wizard.directionPage()->acceptance().has_value());
  CHECK(wizard.positionPage()->summaryText().contains("px/mm"));
  // Step 1's hole table as it was measured: fit residual and sigma per hole, not "-".
  auto* holes = wizard.positionPage()->findChild<QTableWidget*>();
  REQUIRE(holes != nullptr);
  REQUIRE(holes->rowCount() >= 4);
  for (int r = 0; r < holes->rowCount(); ++r) {
    INFO("row " << r << " " << holes->item(r, 0)->text().toStdString());
    CHECK(holes->item(r, 3)->text() != "-");
    CHECK(holes->item(r, 5)->text() != "-");
  }
  CHECK_FALSE(wizard.laserPage()->acceptance().has_value());

  REQUIRE(ClickAndWait(*wizard.laserPage()));
  window.goToStep(WizardStep::kBase);
  REQUIRE(ClickAndWait(*wizard.baseDetectionPage()));
  const auto report =
      nlohmann::json::parse(wizard.baseDetectionPage()->outcome()->truth_report_json.toStdString());
  const double lsq_error = report.at("frames").at("lsq").at("max_error_mm").get<double>();
  INFO("lsq error at the holes after resuming " << lsq_error << " mm");
  CHECK(lsq_error < 0.1);
  window.goToStep(WizardStep::kExport);
  REQUIRE(ClickAndWait(*wizard.exportPage()));
  INFO(wizard.exportPage()->outcomeText().toStdString());
  CHECK(wizard.exportPage()->outcomeText().contains("Written and verified"));
  CHECK(wizard.exportPage()->acceptance()->verdict ==
        wizard.exportPage()->frame()->acceptance.verdict);

  // Steps 1 and 2 were not measured again; the session is complete.
  CHECK(CountMeasurements(path, session::Step::kPositionCalibration) == position_before);
  CHECK(CountMeasurements(path, session::Step::kDirectionCalibration) == direction_before);
  CHECK(CountMeasurements(path, session::Step::kBaseDetection) > 0);
  auto check = session::CheckSession(path.toStdString());
  REQUIRE(check.ok());
  INFO(check->message);
  CHECK(check->resume.complete);
}
