#include "ui/ui_resources.h"

#include <QPainter>
#include <QPixmap>
#include <QSvgRenderer>
#include <QtGlobal>

// Q_INIT_RESOURCE must be used outside any namespace.
static void InitDrillcalQrc() { Q_INIT_RESOURCE(drillcal); }

namespace drillcal::ui {

void InitUiResources() { InitDrillcalQrc(); }

void UseReadableFont(QApplication& app) {
  QFont f = app.font();
  if (f.pointSizeF() < 11.0) f.setPointSizeF(11.0);
  app.setFont(f);
}

QIcon AppIcon() {
  QSvgRenderer svg(QStringLiteral(":/drillcal/drillcal.svg"));
  QIcon icon;
  if (!svg.isValid()) return icon;
  for (int size : {16, 24, 32, 48, 64, 128, 256}) {
    QPixmap pm(size, size);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    svg.render(&p);
    p.end();
    icon.addPixmap(pm);
  }
  return icon;
}

}  // namespace drillcal::ui
