#pragma once

// Helpers of the wizard tests: waiting for the worker, clicking pages, reading the session file.
#include "core/session/session_types.h"

#include <QString>

#include <functional>

class QPushButton;
class QWidget;

namespace drillcal::ui {
class StepPage;
}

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

}  // namespace drillcal::ui::test
