#include "report/report_graphics.h"

#include "i18n/language.h"
#include <QFont>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace drillcal::report {
namespace {

// "Nice" tick step for a range (1, 2 or 5 times a power of ten), about 5 ticks.
double TickStep(double range) {
  if (!(range > 0)) return 1;
  const double raw = range / 5;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

QString Tick(double v, double step) {
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step))), 0, 6);
  if (std::abs(v) < step * 1e-9) v = 0;
  return QString::number(v, 'f', decimals);
}

struct Range {
  double lo = 0, hi = 1;
  void Pad() {
    if (hi - lo < 1e-12) {
      const double d = std::max(std::abs(lo) * 0.01, 1e-6);
      lo -= d;
      hi += d;
    }
    const double m = (hi - lo) * 0.08;
    lo -= m;
    hi += m;
  }
};

Range RangeOf(const std::vector<double>& v) {
  Range r{v.empty() ? 0 : v.front(), v.empty() ? 1 : v.front()};
  for (double x : v) {
    r.lo = std::min(r.lo, x);
    r.hi = std::max(r.hi, x);
  }
  return r;
}

}  // namespace

QImage DrawOverlay(const QImage& image, const ReportImage& what) {
  const double scale = image.width() > 1000 ? 1000.0 / image.width() : 1.0;
  QImage out = image.convertToFormat(QImage::Format_RGB32);
  if (scale < 1) out = out.scaledToWidth(1000, Qt::SmoothTransformation);
  QPainter p(&out);
  p.setRenderHint(QPainter::Antialiasing);
  QFont f("DejaVu Sans");
  f.setPixelSize(std::max(14, out.width() / 40));
  f.setBold(true);
  p.setFont(f);
  const double r = what.mark_radius_px > 0 ? what.mark_radius_px * scale : out.width() / 60.0;
  for (const auto& m : what.marks) {
    const QPointF c(m.x_px * scale, m.y_px * scale);
    p.setPen(QPen(QColor(255, 40, 40), std::max(2.0, out.width() / 400.0)));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(c, r, r);
    p.drawLine(c - QPointF(r * 0.4, 0), c + QPointF(r * 0.4, 0));
    p.drawLine(c - QPointF(0, r * 0.4), c + QPointF(0, r * 0.4));
    const QPointF at = c + QPointF(r * 0.8, -r * 0.8);
    QPainterPath text;
    text.addText(at, f, QString::fromStdString(m.label));
    p.setPen(QPen(Qt::black, 3));
    p.drawPath(text);
    p.fillPath(text, QColor(255, 230, 0));
  }
  return out;
}

QImage DrawPlot(const Plot& plot) {
  const int w = 1200, h = static_cast<int>(std::lround(w * kPlotAspect));
  QImage out(w, h, QImage::Format_RGB32);
  out.fill(Qt::white);
  QPainter p(&out);
  p.setRenderHint(QPainter::Antialiasing);
  QFont f("DejaVu Sans");
  f.setPixelSize(26);
  p.setFont(f);
  const QRectF area(150, 60, w - 190, h - 160);

  Range xr = RangeOf(plot.x), yr = RangeOf(plot.y);
  if (plot.zero_line) {
    yr.lo = std::min(yr.lo, 0.0);
    yr.hi = std::max(yr.hi, 0.0);
  }
  xr.Pad();
  yr.Pad();
  auto X = [&](double v) { return area.left() + (v - xr.lo) / (xr.hi - xr.lo) * area.width(); };
  auto Y = [&](double v) { return area.bottom() - (v - yr.lo) / (yr.hi - yr.lo) * area.height(); };

  p.setPen(QPen(QColor(225, 225, 225), 1));
  const double xs = TickStep(xr.hi - xr.lo), ys = TickStep(yr.hi - yr.lo);
  QFont small = f;
  small.setPixelSize(22);
  p.setFont(small);
  for (double v = std::ceil(xr.lo / xs) * xs; v <= xr.hi; v += xs) {
    p.setPen(QPen(QColor(225, 225, 225), 1));
    p.drawLine(QPointF(X(v), area.top()), QPointF(X(v), area.bottom()));
    p.setPen(Qt::black);
    p.drawText(QRectF(X(v) - 80, area.bottom() + 6, 160, 30), Qt::AlignHCenter | Qt::AlignTop,
               Tick(v, xs));
  }
  for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi; v += ys) {
    p.setPen(QPen(QColor(225, 225, 225), 1));
    p.drawLine(QPointF(area.left(), Y(v)), QPointF(area.right(), Y(v)));
    p.setPen(Qt::black);
    p.drawText(QRectF(0, Y(v) - 15, area.left() - 10, 30), Qt::AlignRight | Qt::AlignVCenter,
               Tick(v, ys));
  }
  p.setPen(QPen(Qt::black, 2));
  p.setBrush(Qt::NoBrush);
  p.drawRect(area);
  p.setClipRect(area);
  if (plot.zero_line) {
    p.setPen(QPen(QColor(120, 120, 120), 2, Qt::DashLine));
    p.drawLine(QPointF(area.left(), Y(0)), QPointF(area.right(), Y(0)));
  }
  if (plot.intercept && plot.slope) {
    p.setPen(QPen(QColor(30, 90, 200), 3));
    p.drawLine(QPointF(X(xr.lo), Y(*plot.intercept + *plot.slope * xr.lo)),
               QPointF(X(xr.hi), Y(*plot.intercept + *plot.slope * xr.hi)));
  }
  p.setPen(QPen(QColor(200, 40, 40), 2));
  p.setBrush(QColor(200, 40, 40));
  for (size_t i = 0; i < std::min(plot.x.size(), plot.y.size()); ++i) {
    const QPointF c(X(plot.x[i]), Y(plot.y[i]));
    if (plot.zero_line) {
      p.drawLine(QPointF(c.x(), Y(0)), c);
    }
    p.drawEllipse(c, 7, 7);
  }
  p.setClipping(false);
  p.setPen(Qt::black);
  p.setFont(f);
  p.drawText(QRectF(0, 10, w, 40), Qt::AlignHCenter, i18n::CoreText(plot.title));
  p.drawText(QRectF(area.left(), h - 55, area.width(), 40), Qt::AlignHCenter,
             i18n::CoreText(plot.x_label));
  p.save();
  p.translate(28, area.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-area.height() / 2, -20, area.height(), 40), Qt::AlignHCenter,
             i18n::CoreText(plot.y_label));
  p.restore();
  return out;
}

}  // namespace drillcal::report
