#pragma once

// The wizard's own messages (docs/TRANSLATION.md). The worker reports in Errors, like the
// core, and an Error's message stays English: the session records a step's failure with it. Its
// templates are English printf formats (Format, core/common/format.h) marked here for `lupdate`
// (translations/ui_wizard_<lang>.ts, context WorkflowWorker); WorkerText shows a message in the
// interface language: the worker's templates found in it (values kept, as i18n::CoreText does for
// the core's), then the core's.
#include <QCoreApplication>
#include <QString>

#include <string>
#include <vector>

namespace drillcal::ui::worker_text {

inline constexpr const char* kNoFurtherMotion =
    QT_TRANSLATE_NOOP("WorkflowWorker", "The robot made no further motion.");
inline constexpr const char* kClosing =
    QT_TRANSLATE_NOOP("WorkflowWorker", "The application is closing.");
inline constexpr const char* kCancelledByOperator =
    QT_TRANSLATE_NOOP("WorkflowWorker", "The step was cancelled by the operator.");
inline constexpr const char* kNotConfirmed = QT_TRANSLATE_NOOP(
    "WorkflowWorker", "The step was cancelled: the operator did not confirm \"%s\".");
inline constexpr const char* kMixedDevices =
    QT_TRANSLATE_NOOP("WorkflowWorker",
                      "Robot, camera and laser must be all \"virtual\" (the simulated cell) or all "
                      "real device addresses; mixing them is not supported.");
inline constexpr const char* kCheckDevices =
    QT_TRANSLATE_NOOP("WorkflowWorker", "Check File > Settings > Devices.");
inline constexpr const char* kScenario = QT_TRANSLATE_NOOP(
    "WorkflowWorker", "The virtual cell's scenario %s: %s. Check File > Settings or the scenario.");
inline constexpr const char* kZones =
    QT_TRANSLATE_NOOP("WorkflowWorker",
                      "The virtual cell's zones: %s. Check File > Settings > Files (Virtual cell "
                      "zones) or the file.");
inline constexpr const char* kNoSession =
    QT_TRANSLATE_NOOP("WorkflowWorker",
                      "Start a new session or resume one first: every measurement is stored in a "
                      "session.");
inline constexpr const char* kNoHeadSession =
    QT_TRANSLATE_NOOP("WorkflowWorker",
                      "no session of cell \"%s\" in %s holds steps 1-3 to compare with. Calibrate "
                      "the head (steps 1-3) in a session of this cell first.");
inline constexpr const char* kWriteNeedsSession =
    QT_TRANSLATE_NOOP("WorkflowWorker", "Open a session first: every robot write is audited.");
inline constexpr const char* kNothingRecorded =
    QT_TRANSLATE_NOOP("WorkflowWorker", "No session is open, so nothing could be recorded.");
inline constexpr const char* kSignOffNotRecorded =
    QT_TRANSLATE_NOOP("WorkflowWorker", "No session is open, so the sign-off was not recorded.");
inline constexpr const char* kExportNotRecorded = QT_TRANSLATE_NOOP(
    "WorkflowWorker", "The export was not of the open session, so it was not recorded.");
inline constexpr const char* kNothingToFinish =
    QT_TRANSLATE_NOOP("WorkflowWorker", "No session is open, so there is nothing to finish.");
// Reasons the pages give to a verdict (Acceptance::Raise; the audit log keeps them English).
inline constexpr const char* kNoFrame =
    QT_TRANSLATE_NOOP("WorkflowWorker", "no frame was computed");
inline constexpr const char* kZoneReason = QT_TRANSLATE_NOOP("WorkflowWorker", "zone '%s': %s");

}  // namespace drillcal::ui::worker_text

namespace drillcal::ui {

// `english` (a worker or core message) in the current interface language; unchanged where no
// template matches.
QString WorkerText(const std::string& english);

// Every template of worker_text (for the test that each has a translation taking its values).
const std::vector<const char*>& WorkerTemplates();

// Adds the worker's templates to the interface's catalogue (i18n::AddQtTemplates), once; the
// wizard calls it in the GUI thread before the worker starts, WorkerText on first use.
void AddWorkerTemplates();

}  // namespace drillcal::ui
