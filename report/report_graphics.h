#pragma once
// The report's pictures, drawn with QPainter: a stored image with its hole marks, and a plot.

#include "report/report_content.h"
#include <QImage>

namespace drillcal::report {

inline constexpr double kPlotAspect = 0.62;  // height / width of a plot

// `image` scaled to at most 1000 px wide, in colour, with a circle and the label of every mark.
QImage DrawOverlay(const QImage& image, const ReportImage& what);

// `plot` as a 1200 px wide picture: axes with ticks and labels, the points, the fitted line or
// the zero line.
QImage DrawPlot(const Plot& plot);

}  // namespace drillcal::report
