#pragma once

#include <QString>
#include <QStringList>

namespace drillcal::ui {
class MainWindow;
class Wizard;
}  // namespace drillcal::ui

namespace drillcal::gui {

// Writes a PNG of every screen of `window` (each step, the review's tabs with the sessions of the
// session folder, the sign-in dialog, the start screen with a resumable session, the settings
// dialog tabs) and of each widget with sample content (3D view, camera view, laser
// fit, trend, no-OpenGL message) into `dir`, sized `width` x `height` logical pixels. With a
// `wizard`, the pages of steps 1-5 are taken after each step ran for real on the virtual cell.
// Returns the files written; on failure returns what was written and sets `error`.
// With a log, WriteScreenshots appends each visible text that is not (wholly) translated in the
// pseudo language (i18n/language.h): "screen: widget: "text" -> words". `allowed_words` are data
// phrases the check ignores (the sample session's cell, workpiece and operator names).
void SetUntranslatedLog(QStringList* log, const QStringList& allowed_words = {});

QStringList WriteScreenshots(ui::MainWindow& window, ui::Wizard* wizard, const QString& dir,
                             int width, int height, QString* error);

}  // namespace drillcal::gui
