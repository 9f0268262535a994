// Kill and resume: a wizard process is killed (SIGKILL) after step 2; a new MainWindow offers the
// interrupted session, resumes it at step 3 with steps 1-2 shown, finishes it, and steps 1-2 were
// not measured again. And one killed in step 4 after two datum holes resumes with them kept.
#include "core/session/measurement_kinds.h"
#include "core/session/session_check.h"
#include "core/session/session_reader.h"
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

#include <algorithm>
#include <string>
#include <vector>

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
  wizard.setSignOffHandler(test::SignInAs(test::kOperator, test::kOperatorPassword, QString()));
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

namespace {
// The hole id of every datum hole observation stored in the session, in order.
std::vector<std::string> HoleObservations(const QString& path) {
  std::vector<std::string> ids;
  auto reader = session::SessionReader::Open(path.toStdString());
  REQUIRE(reader.ok());
  auto m = (*reader)->Measurements(session::Step::kBaseDetection, session::kinds::kHoleObservation);
  REQUIRE(m.ok());
  for (const auto& rec : *m) ids.push_back(rec.payload.at("hole_id").get<std::string>());
  return ids;
}
}  // namespace

TEST_CASE("a session killed after two datum holes resumes step 4 with those holes kept") {
  test::App();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  QProcess helper;
  helper.setProcessChannelMode(QProcess::SeparateChannels);
  helper.start(QStringLiteral(WIZARD_HELPER),
               {dir.path(), QStringLiteral("holes"), QStringLiteral("2")});
  REQUIRE(helper.waitForStarted(10000));
  REQUIRE(helper.waitForFinished(240000));  // it kills itself after the second hole
  const QString out = QString::fromLocal8Bit(helper.readAllStandardOutput());
  INFO(out.toStdString() << helper.readAllStandardError().toStdString());
  CHECK(helper.exitStatus() == QProcess::CrashExit);
  const qsizetype at = out.indexOf(QStringLiteral("after hole 2: "));
  REQUIRE(at >= 0);
  const QString path = out.mid(at + 14).section(QLatin1Char('\n'), 0, 0).trimmed();
  const std::vector<std::string> before = HoleObservations(path);
  // The kill lands while the worker goes on to the third hole: two or three were stored.
  REQUIRE(before.size() >= 2);
  REQUIRE(before.size() <= 3);
  const int laser_before = CountMeasurements(path, session::Step::kLaserCalibration);

  MainWindow window(test::TestSettings(dir));
  Wizard wizard(window);
  window.resize(1600, 950);
  window.show();
  CHECK(wizard.offerResumableSession() == path);
  wizard.controller().setAutoConfirm(true);
  bool ready = false;
  QObject::connect(&wizard, &Wizard::sessionReady, [&] { ready = true; });
  QPushButton* resume = FindButton(window.startPage(), QStringLiteral("Resume session"));
  REQUIRE(resume != nullptr);
  QTest::mouseClick(resume, Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return ready; }, 60000));
  // Resumed on the base page, which says what it keeps.
  CHECK(window.currentStep() == WizardStep::kBase);
  INFO("base page: " << wizard.baseDetectionPage()->message().toStdString());
  CHECK(wizard.baseDetectionPage()->message().contains(QStringLiteral("before the interruption")));
  REQUIRE(ClickAndWait(*wizard.baseDetectionPage()));
  const auto report =
      nlohmann::json::parse(wizard.baseDetectionPage()->outcome()->truth_report_json.toStdString());
  const double lsq_error = report.at("frames").at("lsq").at("max_error_mm").get<double>();
  INFO("lsq error at the holes after resuming step 4: " << lsq_error << " mm");
  CHECK(lsq_error < 0.1);

  // Every datum hole observed exactly once: the kept ones were not measured again.
  const std::vector<std::string> after = HoleObservations(path);
  CHECK(std::vector<std::string>(after.begin(), after.begin() + before.size()) == before);
  std::vector<std::string> sorted = after;
  std::sort(sorted.begin(), sorted.end());
  CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
  CHECK(after.size() == 4);
  CHECK(CountMeasurements(path, session::Step::kLaserCalibration) == laser_before);
}
