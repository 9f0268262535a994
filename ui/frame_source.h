#pragma once

#include <QColor>
#include <QPointF>
#include <QSizeF>
#include <QString>
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace drillcal::ui {

// One hole drawn over the live image: a fitted ellipse in image pixels (OpenCV convention: the
// centre of the top-left pixel is (0, 0)).
struct HoleOverlay {
  QPointF centre_px;     // ellipse centre, image px
  QSizeF semi_axes_px;   // semi-axis along angle_deg (width) and across it (height), px
  double angle_deg = 0;  // direction of the first semi-axis from image +x towards +y, degrees
  QString id;            // label drawn next to the hole ("P1"); empty: no label
  QColor colour = QColor(40, 220, 90);
};

// A mark a running step asked for (workflow::LiveGuidance): where the spindle axis meets the
// surface, where the step expects its next target. Image px, OpenCV convention.
struct GuideMark {
  enum class Kind { kSpindle, kTarget } kind = Kind::kTarget;
  QPointF centre_px;
  double radius_px = 0;  // the expected hole's radius (0: a mark only)
  QString label;         // "P2 expected"
};

// One camera image with the detections that belong to it.
struct CameraFrame {
  cv::Mat image;               // CV_8UC1 grey (CV_8UC3 BGR also shown); never written after push
  std::uint64_t sequence = 0;  // frame number from the source, increasing
  double timestamp_s = 0;      // source clock, seconds
  std::vector<HoleOverlay> holes;  // holes detected in this very image (may be empty)
  std::vector<GuideMark> guides;   // what the step expected when it grabbed this image
};

// Receives frames from a source's own thread. Implementations are thread-safe and return quickly
// (they keep the newest frame; they never wait for the GUI).
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Called from the source's thread for every new frame.
  virtual void PushFrame(CameraFrame frame) = 0;
  // Called from the source's thread when acquisition fails; `message` is for the operator.
  virtual void PushError(const QString& message) = 0;
};

// A live image source (the test pattern, a replay) that delivers
// frames to a sink from its own thread, never from the GUI thread.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Starts delivering to `sink` (not owned; it must outlive Stop()). False with `error` set when
  // the source cannot start.
  virtual bool Start(FrameSink* sink, QString* error) = 0;
  // Stops delivery; when it returns, the sink is not called again. Safe to call twice.
  virtual void Stop() = 0;
  // One line for the status text ("test pattern 1600x1200 at 25 Hz").
  virtual QString Describe() const = 0;
};

}  // namespace drillcal::ui
