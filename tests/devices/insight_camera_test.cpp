#include "devices/camera/insight_camera.h"

#include "devices/sim/insight_server.h"
#include "tests/devices/fault_matrix.h"
#include "tests/devices/test_util.h"

#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::devices;
using namespace drillcal::devices::sim;
using namespace drillcal::devices::test;

namespace {

struct Rig {
  InSightServer server;
  std::unique_ptr<InSightCamera> camera;
  explicit Rig(InSightCameraOptions co = {}, InSightServer::Options so = {}) : server(so) {
    App();
    auto port = server.Listen();
    REQUIRE(port.ok());
    camera = std::make_unique<InSightCamera>(HostPort{"127.0.0.1", *port}, co);
  }
};

double MaxDiff(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() ? cv::norm(a, b, cv::NORM_INF) : 1e9;
}

}  // namespace

TEST_CASE("In-Sight camera logs in, triggers and reads the provider's image pixel for pixel") {
  Rig rig;
  int n = 0;
  rig.server.SetImageProvider([&] { return InSightTestPattern(n++, 321, 203); });
  auto f0 = Await(rig.camera->Grab());
  REQUIRE(f0.ok());
  CHECK(MaxDiff(f0->image, InSightTestPattern(0, 321, 203)) == 0);
  CHECK(f0->image.type() == CV_8UC1);
  auto f1 = Await(rig.camera->Grab());
  REQUIRE(f1.ok());
  CHECK(MaxDiff(f1->image, InSightTestPattern(1, 321, 203)) == 0);
  CHECK(f1->frame_id == f0->frame_id + 1);
  CHECK(rig.server.triggers() == 2);
  CHECK(rig.camera->channel().connection_count() == 1);
  auto info = Await(rig.camera->Describe());
  REQUIRE(info.ok());
  CHECK(info->width == 321);
  CHECK(info->height == 203);
  CHECK(info->pixel_format == "Mono8");
}

TEST_CASE("In-Sight camera without trigger reads the current image only") {
  InSightCameraOptions co;
  co.trigger = false;
  Rig rig(co);
  auto f = Await(rig.camera->Grab());
  REQUIRE(f.ok());
  CHECK(f->image.cols == 640);
  CHECK(rig.server.triggers() == 1);  // the simulator's first image
  REQUIRE(Await(rig.camera->Grab()).ok());
  CHECK(rig.server.triggers() == 1);
}

TEST_CASE("In-Sight camera reports a refused login and a failed trigger") {
  InSightCameraOptions wrong;
  wrong.password = "secret";
  Rig rig(wrong);
  auto r = Await(rig.camera->Grab());
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kDevice);
  CHECK(r.error().message.find("refused the login") != std::string::npos);
  CHECK(r.error().message.find("In-Sight camera 127.0.0.1:") == 0);

  Rig empty;
  empty.server.SetImageProvider([] { return cv::Mat(); });
  auto t = Await(empty.camera->Grab());
  REQUIRE_FALSE(t.ok());
  CHECK(t.error().message.find("status -2") != std::string::npos);
  CHECK(t.error().message.find("sending SW8") != std::string::npos);
}

TEST_CASE("In-Sight camera survives every injected fault within its timeout") {
  const int timeout = 2000;
  const std::vector<FaultCase> cases = FaultMatrix({.skip = 1,
                                                    .short_delay_count = 2,
                                                    .long_delay_ms = 5000,
                                                    .in_time = {32768, 2},
                                                    .too_slow = {64, 20}});
  for (const auto& c : cases) {
    SECTION(c.name) {
      InSightCameraOptions co;
      co.timeout_ms = timeout;
      Rig rig(co);
      REQUIRE(Await(rig.camera->Grab()).ok());
      rig.server.faults().Set(c.plan);  // skip 1: the fault hits RB (the image), 0: SW8
      qint64 ms = 0;
      auto r = AwaitTimed(rig.camera->Grab(), ms);
      INFO(c.name << ": " << (r.ok() ? "ok" : r.error().message));
      CheckFaultOutcome(c, r, ms, timeout, "In-Sight camera");
      if (c.ok && r.ok()) CHECK(MaxDiff(r->image, InSightTestPattern(1)) == 0);
      auto after = Await(rig.camera->Grab());
      REQUIRE(after.ok());
      CHECK(after->image.cols == 640);
    }
  }
}

TEST_CASE("In-Sight camera streams frames until stopped") {
  Rig rig;
  std::vector<uint64_t> ids;
  QObject::connect(rig.camera.get(), &Camera::frameReady,
                   [&](const CameraFrame& f) { ids.push_back(f.frame_id); });
  rig.camera->StartStream(0);
  CHECK(rig.camera->streaming());
  REQUIRE(WaitUntil([&] { return ids.size() >= 3; }));
  rig.camera->StopStream();
  const size_t n = ids.size();
  CHECK(ids[1] == ids[0] + 1);
  WaitUntil([] { return false; }, 100);
  CHECK(ids.size() <= n + 1);
  // A failing camera stops the stream with streamFailed.
  std::vector<std::string> errors;
  QObject::connect(rig.camera.get(), &Camera::streamFailed,
                   [&](const Error& e) { errors.push_back(e.message); });
  rig.server.SetImageProvider([] { return cv::Mat(); });
  rig.camera->StartStream(0);
  REQUIRE(WaitUntil([&] { return !errors.empty(); }));
  CHECK_FALSE(rig.camera->streaming());
}
