// Sessions in a row and the robot write, end to end on the virtual cell with the real MainWindow
// and wizard: a new session starts from empty pages and can export, copy or write nothing of the
// previous one; every robot write is confirmed with the old and the new value (Cancel leaves the
// controller untouched); the exported frame is chosen among this session's stored frames and
// carries its own verdict; a step stopped part-way says where the robot is and brings it back.
#include "core/session/session_reader.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/device_status_bar.h"
#include "ui/settings_dialog.h"
#include "ui/start_page.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/direction_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/laser_page.h"
#include "ui/wizard/position_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"
#include "ui/wizard/write_confirm_dialog.h"

#include <QClipboard>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <catch2/catch.hpp>

#include <optional>
#include <vector>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

namespace {

// Nothing on `page` comes from a result: no verdict, empty tables.
void CheckEmpty(StepPage* page) {
  INFO(page->objectName().toStdString());
  CHECK_FALSE(page->acceptance().has_value());
  for (QTableWidget* t : page->findChildren<QTableWidget*>()) CHECK(t->rowCount() == 0);
  auto* verdict = page->findChild<QLabel*>(QStringLiteral("Verdict"));
  REQUIRE(verdict != nullptr);
  CHECK(verdict->text().contains("No result yet"));
}

// The report of one robot write asked through the controller.
std::optional<RobotWriteReport> WriteThrough(WorkflowController& c, const RobotWriteOrder& order) {
  std::optional<RobotWriteReport> report;
  auto conn = QObject::connect(&c, &WorkflowController::robotWriteDone,
                               [&](const RobotWriteReport& r) { report = r; });
  c.writeToRobot(order);
  WaitUntil([&] { return report.has_value(); }, 30000);
  QObject::disconnect(conn);
  return report;
}

}  // namespace

TEST_CASE_METHOD(
    WizardWindow,
    "a second session shows nothing of the first and cannot export or write its frame") {
  std::vector<robot_export::WritePreview> asked;
  wizard.setWriteHandler([&](const robot_export::WritePreview& p) {
    asked.push_back(p);
    return true;
  });
  REQUIRE(wizard.controller().setAutoConfirm(true));
  wizard.controller().setLiveView(false);

  // Session 1: all five steps, its frame written to BASE_DATA[1].
  REQUIRE(StartSession(window, wizard, QStringLiteral("WP-1"), QStringLiteral("Anna")));
  const QString path1 = wizard.controller().sessionPath();
  REQUIRE(Calibrate(wizard));
  REQUIRE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  window.goToStep(WizardStep::kExport);
  REQUIRE(wizard.exportPage()->hasFrame());
  const workflow::ExportCandidate frame1 = *wizard.exportPage()->frame();
  const std::string base_before_1 = VirtualBaseData(wizard.controller(), 1);
  CHECK(base_before_1.find("X 0.0,") == std::string::npos);  // the nominal base, as commissioned
  CHECK(QString::fromStdString(frame1.session_path) == path1);
  REQUIRE(ClickAndWait(*wizard.exportPage()));
  REQUIRE(asked.size() == 1);
  const std::string base_after_1 = VirtualBaseData(wizard.controller(), 1);
  CHECK(base_after_1 != base_before_1);  // session 1 did write
  CHECK(CountAudit(path1, "written and verified") == 1);

  // Session 2: every page starts empty.
  REQUIRE(StartSession(window, wizard, QStringLiteral("WP-2"), QStringLiteral("Ben")));
  const QString path2 = wizard.controller().sessionPath();
  REQUIRE(path2 != path1);
  CHECK(window.currentStep() == WizardStep::kPosition);
  for (StepPage* p :
       {static_cast<StepPage*>(wizard.positionPage()),
        static_cast<StepPage*>(wizard.directionPage()), static_cast<StepPage*>(wizard.laserPage()),
        static_cast<StepPage*>(wizard.baseDetectionPage()),
        static_cast<StepPage*>(wizard.exportPage())})
    CheckEmpty(p);
  CHECK(wizard.positionPage()->summaryText().contains("No capture yet"));
  CHECK_FALSE(wizard.baseDetectionPage()->outcome().has_value());
  ExportPage* ex = wizard.exportPage();
  CHECK_FALSE(ex->hasFrame());
  CHECK(ex->frameCount() == 0);
  CHECK(ex->exportText().isEmpty());
  CHECK_FALSE(ex->frameText().contains(QFileInfo(path1).fileName()));
  CHECK_FALSE(ex->measureButton()->isEnabled());
  CHECK_FALSE(ex->copyButton()->isEnabled());
  CHECK_FALSE(ex->saveButton()->isEnabled());
  // Going there and pressing Write (mouse and Ctrl+M) does nothing.
  window.goToStep(WizardStep::kExport);
  QTest::mouseClick(ex->measureButton(), Qt::LeftButton);
  QTest::keyClick(&window, Qt::Key_M, Qt::ControlModifier);
  test::Pump(300);
  CHECK_FALSE(ex->isBusy());

  // Even asked directly, the worker writes no frame of session 1 and no frame session 2 lacks.
  auto other = WriteThrough(wizard.controller(), RobotWriteOrder{path1, frame1.ref, {}});
  REQUIRE(other.has_value());
  CHECK_FALSE(other->ok);
  INFO(other->message.toStdString());
  CHECK(other->message.contains("belongs to session"));
  auto missing = WriteThrough(wizard.controller(), RobotWriteOrder{path2, frame1.ref, {}});
  REQUIRE(missing.has_value());
  CHECK_FALSE(missing->ok);
  CHECK(missing->message.contains("no current stored"));
  CHECK(asked.size() == 1);  // nobody was even asked to confirm
  CHECK(VirtualBaseData(wizard.controller(), 1) == base_after_1);
  CHECK(CountAudit(path2, "written and verified") == 0);
  auto reader = session::SessionReader::Open(path2.toStdString());
  REQUIRE(reader.ok());
  auto resume = (*reader)->Resume();
  REQUIRE(resume.ok());
  CHECK_FALSE(resume->complete);

  // Session 2's own run: only its frames are offered, named with its file.
  window.goToStep(WizardStep::kPosition);
  REQUIRE(Calibrate(wizard));
  REQUIRE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  window.goToStep(WizardStep::kExport);
  REQUIRE(ex->hasFrame());
  CHECK(ex->frameCount() == 3);  // least squares, direct and two-hole of run 1
  CHECK(QString::fromStdString(ex->frame()->session_path) == path2);
  CHECK(ex->frameText().contains(QFileInfo(path2).fileName()));
  REQUIRE(ClickAndWait(*ex));
  CHECK(asked.size() == 2);
  CHECK(CountAudit(path2, "written and verified") == 1);
  CHECK(CountAudit(path1, "written and verified") == 1);
}

TEST_CASE_METHOD(
    WizardWindow,
    "the robot write shows where, old and new value and the verdict, Cancel changes nothing") {
  REQUIRE(wizard.controller().setAutoConfirm(true));  // motions only; a write is always asked
  wizard.controller().setLiveView(false);
  REQUIRE(StartSession(window, wizard));
  const QString path = wizard.controller().sessionPath();
  REQUIRE(Calibrate(wizard));
  REQUIRE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  window.goToStep(WizardStep::kExport);
  ExportPage* ex = wizard.exportPage();
  REQUIRE(ex->hasFrame());
  const std::string before = VirtualBaseData(wizard.controller(), 1);
  REQUIRE_FALSE(before.empty());

  // The real dialog, answered by mouse.
  QString what, verdict;
  std::vector<QString> cells;
  bool press_write = false;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    auto* d = qobject_cast<WriteConfirmDialog*>(QApplication::activeModalWidget());
    if (d == nullptr) return;
    what = d->findChild<QLabel*>(QStringLiteral("WriteWhat"))->text();
    verdict = d->findChild<QLabel*>(QStringLiteral("WriteVerdict"))->text();
    auto* t = d->findChild<QTableWidget*>(QStringLiteral("WriteValues"));
    cells.clear();
    for (int r = 0; r < t->rowCount(); ++r)
      for (int c = 0; c < t->columnCount(); ++c) cells.push_back(t->item(r, c)->text());
    const char* button = press_write ? "WriteButton" : "CancelButton";
    QTest::mouseClick(d->findChild<QPushButton*>(QString::fromLatin1(button)), Qt::LeftButton);
  });
  poll.start(50);
  QTest::mouseClick(ex->measureButton(), Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return !ex->isBusy(); }, 60000));
  INFO(what.toStdString());
  CHECK(what.contains("BASE_DATA[1]"));
  CHECK(what.contains("127.0.0.1"));  // the controller
  REQUIRE(cells.size() == 12);
  // The value read first: the virtual KRC starts at the nominal base, as a commissioned one.
  CHECK(cells[0] ==
        QString::number(ex->frame()->base_from_workpiece_nominal.translation().x(), 'f', 4));
  const XyzAbc sent =
      XyzAbcFromRigid(ex->frame()->actual_from_nominal * ex->frame()->base_from_workpiece_nominal);
  CHECK(cells[6] == QString::number(sent.x, 'f', 4));
  const QString frame_verdict =
      QString::fromLatin1(VerdictName(ex->frame()->acceptance.verdict)).toUpper();
  CHECK(verdict.contains(frame_verdict));
  // Cancelled: the controller is untouched, the page says so, the session records it.
  CHECK(VirtualBaseData(wizard.controller(), 1) == before);
  CHECK(ex->outcomeText().contains("cancelled"));
  CHECK_FALSE(ex->acceptance().has_value());
  CHECK(CountAudit(path, "cancelled by the operator") == 1);
  CHECK(CountAudit(path, "written and verified") == 0);

  // Confirmed: written, and the export's verdict is the frame's own.
  press_write = true;
  REQUIRE(ClickAndWait(*ex));
  poll.stop();
  CHECK(VirtualBaseData(wizard.controller(), 1) != before);
  INFO(ex->outcomeText().toStdString());
  CHECK(ex->outcomeText().contains("Written and verified"));
  CHECK(ex->acceptance()->verdict == ex->frame()->acceptance.verdict);
  CHECK(CountAudit(path, "written and verified") == 1);
}

TEST_CASE_METHOD(
    WizardWindow,
    "a later two-hole run does not replace a better frame, the method choice marks the shown "
    "result") {
  wizard.setWriteHandler([](const robot_export::WritePreview&) { return true; });
  REQUIRE(wizard.controller().setAutoConfirm(true));
  wizard.controller().setLiveView(false);
  REQUIRE(StartSession(window, wizard));
  REQUIRE(Calibrate(wizard));
  REQUIRE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  BaseDetectionPage* base = wizard.baseDetectionPage();
  REQUIRE(window.nextEnabled());

  // Choosing two-hole: the three-hole results shown do not answer it.
  auto* two = base->findChild<QRadioButton*>(QStringLiteral("TwoHole"));
  QTest::mouseClick(two, Qt::LeftButton, {}, QPoint(8, two->height() / 2));
  CHECK(base->stale());
  CHECK_FALSE(window.nextEnabled());
  CHECK(base->blockReason().contains("three-hole"));
  auto* three = base->findChild<QRadioButton*>(QStringLiteral("ThreeHole"));
  QTest::mouseClick(three, Qt::LeftButton, {}, QPoint(8, three->height() / 2));
  CHECK_FALSE(base->stale());
  CHECK(window.nextEnabled());

  REQUIRE(MeasureBase(window, wizard, BaseChoice::kTwoHole));
  REQUIRE(base->outcome()->run == 2);
  const Verdict two_verdict = base->acceptance()->verdict;
  CHECK(two_verdict != Verdict::kGreen);

  // The export keeps the better frame of run 1 (least squares) and offers every stored frame.
  window.goToStep(WizardStep::kExport);
  ExportPage* ex = wizard.exportPage();
  CHECK(ex->frameCount() == 4);  // run 1: lsq, direct, two-hole; run 2: two-hole
  REQUIRE(ex->hasFrame());
  CHECK(ex->frame()->ref.run == 1);
  CHECK(ex->frame()->ref.method == BaseMethod::kLeastSquares);
  CHECK(ex->frameText().contains("run 1"));
  // The technician can choose the two-hole frame; its write carries its own (amber) verdict.
  REQUIRE(ex->selectFrame({2, BaseMethod::kTwoHole}));
  CHECK(ex->frameText().contains("two-hole"));
  REQUIRE(ClickAndWait(*ex));
  INFO(ex->outcomeText().toStdString());
  CHECK(ex->outcomeText().contains("Written and verified"));
  CHECK(ex->acceptance()->verdict == two_verdict);
  auto* verdict = ex->findChild<QLabel*>(QStringLiteral("Verdict"));
  CHECK_FALSE(verdict->text().contains("all checks within their limits"));

  // Housekeeping: Copy says what it copied; a save replaces an earlier error on the page and is
  // recorded with the session's operator.
  QTest::mouseClick(ex->copyButton(), Qt::LeftButton);
  CHECK(ex->message().contains("Copied the KUKA (KRL) text"));
  CHECK(QApplication::clipboard()->text() == ex->exportText());
  ex->showError(QStringLiteral("Could not write /nonexistent/x.krl: No such directory"));
  ex->showSaved(QStringLiteral("/tmp/drillcal_base.kuka"));
  emit ex->saved(QStringLiteral("/tmp/drillcal_base.kuka"), QStringLiteral("kuka"));
  CHECK_FALSE(ex->message().contains("Could not write"));
  const QString path = wizard.controller().sessionPath();
  REQUIRE(WaitUntil([&] { return CountAudit(path, "export (kuka) saved to") == 1; }, 10000));
  auto reader = session::SessionReader::Open(path.toStdString());
  REQUIRE(reader.ok());
  bool by_operator = false;
  for (const auto& a : *(*reader)->AuditLog())
    if (a.what.find("saved to") != std::string::npos) by_operator = a.who == "Tester";
  CHECK(by_operator);
}

TEST_CASE_METHOD(
    WizardWindow,
    "a step cancelled part-way says where the robot is and brings it back on request") {
  wizard.controller().setLiveView(false);
  REQUIRE(wizard.controller().setAutoConfirm(false));
  std::vector<MotionRequest> motions;
  int approve = 1000;
  wizard.controller().setMotionHandler([&](const MotionRequest& r) {
    motions.push_back(r);
    return MotionAnswer{approve-- > 0, false};
  });
  REQUIRE(StartSession(window, wizard));
  REQUIRE(ClickAndWait(*wizard.positionPage()));
  REQUIRE(motions.size() == 1);
  CHECK(motions[0].why.contains("taught plate pose"));  // what step 1's text says it does

  // Step 2: the robot already stands at the start pose (no 0 mm move is asked); move 1 is
  // confirmed, the way back is cancelled.
  motions.clear();
  approve = 1;
  window.goToStep(WizardStep::kDirection);
  DirectionPage* page = wizard.directionPage();
  CHECK_FALSE(ClickAndWait(*page));
  REQUIRE(motions.size() == 2);
  for (const auto& m : motions) CHECK(m.largest_step_mm > 0.01);
  CHECK(motions[1].why.contains("back to the start pose after move 1"));
  INFO(page->message().toStdString());
  CHECK(page->message().contains("cancelled"));
  CHECK_FALSE(page->message().contains("Nothing else was moved"));
  auto* away = page->findChild<QLabel*>(QStringLiteral("RobotAway"));
  REQUIRE(WaitUntil([&] { return away->isVisible(); }, 5000));
  INFO(away->text().toStdString());
  CHECK(away->text().contains("from where the step started"));
  CHECK(away->text().contains("5.00 mm"));  // move 1 is 5 mm along head X
  REQUIRE(page->returnButton()->isVisible());

  // Return to start pose: one confirmed motion, then the robot is back.
  motions.clear();
  approve = 1;
  QTest::mouseClick(page->returnButton(), Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return !page->isBusy(); }, 30000));
  REQUIRE(motions.size() == 1);
  CHECK(motions[0].why.contains("back to where the direction calibration started"));
  CHECK_FALSE(page->returnButton()->isVisible());
  CHECK(page->message().contains("back at the pose"));
}

TEST_CASE_METHOD(WizardWindow,
                 "settings refuse a mixed cell, a tolerance change is signed by an engineer and "
                 "audited") {
  {
    AppSettings s = TestSettings(dir);
    SettingsDialog d(s);
    d.findChild<QLineEdit*>(QStringLiteral("RobotAddress"))->setText("192.168.1.10:7000");
    INFO(d.problem().toStdString());
    CHECK(d.problem().contains("mixing them is not supported"));
  }
  REQUIRE(wizard.controller().setAutoConfirm(true));
  wizard.controller().setLiveView(false);
  REQUIRE(StartSession(window, wizard));
  const QString path = wizard.controller().sessionPath();
  QFile::remove(ToleranceLogPath());

  // File > Settings: change one tolerance; OK asks for an engineer's sign-in (the refusals are in
  // settings_sign_in_test.cpp).
  bool done = false;
  int asked = 0;
  window.setSignInHandler(test::SignInAs(test::kEngineer, test::kEngineerPassword, {}, &asked));
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    auto* d = qobject_cast<SettingsDialog*>(QApplication::activeModalWidget());
    if (d == nullptr || done) return;
    auto spins = d->findChildren<QDoubleSpinBox*>();
    spins.front()->setValue(spins.front()->value() + 0.01);
    done = d->problem().isEmpty();
    d->accept();
  });
  poll.start(50);
  window.openSettings();
  poll.stop();
  REQUIRE(done);
  CHECK(asked == 1);
  QFile log(ToleranceLogPath());
  REQUIRE(log.open(QIODevice::ReadOnly));
  const QByteArray line = log.readAll();
  CHECK(line.contains("E. Engineer (engineer)"));
  CHECK(line.contains("rms_green_mm"));
  CHECK(WaitUntil([&] { return CountAudit(path, "tolerances changed") == 1; }, 10000));

  // A real address in the settings: the strip does not claim it is connected.
  AppSettings real = window.settings();
  real.robot_address = QStringLiteral("192.168.1.10:7000");
  window.applySettings(real);
  CHECK(window.deviceStatusBar()->status(DeviceKind::kRobot).state == DeviceState::kNotConnected);
}
