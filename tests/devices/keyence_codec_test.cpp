#include "devices/laser/keyence_codec.h"

#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::devices;

TEST_CASE("DL-EN1 M0 example from the manual decodes both amplifiers") {
  const std::string reply = "M0,+000012345,-000056789\r\n";
  auto d = DecodeEn1M0(reply, En1Format{});
  REQUIRE(d.complete());
  REQUIRE(d.result->ok());
  CHECK(d.consumed == reply.size());
  const auto& v = d.result->value();
  REQUIRE(v.size() == 2);
  CHECK(v[0].kind == KeyenceValueKind::kValue);
  CHECK(v[0].value_mm == Approx(12.345).margin(1e-12));
  CHECK(v[1].value_mm == Approx(-56.789).margin(1e-12));
  CHECK(EncodeKeyenceCommand("M0") == "M0\r\n");
  En1Format two{2, true};
  auto d2 = DecodeEn1M0(reply, two);
  CHECK(d2.result->value()[0].value_mm == Approx(123.45).margin(1e-12));
}

TEST_CASE("DL-EN1 special values of both sets are never read as distances") {
  struct Case {
    const char* field;
    KeyenceValueKind kind;
  };
  const Case cases[] = {
      {"+100000000", KeyenceValueKind::kError},      {"+000100000", KeyenceValueKind::kError},
      {"+099999999", KeyenceValueKind::kOverRange},  {"+000099999", KeyenceValueKind::kOverRange},
      {"-099999999", KeyenceValueKind::kUnderRange}, {"-000099999", KeyenceValueKind::kUnderRange},
      {"-099999998", KeyenceValueKind::kInvalid},    {"-000099998", KeyenceValueKind::kInvalid}};
  for (const auto& c : cases) {
    INFO(c.field);
    auto v = ParseEn1Value(c.field, En1Format{});
    REQUIRE(v.ok());
    CHECK(v->kind == c.kind);
  }
  // Without the short set, the short codes are ordinary readings.
  auto plain = ParseEn1Value("+000099999", En1Format{3, false});
  REQUIRE(plain.ok());
  CHECK(plain->kind == KeyenceValueKind::kValue);
  CHECK(plain->value_mm == Approx(99.999));
  CHECK(En1SpecialField(KeyenceValueKind::kOverRange) == "+099999999");
  CHECK(ParseEn1Value(En1SpecialField(KeyenceValueKind::kInvalid), En1Format{})->kind ==
        KeyenceValueKind::kInvalid);
}

TEST_CASE("DL-EN1 fields beyond the range codes are refused, not read as distances") {
  // Found by tests/fuzz/keyence_codec (corpus regress_en1_beyond_range_codes.txt): "+100020000"
  // was read as 100.02 mm although no reading lies beyond the over-range code.
  for (const char* field :
       {"+100020000", "-100000000", "+0999999999", "-0100000001", "+9999999999"}) {
    INFO(field);
    for (bool short_set : {true, false}) {
      auto v = ParseEn1Value(field, En1Format{3, short_set});
      REQUIRE_FALSE(v.ok());
      CHECK(v.error().code == ErrorCode::kParse);
    }
  }
  auto m0 = DecodeEn1M0("M0,+000012345,+100020000\r\n", En1Format{});
  REQUIRE(m0.complete());
  CHECK_FALSE(m0.result->ok());
  auto largest = ParseEn1Value("+099999998", En1Format{3, true});
  REQUIRE(largest.ok());
  CHECK(largest->kind == KeyenceValueKind::kValue);
  CHECK(largest->value_mm == Approx(99999.998));
}

TEST_CASE("DL-EN1 value formatting round-trips and maps unrepresentable values to codes") {
  const En1Format f{3, true};
  CHECK(FormatEn1Value(12.345, f) == "+000012345");
  CHECK(FormatEn1Value(-56.789, f) == "-000056789");
  CHECK(FormatEn1Value(0.0, f) == "+000000000");
  CHECK(FormatEn1Value(1e9, f) == "+099999999");
  CHECK(FormatEn1Value(-1e9, f) == "-099999999");
  CHECK(FormatEn1Value(std::nan(""), f) == "+100000000");
  for (double mm : {150.001, 299.999, 450.0, -3.25, 0.001}) {
    auto back = ParseEn1Value(FormatEn1Value(mm, f), f);
    REQUIRE(back.ok());
    CHECK(back->value_mm == Approx(mm).margin(1e-9));
  }
}

TEST_CASE("DL-EN1 ER replies become device errors naming the code") {
  for (auto [line, word] : {std::pair{"ER,M0,255\r\n", "255"}, std::pair{"ER,SR,022\r\n", "022"},
                            std::pair{"ER,M0,031\r\n", "031"}, std::pair{"ER,M0,099\r\n", "99"}}) {
    auto d = DecodeEn1M0(line, En1Format{});
    INFO(line);
    REQUIRE(d.complete());
    REQUIRE_FALSE(d.result->ok());
    CHECK(d.result->error().code == ErrorCode::kDevice);
    CHECK(d.result->error().message.find(word) != std::string::npos);
    CHECK(d.consumed == std::string(line).size());
  }
  CHECK(EncodeKeyenceError("M0", 31) == "ER,M0,031\r\n");
}

TEST_CASE("Keyence replies arrive in fragments, garbage fails early") {
  const std::string reply = "M0,+000012345\r\n";
  for (size_t cut = 0; cut < reply.size(); ++cut) {
    INFO(cut);
    CHECK_FALSE(DecodeEn1M0(reply.substr(0, cut), En1Format{}).complete());
  }
  auto garbage = DecodeEn1M0("\x13\xff#?", En1Format{});
  REQUIRE(garbage.complete());
  CHECK(garbage.result->error().code == ErrorCode::kParse);
  auto other = DecodeEn1M0("MS,00,+000012345\r\n", En1Format{});
  REQUIRE(other.complete());
  CHECK(other.result->error().code == ErrorCode::kParse);
  auto bad_value = DecodeEn1M0("M0,+0000x2345\r\n", En1Format{});
  REQUIRE(bad_value.complete());
  CHECK(bad_value.result->error().code == ErrorCode::kParse);
  auto none = DecodeEn1M0("M0\r\n", En1Format{});
  REQUIRE(none.complete());
  CHECK_FALSE(none.result->ok());
  auto endless = DecodeEn1M0("M0," + std::string(5000, '+'), En1Format{});
  REQUIRE(endless.complete());
  CHECK_FALSE(endless.result->ok());
}

TEST_CASE("DL-EN1 MS pairs and SR settings") {
  auto ms = DecodeEn1Ms("MS,01,+000012345,00,-099999999\r\n", En1Format{});
  REQUIRE(ms.complete());
  REQUIRE(ms.result->ok());
  REQUIRE(ms.result->value().size() == 2);
  CHECK(ms.result->value()[0].output_status == "01");
  CHECK(ms.result->value()[1].value.kind == KeyenceValueKind::kUnderRange);
  CHECK_FALSE(DecodeEn1Ms("MS,01\r\n", En1Format{}).result->ok());
  CHECK(EncodeKeyenceReadSetting(1, 38) == "SR,01,038\r\n");
  auto sr = DecodeKeyenceReadSetting("SR,01,038,+000000003\r\n", 1, 38);
  REQUIRE(sr.complete());
  CHECK(sr.result->value() == "+000000003");
  CHECK_FALSE(DecodeKeyenceReadSetting("SR,02,038,+1\r\n", 1, 38).result->ok());
}

TEST_CASE("DL-RS1A values keep the decimal point, +EEE.EE and nines are special") {
  auto d = DecodeRs1aM0("M0,+123.45,-001.50\r\n");
  REQUIRE(d.complete());
  REQUIRE(d.result->ok());
  CHECK(d.result->value()[0].value_mm == Approx(123.45).margin(1e-12));
  CHECK(d.result->value()[1].value_mm == Approx(-1.5).margin(1e-12));
  CHECK(ParseRs1aValue("+EEE.EE")->kind == KeyenceValueKind::kError);
  CHECK(ParseRs1aValue("+999.99")->kind == KeyenceValueKind::kOverRange);
  CHECK(ParseRs1aValue("-999.99")->kind == KeyenceValueKind::kUnderRange);
  CHECK(ParseRs1aValue("-FFF.FF")->kind == KeyenceValueKind::kInvalid);
  CHECK(ParseRs1aValue("+99.999")->kind == KeyenceValueKind::kOverRange);
  CHECK(ParseRs1aValue("+12.345")->value_mm == Approx(12.345));
  for (const char* bad : {"123.45", "+123", "+1.2.3", "+12a.45", "+.", "", "+EE9.99"}) {
    INFO(bad);
    CHECK_FALSE(ParseRs1aValue(bad).ok());
  }
  CHECK(FormatRs1aValue(123.454, 3, 2) == "+123.45");
  CHECK(FormatRs1aValue(-1.5, 3, 2) == "-001.50");
  CHECK(FormatRs1aValue(1000.0, 3, 2) == "+999.99");
  CHECK(FormatRs1aValue(-1000.0, 3, 2) == "-999.99");
  CHECK(Rs1aSpecialField(KeyenceValueKind::kError, 3, 2) == "+EEE.EE");
  for (double mm : {160.0, 200.25, 449.99, -12.5}) {
    auto back = ParseRs1aValue(FormatRs1aValue(mm, 3, 2));
    REQUIRE(back.ok());
    CHECK(back->value_mm == Approx(mm).margin(1e-9));
  }
}
