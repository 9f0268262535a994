#include "devices/laser/keyence_codec.h"

#include "devices/common/device_error.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

TEST_CASE("DL-EN1 FR query reads the decimal position of a sensor's value") {
  CHECK(EncodeKeyenceDecimalQuery(1) == "FR,01,037\r\n");
  CHECK(EncodeKeyenceDecimalQuery(12, 38) == "FR,12,038\r\n");
  CHECK(EncodeKeyenceDecimalReply(1, 37, 3) == "FR,01,037,+000000003\r\n");
  for (auto [reply, places] :
       {std::pair{"FR,01,037,+000000003\r\n", 3}, std::pair{"FR,01,037,2\r\n", 2},
        std::pair{"FR,01,037,01\r\n", 1}, std::pair{"FR,1,37,0\r\n", 0},
        std::pair{"FR,01,037,+000000005\r\n", 5}}) {
    INFO(reply);
    auto d = DecodeKeyenceDecimalPoint(reply, 1);
    REQUIRE(d.complete());
    REQUIRE(d.result->ok());
    CHECK(d.result->value() == places);
    CHECK(d.consumed == std::string(reply).size());
  }
  const std::string reply = EncodeKeyenceDecimalReply(2, 37, 2);
  for (size_t cut = 0; cut < reply.size(); ++cut) {
    INFO(cut);
    CHECK_FALSE(DecodeKeyenceDecimalPoint(reply.substr(0, cut), 2).complete());
  }
  REQUIRE(DecodeKeyenceDecimalPoint(reply, 2).result->value() == 2);
}

TEST_CASE("DL-EN1 FR replies that cannot be trusted are errors, never a decimal position") {
  struct Case {
    const char* reply;
    ErrorCode code;
    const char* words;
  };
  const Case cases[] = {
      {"FR,01,037,+000000007\r\n", ErrorCode::kParse, "7 decimal places"},
      {"FR,01,037,9\r\n", ErrorCode::kParse, "0 to 5"},
      {"FR,01,037,x\r\n", ErrorCode::kParse, "'x' is not a number"},
      {"FR,01,037,-1\r\n", ErrorCode::kParse, "not a number"},
      {"FR,01,037,\r\n", ErrorCode::kParse, "not a number"},
      {"FR,01,037,+0000000003\r\n", ErrorCode::kParse, "not a number"},
      {"FR,01,037\r\n", ErrorCode::kParse, "does not echo"},  // truncated: no value
      {"FR,02,037,3\r\n", ErrorCode::kParse, "does not echo ID 1"},
      {"FR,01,038,3\r\n", ErrorCode::kParse, "data number 37"},
      {"M0,+000012345\r\n", ErrorCode::kParse, "not a Keyence reply"},
      {"ER,FR,022\r\n", ErrorCode::kDevice, "parameter error (022)"},
      {"ER,FR,031\r\n", ErrorCode::kDevice, "mode error (031)"},
      {"\xff\xfe#?", ErrorCode::kParse, "not a Keyence reply"},
  };
  for (const auto& c : cases) {
    INFO(PrintableBytes(c.reply));
    auto d = DecodeKeyenceDecimalPoint(c.reply, 1);
    REQUIRE(d.complete());
    REQUIRE_FALSE(d.result->ok());
    CHECK(d.result->error().code == c.code);
    INFO(d.result->error().message);
    CHECK(d.result->error().message.find(c.words) != std::string::npos);
  }
}

TEST_CASE("DL-EN1 values scale with the decimal position the unit reports") {
  const std::string reply = "M0,+000012345\r\n";
  const double expected[] = {12345.0, 1234.5, 123.45, 12.345, 1.2345, 0.12345};
  for (int places = 0; places <= kEn1MaxDecimalPlaces; ++places) {
    INFO(places);
    auto d = DecodeEn1M0(reply, En1Format{places, true});
    REQUIRE(d.result->ok());
    CHECK(d.result->value()[0].value_mm == Approx(expected[places]).epsilon(1e-12));
    const double mm = 123.456;
    auto back = ParseEn1Value(FormatEn1Value(mm, En1Format{places, true}), En1Format{places, true});
    REQUIRE(back.ok());
    CHECK(back->value_mm == Approx(mm).margin(0.5 * std::pow(10.0, -places) + 1e-12));
  }
}

TEST_CASE("DL-EN1 special values carry a message saying what to check and no number") {
  struct Case {
    const char* field;
    KeyenceValueKind kind;
    const char* words;
  };
  const Case cases[] = {
      {"+100000000", KeyenceValueKind::kError, "alarm"},
      {"+099999999", KeyenceValueKind::kOverRange, "too far"},
      {"-099999999", KeyenceValueKind::kUnderRange, "too close"},
      {"-099999998", KeyenceValueKind::kInvalid, "warming up"},
      {"+000099999", KeyenceValueKind::kOverRange, "measuring range"},
  };
  for (const auto& c : cases) {
    INFO(c.field);
    for (int places : {0, 2, 3, 5}) {
      auto v = ParseEn1Value(c.field, En1Format{places, true});
      REQUIRE(v.ok());
      CHECK(v->kind == c.kind);
      CHECK(std::isnan(v->value_mm));  // 99999.999 mm would be a silently wrong reading
    }
    const std::string m = KeyenceSpecialValueMessage(c.kind, c.field);
    CHECK(m.find(c.field) != std::string::npos);
    CHECK(m.find(c.words) != std::string::npos);
    CHECK(m.find(KeyenceValueKindName(c.kind)) == 0);
  }
  CHECK(KeyenceSpecialValueMessage(KeyenceValueKind::kInvalid, "-099999998")
            .find("no light returns") != std::string::npos);
  CHECK(KeyenceSpecialValueMessage(KeyenceValueKind::kError, "+100000000").find("sensor head") !=
        std::string::npos);
}

TEST_CASE("DL-EN1 truncated or malformed value fields are refused with the reason") {
  for (const char* field : {"+0000123", "-00001", "+", "+00001234567"}) {
    INFO(field);
    auto v = ParseEn1Value(field, En1Format{});
    REQUIRE_FALSE(v.ok());
    CHECK(v.error().code == ErrorCode::kParse);
    CHECK(v.error().message.find("truncated or corrupted") != std::string::npos);
  }
  for (const char* field : {"", "000012345", "+00001.345", "+0000x2345", " +000012345"}) {
    INFO(field);
    auto v = ParseEn1Value(field, En1Format{});
    REQUIRE_FALSE(v.ok());
    CHECK(v.error().message.find("sign and 9 digits") != std::string::npos);
  }
  auto m0 = DecodeEn1M0("M0,+000012345,+00001\r\n", En1Format{});
  REQUIRE(m0.complete());
  REQUIRE_FALSE(m0.result->ok());
  CHECK(m0.result->error().message.find("'+00001'") != std::string::npos);
  auto beyond = ParseEn1Value("+100020000", En1Format{});
  REQUIRE_FALSE(beyond.ok());
  CHECK(beyond.error().message.find("beyond the range codes") != std::string::npos);
}

TEST_CASE("DL-EN1 ER codes each have a name and a message, unknown codes keep their number") {
  std::vector<int> seen;
  for (const auto& e : KeyenceErrorCodes()) {
    INFO(e.code);
    seen.push_back(e.code);
    char line[32];
    std::snprintf(line, sizeof(line), "ER,M0,%03d\r\n", e.code);
    CHECK(EncodeKeyenceError("M0", e.code) == line);
    auto d = DecodeEn1M0(line, En1Format{});
    REQUIRE(d.complete());
    REQUIRE_FALSE(d.result->ok());
    CHECK(d.result->error().code == ErrorCode::kDevice);
    const std::string& m = d.result->error().message;
    char number[8];
    std::snprintf(number, sizeof(number), "(%03d)", e.code);
    CHECK(m.find(std::string(e.name) + " " + number) != std::string::npos);
    CHECK(m.find(e.check) != std::string::npos);
    CHECK(KeyenceErrorName(e.code) == e.name);
    CHECK(FindKeyenceError(e.code) == &e);
  }
  for (int code : {0, 20, 21, 22, 29, 31, 65, 66, 67, 255})
    CHECK(std::find(seen.begin(), seen.end(), code) != seen.end());
  CHECK(KeyenceErrorName(31) == "mode error");
  CHECK(KeyenceErrorName(99) == "unknown error");
  CHECK(FindKeyenceError(99) == nullptr);
  auto unknown = DecodeEn1M0("ER,M0,099\r\n", En1Format{});
  REQUIRE_FALSE(unknown.result->ok());
  CHECK(unknown.result->error().code == ErrorCode::kDevice);
  CHECK(unknown.result->error().message.find("error code 099") != std::string::npos);
  CHECK(unknown.result->error().message.find("manual") != std::string::npos);
  auto other = DecodeEn1M0("ER,SR,022\r\n", En1Format{});
  REQUIRE_FALSE(other.result->ok());
  CHECK(other.result->error().message.find("names SR, not M0") != std::string::npos);
  for (const char* bad : {"ER\r\n", "ER,M0\r\n", "ER,M0,abc\r\n", "ER,M0,-1\r\n", "ER,M0,\r\n"}) {
    INFO(bad);
    auto d = DecodeEn1M0(bad, En1Format{});
    REQUIRE(d.complete());
    REQUIRE_FALSE(d.result->ok());
    CHECK(d.result->error().code == ErrorCode::kParse);
    CHECK(d.result->error().message.find("malformed error reply") != std::string::npos);
  }
}
