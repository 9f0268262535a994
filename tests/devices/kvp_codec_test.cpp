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

TEST_CASE("KUKAVARPROXY replies are decoded with and without the 3-byte tail in the length") {
  // The capture counts the tail (0x10 = 1 + 2 + 10 + 3); other servers send 0x0D (1 + 2 + 10).
  const std::string counted = Hex("00 05 00 10 00 00 0A") + "284.994965" + Hex("00 01 01");
  const std::string uncounted = Hex("00 05 00 0D 00 00 0A") + "284.994965" + Hex("00 01 01");
  CHECK(EncodeKvpReply({5, 0, "284.994965", 0, 1, 1}) == counted);
  CHECK(EncodeKvpReply({5, 0, "284.994965", 0, 1, 1, KvpReplyLength::kWithoutTail}) == uncounted);
  for (const std::string& reply : {counted, uncounted}) {
    INFO(Hex("00") + reply);
    for (size_t cut = 0; cut < reply.size(); ++cut) {
      INFO(cut);
      CHECK_FALSE(
          DecodeKvpReply(std::string_view(reply).substr(0, cut), 5, KvpFunction::kRead).complete());
    }
    // The next reply's bytes are never taken for this one's tail.
    auto d = DecodeKvpReply(reply + Hex("00 06 00 10"), 5, KvpFunction::kRead);
    REQUIRE(d.complete());
    REQUIRE(d.result->ok());
    CHECK(d.consumed == reply.size());
    CHECK(d.result->value().value == "284.994965");
    CHECK(d.result->value().ok());
    // The decoded reply knows the convention: re-encoded it is the same bytes.
    CHECK(EncodeKvpReply(d.result->value()) == reply);
  }
  // An empty value (unknown variable) in both conventions.
  for (const char* empty : {"00 03 00 06 00 00 00 00 01 01", "00 03 00 03 00 00 00 00 01 01"}) {
    auto d = DecodeKvpReply(Hex(empty), 3, KvpFunction::kRead);
    REQUIRE(d.complete());
    REQUIRE(d.result->ok());
    CHECK(d.result->value().value.empty());
    CHECK(d.consumed == 10);
  }
  // A length that fits neither convention names both.
  auto off = DecodeKvpReply(Hex("00 05 00 0E 00 00 0A") + "284.994965" + Hex("00 01 01"), 5,
                            KvpFunction::kRead);
  REQUIRE(off.complete());
  REQUIRE_FALSE(off.result->ok());
  CHECK(off.result->error().code == ErrorCode::kParse);
  CHECK(off.result->error().message.find("with or without the 3-byte tail") != std::string::npos);
}

TEST_CASE("KUKAVARPROXY failure tails 00 01 00 and 00 00 00 are both a failed write") {
  for (auto length : {KvpReplyLength::kCountsTail, KvpReplyLength::kWithoutTail}) {
    for (uint8_t tail_lo : {1, 0}) {
      INFO(static_cast<int>(length) << " " << static_cast<int>(tail_lo));
      const std::string bytes = EncodeKvpReply({9, 1, "", 0, tail_lo, 0, length});
      CHECK(bytes.substr(bytes.size() - 3) ==
            Hex("00") + std::string(1, char(tail_lo)) + Hex("00"));
      auto d = DecodeKvpReply(bytes, 9, KvpFunction::kWrite);
      REQUIRE(d.complete());
      REQUIRE(d.result->ok());
      CHECK_FALSE(d.result->value().ok());
      CHECK(d.consumed == bytes.size());
      // A refusal that still echoes the value is a refusal.
      auto echoed = DecodeKvpReply(EncodeKvpReply({9, 1, "100", 0, tail_lo, 0, length}), 9,
                                   KvpFunction::kWrite);
      REQUIRE(echoed.complete());
      REQUIRE(echoed.result->ok());
      CHECK_FALSE(echoed.result->value().ok());
    }
  }
}

TEST_CASE("KUKAVARPROXY tails that are no status are a parse error, not a value") {
  for (const char* tail : {"00 07 05", "00 00 01", "01 01 01", "00 01 02", "FF FF FF"}) {
    INFO(tail);
    const std::string reply = Hex("00 05 00 10 00 00 0A") + "284.994965" + Hex(tail);
    auto d = DecodeKvpReply(reply, 5, KvpFunction::kRead);
    REQUIRE(d.complete());
    REQUIRE_FALSE(d.result->ok());
    CHECK(d.result->error().code == ErrorCode::kParse);
    CHECK(d.result->error().message.find(std::string("reply tail ") + tail) != std::string::npos);
  }
}
