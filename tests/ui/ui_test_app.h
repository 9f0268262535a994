#pragma once

#include <QApplication>
#include <QImage>

namespace drillcal::ui::test {

// The process-wide QApplication of a UI test executable, created on first use (after
// PreInitializeOpenGl) so that Catch2's test listing at build time needs no display.
QApplication& App();

// Processes events for `ms` milliseconds (timers, queued signals, repaints).
void Pump(int ms);

// Saves `image` as DIR/name.png when DRILLCAL_UI_TEST_DUMP=DIR is set (for looking at test images).
void Dump(const QImage& image, const char* name);

}  // namespace drillcal::ui::test
