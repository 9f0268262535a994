#pragma once
// Replays the images of a folder as camera frames (folder://PATH), in file-name order:
// .png .bmp .tif .tiff .jpg .jpeg .pgm .pnm; colour and 16-bit images are converted to 8-bit grey.

#include "devices/camera/camera.h"

#include <string>
#include <vector>

namespace drillcal::devices {

// Options of a replay folder.
struct FolderCameraOptions {
  bool loop = false;  // after the last image start again (otherwise Grab fails at the end)
};

// Replay of the images in one folder.
class FolderCamera : public Camera {
  Q_OBJECT

 public:
  FolderCamera(std::string folder, FolderCameraOptions options = {}, QObject* parent = nullptr);

  Pending<CameraFrame> Grab(int timeout_ms = -1) override;
  Pending<CameraInfo> Describe(int timeout_ms = -1) override;
  std::string label() const override { return "image folder " + folder_; }

  // Number of images found (lists the folder if not done yet).
  Result<size_t> ImageCount();
  // Index of the image the next Grab returns.
  size_t next_index() const { return next_; }

 private:
  Status List();
  Result<CameraFrame> Load(size_t index);

  std::string folder_;
  FolderCameraOptions options_;
  std::vector<std::string> files_;
  bool listed_ = false;
  size_t next_ = 0;
};

// Converts any OpenCV image (8/16-bit, 1/3/4 channels) to 8-bit grey; an error names `what`.
Result<cv::Mat> ToGray8(const cv::Mat& image, const std::string& what);

}  // namespace drillcal::devices
