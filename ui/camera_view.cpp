#include "ui/camera_view.h"

#include "core/vision/focus_measure.h"
#include "ui/latest_frame_mailbox.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>
#include <QStringList>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace drillcal::ui {
namespace {

constexpr double kMinScale = 0.02;  // widget px per image px
constexpr double kMaxScale = 64.0;
constexpr double kWheelStep = 1.25;  // zoom factor per wheel notch

QImage WrapMat(const cv::Mat& m, QString* problem) {
  if (m.empty()) {
    *problem = QObject::tr("The camera sent an empty image.");
    return {};
  }
  if (m.type() == CV_8UC1)
    return QImage(m.data, m.cols, m.rows, static_cast<qsizetype>(m.step),
                  QImage::Format_Grayscale8);
  if (m.type() == CV_8UC3)
    return QImage(m.data, m.cols, m.rows, static_cast<qsizetype>(m.step), QImage::Format_BGR888);
  *problem = QObject::tr(
                 "The camera sent an image this view cannot show (OpenCV type %1; "
                 "expected 8-bit grey). Check the camera's pixel format setting.")
                 .arg(m.type());
  return {};
}

void DrawHaloText(QPainter& p, const QPointF& at, const QString& text, const QColor& colour) {
  QPainterPath path;
  path.addText(at, p.font(), text);
  p.setPen(QPen(QColor(0, 0, 0, 200), 3.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p.setBrush(Qt::NoBrush);
  p.drawPath(path);
  p.fillPath(path, colour);
}

}  // namespace

CameraView::CameraView(QWidget* parent)
    : QWidget(parent), mailbox_(std::make_unique<LatestFrameMailbox>()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(320, 240);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setCursor(Qt::CrossCursor);
  timer_.setInterval(40);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &CameraView::collect);
  timer_.start();
  rate_clock_.start();
}

CameraView::~CameraView() {
  if (source_ != nullptr) source_->Stop();
}

FrameSink* CameraView::sink() { return mailbox_.get(); }

bool CameraView::setSource(FrameSource* source) {
  if (source_ != nullptr) {
    source_->Stop();
    (void)mailbox_->TakeNewest();  // a frame of the old source still waiting is not shown
  }
  source_ = nullptr;
  source_error_.clear();
  if (source == nullptr) {
    update();
    return true;
  }
  QString error;
  if (!source->Start(mailbox_.get(), &error)) {
    source_error_ = error.isEmpty() ? tr("The camera could not be started.") : error;
    emit sourceError(source_error_);
    update();
    return false;
  }
  source_ = source;
  update();
  return true;
}

QString CameraView::message() const {
  if (source_error_.isEmpty()) return frame_problem_;
  if (frame_problem_.isEmpty()) return source_error_;
  return source_error_ + QLatin1Char(' ') + frame_problem_;
}

void CameraView::setCoalesceIntervalMs(int ms) {
  if (ms > 0) timer_.setInterval(ms);
}

void CameraView::collect() {
  if (auto error = mailbox_->TakeError()) {
    source_error_ = *error;
    emit sourceError(source_error_);
    update();
  }
  if (auto frame = mailbox_->TakeNewest(); frame && !holding_still_) {
    // The camera's rate counts the live frames' sequence numbers only: a still image shown in
    // between (a capture, sequence 0) or another source (its own numbering) starts a new window,
    // else the jump between the numberings read as hundreds of frames per second.
    if (!live_window_ || frame->sequence < last_live_sequence_) {
      live_window_ = true;
      rate_start_sequence_ = frame->sequence;
      rate_start_count_ = displayed_count_;
      rate_clock_.restart();
    }
    last_live_sequence_ = frame->sequence;
    setFrame(std::move(*frame));
  }
  const qint64 ms = rate_clock_.elapsed();
  if (ms >= 1000) {
    shown_fps_ = 1000.0 * (displayed_count_ - rate_start_count_) / ms;
    source_fps_ =
        live_window_ ? 1000.0 * double(last_live_sequence_ - rate_start_sequence_) / ms : 0.0;
    rate_start_count_ = displayed_count_;
    rate_start_sequence_ = last_live_sequence_;
    rate_clock_.restart();
  }
}

void CameraView::showFrame(const CameraFrame& frame) { setFrame(frame); }

void CameraView::showStill(const CameraFrame& frame) {
  holding_still_ = true;
  live_window_ = false;
  (void)mailbox_->TakeNewest();  // a live frame pushed before the result must not replace it
  setFrame(frame);
}

void CameraView::resumeLive() { holding_still_ = false; }

void CameraView::setFrame(CameraFrame frame) {
  const QSize old_size = image_.size();
  image_ = QImage();  // it may point into the old frame's pixels
  frame_ = std::move(frame);
  frame_problem_.clear();
  image_ = WrapMat(frame_.image, &frame_problem_);
  refreshFocus(false);
  if (image_.size() != old_size && (fit_mode_ || old_size.isEmpty())) fitToWindow();
  ++displayed_count_;
  emit frameDisplayed(frame_.sequence);
  update();
}

void CameraView::refreshFocus(bool new_region) {
  const cv::Rect roi(roi_.x(), roi_.y(), roi_.width(), roi_.height());
  focus_ = image_.isNull() ? -1 : VarianceOfLaplacian(frame_.image, roi);
  focus_peak_ = new_region ? std::max(0.0, focus_) : std::max(focus_peak_, focus_);
}

void CameraView::setOverlays(std::vector<HoleOverlay> overlays) {
  overlays_ = std::move(overlays);
  update();
}

void CameraView::setCameraCentre(std::optional<QPointF> centre_px) {
  camera_centre_ = centre_px;
  update();
}

void CameraView::setRoi(const QRect& roi_px) {
  if (!roi_px.isValid())
    roi_ = QRect();
  else if (image_.isNull())
    roi_ = roi_px;
  else
    roi_ = roi_px.intersected(QRect(QPoint(0, 0), image_.size()));
  refreshFocus(true);
  update();
}

void CameraView::clearRoi() {
  const bool had = roi_.isValid();
  roi_ = QRect();
  refreshFocus(true);
  update();
  if (had) emit roiCleared();
}

void CameraView::setViewTransform(const ImageViewTransform& t) {
  if (!(t.scale > 0) || !std::isfinite(t.scale)) return;
  transform_ = t;
  fit_mode_ = false;
  update();
}

void CameraView::fitToWindow() {
  fit_mode_ = true;
  if (!image_.isNull()) transform_ = ImageViewTransform::Fit(image_.size(), QSizeF(size()));
  update();
}

void CameraView::zoomIn() {
  setViewTransform(transform_.ZoomedAbout(QPointF(width() / 2.0, height() / 2.0),
                                          std::min(kWheelStep, kMaxScale / transform_.scale)));
}

void CameraView::zoomOut() {
  setViewTransform(
      transform_.ZoomedAbout(QPointF(width() / 2.0, height() / 2.0),
                             std::max(1.0 / kWheelStep, kMinScale / transform_.scale)));
}

void CameraView::zoomToActualPixels() {
  const double target = 1.0 / devicePixelRatioF();
  setViewTransform(
      transform_.ZoomedAbout(QPointF(width() / 2.0, height() / 2.0), target / transform_.scale));
}

void CameraView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (fit_mode_) fitToWindow();
}

QPointF CameraView::pointer(const QPointF& event_pos) const {
  return PointerCentre(event_pos, devicePixelRatioF());
}

void CameraView::wheelEvent(QWheelEvent* event) {
  const int delta = event->angleDelta().y();
  if (delta == 0 || image_.isNull()) return QWidget::wheelEvent(event);
  double factor = std::pow(kWheelStep, delta / 120.0);
  factor = std::clamp(factor, kMinScale / transform_.scale, kMaxScale / transform_.scale);
  setViewTransform(transform_.ZoomedAbout(pointer(event->position()), factor));
  event->accept();
}

void CameraView::mousePressEvent(QMouseEvent* event) {
  const QPointF p = pointer(event->position());
  if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && space_down_)) {
    drag_ = Drag::kPan;
    setCursor(Qt::ClosedHandCursor);
  } else if (event->button() == Qt::LeftButton && !image_.isNull()) {
    drag_ = Drag::kRoi;
  } else {
    return QWidget::mousePressEvent(event);
  }
  drag_start_ = drag_last_ = p;
  event->accept();
}

void CameraView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF p = pointer(event->position());
  hover_widget_ = p;
  if (drag_ == Drag::kPan) setViewTransform(transform_.Panned(p - drag_last_));
  drag_last_ = p;
  update();
}

void CameraView::mouseReleaseEvent(QMouseEvent* event) {
  const QPointF p = pointer(event->position());
  if (drag_ == Drag::kRoi && event->button() == Qt::LeftButton) {
    drag_ = Drag::kNone;
    // A click without a real drag selects nothing.
    if (std::abs(p.x() - drag_start_.x()) >= 3 || std::abs(p.y() - drag_start_.y()) >= 3) {
      const QRect roi = PixelRoiFromImagePoints(transform_.ImageFromWidget(drag_start_),
                                                transform_.ImageFromWidget(p), image_.size());
      if (!roi.isEmpty()) {
        roi_ = roi;
        refreshFocus(true);
        emit roiSelected(roi_);
      }
    }
    update();
    event->accept();
    return;
  }
  if (drag_ == Drag::kPan) {
    drag_ = Drag::kNone;
    setCursor(space_down_ ? Qt::OpenHandCursor : Qt::CrossCursor);
    event->accept();
    return;
  }
  QWidget::mouseReleaseEvent(event);
}

void CameraView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) {
    fitToWindow();
    event->accept();
  }
}

void CameraView::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_Space:
      if (!event->isAutoRepeat()) {
        space_down_ = true;
        if (drag_ == Drag::kNone) setCursor(Qt::OpenHandCursor);
      }
      break;
    case Qt::Key_F:
      fitToWindow();
      break;
    case Qt::Key_1:
      zoomToActualPixels();
      break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      zoomIn();
      break;
    case Qt::Key_Minus:
      zoomOut();
      break;
    case Qt::Key_Escape:
      if (roi_.isValid()) {
        clearRoi();
        break;
      }
      return QWidget::keyPressEvent(event);
    default:
      return QWidget::keyPressEvent(event);
  }
  event->accept();
}

void CameraView::keyReleaseEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
    space_down_ = false;
    if (drag_ == Drag::kNone) setCursor(Qt::CrossCursor);
    event->accept();
    return;
  }
  QWidget::keyReleaseEvent(event);
}

void CameraView::focusOutEvent(QFocusEvent* event) {
  space_down_ = false;
  if (drag_ == Drag::kNone) setCursor(Qt::CrossCursor);
  QWidget::focusOutEvent(event);
}

void CameraView::drawOverlay(QPainter& p, const HoleOverlay& h) const {
  const QPointF c = transform_.WidgetFromImage(h.centre_px);
  const double a = h.semi_axes_px.width() * transform_.scale;
  const double b = h.semi_axes_px.height() * transform_.scale;
  p.save();
  p.setBrush(Qt::NoBrush);
  p.translate(c);
  p.rotate(h.angle_deg);  // image +x towards +y is clockwise on screen, as QPainter rotates
  p.setPen(QPen(QColor(0, 0, 0, 160), 4));
  p.drawEllipse(QPointF(0, 0), a, b);
  p.setPen(QPen(h.colour, 2));
  p.drawEllipse(QPointF(0, 0), a, b);
  p.restore();
  // Centre cross: fixed screen size so it stays readable at every zoom.
  const double arm = 9;
  p.setPen(QPen(QColor(0, 0, 0, 160), 4));
  p.drawLine(c - QPointF(arm, 0), c + QPointF(arm, 0));
  p.drawLine(c - QPointF(0, arm), c + QPointF(0, arm));
  p.setPen(QPen(h.colour, 2));
  p.drawLine(c - QPointF(arm, 0), c + QPointF(arm, 0));
  p.drawLine(c - QPointF(0, arm), c + QPointF(0, arm));
  if (!h.id.isEmpty()) {
    const double r = std::max(a, b) * 0.7071 + 4;
    p.save();
    QFont f = p.font();
    f.setBold(true);
    f.setPointSizeF(f.pointSizeF() * 1.25);
    p.setFont(f);
    DrawHaloText(p, c + QPointF(r, -r), h.id, h.colour);
    p.restore();
  }
}

void CameraView::drawGuide(QPainter& p, const GuideMark& g) const {
  const QPointF c = transform_.WidgetFromImage(g.centre_px);
  const bool spindle = g.kind == GuideMark::Kind::kSpindle;
  const QColor colour = spindle ? QColor(255, 150, 0) : QColor(255, 80, 220);
  p.save();
  p.setBrush(Qt::NoBrush);
  // A mark outside the visible image (the spindle is usually some 200 mm beside the camera): an
  // arrow at the edge pointing at it.
  const QRectF visible = transform_.WidgetRectOfImage(image_.size())
                             .intersected(QRectF(rect()))
                             .adjusted(24, 24, -24, -24);
  if (!visible.isEmpty() && !visible.contains(c)) {
    const QPointF o = visible.center();
    const QPointF d = c - o;
    const double tx = std::abs(d.x()) > 1e-9 ? (visible.width() / 2) / std::abs(d.x()) : 1e18;
    const double ty = std::abs(d.y()) > 1e-9 ? (visible.height() / 2) / std::abs(d.y()) : 1e18;
    const QPointF tip = o + std::min(tx, ty) * d;
    const double len = std::hypot(d.x(), d.y());
    const QPointF u = d / len, n(-u.y(), u.x());
    const QPolygonF arrow({tip, tip - 24 * u + 11 * n, tip - 24 * u - 11 * n});
    p.setPen(QPen(QColor(0, 0, 0, 160), 3));
    p.setBrush(colour);
    p.drawPolygon(arrow);
    // The label inside the image next to the arrow, along the edge the arrow sits on: beside it
    // on a left or right edge, above or below it on a top or bottom edge. (Placed behind the
    // arrow towards the image's centre it ran over the hole being looked at.)
    const QString text = tr("%1 (outside the image)").arg(g.label);
    const double w = p.fontMetrics().horizontalAdvance(text), h = p.fontMetrics().height();
    const double descent = p.fontMetrics().descent();
    QPointF at;
    if (tx <= ty)  // on the left or right edge
      at = QPointF(u.x() < 0 ? tip.x() + 30 : tip.x() - 30 - w, tip.y() + h / 2 - descent);
    else  // on the top or bottom edge
      at =
          QPointF(tip.x() - w / 2, u.y() < 0 ? tip.y() + 30 + h - descent : tip.y() - 30 - descent);
    at.setX(std::clamp(at.x(), visible.left(), std::max(visible.left(), visible.right() - w)));
    at.setY(std::clamp(at.y(), visible.top() + h, std::max(visible.top() + h, visible.bottom())));
    DrawHaloText(p, at, text, colour);
    p.restore();
    return;
  }
  // Fixed screen sizes (readable at every zoom). The expected hole's ring is drawn a little
  // outside the hole's size, so a detection on it (drawn at the hole's edge) leaves it visible.
  const double r = spindle ? 12.0 : std::max(10.0, 1.3 * g.radius_px * transform_.scale + 6);
  const double arm = spindle ? 20.0 : 6.0;
  for (int pass = 0; pass < 2; ++pass) {
    QPen pen = pass == 0 ? QPen(QColor(0, 0, 0, 160), 4) : QPen(colour, 2);
    if (!spindle) pen.setStyle(Qt::DashLine);  // expected, not found: dashed
    p.setPen(pen);
    p.drawEllipse(c, r, r);
    // The spindle: a cross through its circle; the target: a small cross at its centre.
    pen.setStyle(Qt::SolidLine);
    p.setPen(pen);
    p.drawLine(c - QPointF(arm, 0), c + QPointF(arm, 0));
    p.drawLine(c - QPointF(0, arm), c + QPointF(0, arm));
  }
  if (!g.label.isEmpty()) {
    // Below right of the mark; to its left or above it where the image (or the view) ends there,
    // so a longer (translated) label is never cut at the edge.
    const QRectF shown = transform_.WidgetRectOfImage(image_.size()).intersected(QRectF(rect()));
    const double w = p.fontMetrics().horizontalAdvance(g.label);
    const double off = r * 0.7071 + 4;
    QPointF at = c + QPointF(off, off + 10);
    if (at.x() + w > shown.right() - 4) at.setX(std::max(shown.left() + 4, c.x() - off - w));
    if (at.y() + p.fontMetrics().descent() > shown.bottom() - 4) at.setY(c.y() - off);
    DrawHaloText(p, at, g.label, colour);
  }
  p.restore();
}

void CameraView::drawCrosshair(QPainter& p) const {
  const QPointF centre_px =
      camera_centre_.value_or(QPointF((image_.width() - 1) / 2.0, (image_.height() - 1) / 2.0));
  const QPointF c = transform_.WidgetFromImage(centre_px);
  const QRectF img = transform_.WidgetRectOfImage(image_.size());
  QPen pen(QColor(0, 200, 255, 200), 1, Qt::DashLine);
  p.setPen(pen);
  p.drawLine(QPointF(img.left(), c.y()), QPointF(img.right(), c.y()));
  p.drawLine(QPointF(c.x(), img.top()), QPointF(c.x(), img.bottom()));
  p.setPen(QPen(QColor(0, 200, 255), 2));
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(c, 12, 12);
}

void CameraView::drawInfo(QPainter& p) const {
  QFont f = font();
  p.setFont(f);
  const int line = p.fontMetrics().height();
  // Bottom strip: size, frame, rates, zoom, pixel under the cursor; its parts go on as many
  // lines as the view's width needs (a narrow view, the review's, cut "still image" off).
  QStringList parts;
  if (!image_.isNull()) {
    parts << tr("%1 x %2 px").arg(image_.width()).arg(image_.height())
          << tr("frame %1").arg(frame_.sequence);
    // Live: a source of this view, or frames pushed into its sink (the wizard's camera stream)
    // within the last second.
    if (source_ != nullptr || (!holding_still_ && shown_fps_ > 0))
      parts << tr("camera %1 fps").arg(source_fps_, 0, 'f', 1)
            << tr("shown %1 fps").arg(shown_fps_, 0, 'f', 1);
    else
      parts << tr("still image");
    parts << tr("zoom %1%").arg(transform_.scale * devicePixelRatioF() * 100, 0, 'f', 0);
    if (rect().contains(hover_widget_.toPoint())) {
      const QPointF ip = transform_.ImageFromWidget(hover_widget_);
      const QPoint pix(qRound(ip.x()), qRound(ip.y()));
      if (QRect(QPoint(0, 0), image_.size()).contains(pix))
        parts << tr("pixel (%1, %2) = %3").arg(pix.x()).arg(pix.y()).arg(qGray(image_.pixel(pix)));
    }
    if (roi_.isValid())
      parts
          << tr("ROI %1,%2 %3x%4").arg(roi_.x()).arg(roi_.y()).arg(roi_.width()).arg(roi_.height());
  }
  const QString gap = QStringLiteral("   ");
  QStringList lines;
  for (const QString& part : parts) {
    if (!lines.isEmpty() &&
        p.fontMetrics().horizontalAdvance(lines.back() + gap + part) <= width() - 16)
      lines.back() += gap + part;
    else
      lines << part;
  }
  if (lines.isEmpty()) lines << QString();
  const int strip_h = line * static_cast<int>(lines.size()) + 8;
  const QRectF strip(0, height() - strip_h, width(), strip_h);
  p.fillRect(strip, QColor(0, 0, 0, 170));
  p.setPen(QColor(230, 230, 230));
  p.drawText(strip.adjusted(8, 0, -8, 0), Qt::AlignVCenter | Qt::AlignLeft,
             lines.join(QLatin1Char('\n')));

  // Focus indicator, top right: the number and a bar relative to the best seen in this region.
  if (focus_ >= 0) {
    const QString label = tr("Focus %1").arg(focus_, 0, 'f', focus_ < 100 ? 1 : 0);
    const double w = std::max(180, p.fontMetrics().horizontalAdvance(label) + 24);
    const QRectF box(width() - w - 10, 10, w, 2 * line + 16);
    p.fillRect(box, QColor(0, 0, 0, 170));
    p.setPen(QColor(240, 240, 240));
    p.drawText(box.adjusted(10, 4, -10, 0), Qt::AlignTop | Qt::AlignLeft, label);
    const QRectF bar(box.left() + 10, box.top() + line + 8, box.width() - 20, line * 0.6);
    p.fillRect(bar, QColor(70, 70, 70));
    const double frac = focus_peak_ > 0 ? std::clamp(focus_ / focus_peak_, 0.0, 1.0) : 0.0;
    p.fillRect(QRectF(bar.left(), bar.top(), bar.width() * frac, bar.height()),
               frac > 0.9   ? QColor(60, 200, 90)
               : frac > 0.7 ? QColor(240, 180, 40)
                            : QColor(220, 70, 60));
  }
  const QString message = this->message();
  if (!message.isEmpty()) {
    const QRectF box(10, 10, width() - 220, 2.5 * line);
    p.fillRect(box, QColor(150, 20, 20, 220));
    p.setPen(Qt::white);
    p.drawText(box.adjusted(10, 0, -10, 0), Qt::AlignVCenter | Qt::TextWordWrap, message);
  }
}

void CameraView::paintEvent(QPaintEvent*) {
  ++paint_count_;
  QPainter p(this);
  p.fillRect(rect(), QColor(24, 26, 30));
  if (image_.isNull()) {
    p.setPen(QColor(200, 200, 200));
    p.drawText(rect(), Qt::AlignCenter,
               source_ ? tr("Waiting for the first camera image ...") : tr("No camera image"));
    drawInfo(p);
    return;
  }
  // Draw only the visible part of the image (cheap at high zoom).
  const QRectF full = transform_.WidgetRectOfImage(image_.size());
  const QRectF target = full.intersected(QRectF(rect()));
  if (!target.isEmpty()) {
    const QRectF source((target.left() - transform_.offset.x()) / transform_.scale,
                        (target.top() - transform_.offset.y()) / transform_.scale,
                        target.width() / transform_.scale, target.height() / transform_.scale);
    p.setRenderHint(QPainter::SmoothPixmapTransform, transform_.scale * devicePixelRatioF() < 1.0);
    p.drawImage(target, image_, source);
  }
  p.setRenderHint(QPainter::Antialiasing, true);
  drawCrosshair(p);
  if (roi_.isValid()) {
    const QPointF tl = transform_.WidgetFromImage(QPointF(roi_.left() - 0.5, roi_.top() - 0.5));
    const QPointF br = transform_.WidgetFromImage(
        QPointF(roi_.left() + roi_.width() - 0.5, roi_.top() + roi_.height() - 0.5));
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(255, 220, 0), 2, Qt::DashLine));
    p.drawRect(QRectF(tl, br));
    DrawHaloText(p, tl + QPointF(4, -6), tr("ROI"), QColor(255, 220, 0));
  }
  for (const GuideMark& g : frame_.guides) drawGuide(p, g);
  for (const HoleOverlay& h : frame_.holes) drawOverlay(p, h);
  for (const HoleOverlay& h : overlays_) drawOverlay(p, h);
  if (drag_ == Drag::kRoi) {
    p.setBrush(QColor(255, 220, 0, 40));
    p.setPen(QPen(QColor(255, 220, 0), 1));
    p.drawRect(QRectF(drag_start_, drag_last_).normalized());
  }
  p.setRenderHint(QPainter::Antialiasing, false);
  drawInfo(p);
}

}  // namespace drillcal::ui
