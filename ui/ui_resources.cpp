#include "ui/ui_resources.h"

#include <QtGlobal>

// Q_INIT_RESOURCE must be used outside any namespace.
static void InitDrillcalQrc() { Q_INIT_RESOURCE(drillcal); }

namespace drillcal::ui {

void InitUiResources() { InitDrillcalQrc(); }

}  // namespace drillcal::ui
