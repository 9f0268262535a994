#pragma once

// Numbers as the screens show them (wizard pages, review tables).
#include <QString>

namespace drillcal::ui {

// `v` with `decimals` decimals, never "-0.000" ("-" for non-finite values).
QString Num(double v, int decimals);

}  // namespace drillcal::ui
