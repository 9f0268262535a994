#include "devices/camera/bmp_codec.h"

#include <climits>

#include <array>
#include <cmath>

namespace drillcal::devices {
namespace {

uint32_t U32(std::string_view b, size_t at) {
  return static_cast<uint32_t>(static_cast<uint8_t>(b[at])) |
         static_cast<uint32_t>(static_cast<uint8_t>(b[at + 1])) << 8 |
         static_cast<uint32_t>(static_cast<uint8_t>(b[at + 2])) << 16 |
         static_cast<uint32_t>(static_cast<uint8_t>(b[at + 3])) << 24;
}
uint16_t U16(std::string_view b, size_t at) {
  return static_cast<uint16_t>(static_cast<uint8_t>(b[at]) | static_cast<uint8_t>(b[at + 1]) << 8);
}
void PutU32(std::string& s, uint32_t v) {
  for (int k = 0; k < 4; ++k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}
void PutU16(std::string& s, uint16_t v) {
  s.push_back(static_cast<char>(v & 0xff));
  s.push_back(static_cast<char>(v >> 8));
}
Error Bad(const std::string& why) {
  return MakeError(ErrorCode::kParse, "the image is not a usable BMP: " + why);
}

uint8_t Luma(uint8_t r, uint8_t g, uint8_t b) {
  return static_cast<uint8_t>(std::lround(0.299 * r + 0.587 * g + 0.114 * b));
}

constexpr int64_t kMaxPixels = 100'000'000;

}  // namespace

Result<BmpInfo> ReadBmpInfo(std::string_view b) {
  if (b.size() < 54) return Bad("it is shorter than the 54-byte BMP headers");
  if (b[0] != 'B' || b[1] != 'M') return Bad("it does not start with 'BM'");
  BmpInfo info;
  info.file_size = U32(b, 2);
  const uint32_t dib = U32(b, 14);
  if (dib < 40) return Bad("OS/2 BMP headers are not supported");
  const int32_t w = static_cast<int32_t>(U32(b, 18));
  const int32_t h = static_cast<int32_t>(U32(b, 22));
  if (w <= 0 || h == 0 || h == INT32_MIN)
    return Bad("its size is " + std::to_string(w) + " x " + std::to_string(h));
  info.width = w;
  info.height = h < 0 ? -h : h;
  info.top_down = h < 0;
  if (static_cast<int64_t>(info.width) * info.height > kMaxPixels)
    return Bad("it is larger than 100 megapixels");
  if (U16(b, 26) != 1) return Bad("the plane count is not 1");
  info.bits_per_pixel = U16(b, 28);
  if (info.bits_per_pixel != 8 && info.bits_per_pixel != 24 && info.bits_per_pixel != 32) {
    return Bad(std::to_string(info.bits_per_pixel) +
               "-bit pixels are not supported (8, 24 or 32 bits)");
  }
  const uint32_t compression = U32(b, 30);
  if (!(compression == 0 || (compression == 3 && info.bits_per_pixel == 32))) {
    return Bad("compressed BMPs are not supported (compression " + std::to_string(compression) +
               ")");
  }
  return info;
}

Result<cv::Mat> DecodeBmp(std::string_view b) {
  auto info = ReadBmpInfo(b);
  if (!info.ok()) return info.error();
  const uint32_t offset = U32(b, 10);
  const uint32_t dib = U32(b, 14);
  const int bpp = info->bits_per_pixel;
  const size_t stride = ((static_cast<size_t>(bpp) * info->width + 31) / 32) * 4;
  const size_t needed = static_cast<size_t>(offset) + stride * static_cast<size_t>(info->height);
  if (offset < 14 + dib || needed > b.size()) {
    return Bad("the pixel data (" + std::to_string(needed) +
               " bytes needed) is beyond the end of the " + std::to_string(b.size()) +
               "-byte file");
  }
  std::array<uint8_t, 256> lut{};
  if (bpp == 8) {
    uint32_t colors = U32(b, 46);
    if (colors == 0) colors = 256;
    if (colors > 256) return Bad("the palette has more than 256 entries");
    const size_t palette = 14 + dib;
    if (palette + 4 * colors > offset) return Bad("the palette overlaps the pixel data");
    for (uint32_t k = 0; k < colors; ++k) {
      const size_t e = palette + 4 * k;
      lut[k] = Luma(static_cast<uint8_t>(b[e + 2]), static_cast<uint8_t>(b[e + 1]),
                    static_cast<uint8_t>(b[e]));
    }
  }
  cv::Mat out(info->height, info->width, CV_8UC1);
  for (int y = 0; y < info->height; ++y) {
    const int src_row = info->top_down ? y : info->height - 1 - y;
    const auto* row = reinterpret_cast<const uint8_t*>(b.data()) + offset + stride * src_row;
    uint8_t* dst = out.ptr<uint8_t>(y);
    if (bpp == 8) {
      for (int x = 0; x < info->width; ++x) dst[x] = lut[row[x]];
    } else {
      const int step = bpp / 8;
      for (int x = 0; x < info->width; ++x)
        dst[x] = Luma(row[step * x + 2], row[step * x + 1], row[step * x]);
    }
  }
  return out;
}

Result<std::string> EncodeBmpGray8(const cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC1) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "only non-empty 8-bit grey images (CV_8UC1) can be encoded as BMP");
  }
  const size_t stride = ((static_cast<size_t>(image.cols) + 3) / 4) * 4;
  const uint32_t offset = 14 + 40 + 1024;
  const size_t size = offset + stride * image.rows;
  if (size > 0xffffffffu)
    return MakeError(ErrorCode::kInvalidArgument, "the image is too large for a BMP file");
  std::string s;
  s.reserve(size);
  s += "BM";
  PutU32(s, static_cast<uint32_t>(size));
  PutU32(s, 0);
  PutU32(s, offset);
  PutU32(s, 40);
  PutU32(s, static_cast<uint32_t>(image.cols));
  PutU32(s, static_cast<uint32_t>(image.rows));
  PutU16(s, 1);
  PutU16(s, 8);
  PutU32(s, 0);
  PutU32(s, static_cast<uint32_t>(stride * image.rows));
  PutU32(s, 2835);  // 72 dpi
  PutU32(s, 2835);
  PutU32(s, 256);
  PutU32(s, 0);
  for (int k = 0; k < 256; ++k) {
    s.push_back(static_cast<char>(k));
    s.push_back(static_cast<char>(k));
    s.push_back(static_cast<char>(k));
    s.push_back(0);
  }
  const std::string pad(stride - image.cols, '\0');
  for (int y = image.rows - 1; y >= 0; --y) {
    s.append(reinterpret_cast<const char*>(image.ptr<uint8_t>(y)), image.cols);
    s += pad;
  }
  return s;
}

}  // namespace drillcal::devices
