// BMP images as In-Sight cameras and image folders deliver them (devices/camera/bmp_codec.h):
// ReadBmpInfo and DecodeBmp on any bytes.
// Invariants: DecodeBmp succeeds only when ReadBmpInfo does, with the size it gives; the decoded
// grey image encoded with EncodeBmpGray8 decodes to the same pixels.

#include "devices/camera/bmp_codec.h"
#include "tests/fuzz/fuzz_util.h"

#include <opencv2/core.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace drillcal;
  using namespace drillcal::devices;
  const std::string_view bytes = fuzz::AsView(data, size);
  auto info = ReadBmpInfo(bytes);
  auto image = DecodeBmp(bytes);
  if (!image.ok()) {
    FUZZ_CHECK(image.error().code == ErrorCode::kParse);
    return 0;
  }
  FUZZ_CHECK(info.ok());
  FUZZ_CHECK(image->type() == CV_8UC1);
  FUZZ_CHECK(image->cols == info->width && image->rows == info->height);
  auto encoded = EncodeBmpGray8(*image);
  FUZZ_CHECK(encoded.ok());
  auto again = DecodeBmp(*encoded);
  FUZZ_CHECK(again.ok());
  FUZZ_CHECK(again->size() == image->size());
  FUZZ_CHECK(cv::countNonZero(*again != *image) == 0);
  return 0;
}
