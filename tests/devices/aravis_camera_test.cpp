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

#include <chrono>
#include <csignal>
#include <thread>
#include <vector>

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

// What a stream delivered, recorded by its slots.
struct StreamLog {
  std::vector<uint64_t> ids;
  int pattern_errors = 0;
  std::vector<std::string> errors;
  void Attach(Camera& cam, bool check_pattern = true) {
    QObject::connect(&cam, &Camera::frameReady, [this, check_pattern](const CameraFrame& f) {
      ids.push_back(f.frame_id);
      if (check_pattern) pattern_errors += PatternErrors(f);
    });
    QObject::connect(&cam, &Camera::streamFailed,
                     [this](const Error& e) { errors.push_back(e.message); });
  }
  bool Increasing() const {
    for (size_t i = 1; i < ids.size(); ++i)
      if (ids[i] <= ids[i - 1]) return false;
    return true;
  }
};

// Runs the event loop for `ms` (lets queued deliveries arrive; nothing is judged by time).
void Settle(int ms) {
  WaitUntil([] { return false; }, ms);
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

TEST_CASE("Aravis camera that does not exist ends a stream with streamFailed, not a hang") {
  App();
  AravisCameraOptions options;
  options.timeout_ms = 1500;
  AravisCamera cam("NoSuchCamera-drillcal", options);
  StreamLog log;
  log.Attach(cam);
  cam.StartStream();
  REQUIRE(WaitUntil([&] { return !log.errors.empty(); }, 30000));
  INFO(log.errors[0]);
  CHECK(log.errors[0].find("Aravis camera NoSuchCamera-drillcal, streaming: no camera found") == 0);
  CHECK_FALSE(cam.streaming());
  CHECK(log.ids.empty());
  CHECK(WaitUntil([&] { return !cam.acquiring(); }, 10000));
}

TEST_CASE(
    "Aravis camera streams continuously from its buffer pool, serves a grab and Describe from the "
    "stream, and stops") {
  App();
  MachineLock lock;
  FakeGvCamera fake;
  REQUIRE(fake.Start());
  AravisCameraOptions options;
  options.timeout_ms = 3000;
  options.width = 320;
  options.height = 240;
  options.frame_rate_hz = 50;
  options.buffer_count = 6;
  AravisCamera cam("127.0.0.1", options);
  REQUIRE(WaitForCamera(cam));
  auto info = Await(cam.Describe());
  REQUIRE(info.ok());
  CHECK(info->width == 320);
  CHECK(info->height == 240);

  StreamLog log;
  log.Attach(cam);
  cam.StartStream();
  CHECK(cam.streaming());
  REQUIRE(WaitUntil([&] { return log.ids.size() >= 10; }, 30000));
  CHECK(cam.acquiring());
  CHECK(log.Increasing());
  CHECK(log.pattern_errors == 0);
  // The fake's AcquisitionFrameRate is 1e6 / AcquisitionFramePeriod (us): 50 Hz exactly.
  CHECK(cam.streamStats().source_fps == Approx(50).epsilon(0.01));

  // A grab while streaming is the next complete frame of the stream, taken after the call.
  const uint64_t last_before = log.ids.back();
  const size_t n_before = log.ids.size();
  auto grabbed = Await(cam.Grab());
  INFO((grabbed.ok() ? std::string("ok") : grabbed.error().message));
  REQUIRE(grabbed.ok());
  CHECK(grabbed->frame_id > last_before);
  CHECK(grabbed->image.cols == 320);
  CHECK(PatternErrors(*grabbed) == 0);
  auto during = Await(cam.Describe());
  REQUIRE(during.ok());
  CHECK(during->width == 320);
  // ... and the stream goes on, on the same opening of the camera.
  REQUIRE(WaitUntil([&] { return log.ids.size() >= n_before + 5; }, 30000));
  CHECK(cam.streaming());
  CHECK(cam.opens() == 1);
  CHECK(log.errors.empty());

  // StopStream: nothing is emitted after it and the acquisition ends (bound generous for a
  // loaded machine: a poll interval plus one AcquisitionStop).
  cam.StopStream();
  const size_t at_stop = log.ids.size();
  CHECK_FALSE(cam.streaming());
  CHECK(WaitUntil([&] { return !cam.acquiring(); }, 10000));
  Settle(200);
  CHECK(log.ids.size() == at_stop);
  const StreamStats stats = cam.streamStats();
  CHECK(stats.delivered == at_stop);
  CHECK(stats.received >= stats.delivered + stats.dropped);
  CHECK(log.Increasing());

  // Single grabs work again after the stream, and a new stream starts.
  auto after = Await(cam.Grab());
  REQUIRE(after.ok());
  CHECK(PatternErrors(*after) == 0);
  cam.StartStream();
  REQUIRE(WaitUntil([&] { return log.ids.size() >= at_stop + 3; }, 30000));
  cam.StopStream();
  CHECK(log.errors.empty());
  CHECK(log.pattern_errors == 0);
  CHECK(cam.opens() == 1);
}

TEST_CASE("Aravis camera stream replaces a frame the consumer has not taken instead of queueing") {
  App();
  MachineLock lock;
  FakeGvCamera fake;
  REQUIRE(fake.Start());
  AravisCameraOptions options;
  options.timeout_ms = 3000;
  options.width = 256;
  options.height = 128;
  options.frame_rate_hz = 50;
  AravisCamera cam("127.0.0.1", options);
  REQUIRE(WaitForCamera(cam));
  std::vector<uint64_t> ids;
  uint64_t received_while_busy = 0;
  // The first frame's slot blocks the event loop until the camera has sent 5 more frames (however
  // long that takes): every one of them arrives while the consumer is busy.
  QObject::connect(&cam, &Camera::frameReady, [&](const CameraFrame& f) {
    ids.push_back(f.frame_id);
    if (ids.size() != 1) return;
    const uint64_t start = cam.streamStats().received;
    for (int i = 0; i < 3000 && cam.streamStats().received < start + 5; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    received_while_busy = cam.streamStats().received - start;
  });
  cam.StartStream();
  REQUIRE(WaitUntil([&] { return ids.size() >= 3; }, 30000));
  cam.StopStream();
  REQUIRE(WaitUntil([&] { return !cam.acquiring(); }, 10000));
  REQUIRE(received_while_busy >= 5);
  const StreamStats stats = cam.streamStats();
  INFO("received " << stats.received << ", delivered " << stats.delivered << ", dropped "
                   << stats.dropped);
  // At most one frame waited in the mailbox; the others were replaced.
  CHECK(stats.dropped >= 4);
  // Nothing queued: every received frame was delivered or dropped, except the one in the mailbox
  // at StopStream and one received while the loop noticed the stop.
  CHECK(stats.received <= stats.delivered + stats.dropped + 2);
  CHECK(stats.delivered == ids.size());
  for (size_t i = 1; i < ids.size(); ++i) CHECK(ids[i] > ids[i - 1]);
  // The frame after the busy slot is a newer one: the frames in between were skipped.
  CHECK(ids[1] >= ids[0] + 4);
}

TEST_CASE(
    "Aravis camera killed mid-stream ends the stream with streamFailed, and a streaming camera is "
    "destroyed cleanly") {
  App();
  MachineLock lock;
  {
    FakeGvCamera fake;
    REQUIRE(fake.Start());
    AravisCameraOptions options;
    options.timeout_ms = 1500;
    options.width = 256;
    options.height = 256;
    AravisCamera cam("127.0.0.1", options);
    REQUIRE(WaitForCamera(cam));
    StreamLog log;
    log.Attach(cam);
    cam.StartStream();
    REQUIRE(WaitUntil([&] { return log.ids.size() >= 3; }, 30000));
    fake.Stop();
    REQUIRE(WaitUntil([&] { return !log.errors.empty(); }, 30000));
    INFO(log.errors[0]);
    CHECK(log.errors[0].find("Aravis camera 127.0.0.1, streaming: ") == 0);
    const bool clear = log.errors[0].find("no complete frame for") != std::string::npos ||
                       log.errors[0].find("lost control of the camera") != std::string::npos;
    CHECK(clear);
    CHECK_FALSE(cam.streaming());
    CHECK(WaitUntil([&] { return !cam.acquiring(); }, 15000));
    Settle(100);
    CHECK(log.errors.size() == 1);
    // A grab now fails within its timeout with a sentence (the camera is gone).
    auto gone = Await(cam.Grab(1000));
    REQUIRE_FALSE(gone.ok());
    CHECK(gone.error().message.find("Aravis camera 127.0.0.1") == 0);
  }
  FakeGvCamera again;
  REQUIRE(again.Start());
  {
    AravisCamera cam("127.0.0.1");
    REQUIRE(WaitForCamera(cam));
    StreamLog log;
    log.Attach(cam);
    cam.StartStream();
    REQUIRE(WaitUntil([&] { return log.ids.size() >= 2; }, 30000));
    // Destroyed while streaming (and with a grab waiting on the stream).
    (void)cam.Grab();
  }
  // The camera was released: a new object controls it.
  AravisCamera next("127.0.0.1");
  REQUIRE(WaitForCamera(next));
  auto f = Await(next.Grab());
  REQUIRE(f.ok());
  CHECK(PatternErrors(*f) == 0);
}
