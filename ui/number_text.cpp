#include "ui/number_text.h"

#include <cmath>

namespace drillcal::ui {

QString Num(double v, int decimals) {
  if (!std::isfinite(v)) return QStringLiteral("-");
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // never "-0.000"
  return QString::number(v, 'f', decimals);
}

}  // namespace drillcal::ui
