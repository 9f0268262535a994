#pragma once
// The camera interface: grab one frame, stream frames, report resolution and pixel format.
// Frames are 8-bit grey cv::Mat (CV_8UC1) that core/ consumes directly.

#include "devices/common/pending.h"

#include <QObject>
#include <QTimer>
#include <opencv2/core.hpp>

#include <cstdint>
#include <string>

namespace drillcal::devices {

// One grabbed frame.
struct CameraFrame {
  cv::Mat image;             // CV_8UC1, owned (never aliases a driver buffer)
  uint64_t frame_id = 0;     // camera or replay counter
  int64_t timestamp_ns = 0;  // host receive time, ns since the epoch
  std::string source;        // camera label / file name
};

// Counters of a camera's current (or last) stream, reset by StartStream.
struct StreamStats {
  uint64_t received = 0;    // complete frames the source produced while streaming
  uint64_t delivered = 0;   // frames emitted through frameReady
  uint64_t dropped = 0;     // complete frames replaced before the consumer took them (the consumer
                            // was slower than the source: latest-frame mailbox, missed ticks)
  uint64_t incomplete = 0;  // frames the camera sent incompletely (lost packets), never delivered
  uint64_t underruns = 0;   // frames the camera sent while no buffer of the pool was free
  double source_fps = 0;    // the rate the source was set to or reports (0: not known)
};

// Resolution and format a camera delivers.
struct CameraInfo {
  int width = 0;
  int height = 0;
  std::string pixel_format;  // as the camera names it ("Mono8"); frames are converted to 8-bit grey
  std::string model;         // vendor / model / serial, when known
};

// A camera delivering 8-bit grey frames; implementations: InSightCamera, AravisCamera,
// FolderCamera.
class Camera : public QObject {
  Q_OBJECT

 public:
  using QObject::QObject;
  ~Camera() override = default;

  // Grabs one frame taken after the call; timeout_ms -1 uses the camera's default.
  virtual Pending<CameraFrame> Grab(int timeout_ms = -1) = 0;
  // Resolution and pixel format (may grab a frame to find out).
  virtual Pending<CameraInfo> Describe(int timeout_ms = -1) = 0;
  // "In-Sight camera 10.0.0.3:23", "Aravis camera Aravis-GV01", "image folder /data/run1".
  virtual std::string label() const = 0;

  // Streams frames and emits frameReady for each (in this object's thread) until StopStream() or
  // an error (then streamFailed is emitted once and streaming stops). This default grabs frames
  // back to back (at least `min_interval_ms` apart); AravisCamera streams continuously from a
  // buffer pool, FolderCamera replays at its set rate, InSightCamera pipelines trigger and read
  // (docs/DEVICES.md, "Live streaming"). A Grab() while streaming returns a frame taken after the
  // call and does not stop the stream.
  virtual void StartStream(int min_interval_ms = 0);
  // Stops streaming at once: no frameReady is emitted after this call (a grab in progress
  // completes but is not emitted; a camera's own acquisition stops shortly after).
  virtual void StopStream();
  // True while streaming.
  bool streaming() const { return streaming_; }
  // Counters of the current (or last) stream.
  virtual StreamStats streamStats() const { return stats_; }

 signals:
  // A streamed frame.
  void frameReady(const drillcal::devices::CameraFrame& frame);
  // Streaming stopped because of this error.
  void streamFailed(const drillcal::Error& error);

 protected:
  // For subclasses that stream natively.
  void set_streaming(bool on) { streaming_ = on; }
  StreamStats stats_;

 private:
  void GrabNext();

  bool streaming_ = false;
  int min_interval_ms_ = 0;
  uint64_t stream_generation_ = 0;
};

// Host time now in ns since the epoch (frame timestamps).
int64_t HostTimeNs();

}  // namespace drillcal::devices

Q_DECLARE_METATYPE(drillcal::devices::CameraFrame)
Q_DECLARE_METATYPE(drillcal::Error)
