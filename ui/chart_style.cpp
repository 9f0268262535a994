#include "ui/chart_style.h"

#include <QAbstractAxis>
#include <QChart>
#include <QFont>

namespace drillcal::ui {

QColor ComponentColour(int index) {
  static const QColor kColours[3] = {QColor(215, 50, 50), QColor(40, 160, 60),
                                     QColor(50, 100, 230)};
  return kColours[((index % 3) + 3) % 3];
}

void StyleChart(QChart* chart) {
  chart->setAnimationOptions(QChart::NoAnimation);
  QFont title = chart->titleFont();
  title.setPointSizeF(std::max(11.0, title.pointSizeF() * 1.2));
  title.setBold(true);
  chart->setTitleFont(title);
  chart->legend()->setAlignment(Qt::AlignBottom);
  QFont legend = chart->legend()->font();
  legend.setPointSizeF(std::max(10.0, legend.pointSizeF()));
  chart->legend()->setFont(legend);
  chart->setMargins(QMargins(6, 6, 6, 6));
}

void StyleAxis(QAbstractAxis* axis, const QString& title) {
  axis->setTitleText(title);
  QFont f = axis->titleFont();
  f.setPointSizeF(std::max(10.0, f.pointSizeF()));
  f.setBold(false);
  axis->setTitleFont(f);
  QFont l = axis->labelsFont();
  l.setPointSizeF(std::max(9.5, l.pointSizeF()));
  axis->setLabelsFont(l);
}

void PadRange(double& lo, double& hi, double fraction, double min_span) {
  double span = hi - lo;
  if (!(span > min_span)) {
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * min_span;
    hi = mid + 0.5 * min_span;
    span = min_span;
  }
  lo -= fraction * span;
  hi += fraction * span;
}

}  // namespace drillcal::ui
