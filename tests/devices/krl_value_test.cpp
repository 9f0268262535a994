#include "devices/robot/krl_value.h"

#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <random>

using namespace drillcal;
using namespace drillcal::devices;

TEST_CASE("ParseKrlFrame reads the E6POS string of a real controller") {
  const char* pos_act =
      "{E6POS: X 284.994965, Y -694.390015, Z 41.2502708, A 131.432007, B -0.0190000087, C "
      "179.994003, S 2, T 10, "
      "E1 0.0, E2 0.0, E3 0.0, E4 0.0, E5 0.0, E6 0.0}";
  auto p = ParseKrlFrame(pos_act);
  REQUIRE(p.ok());
  CHECK(p->x == 284.994965);
  CHECK(p->y == -694.390015);
  CHECK(p->z == 41.2502708);
  CHECK(p->a == 131.432007);
  CHECK(p->b == -0.0190000087);
  CHECK(p->c == 179.994003);
  auto s = ParseKrlStruct(pos_act);
  REQUIRE(s.ok());
  CHECK(s->type == "E6POS");
  CHECK(s->fields.size() == 14);
  CHECK(s->Find("t")->text == "10");
}

TEST_CASE("ParseKrlFrame reads FRAME, POS and untyped $config.dat literals, with exponents") {
  auto f = ParseKrlFrame("{FRAME: X 0.0, Y 0.0, Z 244.0, A -90.0, B 0.0, C 180.0}");
  REQUIRE(f.ok());
  CHECK(f->z == 244.0);
  CHECK(f->a == -90.0);
  auto d = ParseKrlFrame("{X 2700.0,Y -500.0,Z -656.0,A 0.0,B 0.0,C 0.0}");
  REQUIRE(d.ok());
  CHECK(d->x == 2700.0);
  CHECK(d->z == -656.0);
  auto e = ParseKrlFrame(
      "{POS: X 2.22039314E-12, Y -1.5e+02, Z +3, A 1.0E-3, B -0.5E1, C .25, S 6, T 27}");
  REQUIRE(e.ok());
  CHECK(e->x == Approx(2.22039314e-12).epsilon(1e-12));
  CHECK(e->y == -150.0);
  CHECK(e->z == 3.0);
  CHECK(e->a == 1e-3);
  CHECK(e->b == -5.0);
  CHECK(e->c == 0.25);
}

TEST_CASE("An empty value is an error naming a missing variable") {
  for (const char* empty : {"", "   ", "\r\n"}) {
    auto r = ParseKrlFrame(empty);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == ErrorCode::kNotFound);
    CHECK(r.error().message.find("does not exist") != std::string::npos);
  }
}

TEST_CASE("Malformed KRL values are parse errors, never silently zero") {
  for (const char* bad :
       {"{X 1.0, Y 2.0, Z 3.0, A 0, B 0}",                      // no C
        "{AXIS: A1 0.0, A2 -90.0, A3 90.0, A4 0, A5 0, A6 0}",  // wrong type
        "{X 1.0, Y nan, Z 3, A 0, B 0, C 0}", "{X 1.0, Y inf, Z 3, A 0, B 0, C 0}", "{X 1.0 Y 2.0}",
        "{X}", "{X 1,}", "{}", "X 1, Y 2", "{X 1.0, Y 2..0, Z 0, A 0, B 0, C 0}",
        "{X 1.0, Y 1e999, Z 0, A 0, B 0, C 0}", "{X \"a, Y 1}", "{X {Y 1}, Y 2"}) {
    INFO(bad);
    auto r = ParseKrlFrame(bad);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == ErrorCode::kParse);
  }
}

TEST_CASE("A component given twice is a parse error, not the first of the two") {
  // Found by tests/fuzz/krl_value (corpus regress_duplicate_component.txt): "{AXIS: ..., A2 -90.0,
  // ..., A2 -1.0E1}" read as A2 = -90 and did not even compare equal to itself.
  for (const char* dup : {"{X 1.0, Y 2.0, Z 3.0, A 0, B 0, C 0, X 5.0}",
                          "{FRAME: X 1, x 2, Y 0, Z 0, A 0, B 0, C 0}"}) {
    INFO(dup);
    auto s = ParseKrlStruct(dup);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().code == ErrorCode::kParse);
    CHECK(s.error().message.find("appears twice") != std::string::npos);
    CHECK_FALSE(ParseKrlFrame(dup).ok());
  }
  auto axis = ParseKrlAxis("{AXIS: A1 0.0, A2 -90.0, A3 90.0, A4 1.5, A5 45.5, A2 -1.0E1}");
  CHECK_FALSE(axis.ok());
  const std::string written = "{X 1.0, X 2.0}";
  auto cmp = CompareWrittenValue(written, written);
  REQUIRE_FALSE(cmp.ok());
  CHECK(cmp.error().code == ErrorCode::kInvalidArgument);
}

TEST_CASE("A component value after a line end is scanned like one after a space") {
  // Found by tests/fuzz/krl_value (corpus regress_value_after_line_end.txt): "{X 1.5,Y\n{ -0 ...}"
  // gave Y the text "{ -0 ..." (an unbalanced structure), which FormatKrlStruct wrote and
  // ParseKrlStruct then refused.
  for (const char* bad : {"{X 1.5,Y\n{ -0 1.0}", "{X 1.5, Y\r\n\"abc, Z 1}"}) {
    INFO(bad);
    auto s = ParseKrlStruct(bad);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().code == ErrorCode::kParse);
  }
  auto ok = ParseKrlStruct("{FRAME:\r\n X 1.5,\n Y\n{A 1}\r\n, Z\t3}");
  REQUIRE(ok.ok());
  CHECK(ok->type == "FRAME");
  REQUIRE(ok->fields.size() == 3);
  CHECK(ok->fields[1].text == "{A 1}");
  auto again = ParseKrlStruct(FormatKrlStruct(*ok));
  REQUIRE(again.ok());
  CHECK(again->fields[1].text == "{A 1}");
}

TEST_CASE("ParseKrlStruct keeps nested, string, enum and bool components as text") {
  auto s = ParseKrlStruct(
      "{LDAT: VEL 2.0, ACC 100.0, APO_DIST 100, APO_FAC 50.0, ORI_TYP #VAR, CIRC_TYP #BASE, NAME[] "
      "\"a, b\", "
      "SUB {X 1, Y 2}, ON TRUE}");
  REQUIRE(s.ok());
  CHECK(s->type == "LDAT");
  CHECK(s->Find("ORI_TYP")->text == "#VAR");
  CHECK(s->Find("SUB")->text == "{X 1, Y 2}");
  CHECK(s->Find("ON")->text == "TRUE");
  CHECK(FormatKrlStruct(*ParseKrlStruct("{FRAME: X 1.0,Y 2}")) == "{FRAME: X 1.0, Y 2}");
  auto num = s->Number("ORI_TYP");
  REQUIRE_FALSE(num.ok());
  CHECK(num.error().message.find("ORI_TYP") != std::string::npos);
}

TEST_CASE("ParseKrlAxis reads joint angles") {
  auto a = ParseKrlAxis("{AXIS: A1 0.0, A2 -90.0, A3 90.0, A4 0.0, A5 45.5, A6 -1.0E1}");
  REQUIRE(a.ok());
  CHECK((*a)[1] == -90.0);
  CHECK((*a)[4] == 45.5);
  CHECK((*a)[5] == -10.0);
  CHECK_FALSE(ParseKrlAxis("{E6POS: X 1, Y 2, Z 3, A 4, B 5, C 6}").ok());
}

TEST_CASE("FormatKrlReal writes single-precision values the controller stores exactly") {
  CHECK(FormatKrlReal(2700.0) == "2700.0");
  CHECK(FormatKrlReal(0.0) == "0.0");
  CHECK(FormatKrlReal(-0.0) == "0.0");
  CHECK(FormatKrlReal(-0.3) == "-0.3");
  CHECK(FormatKrlReal(284.994965) == "284.99496");
  CHECK(FormatKrlReal(2.22039314e-12) == "2.2203931E-12");
  CHECK(FormatKrlReal(1.5e20) == "1.5E20");
  CHECK(FormatKrlReal(1e9) == "1.0E9");
  // Round trip through float: parse(format(v)) == float(v) for random values of every magnitude.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> mant(-10, 10);
  std::uniform_int_distribution<int> ex(-30, 30);
  for (int i = 0; i < 20000; ++i) {
    const double v = mant(rng) * std::pow(10.0, ex(rng));
    const std::string s = FormatKrlReal(v);
    auto back = ParseKrlReal(s);
    REQUIRE(back.ok());
    CHECK(static_cast<float>(*back) == static_cast<float>(v));
    CHECK(s.find('.') != std::string::npos);
    CHECK(s.find('e') == std::string::npos);
  }
}

TEST_CASE("FormatKrlFrame round-trips through ParseKrlFrame within single precision") {
  const XyzAbc f{2700.123456789, -500.5, -656.0, 179.9999, -0.05, -0.01};
  const std::string s = FormatKrlFrame(f);
  CHECK(s == "{X 2700.1235,Y -500.5,Z -656.0,A 179.9999,B -0.05,C -0.01}");
  CHECK(FormatKrlFrame(f, "FRAME").rfind("{FRAME: X 2700.1235, Y -500.5", 0) == 0);
  auto back = ParseKrlFrame(s);
  REQUIRE(back.ok());
  const auto in = f.ToArray(), out = back->ToArray();
  for (int k = 0; k < 6; ++k) CHECK(SameKrlReal(in[k], out[k], k >= 3));
  CHECK_FALSE(ValidateFrame({0, std::nan(""), 0, 0, 0, 0}, "target").ok());
  CHECK_FALSE(ValidateFrame({0, 0, 1e8, 0, 0, 0}, "target").ok());
  CHECK(ValidateFrame(f, "target").ok());
}

TEST_CASE("SameKrlReal tolerates single-precision rounding and angle wrap, nothing more") {
  CHECK(SameKrlReal(2700.1234, static_cast<float>(2700.1234)));
  CHECK_FALSE(SameKrlReal(2700.1234, 2700.1244));
  CHECK(SameKrlReal(0.0, 2.22039314e-12));
  CHECK_FALSE(SameKrlReal(0.0, 1e-5));
  CHECK(SameKrlReal(180.0, -180.0, true));
  CHECK_FALSE(SameKrlReal(180.0, -180.0, false));
  CHECK(SameKrlReal(-0.3, static_cast<float>(-0.3), true));
  CHECK(SameKrlReal(-0.3, 359.7, true));
  CHECK_FALSE(SameKrlReal(std::nan(""), std::nan("")));
}

TEST_CASE("CompareWrittenValue checks the read-back field by field") {
  CHECK(CompareWrittenValue(
            "{X 2700.0,Y -500.0,Z -656.0,A 0.0,B 0.0,C 180.0}",
            "{FRAME: X 2700.0, Y -500.0, Z -656.0, A 2.22039314E-12, B 0.0, C -180.0}")
            .ok());
  auto diff = CompareWrittenValue("{X 2700.0,Y -500.0}", "{FRAME: X 2700.0, Y -500.1, Z 0.0}");
  REQUIRE_FALSE(diff.ok());
  CHECK(diff.error().code == ErrorCode::kDevice);
  CHECK(diff.error().message.find("component Y") != std::string::npos);
  CHECK(diff.error().message.find("-500.1") != std::string::npos);
  auto missing = CompareWrittenValue("{X 1.0,Q 2.0}", "{X 1.0}");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().message.find("Q") != std::string::npos);
  CHECK(CompareWrittenValue("12", "12").ok());
  CHECK(CompareWrittenValue("0.1", "0.100000001").ok());
  CHECK_FALSE(CompareWrittenValue("0.1", "0.2").ok());
  CHECK(CompareWrittenValue("TRUE", "true").ok());
  CHECK(CompareWrittenValue("#BASE", "#base").ok());
  CHECK_FALSE(CompareWrittenValue("\"Palet\"", "\"palet\"").ok());
  auto empty = CompareWrittenValue("1", "");
  REQUIRE_FALSE(empty.ok());
  CHECK(empty.error().code == ErrorCode::kNotFound);
}

TEST_CASE("IsValidKrlVariableName accepts KRL references and rejects injection") {
  for (const char* ok : {"$POS_ACT", "$POS_ACT.X", "BASE_DATA[3]", "BASE_NAME[2,]", "MY_ARR[1, 2]",
                         "DRILLCAL_REQ", "_x"}) {
    INFO(ok);
    CHECK(IsValidKrlVariableName(ok));
  }
  for (const char* bad : {"", "1ABC", "A B", "A;B", "A\nB", "BASE_DATA[3", "X]", "A=1", "\"x\""}) {
    INFO(bad);
    CHECK_FALSE(IsValidKrlVariableName(bad));
  }
}
