#include "tests/ui/wizard_test_util.h"

#include "core/session/session_reader.h"
#include "ui/wizard/step_page.h"

#include <QElapsedTimer>
#include <QPushButton>
#include <QTest>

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

}  // namespace drillcal::ui::test
