#pragma once
// Windows BMP images as In-Sight cameras send them (pure, no Qt): decoding 8-bit palettised,
// 24-bit and 32-bit uncompressed files (bottom-up or top-down) into 8-bit grey, and encoding 8-bit
// grey images with a grey palette.

#include "core/common/result.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <string_view>

namespace drillcal::devices {

// Header facts of a BMP file.
struct BmpInfo {
  uint32_t file_size = 0;  // from the file header (bytes)
  int width = 0;
  int height = 0;  // always positive; top_down tells the row order
  bool top_down = false;
  int bits_per_pixel = 0;
};

// Reads the headers; an error says what is wrong or unsupported.
Result<BmpInfo> ReadBmpInfo(std::string_view bytes);

// Decodes a BMP into a CV_8UC1 image (colour is converted with Rec. 601 luma weights).
Result<cv::Mat> DecodeBmp(std::string_view bytes);

// Encodes a CV_8UC1 image as an 8-bit BMP with a 256-entry grey palette (bottom-up rows).
Result<std::string> EncodeBmpGray8(const cv::Mat& image);

}  // namespace drillcal::devices
