#include "devices/camera/folder_camera.h"

#include "devices/camera/open_camera.h"
#include "tests/devices/test_util.h"

#include <QTemporaryDir>
#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>

using namespace drillcal;
using namespace drillcal::devices;
using namespace drillcal::devices::test;

TEST_CASE("Folder camera replays images in name order and converts them to 8-bit grey") {
  App();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  const std::string d = dir.path().toStdString();
  cv::Mat a(40, 60, CV_8UC1, cv::Scalar(10));
  cv::Mat b(40, 60, CV_16UC1, cv::Scalar(256 * 77));
  cv::Mat c(40, 60, CV_8UC3, cv::Scalar(30, 30, 30));
  REQUIRE(cv::imwrite(d + "/frame_002.png", b));
  REQUIRE(cv::imwrite(d + "/frame_001.png", a));
  REQUIRE(cv::imwrite(d + "/frame_003.bmp", c));
  std::ofstream(d + "/notes.txt") << "not an image";
  auto uri = ParseCameraUri("folder://" + d);
  REQUIRE(uri.ok());
  auto cam = OpenCamera(*uri);
  REQUIRE(cam.ok());
  auto info = Await((*cam)->Describe());
  REQUIRE(info.ok());
  CHECK(info->width == 60);
  CHECK(info->height == 40);
  const uint8_t expect[] = {10, 77, 30};
  for (int i = 0; i < 3; ++i) {
    auto f = Await((*cam)->Grab());
    REQUIRE(f.ok());
    CHECK(f->image.type() == CV_8UC1);
    CHECK(f->frame_id == static_cast<uint64_t>(i));
    CHECK(f->image.at<uint8_t>(5, 5) == expect[i]);
  }
  auto end = Await((*cam)->Grab());
  REQUIRE_FALSE(end.ok());
  CHECK(end.error().message.find("all 3 images") != std::string::npos);
  FolderCamera looping(d, FolderCameraOptions{true});
  for (int i = 0; i < 4; ++i) REQUIRE(Await(looping.Grab()).ok());
  CHECK(looping.next_index() == 1);
}

TEST_CASE("Folder camera reports missing and empty folders") {
  App();
  FolderCamera none("/no/such/folder/drillcal");
  auto r = Await(none.Grab());
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().message.find("does not exist") != std::string::npos);
  QTemporaryDir dir;
  FolderCamera empty(dir.path().toStdString());
  auto e = Await(empty.Grab());
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().message.find("holds no images") != std::string::npos);
  CHECK_FALSE(ToGray8(cv::Mat(), "x").ok());
  CHECK_FALSE(ToGray8(cv::Mat(2, 2, CV_32FC1), "x").ok());
}
