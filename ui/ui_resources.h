#pragma once

#include <QApplication>
#include <QIcon>

namespace drillcal::ui {

// Registers the compiled-in resources (resources/drillcal.qrc: ":/drillcal/drillcal.svg"); call
// once after the QApplication exists (a static library's resources are not registered otherwise).
void InitUiResources();

// A readable base font for a shop-floor screen: at least 11 pt (the application and the GUI tests
// both use it, so the layout tests see the screens as a technician does).
void UseReadableFont(QApplication& app);

// The application icon, rendered from the SVG with QSvgRenderer at 16 to 256 px (works without
// Qt's SVG icon-engine plugin). Needs InitUiResources() first.
QIcon AppIcon();

}  // namespace drillcal::ui
