#include "tests/ui/wizard_test_util.h"

#include "core/session/session_reader.h"
#include "core/sim/virtual_cell_config.h"
#include "core/workflow/cell_config.h"
#include "tests/ui/ui_test_app.h"
#include "ui/start_page.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/direction_page.h"
#include "ui/wizard/laser_page.h"
#include "ui/wizard/position_page.h"
#include "ui/wizard/step_page.h"
#include "ui/wizard/workflow_controller.h"

#include <QElapsedTimer>
#include <QFile>
#include <QPushButton>
#include <QRadioButton>
#include <QTest>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>

namespace drillcal::ui::test {

AppSettings TestSettings(const QTemporaryDir& dir) {
  AppSettings s;
  s.session_directory = dir.path();
  s.users_file = TestUsersFile();
  return s;
}

namespace {
// The settings of a WizardWindow, made before its MainWindow (after the QApplication).
AppSettings WindowSettings(const QTemporaryDir& dir,
                           const std::function<void(AppSettings&)>& adjust) {
  App();
  if (!dir.isValid()) throw std::runtime_error("no temporary folder for the sessions");
  AppSettings s = TestSettings(dir);
  if (adjust) adjust(s);
  return s;
}
}  // namespace

WizardWindow::WizardWindow(const std::function<void(AppSettings&)>& adjust)
    : window(WindowSettings(dir, adjust)), wizard(window) {
  // Robot writes are signed by the test operator (tests of the sign-off answer otherwise).
  wizard.setSignOffHandler(SignInAs(kOperator, kOperatorPassword, QString()));
  window.resize(1600, 950);
  window.show();
}

bool WaitUntil(const std::function<bool()>& done, int timeout_ms) {
  // No App() here: the session helper runs with its own QApplication.
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QTest::qSleep(2);
  }
  return true;
}

bool ClickAndWait(StepPage& page, int timeout_ms) {
  QTest::mouseClick(page.measureButton(), Qt::LeftButton);
  if (!WaitUntil([&] { return !page.isBusy(); }, timeout_ms)) return false;
  return page.acceptance().has_value();
}

QPushButton* FindButton(QWidget* root, const QString& text) {
  for (QPushButton* b : root->findChildren<QPushButton*>()) {
    if (b->text().remove(QLatin1Char('&')).contains(text)) return b;
  }
  return nullptr;
}

int CountMeasurements(const QString& path, session::Step step) {
  auto reader = session::SessionReader::Open(path.toStdString());
  if (!reader) return -1;
  auto m = (*reader)->Measurements(step);
  if (!m) return -1;
  return static_cast<int>(m->size());
}

bool StartSession(MainWindow& window, Wizard& wizard, const QString& workpiece,
                  const QString& operator_name, const QString& cell) {
  StartPage* start = window.startPage();
  if (start == nullptr) return false;
  start->setRequest({cell, workpiece, operator_name});
  bool ready = false;
  auto conn = QObject::connect(&wizard, &Wizard::sessionReady, [&] { ready = true; });
  QPushButton* b = FindButton(start, QStringLiteral("Start new session"));
  if (b != nullptr) QTest::mouseClick(b, Qt::LeftButton);
  const bool ok = b != nullptr && WaitUntil([&] { return ready; }, 60000);
  QObject::disconnect(conn);
  return ok;
}

bool StartRefused(StartPage& start, const QString& cell, int timeout_ms) {
  start.setRequest({cell, QStringLiteral("WP-17"), QStringLiteral("Tester")});
  QPushButton* b = FindButton(&start, QStringLiteral("Start new session"));
  if (b == nullptr) return false;
  QTest::mouseClick(b, Qt::LeftButton);
  return WaitUntil([&] { return start.message().contains("could not start"); }, timeout_ms);
}

bool Calibrate(Wizard& wizard) {
  return ClickAndWait(*wizard.positionPage()) && ClickAndWait(*wizard.directionPage()) &&
         ClickAndWait(*wizard.laserPage());
}

bool MeasureBase(MainWindow& window, Wizard& wizard, BaseChoice choice) {
  window.goToStep(WizardStep::kBase);
  BaseDetectionPage* base = wizard.baseDetectionPage();
  auto* button = base->findChild<QRadioButton*>(
      choice == BaseChoice::kTwoHole ? QStringLiteral("TwoHole") : QStringLiteral("ThreeHole"));
  if (button == nullptr) return false;
  QTest::mouseClick(button, Qt::LeftButton, {}, QPoint(8, button->height() / 2));
  return base->choice() == choice && ClickAndWait(*base);
}

int CountAudit(const QString& path, const std::string& what) {
  auto reader = session::SessionReader::Open(path.toStdString());
  if (!reader) return -1;
  auto log = (*reader)->AuditLog();
  if (!log) return -1;
  int n = 0;
  for (const auto& a : *log) n += a.what.find(what) != std::string::npos ? 1 : 0;
  return n;
}

bool InVirtualCell(WorkflowController& controller,
                   const std::function<void(devices::VirtualCellHost&)>& fn, int timeout_ms) {
  auto done = std::make_shared<std::atomic<bool>>(false);
  controller.withVirtualCell([fn, done](devices::VirtualCellHost& host) {
    fn(host);
    done->store(true);
  });
  return WaitUntil([&] { return done->load(); }, timeout_ms);
}

std::string VirtualBaseData(WorkflowController& controller, int n) {
  struct Box {
    std::mutex mutex;
    std::optional<std::string> value;
  };
  auto box = std::make_shared<Box>();
  InVirtualCell(controller, [box, n](devices::VirtualCellHost& host) {
    auto v = host.simulators().kuka().Variable("BASE_DATA[" + std::to_string(n) + "]");
    std::lock_guard<std::mutex> lock(box->mutex);
    box->value = v.value_or(std::string());
  });
  std::lock_guard<std::mutex> lock(box->mutex);
  return box->value.value_or(std::string());
}

LoopbackCell::LoopbackCell() : host(sim::VirtualCellConfig::Default()) {
  auto started = host.Start();
  if (!started) throw std::runtime_error("loopback cell: " + started.error().message);
  ports = *started;
}

nlohmann::json LoopbackCell::ConfigJson() {
  return workflow::CellConfigToJson(workflow::CellConfigForVirtualCell(host.cell()));
}

AppSettings LoopbackCell::Settings(AppSettings settings, const QString& cell_file) {
  settings.robot_address = QStringLiteral("127.0.0.1:%1").arg(ports.kuka);
  settings.laser_address = QStringLiteral("127.0.0.1:%1").arg(ports.laser);
  settings.camera_address = QString::fromStdString(host.simulators().insight_uri());
  settings.cell_config_file = cell_file;
  return settings;
}

QString WriteCellFile(const QTemporaryDir& dir, const nlohmann::json& config) {
  QFile f(dir.filePath(QStringLiteral("cell.json")));
  if (!f.open(QIODevice::WriteOnly)) return QString();
  const QByteArray bytes = QByteArray::fromStdString(config.dump(2));
  if (f.write(bytes) != bytes.size()) return QString();
  f.close();
  return f.fileName();
}

}  // namespace drillcal::ui::test
