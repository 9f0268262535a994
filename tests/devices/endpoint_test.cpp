#include "devices/common/endpoint.h"

#include "devices/common/device_error.h"
#include "devices/common/line_reader.h"

#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::devices;

TEST_CASE("ParseHostPort accepts host:port, IPv6 in brackets and a default port") {
  auto a = ParseHostPort("192.168.1.10:7000");
  REQUIRE(a.ok());
  CHECK(a->host == "192.168.1.10");
  CHECK(a->port == 7000);
  CHECK(a->ToString() == "192.168.1.10:7000");
  auto b = ParseHostPort("[::1]:64000");
  REQUIRE(b.ok());
  CHECK(b->host == "::1");
  CHECK(b->ToString() == "[::1]:64000");
  auto c = ParseHostPort("camera.local", 23);
  REQUIRE(c.ok());
  CHECK(c->port == 23);
}

TEST_CASE("ParseHostPort rejects malformed addresses with a sentence") {
  for (const char* bad : {"", ":7000", "host:", "host:0", "host:65536", "host:70x", "::1:7000",
                          "[::1", "a b:1", "host", "[[1]:7000", "[a]b]:1", "a]b:1", "[]:1"}) {
    auto r = ParseHostPort(bad);
    INFO(bad);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == ErrorCode::kInvalidArgument);
    CHECK(r.error().message.find("HOST:PORT") != std::string::npos);
  }
}

TEST_CASE("NextLine splits CR LF, LF and optionally lone CR") {
  auto l = NextLine("M0,+1\r\nrest");
  REQUIRE(l);
  CHECK(l->text == "M0,+1");
  CHECK(l->end == 7);
  CHECK_FALSE(NextLine("M0,+1\r"));
  auto cr = NextLine("M0\rX", 0, true);
  REQUIRE(cr);
  CHECK(cr->text == "M0");
  CHECK(cr->end == 3);
  auto crlf = NextLine("M0\r\nX", 0, true);
  REQUIRE(crlf);
  CHECK(crlf->end == 4);
  CHECK(Trimmed("  a b \r\n") == "a b");
  CHECK(StartsWithNoCase("user logged in", "User Logged"));
}

TEST_CASE("DeviceError composes one sentence and PrintableBytes escapes control bytes") {
  const Error e = DeviceError(ErrorCode::kTimeout, "Keyence DL-EN1 1.2.3.4:64000", "no reply",
                              "check the cable");
  CHECK(e.message == "Keyence DL-EN1 1.2.3.4:64000: no reply; check the cable.");
  CHECK(e.message.find('\n') == std::string::npos);
  CHECK(PrintableBytes(std::string("A\r\n\x01", 4)) == "A\\r\\n\\x01");
  CHECK(IsDeviceError(MakeError(ErrorCode::kTimeout, "x")));
  CHECK_FALSE(IsDeviceError(MakeError(ErrorCode::kInvalidArgument, "x")));
  // A reply that is not the protocol is the device's failure only when it came from a device.
  CHECK_FALSE(IsDeviceError(MakeError(ErrorCode::kParse, "x")));
  CHECK(IsDeviceError(FromDevice(MakeError(ErrorCode::kParse, "x"), ErrorSource::kLaser)));
  // Computed results and refusals never are, whatever the source.
  CHECK_FALSE(IsDeviceError(MakeError(ErrorCode::kDegenerateGeometry, "collinear")));
  CHECK_FALSE(IsDeviceError(FromDevice(MakeError(ErrorCode::kRefused, "x"), ErrorSource::kRobot)));
  // The innermost mark is kept.
  CHECK(FromDevice(FromDevice(MakeError(ErrorCode::kTimeout, "x"), ErrorSource::kCamera),
                   ErrorSource::kRobot)
            .source == ErrorSource::kCamera);
}
