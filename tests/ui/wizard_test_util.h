#pragma once

// Helpers of the wizard tests: the window they start from, waiting for the worker, clicking
// pages, reading the session file, the virtual cell in the worker thread and on loopback.
#include "core/session/session_types.h"
#include "devices/cell/virtual_cell_host.h"
#include "devices/sim/device_simulators.h"
#include "ui/app_settings.h"
#include "ui/main_window.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_types.h"

#include <QString>
#include <QTemporaryDir>
#include <nlohmann/json.hpp>

#include <functional>
#include <string>

class QPushButton;
class QWidget;

namespace drillcal::ui {
class StartPage;
class StepPage;
class WorkflowController;
}  // namespace drillcal::ui

namespace drillcal::ui::test {

// The default settings (the virtual cell) with the sessions kept in `dir`.
AppSettings TestSettings(const QTemporaryDir& dir);

// How most wizard tests start: a temporary session folder, the real MainWindow on
// TestSettings(dir) (changed by `adjust` when given) with its Wizard, shown at 1600 x 950. For
// TEST_CASE_METHOD(test::WizardWindow, ...), whose body then uses `dir`, `window` and `wizard`.
// Creates the test's QApplication first; throws when no temporary folder can be made.
struct WizardWindow {
  explicit WizardWindow(const std::function<void(AppSettings&)>& adjust = nullptr);
  QTemporaryDir dir;
  MainWindow window;
  Wizard wizard;
};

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
                  const QString& operator_name = "Tester",
                  const QString& cell = QStringLiteral("Virtual cell"));
// Asks for a new session of `cell` by clicking "Start new session"; true when the start page says
// it could not start within `timeout_ms`.
bool StartRefused(StartPage& start, const QString& cell, int timeout_ms);
// Steps 1-3 of the open session, each by its Measure button; true when each produced a result.
bool Calibrate(Wizard& wizard);
// Step 4 with `choice` (chosen by mouse on the base-detection page); true when it produced a
// result.
bool MeasureBase(MainWindow& window, Wizard& wizard, BaseChoice choice);
// Audit entries of the session file whose text contains `what` (-1 when it cannot be read).
int CountAudit(const QString& path, const std::string& what);
// Runs `fn` on the controller's virtual cell in the worker thread and waits for it; false when it
// did not run within `timeout_ms` (no virtual cell, or the worker is busy). `fn` may still run
// later then: it must hold what it uses by value.
bool InVirtualCell(WorkflowController& controller,
                   const std::function<void(devices::VirtualCellHost&)>& fn,
                   int timeout_ms = 10000);
// BASE_DATA[n] as the virtual cell's KUKAVARPROXY server holds it, read in the worker thread
// (empty when there is no virtual cell or it did not answer in time).
std::string VirtualBaseData(WorkflowController& controller, int n);

// The virtual cell's protocol servers on loopback, reached by address like a plant's
// KUKAVARPROXY, DL-EN1 and In-Sight: the stand-in for a real cell. Throws when they cannot start.
struct LoopbackCell {
  LoopbackCell();
  devices::VirtualCellHost host;
  devices::sim::SimulatorPorts ports;
  // The cell's configuration as its file holds it (the virtual cell's, CellConfigToJson).
  nlohmann::json ConfigJson();
  // `settings` with the robot, laser and camera at the servers and `cell_file` as the cell file.
  AppSettings Settings(AppSettings settings, const QString& cell_file);
};

// Writes `config` (indented by 2) to dir/cell.json; its path, or empty when it cannot be written.
QString WriteCellFile(const QTemporaryDir& dir, const nlohmann::json& config);

}  // namespace drillcal::ui::test
