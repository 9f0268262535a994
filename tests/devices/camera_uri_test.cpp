#include "devices/camera/camera_uri.h"

#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::devices;

TEST_CASE("Camera URIs: insight, aravis and folder forms") {
  auto a = ParseCameraUri("insight://10.0.0.3");
  REQUIRE(a.ok());
  CHECK(a->kind == CameraKind::kInSight);
  CHECK(a->endpoint.port == 23);
  CHECK(a->user == "admin");
  CHECK(a->trigger);
  auto b = ParseCameraUri("insight://op:pw@cam.local:2323?trigger=0");
  REQUIRE(b.ok());
  CHECK(b->user == "op");
  CHECK(b->password == "pw");
  CHECK(b->endpoint.host == "cam.local");
  CHECK(b->endpoint.port == 2323);
  CHECK_FALSE(b->trigger);
  auto c = ParseCameraUri("aravis://Aravis-GV01");
  REQUIRE(c.ok());
  CHECK(c->kind == CameraKind::kAravis);
  CHECK(c->name == "Aravis-GV01");
  CHECK(ParseCameraUri("aravis://")->name.empty());
  auto d = ParseCameraUri("folder:///data/run 1?loop=1");
  REQUIRE(d.ok());
  CHECK(d->path == "/data/run 1");
  CHECK(d->loop);
  CHECK(ParseCameraUri("folder://relative/dir")->path == "relative/dir");
}

TEST_CASE("Camera URIs: malformed ones say which forms are accepted") {
  for (const char* bad :
       {"", "10.0.0.3", "http://x", "insight://", "insight://host:0", "folder://",
        "insight://@host", "insight://h?loop=1", "folder:///x?trigger=1", "folder:///x?loop=2"}) {
    INFO(bad);
    auto r = ParseCameraUri(bad);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == ErrorCode::kInvalidArgument);
    CHECK(r.error().message.find("insight://HOST[:PORT]") != std::string::npos);
  }
}
