#pragma once

// Helpers of the wizard tests: waiting for the worker, clicking pages, reading the session file.
#include "core/session/session_types.h"

#include <QString>

#include <functional>

class QPushButton;
class QWidget;

namespace drillcal::ui {
class MainWindow;
class StepPage;
class Wizard;
class WorkflowController;
}  // namespace drillcal::ui

namespace drillcal::ui::test {

// Processes events until `done` is true; false after `timeout_ms`.
bool WaitUntil(const std::function<bool()>& done, int timeout_ms);
// Clicks the page's Measure button with the mouse and waits until the step stopped; true when it
// produced a result (acceptance set), false on failure or timeout.
bool ClickAndWait(StepPage& page, int timeout_ms = 120000);
// The first push button under `root` whose text contains `text` (nullptr when none).
QPushButton* FindButton(QWidget* root, const QString& text);
// Number of raw measurements stored for `step` in the session file (-1 when it cannot be read).
int CountMeasurements(const QString& path, session::Step step);
// Starts a new session by clicking "Start new session" on the start page; true when it opened.
bool StartSession(MainWindow& window, Wizard& wizard, const QString& workpiece = "WP-17",
                  const QString& operator_name = "Tester");
// Audit entries of the session file whose text contains `what` (-1 when it cannot be read).
int CountAudit(const QString& path, const std::string& what);
// BASE_DATA[n] as the virtual cell's KUKAVARPROXY server holds it, read in the worker thread
// (empty when there is no virtual cell or it did not answer in time).
std::string VirtualBaseData(WorkflowController& controller, int n);

}  // namespace drillcal::ui::test
