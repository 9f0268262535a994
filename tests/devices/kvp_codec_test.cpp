#include "devices/robot/kvp_codec.h"

#include "tests/devices/test_util.h"

#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::devices;
using drillcal::devices::test::Hex;

TEST_CASE("KUKAVARPROXY read request matches the capture byte for byte") {
  auto bytes = EncodeKvpRequest({0, KvpFunction::kRead, "$POS_ACT.x", ""});
  REQUIRE(bytes.ok());
  CHECK(*bytes == Hex("00 00 00 0D 00 00 0A") + "$POS_ACT.x");
}

TEST_CASE("KUKAVARPROXY reply from the capture decodes to the value") {
  const std::string reply = Hex("00 00 00 10 00 00 0A") + "284.994965" + Hex("00 01 01");
  auto d = DecodeKvpReply(reply, 0, KvpFunction::kRead);
  REQUIRE(d.complete());
  REQUIRE(d.result->ok());
  CHECK(d.consumed == reply.size());
  CHECK(d.result->value().value == "284.994965");
  CHECK(d.result->value().ok());
  CHECK(EncodeKvpReply(d.result->value()) == reply);
}

TEST_CASE("KUKAVARPROXY write request and echo reply") {
  KvpRequest w{0x1234, KvpFunction::kWrite, "BASE_DATA[3]",
               "{X 1.0,Y 2.0,Z 3.0,A 0.0,B 0.0,C 0.0}"};
  auto bytes = EncodeKvpRequest(w);
  REQUIRE(bytes.ok());
  const std::string expect = Hex("12 34") + Hex("00 36") + Hex("01") + Hex("00 0C") +
                             "BASE_DATA[3]" + Hex("00 25") + w.value;
  CHECK(expect.size() == 4 + 0x36);
  CHECK(*bytes == expect);
  auto back = DecodeKvpRequest(*bytes);
  REQUIRE(back.complete());
  REQUIRE(back.result->ok());
  CHECK(back.result->value().name == "BASE_DATA[3]");
  CHECK(back.result->value().value == w.value);
  CHECK(back.result->value().id == 0x1234);
  KvpReply echo{0x1234, 1, w.value, 0, 1, 1};
  auto d = DecodeKvpReply(EncodeKvpReply(echo), 0x1234, KvpFunction::kWrite);
  REQUIRE(d.complete());
  CHECK(d.result->value().value == w.value);
}

TEST_CASE(
    "KUKAVARPROXY replies longer than 255 bytes are read over the full u16 length, in any "
    "fragments") {
  std::string value =
      "{E6POS: X 284.994965, Y -694.390015, Z 41.2502708, A 131.432007, B -0.0190000087, C "
      "179.994003, S 2, T 10";
  while (value.size() < 700) value += ", E1 0.0";
  value += "}";
  const std::string reply = EncodeKvpReply({7, 0, value, 0, 1, 1});
  REQUIRE(reply.size() > 700);
  for (size_t cut = 0; cut < reply.size(); cut += 13) {
    auto partial = DecodeKvpReply(std::string_view(reply).substr(0, cut), 7, KvpFunction::kRead);
    INFO(cut);
    CHECK_FALSE(partial.complete());
  }
  auto full = DecodeKvpReply(reply + "extra", 7, KvpFunction::kRead);
  REQUIRE(full.complete());
  CHECK(full.consumed == reply.size());
  CHECK(full.result->value().value == value);
}

TEST_CASE("KUKAVARPROXY status 0 and empty values are decoded as such") {
  auto failed = DecodeKvpReply(EncodeKvpReply({3, 1, "", 0, 1, 0}), 3, KvpFunction::kWrite);
  REQUIRE(failed.complete());
  REQUIRE(failed.result->ok());
  CHECK_FALSE(failed.result->value().ok());
  auto empty = DecodeKvpReply(Hex("00 03 00 06 00 00 00 00 01 01"), 3, KvpFunction::kRead);
  REQUIRE(empty.complete());
  CHECK(empty.result->value().value.empty());
  CHECK(empty.result->value().ok());
}

TEST_CASE("KUKAVARPROXY garbage is detected from the header, before waiting for its length") {
  // Wrong id after 2 bytes.
  auto id = DecodeKvpReply(Hex("00 09"), 3, KvpFunction::kRead);
  REQUIRE(id.complete());
  CHECK(id.result->error().code == ErrorCode::kParse);
  CHECK(id.result->error().message.find("message id 9") != std::string::npos);
  // Wrong function byte.
  auto fn = DecodeKvpReply(Hex("00 03 00 10 01"), 3, KvpFunction::kRead);
  REQUIRE(fn.complete());
  CHECK(fn.result->error().code == ErrorCode::kParse);
  // Length fields that disagree.
  auto len = DecodeKvpReply(Hex("00 03 00 10 00 00 20"), 3, KvpFunction::kRead);
  REQUIRE(len.complete());
  CHECK(len.result->error().code == ErrorCode::kParse);
  // Too small a length.
  auto small = DecodeKvpReply(Hex("00 03 00 02 00"), 3, KvpFunction::kRead);
  REQUIRE(small.complete());
  CHECK(small.result->error().code == ErrorCode::kParse);
  // Text from a telnet server.
  auto text = DecodeKvpReply("Welcome to In-Sight", 3, KvpFunction::kRead);
  REQUIRE(text.complete());
  CHECK_FALSE(text.result->ok());
}

TEST_CASE("KUKAVARPROXY encoder refuses empty names and oversized messages") {
  CHECK_FALSE(EncodeKvpRequest({0, KvpFunction::kRead, "", ""}).ok());
  CHECK_FALSE(EncodeKvpRequest({0, KvpFunction::kWrite, "X", std::string(70000, 'a')}).ok());
  CHECK(EncodeKvpRequest({0, KvpFunction::kWrite, "X", std::string(60000, 'a')}).ok());
  auto bad = DecodeKvpRequest(Hex("00 01 00 04 07 00 01") + "X");
  REQUIRE(bad.complete());
  CHECK_FALSE(bad.result->ok());
}
