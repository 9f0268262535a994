#pragma once

#include <QPointF>
#include <QRect>
#include <QRectF>
#include <QSize>
#include <QSizeF>

namespace drillcal::ui {

// Placement of an image in a widget. Image points use the OpenCV convention (the centre of the
// top-left pixel is (0, 0), pixel i covers [i - 0.5, i + 0.5]); widget points are Qt logical
// coordinates (the widget's top-left corner is (0, 0)):  widget = offset + scale * (image + 0.5).
struct ImageViewTransform {
  double scale = 1.0;  // widget px per image px (> 0)
  QPointF offset;      // widget position of the image's top-left corner

  // Widget point of an image point.
  QPointF WidgetFromImage(const QPointF& image_px) const;
  // Image point of a widget point (exact inverse of WidgetFromImage).
  QPointF ImageFromWidget(const QPointF& widget) const;
  // Widget rectangle covered by an image of `image_size` pixels.
  QRectF WidgetRectOfImage(const QSize& image_size) const;
  // The whole image centred in the widget, as large as fits.
  static ImageViewTransform Fit(const QSize& image_size, const QSizeF& widget_size);
  // Zoomed by `factor` about `anchor_widget`: the image point under the anchor stays under it.
  ImageViewTransform ZoomedAbout(const QPointF& anchor_widget, double factor) const;
  // Moved by `delta_widget` logical pixels.
  ImageViewTransform Panned(const QPointF& delta_widget) const;
};

// The widget point at the centre of the physical pixel under a mouse event at `event_pos`
// (Qt reports the pixel's top-left corner; with device pixel ratio r a pixel is 1/r wide).
QPointF PointerCentre(const QPointF& event_pos, double device_pixel_ratio);

// Image pixels whose centres lie in the rectangle spanned by image points a and b, clipped to an
// image of `image_size`, as x, y, width, height (cv::Rect semantics); empty when there are none.
QRect PixelRoiFromImagePoints(const QPointF& a, const QPointF& b, const QSize& image_size);

}  // namespace drillcal::ui
