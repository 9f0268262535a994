#include "tests/ui/wizard_test_util.h"

#include "core/session/session_reader.h"
#include "devices/cell/virtual_cell_host.h"
#include "ui/start_page.h"
#include "ui/wizard/step_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QElapsedTimer>
#include <QPushButton>
#include <QTest>

#include <memory>
#include <mutex>
#include <optional>

namespace drillcal::ui::test {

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
                  const QString& operator_name) {
  StartPage* start = window.startPage();
  if (start == nullptr) return false;
  start->setRequest({QStringLiteral("Virtual cell"), workpiece, operator_name});
  bool ready = false;
  auto conn = QObject::connect(&wizard, &Wizard::sessionReady, [&] { ready = true; });
  QPushButton* b = FindButton(start, QStringLiteral("Start new session"));
  if (b != nullptr) QTest::mouseClick(b, Qt::LeftButton);
  const bool ok = b != nullptr && WaitUntil([&] { return ready; }, 60000);
  QObject::disconnect(conn);
  return ok;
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

std::string VirtualBaseData(WorkflowController& controller, int n) {
  struct Box {
    std::mutex mutex;
    std::optional<std::string> value;
  };
  auto box = std::make_shared<Box>();
  controller.withVirtualCell([box, n](devices::VirtualCellHost& host) {
    auto v = host.simulators().kuka().Variable("BASE_DATA[" + std::to_string(n) + "]");
    std::lock_guard<std::mutex> lock(box->mutex);
    box->value = v.value_or(std::string());
  });
  WaitUntil(
      [&] {
        std::lock_guard<std::mutex> lock(box->mutex);
        return box->value.has_value();
      },
      10000);
  std::lock_guard<std::mutex> lock(box->mutex);
  return box->value.value_or(std::string());
}

}  // namespace drillcal::ui::test
