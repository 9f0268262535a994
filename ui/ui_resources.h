#pragma once

namespace drillcal::ui {

// Registers the compiled-in resources (resources/drillcal.qrc: ":/drillcal/drillcal.svg"); call
// once after the QApplication exists (a static library's resources are not registered otherwise).
void InitUiResources();

}  // namespace drillcal::ui
