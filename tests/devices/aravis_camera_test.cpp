#include "devices/camera/aravis_camera.h"

#include "devices/camera/open_camera.h"
#include "devices/common/device_error.h"
#include "tests/devices/test_util.h"

#include <QProcess>
#include <QStandardPaths>
#include <catch2/catch.hpp>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <csignal>

using namespace drillcal;
using namespace drillcal::devices;
using namespace drillcal::devices::test;

namespace {

// The fake camera binds GVCP port 3956 on 127.0.0.1, so only one may run on the machine at a
// time: test runs in other build trees wait for this lock.
class MachineLock {
 public:
  MachineLock() {
    fd_ = ::open("/tmp/drillcal-arv-fake-gv-camera.lock", O_CREAT | O_RDWR, 0666);
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~MachineLock() {
    if (fd_ >= 0) {
      ::flock(fd_, LOCK_UN);
      ::close(fd_);
    }
  }

 private:
  int fd_ = -1;
};

// arv-fake-gv-camera-0.8 on 127.0.0.1, started by the test and stopped (SIGINT) after it.
class FakeGvCamera {
 public:
  bool Start() {
    const QString exe = QStandardPaths::findExecutable("arv-fake-gv-camera-0.8");
    if (exe.isEmpty()) return false;
    process_.setProgram(exe);
    process_.setArguments({"-i", "127.0.0.1", "-s", "GV01"});
    process_.setProcessChannelMode(QProcess::MergedChannels);
    process_.start();
    return process_.waitForStarted(5000);
  }
  void Stop() {
    if (process_.state() == QProcess::NotRunning) return;
    ::kill(static_cast<pid_t>(process_.processId()), SIGINT);
    if (!process_.waitForFinished(5000)) {
      process_.kill();
      process_.waitForFinished(2000);
    }
  }
  ~FakeGvCamera() { Stop(); }
  QString output() { return QString::fromLocal8Bit(process_.readAll()); }

 private:
  QProcess process_;
};

// Waits until the fake answers on the network (it needs a moment after the process started).
bool WaitForCamera(Camera& cam) {
  for (int attempt = 0; attempt < 15; ++attempt) {
    if (Await(cam.Describe(1000)).ok()) return true;
  }
  return false;
}

int PatternErrors(const CameraFrame& f) {
  int bad = 0;
  for (int y = 0; y < f.image.rows; ++y) {
    const auto* row = f.image.ptr<uint8_t>(y);
    for (int x = 0; x < f.image.cols; ++x)
      bad += row[x] != static_cast<uint8_t>((x + y + f.frame_id) % 255);
  }
  return bad;
}

}  // namespace

TEST_CASE(
    "Aravis camera grabs the fake GigE camera's pattern, reconnects after it restarts, and times "
    "out cleanly") {
  App();
  MachineLock lock;
  FakeGvCamera fake;
  REQUIRE(fake.Start());
  // Through its URI first (GigE Vision gives one application control at a time, so this camera
  // object is released before the next one opens the fake).
  {
    auto uri = ParseCameraUri("aravis://127.0.0.1");
    REQUIRE(uri.ok());
    auto by_uri = OpenCamera(*uri, 3000);
    REQUIRE(by_uri.ok());
    REQUIRE(WaitForCamera(**by_uri));
    auto fu = Await((*by_uri)->Grab());
    INFO((fu.ok() ? std::string("ok") : fu.error().message));
    REQUIRE(fu.ok());
    CHECK(PatternErrors(*fu) == 0);
  }
  AravisCameraOptions options;
  options.timeout_ms = 3000;
  AravisCamera cam("127.0.0.1", options);
  REQUIRE(WaitForCamera(cam));

  auto info = Await(cam.Describe());
  REQUIRE(info.ok());
  CHECK(info->width == 512);
  CHECK(info->height == 512);
  CHECK(info->pixel_format == "Mono8");
  CHECK(info->model.find("GV01") != std::string::npos);

  // pixel (x, y) = (x + y + frame_id) % 255 at the fake's default gain and exposure.
  uint64_t last_id = 0;
  for (int i = 0; i < 5; ++i) {
    auto f = Await(cam.Grab());
    REQUIRE(f.ok());
    REQUIRE(f->image.type() == CV_8UC1);
    REQUIRE(f->image.cols == 512);
    CHECK(PatternErrors(*f) == 0);
    if (i > 0) CHECK(f->frame_id != last_id);
    last_id = f->frame_id;
  }
  CHECK(cam.frames() == 5);

  // The camera goes away: the grab fails within its timeout, with a sentence.
  fake.Stop();
  qint64 ms = 0;
  auto gone = AwaitTimed(cam.Grab(1500), ms);
  REQUIRE_FALSE(gone.ok());
  CHECK(gone.error().message.find("Aravis camera 127.0.0.1") == 0);
  CHECK(ms <= 1500 + kTimeoutSlackMs);

  // It comes back: the next grabs reopen it.
  FakeGvCamera again;
  REQUIRE(again.Start());
  bool reopened = false;
  for (int attempt = 0; attempt < 15 && !reopened; ++attempt) {
    auto f = Await(cam.Grab(1000));
    reopened = f.ok() && PatternErrors(*f) == 0;
  }
  CHECK(reopened);
  CHECK(cam.opens() >= 2);
}

TEST_CASE("Aravis camera that does not exist fails within the timeout") {
  App();
  AravisCameraOptions options;
  options.timeout_ms = 1500;
  AravisCamera cam("NoSuchCamera-drillcal", options);
  qint64 ms = 0;
  auto r = AwaitTimed(cam.Grab(), ms);
  REQUIRE_FALSE(r.ok());
  CHECK(IsDeviceError(r.error()));
  CHECK(r.error().message.find("NoSuchCamera-drillcal") != std::string::npos);
  CHECK(ms <= 1500 + kTimeoutSlackMs);
}
