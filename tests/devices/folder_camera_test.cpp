#include "devices/camera/folder_camera.h"

#include "devices/camera/open_camera.h"
#include "tests/devices/test_util.h"

#include <QTemporaryDir>
#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <fstream>
#include <thread>
#include <vector>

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

namespace {

// Three 40 x 60 images of grey 10, 20, 30 in a new temporary folder.
std::string ThreeImages(QTemporaryDir& dir) {
  const std::string d = dir.path().toStdString();
  for (int i = 0; i < 3; ++i)
    cv::imwrite(d + "/frame_00" + std::to_string(i) + ".png",
                cv::Mat(40, 60, CV_8UC1, cv::Scalar(10 * (i + 1))));
  return d;
}

}  // namespace

TEST_CASE("Folder camera streams at its set rate, looping, with increasing frame ids") {
  App();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  FolderCameraOptions o;
  o.loop = true;
  o.frame_rate_hz = 100;
  FolderCamera cam(ThreeImages(dir), o);
  std::vector<uint64_t> ids;
  int wrong_image = 0;
  QObject::connect(&cam, &Camera::frameReady, [&](const CameraFrame& f) {
    ids.push_back(f.frame_id);
    // The replay keeps real time: frame time k shows image k mod 3 even when frames were skipped.
    wrong_image += f.image.at<uint8_t>(5, 5) != 10 * (f.frame_id % 3 + 1);
  });
  cam.StartStream();
  CHECK(cam.streaming());
  CHECK(cam.streamStats().source_fps == Approx(100));
  REQUIRE(WaitUntil([&] { return ids.size() >= 10; }, 30000));
  cam.StopStream();
  const size_t n = ids.size();
  WaitUntil([] { return false; }, 100);
  CHECK(ids.size() == n);
  CHECK(ids[0] == 0);
  for (size_t i = 1; i < ids.size(); ++i) CHECK(ids[i] > ids[i - 1]);
  CHECK(wrong_image == 0);
  const StreamStats s = cam.streamStats();
  CHECK(s.delivered == n);
  CHECK(s.received == s.delivered + s.dropped);
  CHECK(ids.back() + 1 == s.received);  // every frame time is delivered or counted as dropped
}

TEST_CASE("Folder camera stream skips the frame times a slow consumer missed") {
  App();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  FolderCameraOptions o;
  o.loop = true;
  o.frame_rate_hz = 100;
  FolderCamera cam(ThreeImages(dir), o);
  std::vector<uint64_t> ids;
  QObject::connect(&cam, &Camera::frameReady, [&](const CameraFrame& f) {
    ids.push_back(f.frame_id);
    // At least 10 frame times pass while the first slot is busy.
    if (ids.size() == 1) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  });
  cam.StartStream();
  REQUIRE(WaitUntil([&] { return ids.size() >= 2; }, 30000));
  cam.StopStream();
  CHECK(ids[1] >= ids[0] + 10);
  CHECK(cam.streamStats().dropped >= 9);
}

TEST_CASE("Folder camera stream without loop ends with streamFailed after the last image") {
  App();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  FolderCameraOptions o;
  o.frame_rate_hz = 200;
  FolderCamera cam(ThreeImages(dir), o);
  int frames = 0;
  std::vector<std::string> errors;
  QObject::connect(&cam, &Camera::frameReady, [&](const CameraFrame&) { ++frames; });
  QObject::connect(&cam, &Camera::streamFailed,
                   [&](const Error& e) { errors.push_back(e.message); });
  cam.StartStream();
  REQUIRE(WaitUntil([&] { return !errors.empty(); }, 30000));
  CHECK(errors[0].find("all 3 images have been replayed") != std::string::npos);
  CHECK(frames >= 1);
  CHECK(frames <= 3);
  CHECK_FALSE(cam.streaming());
  // A missing folder fails the stream at once with its sentence.
  FolderCamera none("/no/such/folder/drillcal", o);
  std::vector<std::string> none_errors;
  QObject::connect(&none, &Camera::streamFailed,
                   [&](const Error& e) { none_errors.push_back(e.message); });
  none.StartStream();
  REQUIRE(WaitUntil([&] { return !none_errors.empty(); }, 30000));
  CHECK(none_errors[0].find("does not exist") != std::string::npos);
}
