// PNG encoding of images for sessions (kept apart so that code storing ready-made PNG bytes does
// not pull in OpenCV's image codecs).
#include "core/session/session_writer.h"

#include <opencv2/imgcodecs.hpp>

namespace drillcal::session {

Result<std::vector<std::uint8_t>> EncodePng(const cv::Mat& image) {
  if (image.empty())
    return MakeError(ErrorCode::kInvalidArgument, "the image is empty; nothing to store");
  const int depth = image.depth();
  const int ch = image.channels();
  if (!(depth == CV_8U || depth == CV_16U) || !(ch == 1 || ch == 3 || ch == 4)) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        "PNG stores 8- or 16-bit images with 1, 3 or 4 channels; convert the image first");
  }
  std::vector<std::uint8_t> png;
  try {
    if (!cv::imencode(".png", image, png))
      return MakeError(ErrorCode::kInternal, "PNG encoding failed");
  } catch (const cv::Exception& e) {
    return MakeError(ErrorCode::kInternal, std::string("PNG encoding failed: ") + e.what());
  }
  return png;
}

Result<std::int64_t> SessionWriter::AddMeasurement(Step step, const std::string& kind,
                                                   const nlohmann::json& payload,
                                                   const cv::Mat& image) {
  auto png = EncodePng(image);
  if (!png) return png.error();
  return AddMeasurement(step, kind, payload, *png);
}

}  // namespace drillcal::session
