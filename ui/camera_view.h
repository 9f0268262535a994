#pragma once

#include "ui/frame_source.h"
#include "ui/image_view_transform.h"

#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <QWidget>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace drillcal::ui {

class LatestFrameMailbox;

// Live camera view. Frames come from a FrameSource's thread into a mailbox; a GUI timer (40 ms,
// PlotJuggler's replot period) takes the newest one, so a fast camera never floods the event loop.
// Draws the detected holes (ellipse, centre cross, id), the camera-centre crosshair, the ROI and a
// focus indicator. Mouse: left drag selects an ROI, wheel zooms about the cursor, middle drag or
// Space + left drag pans, double click fits. Keys: F fit, 1 one image pixel per screen pixel,
// +/- zoom, Esc clears the ROI.
class CameraView : public QWidget {
  Q_OBJECT
 public:
  explicit CameraView(QWidget* parent = nullptr);
  ~CameraView() override;  // stops the source

  // Shows frames from `source` (not owned; valid until setSource(nullptr) or destruction), after
  // stopping the previous one. False, with the error shown in the view, when it cannot start.
  bool setSource(FrameSource* source);
  // The thread-safe sink of this view, for adapters that push frames themselves.
  FrameSink* sink();
  // Shows one frame now (GUI thread), e.g. a captured still image.
  void showFrame(const CameraFrame& frame);
  // Shows a captured result (a still image with its overlays) and holds it: frames that reach
  // the sink afterwards (a live frame already on its way) are dropped until resumeLive().
  void showStill(const CameraFrame& frame);
  // Frames from the sink are shown again.
  void resumeLive();
  bool holdsStill() const { return holding_still_; }
  // Overlays not tied to a frame (e.g. the detection of a captured image), drawn over every frame.
  void setOverlays(std::vector<HoleOverlay> overlays);
  // Camera-centre crosshair position, image px; default: the image centre ((w-1)/2, (h-1)/2).
  void setCameraCentre(std::optional<QPointF> centre_px);
  // Region of interest in image pixels (cv::Rect semantics), clipped to the image on screen; an
  // empty rect removes it.
  void setRoi(const QRect& roi_px);
  QRect roi() const { return roi_; }
  // Period of the frame-collecting timer, ms (> 0).
  void setCoalesceIntervalMs(int ms);

  // Current placement of the image in the widget.
  const ImageViewTransform& viewTransform() const { return transform_; }
  // Sets the placement and leaves fit-to-window mode.
  void setViewTransform(const ImageViewTransform& t);
  // True while the image follows the widget size.
  bool fitMode() const { return fit_mode_; }
  // Image pixel (OpenCV convention) under a widget point.
  QPointF imageFromWidget(const QPointF& widget) const {
    return transform_.ImageFromWidget(widget);
  }

  // Paint events handled so far.
  int paintCount() const { return paint_count_; }
  // Frames taken from the mailbox and shown so far.
  int displayedFrameCount() const { return displayed_count_; }
  // The camera's frame rate and the rate shown, over the last whole second (0 before it).
  double sourceFps() const { return source_fps_; }
  double shownFps() const { return shown_fps_; }
  // Sequence number of the frame on screen (0 before the first).
  std::uint64_t displayedSequence() const { return frame_.sequence; }
  // The step's marks drawn over the frame on screen (spindle, expected target).
  const std::vector<GuideMark>& displayedGuides() const { return frame_.guides; }
  // Focus indicator of the frame on screen (VarianceOfLaplacian over the ROI or whole image), -1 if
  // none.
  double focusMeasure() const { return focus_; }
  // Size of the frame on screen, image px.
  QSize imageSize() const { return image_.size(); }
  // Message drawn over the image (source failure or unshowable frame), empty when none.
  QString message() const;

 public slots:
  void fitToWindow();
  void zoomIn();
  void zoomOut();
  // One image pixel per physical screen pixel, about the widget centre.
  void zoomToActualPixels();
  // Clears the ROI and emits roiCleared().
  void clearRoi();

 signals:
  // The operator dragged a region: image pixels, x, y, width, height (cv::Rect semantics).
  void roiSelected(const QRect& roi_px);
  void roiCleared();
  // A new frame went on screen.
  void frameDisplayed(std::uint64_t sequence);
  // The source reported a failure (also drawn in the view).
  void sourceError(const QString& message);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void focusOutEvent(QFocusEvent* event) override;

 private:
  void collect();
  void setFrame(CameraFrame frame);
  // Recomputes the focus measure; a new region restarts the best-so-far.
  void refreshFocus(bool new_region);
  void drawOverlay(QPainter& p, const HoleOverlay& h) const;
  void drawGuide(QPainter& p, const GuideMark& g) const;
  void drawCrosshair(QPainter& p) const;
  void drawInfo(QPainter& p) const;
  QPointF pointer(const QPointF& event_pos) const;

  std::unique_ptr<LatestFrameMailbox> mailbox_;
  FrameSource* source_ = nullptr;
  QTimer timer_;
  CameraFrame frame_;
  QImage image_;  // wraps frame_.image (no copy) or holds a converted copy
  std::vector<HoleOverlay> overlays_;
  std::optional<QPointF> camera_centre_;
  QRect roi_;
  QString source_error_;   // last failure reported by the source
  QString frame_problem_;  // why the frame on screen cannot be shown
  ImageViewTransform transform_;
  bool fit_mode_ = true;
  double focus_ = -1;
  double focus_peak_ = 0;
  int paint_count_ = 0;
  int displayed_count_ = 0;
  bool holding_still_ = false;
  QElapsedTimer rate_clock_;
  double shown_fps_ = 0;
  std::uint64_t rate_start_sequence_ = 0;
  std::uint64_t last_live_sequence_ = 0;
  bool live_window_ = false;  // the rate window began with a live frame of the current numbering
  int rate_start_count_ = 0;
  double source_fps_ = 0;
  // Interaction state.
  enum class Drag { kNone, kRoi, kPan } drag_ = Drag::kNone;
  bool space_down_ = false;
  QPointF drag_start_, drag_last_;
  QPointF hover_widget_{-1, -1};
};

}  // namespace drillcal::ui
