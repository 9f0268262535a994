// The real MainWindow + wizard driven end to end on the virtual cell by mouse and keyboard: all
// five steps, the least-squares frame checked against the virtual cell's truth, the session file
// complete; and the failure paths (motion dialog cancelled, a device error) leave the page usable.
#include "core/session/session_check.h"
#include "core/session/session_reader.h"
#include "devices/cell/virtual_cell_host.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/camera_view.h"
#include "ui/device_status_bar.h"
#include "ui/start_page.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/direction_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/laser_page.h"
#include "ui/wizard/motion_dialog.h"
#include "ui/wizard/position_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QCheckBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

namespace {

// A 1 mm plausibility limit (Settings > Tolerances): the session's frame exceeds it.
struct StrictWizardWindow : WizardWindow {
  StrictWizardWindow()
      : WizardWindow([](AppSettings& s) { s.limits.plausible_translation_mm = 1.0; }) {}
};

}  // namespace

TEST_CASE_METHOD(WizardWindow,
                 "the wizard runs all five steps on the virtual cell and its frame matches the "
                 "truth") {
  QApplication::setActiveWindow(&window);
  REQUIRE(wizard.controller().setAutoConfirm(true));
  wizard.setWriteHandler([](const robot_export::WritePreview&) { return true; });
  // Before a session Next is blocked and the steps are not reachable.
  CHECK_FALSE(window.nextEnabled());
  REQUIRE(StartSession(window, wizard));
  REQUIRE(window.currentStep() == WizardStep::kPosition);
  const QString path = wizard.controller().sessionPath();
  REQUIRE(QFile::exists(path));
  // While idle the page shows the camera's live stream (grabbed in the worker thread).
  CHECK(WaitUntil([&] { return wizard.positionPage()->cameraView()->displayedFrameCount() >= 2; },
                  15000));

  // Step 1 by mouse; Next only after the result.
  CHECK_FALSE(window.nextEnabled());
  REQUIRE(ClickAndWait(*wizard.positionPage()));
  INFO(wizard.positionPage()->message().toStdString());
  CHECK(wizard.positionPage()->acceptance()->verdict == Verdict::kGreen);
  CHECK(wizard.positionPage()->summaryText().contains("px/mm"));
  REQUIRE(window.nextEnabled());
  QApplication::setActiveWindow(&window);
  QTest::keyClick(&window, Qt::Key_N, Qt::AltModifier);
  REQUIRE(window.currentStep() == WizardStep::kDirection);

  // Step 2 by keyboard: focus the Measure button and press Space.
  DirectionPage* dir_page = wizard.directionPage();
  dir_page->measureButton()->setFocus();
  QTest::keyClick(dir_page->measureButton(), Qt::Key_Space);
  REQUIRE(WaitUntil([&] { return !dir_page->isBusy() && dir_page->acceptance(); }, 120000));
  CHECK(dir_page->acceptance()->verdict != Verdict::kRed);
  QApplication::setActiveWindow(&window);
  QTest::keyClick(&window, Qt::Key_N, Qt::AltModifier);
  REQUIRE(window.currentStep() == WizardStep::kLaser);

  // Step 3 by keyboard (Ctrl+M presses the page's button; the gauges are placed through the
  // virtual cell's operator stand-in).
  QApplication::setActiveWindow(&window);
  QPushButton* next_button = FindButton(&window, QStringLiteral("Next"));
  next_button->setFocus();  // where the focus is after pressing Next
  QTest::keyClick(next_button, Qt::Key_M, Qt::ControlModifier);
  REQUIRE(wizard.laserPage()->isBusy());
  REQUIRE(WaitUntil([&] { return !wizard.laserPage()->isBusy(); }, 120000));
  REQUIRE(wizard.laserPage()->acceptance().has_value());
  CHECK(wizard.laserPage()->acceptance()->verdict != Verdict::kRed);
  CHECK(wizard.laserPage()->summaryText().contains("s_z0"));
  QTest::mouseClick(FindButton(&window, QStringLiteral("Next")), Qt::LeftButton);
  REQUIRE(window.currentStep() == WizardStep::kBase);

  // Step 4: three-hole, direct and least squares side by side.
  BaseDetectionPage* base = wizard.baseDetectionPage();
  REQUIRE(base->choice() == BaseChoice::kThreeHole);
  int holes_reported = 0;
  QObject::connect(&wizard.controller(), &WorkflowController::datumHoleMeasured,
                   [&](const QString& text) { holes_reported += text.contains("laser") ? 1 : 0; });
  REQUIRE(ClickAndWait(*base));
  CHECK(holes_reported == 4);  // one progress line per datum hole, as it was measured
  REQUIRE(base->outcome().has_value());
  CHECK(base->outcome()->result.frames.count(BaseMethod::kDirect) == 1);
  CHECK(base->outcome()->result.frames.count(BaseMethod::kLeastSquares) == 1);
  CHECK(base->methodText(BaseMethod::kLeastSquares).contains("Predicted error"));
  // The virtual cell's truth: the lsq frame moves every datum hole to within 0.1 mm of where it
  // really is.
  const auto report = nlohmann::json::parse(base->outcome()->truth_report_json.toStdString());
  const double lsq_error = report.at("frames").at("lsq").at("max_error_mm").get<double>();
  INFO("lsq error at the holes " << lsq_error << " mm");
  CHECK(lsq_error < 0.1);
  CHECK(lsq_error >= 0.0);
  REQUIRE(window.nextEnabled());
  // The 3D view's first OpenGL frame re-creates the native window; let it settle.
  test::Pump(300);
  QApplication::setActiveWindow(&window);
  INFO("focus " << (QApplication::focusWidget()
                        ? QApplication::focusWidget()->metaObject()->className()
                        : "none")
                << " active "
                << (QApplication::activeWindow()
                        ? QApplication::activeWindow()->metaObject()->className()
                        : "none"));
  QTest::keyClick(&window, Qt::Key_N, Qt::AltModifier);
  REQUIRE(window.currentStep() == WizardStep::kExport);

  // Step 5: the KUKA text, then the verified robot write.
  ExportPage* ex = wizard.exportPage();
  CHECK(ex->exportText().contains("BASE_DATA[1]"));
  ex->setFormat(robot_export::ExportFormat::kJson);
  CHECK(ex->exportText().contains("actual_from_nominal"));
  REQUIRE(ClickAndWait(*ex));
  INFO(ex->outcomeText().toStdString());
  CHECK(ex->acceptance()->verdict == ex->frame()->acceptance.verdict);  // the frame's own verdict
  CHECK(ex->outcomeText().contains("read back"));

  // The session file: complete, and the robot write is in the audit log.
  auto check = session::CheckSession(path.toStdString());
  REQUIRE(check.ok());
  INFO(check->message);
  CHECK(check->resume.complete);
  auto reader = session::SessionReader::Open(path.toStdString());
  REQUIRE(reader.ok());
  auto audit = (*reader)->AuditLog();
  REQUIRE(audit.ok());
  bool write_audited = false;
  for (const auto& a : *audit)
    if (a.step == session::Step::kExport) write_audited = true;
  CHECK(write_audited);
}

TEST_CASE_METHOD(WizardWindow,
                 "cancelling a motion dialog and a device error leave the page usable with a "
                 "message") {
  QApplication::setActiveWindow(&window);
  wizard.controller().setLiveView(false);
  REQUIRE(StartSession(window, wizard));

  // The real motion dialog: shown with the targets, then Cancel.
  QString dialog_text;
  bool virtual_box = false;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    auto* d = qobject_cast<MotionDialog*>(QApplication::activeModalWidget());
    if (d == nullptr) return;
    for (QLabel* l : d->findChildren<QLabel*>()) dialog_text += l->text();
    virtual_box = d->findChild<QCheckBox*>(QStringLiteral("ConfirmRestOfStep")) != nullptr;
    QTest::mouseClick(d->findChild<QPushButton*>(QStringLiteral("CancelButton")), Qt::LeftButton);
  });
  poll.start(50);
  PositionPage* page = wizard.positionPage();
  QTest::mouseClick(page->measureButton(), Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return !page->isBusy(); }, 60000));
  poll.stop();
  CHECK(dialog_text.contains("mm/s"));
  CHECK(virtual_box);
  INFO(page->message().toStdString());
  CHECK(page->message().contains("cancelled"));
  // It names the button that repeats the step (not "the button").
  CHECK(page->message().endsWith(QStringLiteral("Press \"%1\" to repeat the step.")
                                     .arg(page->measureButton()->text().remove(QLatin1Char('&')))));
  CHECK_FALSE(page->acceptance().has_value());
  CHECK(page->measureButton()->isEnabled());
  CHECK_FALSE(window.nextEnabled());

  // The operator cancels a manual action (placing the first gauge block): the step stops.
  REQUIRE(wizard.controller().setAutoConfirm(false));
  int asked = 0;
  wizard.controller().setMotionHandler([](const MotionRequest&) {
    return MotionAnswer{true, false};
  });
  wizard.controller().setOperatorHandler([&](const workflow::OperatorRequest& r) {
    ++asked;
    CHECK_FALSE(r.instruction.empty());
    return false;
  });
  window.goToStep(WizardStep::kLaser);
  CHECK_FALSE(ClickAndWait(*wizard.laserPage(), 60000));
  CHECK(asked == 1);
  INFO(wizard.laserPage()->message().toStdString());
  CHECK(wizard.laserPage()->message().contains("cancelled"));
  CHECK(wizard.laserPage()->message().contains(
      QStringLiteral("Press \"%1\"")
          .arg(wizard.laserPage()->measureButton()->text().remove(QLatin1Char('&')))));
  CHECK(wizard.laserPage()->measureButton()->isEnabled());

  // A device error: the laser answers every request with its error reply.
  REQUIRE(wizard.controller().setAutoConfirm(true));
  wizard.controller().withVirtualCell([](devices::VirtualCellHost& host) {
    devices::sim::FaultPlan plan;
    plan.kind = devices::sim::FaultKind::kErrorReply;
    host.simulators().laser().faults().Set(plan);
  });
  window.goToStep(WizardStep::kLaser);
  LaserPage* laser = wizard.laserPage();
  CHECK_FALSE(ClickAndWait(*laser, 90000));
  INFO(laser->message().toStdString());
  CHECK_FALSE(laser->message().isEmpty());
  CHECK(laser->measureButton()->isEnabled());
  CHECK_FALSE(window.nextEnabled());
  // The status strip names the failed device, and only that one.
  DeviceStatusBar* strip = window.deviceStatusBar();
  CHECK(WaitUntil([&] { return strip->status(DeviceKind::kLaser).state == DeviceState::kError; },
                  5000));
  CHECK(strip->status(DeviceKind::kRobot).state == DeviceState::kConnected);
  CHECK(strip->status(DeviceKind::kCamera).state == DeviceState::kConnected);

  // Repaired, the same steps run (position after its cancel, laser after its error).
  wizard.controller().withVirtualCell(
      [](devices::VirtualCellHost& host) { host.simulators().laser().faults().Clear(); });
  REQUIRE(ClickAndWait(*laser));
  CHECK(laser->acceptance()->verdict != Verdict::kRed);
  CHECK(WaitUntil(
      [&] { return strip->status(DeviceKind::kLaser).state == DeviceState::kConnected; }, 5000));
  window.goToStep(WizardStep::kPosition);
  REQUIRE(ClickAndWait(*page));
  CHECK(page->acceptance()->verdict == Verdict::kGreen);
}

TEST_CASE_METHOD(StrictWizardWindow,
                 "an engineer's acceptance of a two-hole frame and of a refused robot write are "
                 "audited") {
  wizard.controller().setLiveView(false);
  REQUIRE(wizard.controller().setAutoConfirm(true));
  int writes_asked = 0;
  wizard.setWriteHandler([&](const robot_export::WritePreview& p) {
    ++writes_asked;
    CHECK(p.gate_overridden);
    CHECK(p.verdict.verdict == Verdict::kRed);  // confirmed as what it is: red, overridden
    return true;
  });
  REQUIRE(StartSession(window, wizard));
  REQUIRE(test::Calibrate(wizard));
  REQUIRE(test::MeasureBase(window, wizard, BaseChoice::kTwoHole));
  BaseDetectionPage* base = wizard.baseDetectionPage();
  REQUIRE(base->outcome()->result.frames.count(BaseMethod::kTwoHole) == 1);
  CHECK(base->outcome()->result.holes.size() == 2);  // only P1 and P2 were measured
  const Verdict v = base->acceptance()->verdict;
  INFO("two-hole verdict " << VerdictName(v));
  REQUIRE(v != Verdict::kGreen);
  REQUIRE(base->overrideButton()->isVisible());
  wizard.setOverrideHandler(
      test::SignInAsEngineer(QStringLiteral("two-hole uncertainty acceptable for this panel")));
  QTest::mouseClick(base->overrideButton(), Qt::LeftButton);
  CHECK(base->overridden());
  CHECK(window.nextEnabled());
  // The export offers the two-hole frame.
  CHECK(wizard.exportPage()->exportText().contains("BASE_DATA[1]"));
  const QString path = wizard.controller().sessionPath();
  CHECK(WaitUntil([&] { return test::CountAudit(path, "engineer override") == 1; }, 10000));

  // The plausibility gate refuses the write (red); the engineer's acceptance lets the same
  // press go through (no second press), confirmed with the red verdict, and both are recorded.
  window.goToStep(WizardStep::kExport);
  ExportPage* ex = wizard.exportPage();
  REQUIRE(ClickAndWait(*ex));  // a result: the refusal, red
  CHECK(ex->acceptance()->verdict == Verdict::kRed);
  INFO(ex->outcomeText().toStdString());
  CHECK(ex->outcomeText().contains("Not written"));
  CHECK(writes_asked == 0);
  REQUIRE(ex->overrideButton()->isVisible());
  QTest::mouseClick(ex->overrideButton(), Qt::LeftButton);
  REQUIRE(ex->gateOverride().has_value());
  REQUIRE(WaitUntil([&] { return !ex->isBusy() && writes_asked == 1; }, 60000));
  CHECK(WaitUntil([&] { return ex->outcomeText().contains("Written and verified"); }, 10000));
  CHECK(ex->outcomeText().contains("overridden"));
  CHECK(ex->acceptance()->verdict == Verdict::kRed);  // never a fresh green
  CHECK(ex->overridden());
  CHECK(test::CountAudit(path, "plausibility override") == 1);

  // Re-running a calibration step makes the frame out of date: measure the holes again.
  window.goToStep(WizardStep::kLaser);
  REQUIRE(ClickAndWait(*wizard.laserPage()));
  CHECK(WaitUntil([&] { return !wizard.baseDetectionPage()->acceptance().has_value(); }, 5000));
  CHECK_FALSE(wizard.exportPage()->hasFrame());
  window.goToStep(WizardStep::kBase);
  CHECK_FALSE(window.nextEnabled());
}

TEST_CASE_METHOD(WizardWindow,
                 "after the settings switch to a real cell a new session says what is missing") {
  REQUIRE(wizard.controller().isVirtualCell());
  AppSettings real = TestSettings(dir);
  real.robot_address = QStringLiteral("192.0.2.10:7000");
  real.camera_address = QStringLiteral("insight://192.0.2.11:23");
  real.laser_address = QStringLiteral("192.0.2.12:24691");
  StartPage* start = window.startPage();
  auto start_with = [&](const AppSettings& s) {
    window.applySettings(s);
    emit window.settingsChanged(s);
    start->setMessage(QString());
    return test::StartRefused(*start, QStringLiteral("Cell 3"), 20000);
  };
  SECTION("no cell configuration file") {
    REQUIRE(start_with(real));
    INFO(start->message().toStdString());
    CHECK_FALSE(wizard.controller().isVirtualCell());
    CHECK(start->message().contains("cell configuration file"));
  }
  SECTION("a cell configuration file that is not JSON") {
    QFile f(dir.filePath(QStringLiteral("cell.json")));
    REQUIRE(f.open(QIODevice::WriteOnly));
    f.write("{ \"plate\": ");
    f.close();
    real.cell_config_file = f.fileName();
    REQUIRE(start_with(real));
    INFO(start->message().toStdString());
    CHECK(start->message().contains("cell.json:1:"));  // the file and the line
    CHECK(start->message().contains("JSON syntax error"));
  }
  SECTION("real and virtual devices mixed") {
    real.camera_address = QStringLiteral("virtual");
    REQUIRE(start_with(real));
    INFO(start->message().toStdString());
    CHECK(start->message().contains("mixing"));
  }
  CHECK(wizard.controller().sessionPath().isEmpty());
  CHECK_FALSE(window.nextEnabled());
}

TEST_CASE(
    "a real cell (protocol servers on loopback, its configuration file) runs step 1 with every "
    "motion confirmed") {
  test::App();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  // Stand-in for the plant's hardware: the virtual cell's servers, reached by address like any
  // real KUKAVARPROXY, DL-EN1 and In-Sight, and its configuration written as the cell's file.
  test::LoopbackCell cell;
  nlohmann::json file = cell.ConfigJson();
  file.erase("limits");  // without the file's own limits, the settings' tolerances apply
  const QString cell_name = QString::fromStdString(file.at("cell_name").get<std::string>());
  const QString cell_file = test::WriteCellFile(dir, file);
  REQUIRE_FALSE(cell_file.isEmpty());
  AppSettings real = cell.Settings(TestSettings(dir), cell_file);
  real.limits.max_green_mm = 0.0777;  // the settings' tolerances reach the session's gate
  MainWindow window(real);
  Wizard wizard(window);
  window.show();
  REQUIRE_FALSE(wizard.controller().isVirtualCell());
  CHECK_FALSE(wizard.controller().setAutoConfirm(true));  // never on a real cell
  int motions = 0;
  wizard.controller().setMotionHandler([&](const MotionRequest& r) {
    ++motions;
    CHECK_FALSE(r.virtual_cell);
    CHECK_FALSE(r.targets.empty());
    MotionAnswer a;
    a.move = true;
    a.confirm_rest_of_step = true;  // must be ignored on a real cell: every motion is asked
    return a;
  });
  StartPage* start = window.startPage();
  // A session for another cell than the file's is refused, naming both.
  REQUIRE(test::StartRefused(*start, QStringLiteral("Cell 3"), 20000));
  INFO(start->message().toStdString());
  CHECK(start->message().contains("Cell 3"));
  CHECK(start->message().contains(cell_name));
  start->setRequest({cell_name, QStringLiteral("WP-17"), QStringLiteral("Tester")});
  QTest::mouseClick(FindButton(start, QStringLiteral("Start new session")), Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return !wizard.controller().sessionPath().isEmpty(); }, 20000));
  {
    auto reader = session::SessionReader::Open(wizard.controller().sessionPath().toStdString());
    REQUIRE(reader.ok());
    auto stored = (*reader)->Session();
    REQUIRE(stored.ok());
    const nlohmann::json& dc = stored->metadata.device_config;
    CHECK(dc.at("virtual_cell") == false);
    CHECK(dc.at("cell_config").at("limits").at("max_green_mm").get<double>() == 0.0777);
  }
  window.goToStep(WizardStep::kPosition);
  REQUIRE(ClickAndWait(*wizard.positionPage()));
  INFO(wizard.positionPage()->message().toStdString());
  REQUIRE(wizard.positionPage()->acceptance().has_value());
  CHECK(wizard.positionPage()->acceptance()->verdict == Verdict::kGreen);
  CHECK(motions >= 1);
  CHECK(window.nextEnabled());
}
