#pragma once
// Replays the images of a folder as camera frames (folder://PATH), in file-name order:
// .png .bmp .tif .tiff .jpg .jpeg .pgm .pnm; colour and 16-bit images are converted to 8-bit grey.
// Streaming replays at a set rate like a live camera: frame k is due at start + k / rate on the
// steady clock (a late frame does not shift the ones after it); when the consumer is too slow the
// frames whose time has passed are skipped (counted as dropped), so the replay keeps real time.

#include "devices/camera/camera.h"

#include <string>
#include <vector>

namespace drillcal::devices {

// Options of a replay folder.
struct FolderCameraOptions {
  bool loop = false;         // after the last image start again (otherwise Grab fails at the end)
  double frame_rate_hz = 0;  // streaming: frames per second; 0: StartStream's min interval, or
                             // back to back when that is 0 too
};

// Replay of the images in one folder.
class FolderCamera : public Camera {
  Q_OBJECT

 public:
  FolderCamera(std::string folder, FolderCameraOptions options = {}, QObject* parent = nullptr);

  Pending<CameraFrame> Grab(int timeout_ms = -1) override;
  Pending<CameraInfo> Describe(int timeout_ms = -1) override;
  std::string label() const override { return "image folder " + folder_; }

  // Replays at options.frame_rate_hz (or one frame per `min_interval_ms`, or back to back); the
  // frames' ids count the stream's frame times from 0 (a gap is a dropped frame). The end of a
  // folder without `loop` ends the stream with streamFailed ("all N images have been replayed").
  void StartStream(int min_interval_ms = 0) override;
  void StopStream() override;

  // Number of images found (lists the folder if not done yet).
  Result<size_t> ImageCount();
  // Index of the image the next Grab returns.
  size_t next_index() const { return next_; }

 private:
  Status List();
  Result<CameraFrame> Load(size_t index);
  void Tick(uint64_t generation);
  void Fail(const Error& error);

  std::string folder_;
  FolderCameraOptions options_;
  std::vector<std::string> files_;
  bool listed_ = false;
  size_t next_ = 0;
  // Streaming.
  QTimer timer_;
  uint64_t generation_ = 0;
  int64_t period_ns_ = 0;   // 0: back to back
  int64_t start_ns_ = 0;    // steady clock, ns
  uint64_t next_tick_ = 0;  // the frame time delivered next
};

// Converts any OpenCV image (8/16-bit, 1/3/4 channels) to 8-bit grey; an error names `what`.
Result<cv::Mat> ToGray8(const cv::Mat& image, const std::string& what);

}  // namespace drillcal::devices
