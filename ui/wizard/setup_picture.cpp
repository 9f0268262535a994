#include "ui/wizard/setup_picture.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace drillcal::ui {
namespace {

const QColor kMetal(120, 130, 140);
const QColor kPlate(200, 205, 210);
const QColor kCamera(33, 100, 200);
const QColor kLaser(200, 30, 30);
const QColor kText(40, 40, 40);

// The measuring head at `x` (centre of the spindle) with its bottom at `bottom`.
void DrawHead(QPainter& p, double x, double bottom) {
  p.setPen(QPen(Qt::black, 1));
  p.setBrush(kMetal);
  p.drawRect(QRectF(x - 22, bottom - 62, 44, 44));  // spindle housing
  p.setBrush(QColor(90, 90, 90));
  p.drawRect(QRectF(x - 4, bottom - 18, 8, 18));  // cutter
  p.setBrush(kCamera);
  p.drawRect(QRectF(x + 28, bottom - 56, 22, 34));  // camera
  p.drawText(QRectF(x + 24, bottom - 76, 60, 16), SetupPicture::tr("camera"));
  p.setBrush(kLaser);
  p.drawRect(QRectF(x - 50, bottom - 52, 18, 26));  // laser
  p.drawText(QRectF(x - 82, bottom - 76, 60, 16), SetupPicture::tr("laser"));
}

void Arrow(QPainter& p, QPointF a, QPointF b) {
  p.drawLine(a, b);
  const QPointF d = (b - a) / std::max(1.0, std::hypot((b - a).x(), (b - a).y()));
  const QPointF n(-d.y(), d.x());
  QPolygonF head;
  head << b << b - 8 * d + 4 * n << b - 8 * d - 4 * n;
  p.setBrush(p.pen().color());
  p.drawPolygon(head);
}

}  // namespace

SetupPicture::SetupPicture(WizardStep step, QWidget* parent) : QWidget(parent), step_(step) {
  setObjectName(QStringLiteral("SetupPicture"));
  setToolTip(tr("Set-up of this step"));
}

void SetupPicture::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(245, 247, 250));
  p.setPen(QColor(200, 200, 200));
  p.drawRect(rect().adjusted(0, 0, -1, -1));
  QFont f = p.font();
  f.setPointSizeF(8.5);
  p.setFont(f);
  const double w = width(), h = height();
  const double ground = h - 26;
  p.setPen(kText);
  switch (step_) {
    case WizardStep::kPosition:
    case WizardStep::kDirection: {
      p.setBrush(kPlate);
      p.drawRect(QRectF(40, ground, w - 80, 10));
      p.drawText(QRectF(40, ground + 10, w - 80, 14), Qt::AlignCenter,
                 tr("calibration plate P1..P5"));
      const double head_x = w * 0.45;
      DrawHead(p, head_x, ground - (step_ == WizardStep::kDirection ? 8 : 0));
      p.setPen(QPen(kCamera, 1, Qt::DashLine));
      p.drawLine(QPointF(head_x + 39, ground - 22), QPointF(head_x + 39, ground));
      if (step_ == WizardStep::kDirection) {
        // The axes' corner moves left as far as its label needs ("Werkzeug" is longer than
        // "tool").
        const QString axes = tr("tool\nX, Y");
        const double label_w = p.fontMetrics().boundingRect(QRect(0, 0, 400, 60), 0, axes).width();
        const double x0 = w - std::max(58.0, label_w + 14);
        p.setPen(QPen(QColor(0, 120, 0), 2));
        Arrow(p, QPointF(x0, 14), QPointF(w - 12, 14));
        Arrow(p, QPointF(x0, 14), QPointF(x0, 52));
        p.drawText(QRectF(x0 + 6, 20, w - x0 - 6, 32), Qt::AlignLeft | Qt::AlignTop, axes);
      } else {
        p.setPen(kText);
        // One line (a second one ran under the head's labels), elided if the picture is narrow.
        const QString caption = tr("spindle over centre hole, foot at safety height");
        p.drawText(QRectF(8, 4, w - 16, 16), Qt::AlignLeft | Qt::AlignTop | Qt::TextSingleLine,
                   p.fontMetrics().elidedText(caption, Qt::ElideRight, int(w - 16)));
      }
      break;
    }
    case WizardStep::kLaser: {
      p.setBrush(kPlate);
      p.drawRect(QRectF(30, ground, w - 60, 10));
      p.setBrush(QColor(230, 190, 90));
      p.drawRect(QRectF(w * 0.28, ground - 26, 44, 26));  // gauge block
      p.setPen(kText);
      p.drawText(QRectF(w * 0.28 - 20, ground + 10, 90, 14), Qt::AlignCenter, tr("gauge block"));
      const double head_x = w * 0.55;
      DrawHead(p, head_x, ground - 18);
      p.setPen(QPen(kLaser, 1.5));
      p.drawLine(QPointF(head_x - 41, ground - 44), QPointF(w * 0.28 + 22, ground - 26));
      p.setPen(kText);
      p.drawText(QRectF(w * 0.62, ground - 20, w * 0.38, 16), tr("heights 0..70 mm"));
      break;
    }
    case WizardStep::kBase: {
      p.setBrush(QColor(180, 200, 220));
      p.drawRect(QRectF(20, ground - 6, w - 40, 16));
      p.setPen(kText);
      p.drawText(QRectF(20, ground + 10, w - 40, 14), Qt::AlignCenter,
                 tr("workpiece with datum holes P1..P4"));
      p.setBrush(Qt::black);
      for (int i = 0; i < 4; ++i) p.drawEllipse(QPointF(40 + i * (w - 80) / 3, ground + 2), 3, 3);
      DrawHead(p, w * 0.42, ground - 20);
      p.setPen(QPen(kCamera, 1, Qt::DashLine));
      p.drawLine(QPointF(w * 0.42 + 39, ground - 42), QPointF(40 + (w - 80) / 3, ground - 6));
      break;
    }
    case WizardStep::kExport: {
      p.setBrush(QColor(60, 60, 60));
      p.drawRect(QRectF(w - 110, 30, 80, 70));
      p.setPen(Qt::white);
      p.drawText(QRectF(w - 110, 30, 80, 70), Qt::AlignCenter, tr("robot\ncontroller"));
      p.setPen(kText);
      p.setBrush(QColor(250, 250, 250));
      p.drawRect(QRectF(20, 30, 100, 70));
      p.drawText(QRectF(20, 30, 100, 70), Qt::AlignCenter, tr("BASE_DATA[n]\nX Y Z A B C"));
      p.setPen(QPen(QColor(0, 120, 0), 2));
      Arrow(p, QPointF(125, 55), QPointF(w - 115, 55));
      p.setPen(QPen(QColor(25, 118, 210), 2));
      Arrow(p, QPointF(w - 115, 80), QPointF(125, 80));
      p.setPen(kText);
      p.drawText(QRectF(125, 36, w - 240, 16), Qt::AlignCenter, tr("write"));
      // Under the boxes: the gap between them is too narrow for the words.
      p.drawText(QRectF(20, 102, w - 40, 16), Qt::AlignCenter, tr("read back and compared"));
      break;
    }
    default:
      break;
  }
}

}  // namespace drillcal::ui
