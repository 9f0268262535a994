#pragma once

#include <QColor>

class QAbstractAxis;
class QChart;

namespace drillcal::ui {

// Colours of the x/a, y/b and z/c components in every plot (the 3D view's axis colours).
QColor ComponentColour(int index);

// Readable shop-floor defaults for a chart: larger fonts, no animation, legend at the bottom.
void StyleChart(QChart* chart);

// Axis title and label fonts at a readable size.
void StyleAxis(QAbstractAxis* axis, const QString& title);

// Extends [lo, hi] by `fraction` of its span on each side (a minimum span if lo == hi).
void PadRange(double& lo, double& hi, double fraction, double min_span);

}  // namespace drillcal::ui
