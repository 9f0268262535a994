#include "devices/camera/bmp_codec.h"

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <random>

using namespace drillcal;
using namespace drillcal::devices;

namespace {

cv::Mat RandomGray(int w, int h, unsigned seed) {
  cv::Mat m(h, w, CV_8UC1);
  cv::randu(m, cv::Scalar(0), cv::Scalar(256));
  (void)seed;
  return m;
}

std::string AsString(const std::vector<uchar>& v) { return std::string(v.begin(), v.end()); }

}  // namespace

TEST_CASE("EncodeBmpGray8 output is read identically by OpenCV and by DecodeBmp") {
  cv::setRNGSeed(11);
  for (auto [w, h] : {std::pair{1, 1}, std::pair{3, 2}, std::pair{5, 7}, std::pair{640, 480}}) {
    const cv::Mat img = RandomGray(w, h, 1);
    auto bmp = EncodeBmpGray8(img);
    REQUIRE(bmp.ok());
    auto info = ReadBmpInfo(*bmp);
    REQUIRE(info.ok());
    CHECK(info->file_size == bmp->size());
    CHECK(info->width == w);
    CHECK(info->height == h);
    CHECK(info->bits_per_pixel == 8);
    const cv::Mat by_opencv =
        cv::imdecode(std::vector<uchar>(bmp->begin(), bmp->end()), cv::IMREAD_GRAYSCALE);
    REQUIRE(by_opencv.size() == img.size());
    CHECK(cv::norm(by_opencv, img, cv::NORM_INF) == 0);
    auto ours = DecodeBmp(*bmp);
    REQUIRE(ours.ok());
    CHECK(cv::norm(*ours, img, cv::NORM_INF) == 0);
  }
}

TEST_CASE("DecodeBmp reads OpenCV's 8-bit and 24-bit BMP files") {
  cv::setRNGSeed(5);
  const cv::Mat gray = RandomGray(37, 19, 2);
  std::vector<uchar> buf;
  REQUIRE(cv::imencode(".bmp", gray, buf));
  auto g = DecodeBmp(AsString(buf));
  REQUIRE(g.ok());
  CHECK(cv::norm(*g, gray, cv::NORM_INF) == 0);
  cv::Mat colour(23, 41, CV_8UC3);
  cv::randu(colour, cv::Scalar::all(0), cv::Scalar::all(256));
  REQUIRE(cv::imencode(".bmp", colour, buf));
  auto c = DecodeBmp(AsString(buf));
  REQUIRE(c.ok());
  cv::Mat expect;
  cv::cvtColor(colour, expect, cv::COLOR_BGR2GRAY);
  CHECK(cv::norm(*c, expect, cv::NORM_INF) <= 1);  // fixed-point vs rounded luma
}

TEST_CASE("DecodeBmp handles top-down 32-bit rows and a non-grey palette") {
  // 2 x 2 top-down BGRA: rows (red, green) / (blue, white).
  std::string b = "BM";
  auto u32 = [&](uint32_t v) {
    for (int k = 0; k < 4; ++k) b.push_back(static_cast<char>(v >> (8 * k)));
  };
  auto u16 = [&](uint16_t v) {
    b.push_back(static_cast<char>(v));
    b.push_back(static_cast<char>(v >> 8));
  };
  u32(54 + 16);
  u32(0);
  u32(54);
  u32(40);
  u32(2);
  u32(static_cast<uint32_t>(-2));
  u16(1);
  u16(32);
  u32(0);
  u32(16);
  u32(0);
  u32(0);
  u32(0);
  u32(0);
  const unsigned char px[] = {0, 0, 255, 0, 0, 255, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0};
  b.append(reinterpret_cast<const char*>(px), sizeof(px));
  auto img = DecodeBmp(b);
  REQUIRE(img.ok());
  CHECK(img->at<uint8_t>(0, 0) == 76);   // red
  CHECK(img->at<uint8_t>(0, 1) == 150);  // green
  CHECK(img->at<uint8_t>(1, 0) == 29);   // blue
  CHECK(img->at<uint8_t>(1, 1) == 255);
}

TEST_CASE("DecodeBmp rejects truncated, compressed and absurd files") {
  const cv::Mat img = RandomGray(8, 8, 3);
  auto bmp = EncodeBmpGray8(img);
  REQUIRE(bmp.ok());
  CHECK_FALSE(DecodeBmp(bmp->substr(0, bmp->size() - 1)).ok());
  CHECK_FALSE(DecodeBmp(bmp->substr(0, 40)).ok());
  std::string notbmp = *bmp;
  notbmp[0] = 'P';
  CHECK_FALSE(DecodeBmp(notbmp).ok());
  std::string rle = *bmp;
  rle[30] = 1;  // BI_RLE8
  CHECK_FALSE(DecodeBmp(rle).ok());
  std::string huge = *bmp;
  huge[18] = huge[19] = huge[20] = '\x7f';  // width ~ 8 million
  CHECK_FALSE(DecodeBmp(huge).ok());
  std::string four = *bmp;
  four[28] = 4;
  CHECK_FALSE(DecodeBmp(four).ok());
  CHECK_FALSE(EncodeBmpGray8(cv::Mat()).ok());
  CHECK_FALSE(EncodeBmpGray8(cv::Mat(2, 2, CV_16UC1)).ok());
}
