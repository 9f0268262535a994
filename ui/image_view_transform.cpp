#include "ui/image_view_transform.h"

#include <algorithm>
#include <cmath>

namespace drillcal::ui {

QPointF ImageViewTransform::WidgetFromImage(const QPointF& p) const {
  return offset + scale * (p + QPointF(0.5, 0.5));
}

QPointF ImageViewTransform::ImageFromWidget(const QPointF& w) const {
  return (w - offset) / scale - QPointF(0.5, 0.5);
}

QRectF ImageViewTransform::WidgetRectOfImage(const QSize& s) const {
  return QRectF(offset, QSizeF(s.width() * scale, s.height() * scale));
}

ImageViewTransform ImageViewTransform::Fit(const QSize& image, const QSizeF& widget) {
  ImageViewTransform t;
  if (image.isEmpty() || widget.isEmpty()) return t;
  t.scale = std::min(widget.width() / image.width(), widget.height() / image.height());
  t.offset = QPointF((widget.width() - t.scale * image.width()) / 2,
                     (widget.height() - t.scale * image.height()) / 2);
  return t;
}

ImageViewTransform ImageViewTransform::ZoomedAbout(const QPointF& anchor, double factor) const {
  ImageViewTransform t = *this;
  if (!(factor > 0) || !std::isfinite(factor)) return t;
  const QPointF image_point = ImageFromWidget(anchor);
  t.scale = scale * factor;
  t.offset = anchor - t.scale * (image_point + QPointF(0.5, 0.5));
  return t;
}

ImageViewTransform ImageViewTransform::Panned(const QPointF& delta) const {
  ImageViewTransform t = *this;
  t.offset += delta;
  return t;
}

QPointF PointerCentre(const QPointF& pos, double dpr) {
  const double half = 0.5 / (dpr > 0 ? dpr : 1.0);
  return pos + QPointF(half, half);
}

QRect PixelRoiFromImagePoints(const QPointF& a, const QPointF& b, const QSize& image) {
  const int x0 = std::max(0, int(std::ceil(std::min(a.x(), b.x()))));
  const int y0 = std::max(0, int(std::ceil(std::min(a.y(), b.y()))));
  const int x1 = std::min(image.width() - 1, int(std::floor(std::max(a.x(), b.x()))));
  const int y1 = std::min(image.height() - 1, int(std::floor(std::max(a.y(), b.y()))));
  if (x1 < x0 || y1 < y0) return {};
  return QRect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

}  // namespace drillcal::ui
