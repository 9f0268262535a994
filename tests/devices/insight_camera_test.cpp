#include "devices/camera/insight_camera.h"

#include "devices/camera/bmp_codec.h"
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

namespace {

using Segments = InSightServer::Segments;
using SizeLine = InSightServer::SizeLine;
using LoginFault = InSightServer::LoginFault;

struct Variant {
  std::string name;
  bool banner;
  Segments segments;
  SizeLine size_line;
};

std::vector<Variant> FirmwareVariants() {
  std::vector<Variant> out;
  for (bool banner : {true, false}) {
    for (Segments seg : {Segments::kSplit, Segments::kJoined}) {
      for (SizeLine size : {SizeLine::kBytes, SizeLine::kHexChars}) {
        out.push_back({std::string(banner ? "welcome line" : "no welcome line") +
                           (seg == Segments::kSplit ? ", prompts split" : ", prompts joined") +
                           (size == SizeLine::kBytes ? ", size in bytes" : ", size in hex chars"),
                       banner, seg, size});
      }
    }
  }
  return out;
}

InSightServer::Options With(const Variant& v) {
  InSightServer::Options so;
  so.banner = v.banner;
  so.segments = v.segments;
  so.size_line = v.size_line;
  return so;
}

// A bad-input grab: fails with `code` and a message containing `what`, well within the timeout,
// and the next grab with the fault removed succeeds.
void CheckBadInput(InSightServer::Options so, ErrorCode code, const std::string& what,
                   const std::string& step) {
  const int timeout = 3000;
  InSightCameraOptions co;
  co.timeout_ms = timeout;
  Rig rig(co, so);
  rig.server.SetImageProvider([] { return InSightTestPattern(3, 321, 203); });
  qint64 ms = 0;
  auto r = AwaitTimed(rig.camera->Grab(), ms);
  REQUIRE_FALSE(r.ok());
  INFO(r.error().message);
  CHECK(r.error().code == code);
  CHECK(r.error().message.find(what) != std::string::npos);
  CHECK(r.error().message.find("In-Sight camera 127.0.0.1:") == 0);
  CHECK(r.error().message.find(step) != std::string::npos);
  CHECK(r.error().source == ErrorSource::kCamera);
  CHECK(ms < timeout / 2);  // a specific error, not the timeout
  rig.server.options() = InSightServer::Options{};
  auto after = Await(rig.camera->Grab());
  REQUIRE(after.ok());
  CHECK(MaxDiff(after->image, InSightTestPattern(3, 321, 203)) == 0);
}

}  // namespace

TEST_CASE("In-Sight camera works with every firmware login and size line variant") {
  for (const Variant& v : FirmwareVariants()) {
    SECTION(v.name) {
      Rig rig({}, With(v));
      int n = 0;
      rig.server.SetImageProvider([&] { return InSightTestPattern(n++, 321, 203); });
      auto f0 = Await(rig.camera->Grab());
      INFO(v.name << ": " << (f0.ok() ? "ok" : f0.error().message));
      REQUIRE(f0.ok());
      CHECK(MaxDiff(f0->image, InSightTestPattern(0, 321, 203)) == 0);
      auto f1 = Await(rig.camera->Grab());
      REQUIRE(f1.ok());
      CHECK(MaxDiff(f1->image, InSightTestPattern(1, 321, 203)) == 0);
      CHECK(rig.camera->channel().connection_count() == 1);
      auto info = Await(rig.camera->Describe());
      REQUIRE(info.ok());
      CHECK(info->width == 321);
      // A new session (the camera dropped us) logs in again in the same variant.
      rig.server.DropSessions();
      auto f2 = Await(rig.camera->Grab());
      REQUIRE(f2.ok());
      CHECK(MaxDiff(f2->image, InSightTestPattern(2, 321, 203)) == 0);
      CHECK(rig.camera->channel().connection_count() == 2);
    }
  }
}

TEST_CASE("In-Sight camera reports a refused login in every login variant") {
  for (const Variant& v : FirmwareVariants()) {
    if (v.size_line != SizeLine::kBytes) continue;  // the size line plays no part in the login
    for (bool bare : {false, true}) {
      SECTION(v.name + (bare ? ", refused by a bare User: prompt" : ", refused with a message")) {
        InSightServer::Options so = With(v);
        if (bare) so.login_fault = LoginFault::kRefuseByPrompt;
        InSightCameraOptions co;
        co.timeout_ms = 3000;
        if (!bare) co.password = "secret";
        Rig rig(co, so);
        qint64 ms = 0;
        auto r = AwaitTimed(rig.camera->Grab(), ms);
        REQUIRE_FALSE(r.ok());
        INFO(r.error().message);
        CHECK(r.error().code == ErrorCode::kDevice);
        CHECK(r.error().message.find("refused the login") != std::string::npos);
        CHECK(r.error().message.find(bare ? "asked for the user name again" : "Invalid Password") !=
              std::string::npos);
        CHECK(ms < 1500);
        CHECK(rig.server.triggers() == 0);
      }
    }
  }
}

TEST_CASE("In-Sight camera rejects bad login input with a specific message") {
  InSightServer::Options so;
  SECTION("garbage instead of the User prompt") {
    so.login_fault = LoginFault::kGarbageUserPrompt;
    CheckBadInput(so, ErrorCode::kParse, "binary bytes instead of the 'User:' prompt",
                  "waiting for the User: prompt");
  }
  SECTION("garbage instead of the User prompt, no welcome line, joined") {
    so.login_fault = LoginFault::kGarbageUserPrompt;
    so.banner = false;
    so.segments = Segments::kJoined;
    CheckBadInput(so, ErrorCode::kParse, "binary bytes instead of the 'User:' prompt",
                  "waiting for the User: prompt");
  }
  SECTION("garbage instead of the Password prompt") {
    so.login_fault = LoginFault::kGarbagePasswordPrompt;
    CheckBadInput(so, ErrorCode::kParse, "binary bytes instead of the 'Password:' prompt",
                  "waiting for the Password: prompt");
  }
  SECTION("a refusal of the right password") {
    so.login_fault = LoginFault::kRefuse;
    CheckBadInput(so, ErrorCode::kDevice, "refused the login ('Invalid Password')", "logging in");
  }
}

TEST_CASE("In-Sight camera rejects bad image replies with a specific message") {
  for (SizeLine unit : {SizeLine::kBytes, SizeLine::kHexChars}) {
    const std::string u = unit == SizeLine::kBytes ? " (size in bytes)" : " (size in hex chars)";
    for (size_t keep : {size_t{1000}, size_t{1001}, size_t{20}}) {
      SECTION("truncated image, " + std::to_string(keep) + " bytes" + u) {
        InSightServer::Options so;
        so.size_line = unit;
        so.truncate_image_bytes = keep;
        CheckBadInput(so, ErrorCode::kParse, "the image is truncated", "reading the image (RB)");
      }
    }
  }
  SECTION("size line that fits neither interpretation") {
    InSightServer::Options so;
    so.size_line = SizeLine::kNeither;
    const size_t bmp = EncodeBmpGray8(InSightTestPattern(0, 321, 203))->size();
    CheckBadInput(so, ErrorCode::kParse,
                  "size line says " + std::to_string(bmp + 7) +
                      ", which is neither the BMP "
                      "header's " +
                      std::to_string(bmp) + " bytes nor its " + std::to_string(2 * bmp) +
                      " hex characters",
                  "reading the image (RB)");
  }
  SECTION("size line that is not a number") {
    InSightServer::Options so;
    so.size_line = SizeLine::kNotANumber;
    CheckBadInput(so, ErrorCode::kParse, "the image size line is not a number ('12AB?')",
                  "reading the image (RB)");
  }
}

TEST_CASE(
    "In-Sight camera streams pipelined on one login, serves a grab during the stream and stops at "
    "once") {
  Rig rig;
  int n = 0;
  rig.server.SetImageProvider([&] { return InSightTestPattern(n++, 96, 64); });
  std::vector<uint64_t> ids;
  int wrong = 0;
  bool grab_in_stream = false;
  QObject::connect(rig.camera.get(), &Camera::frameReady, [&](const CameraFrame& f) {
    ids.push_back(f.frame_id);
    // Before the grab below, frame k is the image of trigger k.
    if (!grab_in_stream)
      wrong += MaxDiff(f.image, InSightTestPattern(static_cast<int>(f.frame_id), 96, 64)) != 0;
  });
  std::vector<std::string> errors;
  QObject::connect(rig.camera.get(), &Camera::streamFailed,
                   [&](const Error& e) { errors.push_back(e.message); });
  rig.camera->StartStream(0);
  REQUIRE(WaitUntil([&] { return ids.size() >= 10; }, 30000));
  CHECK(wrong == 0);
  for (size_t i = 1; i < ids.size(); ++i) CHECK(ids[i] == ids[i - 1] + 1);
  grab_in_stream = true;
  const size_t before = ids.size();
  auto g = Await(rig.camera->Grab());
  REQUIRE(g.ok());
  CHECK(g->image.cols == 96);
  REQUIRE(WaitUntil([&] { return ids.size() >= before + 5; }, 30000));
  CHECK(rig.camera->streaming());
  CHECK(rig.camera->channel().connection_count() == 1);  // the login is kept
  rig.camera->StopStream();
  const size_t at_stop = ids.size();
  WaitUntil([] { return false; }, 200);
  CHECK(ids.size() == at_stop);
  CHECK(errors.empty());
  const StreamStats s = rig.camera->streamStats();
  CHECK(s.delivered == at_stop);
  CHECK(s.dropped == 0);
  // The pipeline had at most two grabs in flight: the server saw at most two triggers more.
  CHECK(rig.server.triggers() <= static_cast<int>(at_stop) + 1 + 2);
  // Streaming again on the same connection.
  rig.camera->StartStream(0);
  REQUIRE(WaitUntil([&] { return ids.size() >= at_stop + 3; }, 30000));
  rig.camera->StopStream();
  CHECK(rig.camera->channel().connection_count() == 1);
}

TEST_CASE("In-Sight camera stream with a minimum interval grabs one frame at a time") {
  Rig rig;
  std::vector<uint64_t> ids;
  QObject::connect(rig.camera.get(), &Camera::frameReady,
                   [&](const CameraFrame& f) { ids.push_back(f.frame_id); });
  rig.camera->StartStream(20);
  REQUIRE(WaitUntil([&] { return ids.size() >= 3; }, 30000));
  rig.camera->StopStream();
  const size_t n = ids.size();
  WaitUntil([] { return false; }, 100);
  CHECK(ids.size() <= n + 1);
  CHECK_FALSE(rig.camera->streaming());
  CHECK(rig.camera->streamStats().delivered >= 3);
}
