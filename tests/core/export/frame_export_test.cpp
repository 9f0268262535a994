// Export formats: every writer's text reads back through its parser to 1e-6 mm / 1e-6 deg over
// random frames, including B at and near +/-90 deg; golden values from DEVICES.md; malformed text.
#include "core/export/frame_export.h"

#include "core/export/abb_export.h"
#include "core/export/export_text.h"
#include "core/export/fanuc_export.h"
#include "core/export/json_csv_export.h"
#include "core/export/kuka_export.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <regex>

namespace drillcal::robot_export {
namespace {

constexpr ExportFormat kAll[] = {ExportFormat::kKuka, ExportFormat::kAbb, ExportFormat::kFanuc,
                                 ExportFormat::kJson, ExportFormat::kCsv};

// Random frames: uniform rotations, random XYZABC, and B at and near the gimbal lock.
struct FrameSource {
  std::mt19937_64 rng{20240517};
  int i = 0;
  Rigid3 Next(double max_t_mm) {
    std::uniform_real_distribution<double> t(-max_t_mm, max_t_mm), deg(-180, 180), b(-90, 90),
        n(-1, 1);
    const Eigen::Vector3d tr(t(rng), t(rng), t(rng));
    ++i;
    switch (i % 4) {
      case 0: {
        Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
        q.normalize();
        return MakeRigid(q.toRotationMatrix(), tr);
      }
      case 1: {
        // B = +/-(90 - 10^-k), k = 0..12, and exactly +/-90.
        const int k = (i / 4) % 14;
        const double off = k == 13 ? 0.0 : std::pow(10.0, -k);
        const double sign = (i / 56) % 2 ? -1.0 : 1.0;
        return RigidFromXyzAbc(
            XyzAbc{tr.x(), tr.y(), tr.z(), deg(rng), sign * (90.0 - off), deg(rng)});
      }
      default:
        return RigidFromXyzAbc(XyzAbc{tr.x(), tr.y(), tr.z(), deg(rng), b(rng), deg(rng)});
    }
  }
};

struct MaxError {
  double mm = 0, deg = 0;
  void Add(const Rigid3& a, const Rigid3& b) {
    const FrameDifference d = CompareFrames(a, b);
    mm = std::max(mm, d.translation_mm);
    deg = std::max(deg, d.rotation_deg);
  }
};

TEST_CASE("every format round-trips random frames to 1e-6 mm and 1e-6 deg", "[export]") {
  FrameSource src;
  const int kFrames = 600;
  for (ExportFormat f : kAll) {
    MaxError exported, correction, nominal;
    double max_value_diff = 0;  // written numbers vs the frame's XYZABC (KUKA, Fanuc, CSV)
    for (int k = 0; k < kFrames; ++k) {
      ExportRequest r;
      r.actual_from_nominal = src.Next(k % 2 ? 50.0 : 5000.0);
      if (k % 3 != 0) r.nominal_base = src.Next(5000.0);
      r.base_index = 1 + k % 9;
      r.pr_index = k % 2 ? 0 : 90 + k % 9;
      r.name = f == ExportFormat::kAbb ? "wobj_" + std::to_string(k) : "Base " + std::to_string(k);
      if (k % 5 == 0)
        r.comment = "session 1234, result " + std::to_string(k) + "; checked, ok: \"yes\" [x]";
      auto text = WriteExport(f, r);
      INFO(ExportFormatName(f) << " frame " << k);
      REQUIRE(text.ok());
      auto p = ParseExport(f, *text);
      INFO(*text);
      REQUIRE(p.ok());
      exported.Add(p->frame, r.ExportedFrame());
      REQUIRE(p->actual_from_nominal.has_value());
      correction.Add(*p->actual_from_nominal, r.actual_from_nominal);
      REQUIRE(p->nominal_base.has_value() == r.nominal_base.has_value());
      if (r.nominal_base) nominal.Add(*p->nominal_base, *r.nominal_base);
      CHECK(p->name == r.EffectiveName());
      if (f != ExportFormat::kAbb) CHECK(p->base_index == r.base_index);
      if (f == ExportFormat::kFanuc) CHECK(p->pr_index == r.EffectivePrIndex());
      if (f == ExportFormat::kKuka || f == ExportFormat::kFanuc || f == ExportFormat::kCsv) {
        const auto a = XyzAbcFromRigid(r.ExportedFrame()).ToArray();
        const auto b = p->frame_values.ToArray();
        for (int c = 0; c < 6; ++c)
          max_value_diff = std::max(max_value_diff, std::abs(a[c] - b[c]));
      }
    }
    std::printf(
        "%-5s round trip over %d frames: exported frame max %.3g mm %.3g deg; correction max %.3g "
        "mm %.3g "
        "deg; nominal max %.3g mm %.3g deg; written numbers max %.3g\n",
        ExportFormatName(f), kFrames, exported.mm, exported.deg, correction.mm, correction.deg,
        nominal.mm, nominal.deg, max_value_diff);
    CHECK(exported.mm <= 1e-6);
    CHECK(exported.deg <= 1e-6);
    CHECK(correction.mm <= 1e-6);
    CHECK(correction.deg <= 1e-6);
    CHECK(nominal.mm <= 1e-6);
    CHECK(nominal.deg <= 1e-6);
    if (f == ExportFormat::kKuka || f == ExportFormat::kFanuc)
      CHECK(max_value_diff <= 0.5e-7 * 1.0001);
    if (f == ExportFormat::kJson || f == ExportFormat::kCsv) {
      // Shortest exact text: only the rounding of the matrix <-> XYZABC conversion remains.
      CHECK(exported.mm <= 1e-9);
      CHECK(exported.deg <= 1e-9);
    }
  }
}

TEST_CASE("fewer decimals would not meet 1e-6 deg: the precision is needed", "[export]") {
  // Six decimals in A, B, C can put more than 1e-6 deg of rotation error into a frame: near B = 90
  // the errors of A and C act about the same axis and add up.
  const XyzAbc f{0, 0, 0, 10.00000049, 89.99999951, 30.00000051};
  XyzAbc rounded = f;
  for (double* v : {&rounded.a, &rounded.b, &rounded.c}) *v = std::round(*v * 1e6) / 1e6;
  CHECK(CompareFrames(RigidFromXyzAbc(f), RigidFromXyzAbc(rounded)).rotation_deg > 1e-6);
  auto back = ParseKukaFrame(FormatKukaFrame(f));
  REQUIRE(back.ok());
  CHECK(CompareFrames(RigidFromXyzAbc(f), RigidFromXyzAbc(*back)).rotation_deg < 2e-7);
}

TEST_CASE("golden values: the DEVICES.md check rotation in each format", "[export]") {
  ExportRequest r;
  r.actual_from_nominal = RigidFromXyzAbc(XyzAbc{12.5, -3.25, 0.5, 30, 20, 10});
  r.base_index = 3;
  r.name = "WING_L";
  auto kuka = WriteExport(ExportFormat::kKuka, r);
  REQUIRE(kuka.ok());
  CHECK(kuka->find("BASE_DATA[3]={X 12.5000000,Y -3.2500000,Z 0.5000000,A 30.0000000,B "
                   "20.0000000,C 10.0000000}\n") != std::string::npos);
  CHECK(kuka->find("BASE_NAME[3,]=\"WING_L\"\n") != std::string::npos);
  CHECK(kuka->find("$BASE=BASE_DATA[3]\n") != std::string::npos);
  auto abb = WriteExport(ExportFormat::kAbb, r);
  REQUIRE(abb.ok());
  auto p = ParseExport(ExportFormat::kAbb, *abb);
  REQUIRE(p.ok());
  const QuatWxyz q = AbbQuaternionFromRotation(p->frame.linear());
  CHECK(q.w == Approx(0.951549).margin(1e-6));
  CHECK(q.x == Approx(0.038135).margin(1e-6));
  CHECK(q.y == Approx(0.189308).margin(1e-6));
  CHECK(q.z == Approx(0.239298).margin(1e-6));
  CHECK(abb->find(
            "PERS wobjdata WING_L:=[FALSE,TRUE,\"\",[[12.5000000,-3.2500000,0.5000000],[0.95154") !=
        std::string::npos);
  CHECK(abb->find("],[[0,0,0],[1,0,0,0]]];\n") != std::string::npos);
  auto fanuc = WriteExport(ExportFormat::kFanuc, r);
  REQUIRE(fanuc.ok());
  CHECK(fanuc->find("PR[3,4]=10.0000000 ;") != std::string::npos);  // W = C
  CHECK(fanuc->find("PR[3,5]=20.0000000 ;") != std::string::npos);  // P = B
  CHECK(fanuc->find("PR[3,6]=30.0000000 ;") != std::string::npos);  // R = A
  CHECK(fanuc->find("UFRAME[3]=PR[3] ;") != std::string::npos);
  r.pr_index = 50;
  CHECK(WriteExport(ExportFormat::kFanuc, r)->find("UFRAME[3]=PR[50] ;") != std::string::npos);
}

TEST_CASE("the corrected base is C * BASE_nominal", "[export]") {
  ExportRequest r;
  r.actual_from_nominal = RigidFromXyzAbc(XyzAbc{1.2, -0.8, 0.5, 0.3, -0.1, 0.05});
  r.nominal_base = RigidFromXyzAbc(XyzAbc{2700, -500, -656, 0, 0, 0});
  const Eigen::Vector3d p_nominal_in_base(100, 200, 0);  // a program point in the nominal base
  const Eigen::Vector3d expected = r.actual_from_nominal * (*r.nominal_base * p_nominal_in_base);
  for (ExportFormat f : kAll) {
    auto p = ParseExport(f, WriteExport(f, r).value());
    REQUIRE(p.ok());
    CHECK((p->frame * p_nominal_in_base - expected).norm() < 1e-6);
  }
}

TEST_CASE("every export says plainly whether it is the corrected base or the correction",
          "[export]") {
  ExportRequest r;
  r.actual_from_nominal = RigidFromXyzAbc(XyzAbc{1.2, -0.8, 0.5, 0.3, -0.1, 0.05});
  r.base_index = 3;
  r.name = "WING_L";
  for (const bool with_base : {true, false}) {
    if (with_base)
      r.nominal_base = RigidFromXyzAbc(XyzAbc{2700, -500, -656, 0, 0, 0});
    else
      r.nominal_base.reset();
    const std::string meaning = ExportedFrameMeaning(r);
    CHECK(meaning.rfind(with_base ? "corrected base = C * BASE_nominal"
                                  : "correction C = actual_from_nominal (not a base",
                        0) == 0);
    for (ExportFormat f : kAll) {
      INFO(ExportFormatName(f) << (with_base ? " with" : " without") << " BASE_nominal");
      const std::string t = WriteExport(f, r).value();
      INFO(t);
      if (f == ExportFormat::kFanuc) {
        // Remarks hold about 32 characters: the sentence is cut at blanks over several lines.
        std::string remarks;
        static const std::regex kRemark(R"(^\s*\d+:\s*! (.*) ;$)");
        for (const auto& line : text::SplitLines(t)) {
          std::smatch m;
          if (std::regex_match(line, m, kRemark)) {
            CHECK(m[1].str().size() <= 28);
            CHECK(m[1].str().find(';') == std::string::npos);
            remarks += (remarks.empty() ? "" : " ") + m[1].str();
          }
        }
        CHECK(remarks.find(meaning) != std::string::npos);
      } else if (f == ExportFormat::kJson) {
        CHECK(nlohmann::json::parse(t)["exported_frame_meaning"] == meaning);
      } else {
        CHECK(t.find(meaning) != std::string::npos);
      }
      // Never the other sentence.
      CHECK(t.find(with_base ? "not a base" : "corrected base =") == std::string::npos);
      if (f == ExportFormat::kKuka) {
        // Valid KRL: every line is a comment or an assignment of the base.
        static const std::regex kCode(
            R"(^(BASE_DATA\[3\]=\{.*\}|BASE_NAME\[3,\]=".*"|\$BASE=BASE_DATA\[3\])$)");
        for (const auto& line : text::SplitLines(t)) {
          INFO(line);
          CHECK((line.rfind(";", 0) == 0 || std::regex_match(line, kCode)));
        }
        CHECK(t.find(with_base ? ";FOLD drillcal: corrected base 3 \"WING_L\""
                               : ";FOLD drillcal: correction C (not a corrected base) as base 3") !=
              std::string::npos);
      }
    }
  }
}

TEST_CASE("KRL FRAME values as controllers print them", "[export]") {
  auto a =
      ParseKukaFrame("{FRAME: X 284.994965, Y -694.39, Z 41.25, A 131.43, B -0.019, C 179.99}");
  REQUIRE(a.ok());
  CHECK(a->x == 284.994965);
  CHECK(a->c == 179.99);
  auto b = ParseKukaFrame("{x 1,y 2,z 3,a 4,b 2.22039314E-12,c -6}");
  REQUIRE(b.ok());
  CHECK(b->b == 2.22039314E-12);
  auto c = ParseKukaFrame("{C 6, A 4, B 5, X 1, Z 3, Y 2}");
  REQUIRE(c.ok());
  CHECK(c->ToArray() == std::array<double, 6>{1, 2, 3, 4, 5, 6});
  for (const char* bad : {"X 1,Y 2,Z 3,A 4,B 5,C 6", "{X 1,Y 2,Z 3,A 4,B 5}",
                          "{X 1,X 1,Y 2,Z 3,A 4,B 5,C 6}", "{X 1,Y 2,Z 3,A 4,B 5,C six}",
                          "{E6POS: X 1,Y 2,Z 3,A 4,B 5,C 6}", "{X 1,Y 2,Z 3,A 4,B 5,C 6,S 2}",
                          "{X nan,Y 2,Z 3,A 4,B 5,C 6}", "{X 1e999,Y 2,Z 3,A 4,B 5,C 6}", "{}"}) {
    INFO(bad);
    CHECK_FALSE(ParseKukaFrame(bad).ok());
  }
}

TEST_CASE("a $config.dat with several bases", "[export]") {
  const std::string config =
      "DEFDAT  $CONFIG\r\n"
      "DECL FRAME BASE_DATA[32]\r\n"
      "BASE_DATA[1]={X 0.0,Y 0.0,Z 0.0,A 0.0,B 0.0,C 0.0}\r\n"
      "BASE_DATA[2]={X 2700.0,Y -500.0,Z -656.0,A 0.0,B 0.0,C 0.0}\r\n"
      "BASE_NAME[2,]=\"Palet_base\"\r\n"
      "BASE_TYPE[2]=#BASE\r\n"
      "ENDDAT\r\n";
  auto bases = ParseKukaBases(config);
  REQUIRE(bases.ok());
  REQUIRE(bases->size() == 2);
  CHECK((*bases)[1].index == 2);
  CHECK((*bases)[1].name == "Palet_base");
  CHECK((*bases)[1].frame.x == 2700.0);
  CHECK((*bases)[1].line == 4);
  auto one = ParseExport(ExportFormat::kKuka, config);
  REQUIRE_FALSE(one.ok());
  CHECK(one.error().message.find("2 different bases") != std::string::npos);
  auto clash = ParseKukaBases(
      "BASE_DATA[2]={X 1,Y 0,Z 0,A 0,B 0,C 0}\nBASE_DATA[2]={X 2,Y 0,Z 0,A 0,B 0,C 0}\n");
  REQUIRE_FALSE(clash.ok());
  CHECK(clash.error().message ==
        "line 2: BASE_DATA[2] is assigned a different value than on line 1");
  auto broken = ParseKukaBases("; ok\nBASE_DATA[2]={X 1,Y 0,Z 0,A 0,B 0,C 0\n");
  REQUIRE_FALSE(broken.ok());
  CHECK(broken.error().message.find("line 2: malformed line") == 0);
}

TEST_CASE("parsers refuse malformed exports with a reason", "[export]") {
  ExportRequest r;
  r.actual_from_nominal = RigidFromXyzAbc(XyzAbc{1, 2, 3, 0.1, 0.2, 0.3});
  r.name = "b1";
  SECTION("ABB") {
    std::string t = WriteExport(ExportFormat::kAbb, r).value();
    auto at = t.find("[FALSE,TRUE");
    REQUIRE(at != std::string::npos);
    CHECK(
        ParseAbb(std::string(t).replace(at, 7, "[TRUE,")).error().message.find("robhold is TRUE") !=
        std::string::npos);
    CHECK(ParseAbb("PERS wobjdata w:=[FALSE,TRUE,\"\",[[1,2,3],[0.9,0,0,0]],[[0,0,0],[1,0,0,0]]];")
              .error()
              .message.find("not normalised") != std::string::npos);
    CHECK_FALSE(
        ParseAbb("PERS wobjdata w:=[FALSE,TRUE,\"\",[[1,2],[1,0,0,0]],[[0,0,0],[1,0,0,0]]];").ok());
    CHECK_FALSE(
        ParseAbb("PERS tooldata t:=[TRUE,[[0,0,0],[1,0,0,0]],[1,[0,0,1],[1,0,0,0],0,0,0]];").ok());
    // uframe and oframe compose.
    auto two = ParseAbb(
        "TASK PERS wobjdata "
        "w:=[FALSE,TRUE,\"\",[[10,0,0],[1,0,0,0]],[[0,5,0],[0.7071067812,0,0,0.7071067812]]];");
    REQUIRE(two.ok());
    CHECK((two->frame.translation() - Eigen::Vector3d(10, 5, 0)).norm() < 1e-9);
    CHECK(XyzAbcFromRigid(two->frame).a == Approx(90).margin(1e-8));
  }
  SECTION("Fanuc") {
    std::string t = WriteExport(ExportFormat::kFanuc, r).value();
    auto at = t.find("PR[1,5]=");
    REQUIRE(at != std::string::npos);
    std::string missing = t;
    missing.replace(at, 5, "PR[7,");
    CHECK(ParseFanuc(missing).error().message.find("PR[1,5] (P) is not set") != std::string::npos);
    std::string wrong_pr = t;
    wrong_pr.replace(wrong_pr.find("UFRAME[1]=PR[1]"), 15, "UFRAME[1]=PR[2]");
    CHECK(ParseFanuc(wrong_pr).error().message.find("does not set") != std::string::npos);
    CHECK(ParseFanuc("/PROG X\n/MN\n   1:  J P[1] 100% FINE\n/END\n")
              .error()
              .message.find("line 3: not a TP line") == 0);
  }
  SECTION("JSON") {
    std::string t = WriteExport(ExportFormat::kJson, r).value();
    nlohmann::json j = nlohmann::json::parse(t);
    j["actual_from_nominal"]["xyzabc"]["x"] = 1.5;  // edited one copy only
    CHECK(ParseJsonExport(j.dump()).error().message.find("disagree") != std::string::npos);
    CHECK(ParseJsonExport("{\"format\": \"other\"}")
              .error()
              .message.find("not a drillcal frame export") != std::string::npos);
    CHECK_FALSE(ParseJsonExport("[1,2").ok());
    j = nlohmann::json::parse(t);
    j["format_version"] = 2;
    CHECK(ParseJsonExport(j.dump()).error().code == ErrorCode::kUnsupported);
    // A "format" that is not a string threw nlohmann's type_error out of the parser (reproduced
    // with tests/fuzz/frame_export, corpus regress_json_format_not_string.txt).
    for (const char* other : {R"({"format": 1})", R"({"format": null})", R"({"format": [1]})"}) {
      INFO(other);
      auto e = ParseJsonExport(other);
      REQUIRE_FALSE(e.ok());
      CHECK(e.error().code == ErrorCode::kParse);
    }
    // Integers beyond int wrapped: format_version 2^32 + 1 read as 1, base_index 2^32 + 3 as 3.
    j = nlohmann::json::parse(t);
    j["format_version"] = 4294967297ull;
    CHECK(ParseJsonExport(j.dump()).error().code == ErrorCode::kUnsupported);
    j = nlohmann::json::parse(t);
    j["base_index"] = 4294967299ull;
    CHECK(ParseJsonExport(j.dump()).error().code == ErrorCode::kParse);
    j["base_index"] = -4294967293ll;
    CHECK(ParseJsonExport(j.dump()).error().code == ErrorCode::kParse);
  }
  SECTION("CSV") {
    r.name = "Base, \"left\"";
    std::string t = WriteExport(ExportFormat::kCsv, r).value();
    auto p = ParseCsvExport(t);
    REQUIRE(p.ok());
    CHECK(p->name == "Base, \"left\"");
    CHECK(ParseCsvExport("x,y\n").error().message.find("line 1: expected the header") == 0);
    std::string bad = t;
    bad.replace(bad.rfind(','), 1, ",abc,");
    // Line 1 says which frame is exported, line 2 is the header.
    CHECK(ParseCsvExport(bad).error().message.find("line 3: expected 13 fields") == 0);
  }
}

TEST_CASE("register, base and frame numbers beyond int are parse errors, never exceptions",
          "[export]") {
  // std::stoi threw std::out_of_range out of the KUKA and Fanuc parsers for a (\d+) longer than
  // an int, and the CSV reader cast base_index 1e300 to int (undefined behaviour); reproduced
  // with tests/fuzz/frame_export (corpus regress_*_index_out_of_range.txt).
  ExportRequest r;
  r.actual_from_nominal = RigidFromXyzAbc(XyzAbc{1, 2, 3, 0.1, 0.2, 0.3});
  const std::string huge = "99999999999";
  const std::string kuka = WriteExport(ExportFormat::kKuka, r).value();
  const std::string fanuc = WriteExport(ExportFormat::kFanuc, r).value();
  const std::string csv = WriteExport(ExportFormat::kCsv, r).value();
  auto replace_all = [](std::string t, const std::string& from, const std::string& to) {
    for (auto at = t.find(from); at != std::string::npos; at = t.find(from, at + to.size()))
      t.replace(at, from.size(), to);
    return t;
  };
  const std::string bad[][2] = {
      {"kuka", replace_all(kuka, "BASE_DATA[1]", "BASE_DATA[" + huge + "]")},
      {"kuka", replace_all(kuka, "BASE_NAME[1,]", "BASE_NAME[" + huge + ",]")},
      {"kuka", replace_all(kuka, "$BASE=BASE_DATA[1]", "$BASE=BASE_DATA[" + huge + "]")},
      {"fanuc", replace_all(fanuc, "PR[1,", "PR[" + huge + ",")},
      {"fanuc", replace_all(fanuc, "UFRAME[1]=PR[1", "UFRAME[" + huge + "]=PR[1")},
      {"fanuc", replace_all(fanuc, "UFRAME[1]=PR[1", "UFRAME[1]=PR[" + huge)},
      {"csv", replace_all(csv, "actual_from_nominal,1,", "actual_from_nominal,1e300,")},
      {"csv", replace_all(csv, "actual_from_nominal,1,", "actual_from_nominal,-4,")}};
  for (const auto& [format, text] : bad) {
    INFO(format << ":\n" << text);
    auto parsed = ParseExport(*ParseExportFormat(format), text);
    REQUIRE_FALSE(parsed.ok());
    CHECK(parsed.error().code == ErrorCode::kParse);
  }
  CHECK(text::ParseIndex("2147483647") == 2147483647);
  CHECK_FALSE(text::ParseIndex("2147483648").has_value());
  CHECK_FALSE(text::ParseIndex("").has_value());
}

TEST_CASE("invalid export requests are refused before anything is written", "[export]") {
  ExportRequest r;
  r.base_index = 33;
  CHECK(WriteExport(ExportFormat::kKuka, r).error().message.find("1..32") != std::string::npos);
  r.base_index = 10;
  CHECK(WriteExport(ExportFormat::kFanuc, r).error().message.find("1..9") != std::string::npos);
  r.base_index = 2;
  r.name = "2nd base";
  CHECK(WriteExport(ExportFormat::kAbb, r).error().message.find("RAPID identifier") !=
        std::string::npos);
  r.name = "a name that is far too long for KUKA";
  CHECK_FALSE(WriteExport(ExportFormat::kKuka, r).ok());
  r.name = "with\"quote";
  CHECK_FALSE(WriteExport(ExportFormat::kKuka, r).ok());
  r.name = "ok";
  r.comment = "two\nlines";
  CHECK_FALSE(WriteExport(ExportFormat::kJson, r).ok());
  r.comment.clear();
  r.actual_from_nominal.translation().x() = std::nan("");
  CHECK(WriteExport(ExportFormat::kCsv, r).error().message.find("non-finite") != std::string::npos);
  r.actual_from_nominal = Rigid3::Identity();
  r.actual_from_nominal.translation().x() = 2e6;
  CHECK(WriteExport(ExportFormat::kKuka, r).error().message.find("units") != std::string::npos);
  r.actual_from_nominal = Rigid3::Identity();
  r.actual_from_nominal.linear()(0, 0) = 2;
  CHECK(WriteExport(ExportFormat::kKuka, r).error().message.find("not a rigid transform") !=
        std::string::npos);
  CHECK(ParseExportFormat("kuka") == ExportFormat::kKuka);
  CHECK_FALSE(ParseExportFormat("KUKA").has_value());
}

TEST_CASE("numbers are written without locale and without negative zero", "[export]") {
  CHECK(FormatFixed(-0.0, 7) == "0.0000000");
  CHECK(FormatFixed(-0.00000001, 7) == "0.0000000");
  CHECK(FormatFixed(-0.00000006, 7) == "-0.0000001");
  CHECK(FormatFixed(1234.5, 3) == "1234.500");
  CHECK(ParseNumber("+1.5") == 1.5);
  CHECK(ParseNumber(" -2e-3 ") == -0.002);
  CHECK_FALSE(ParseNumber("1,5").has_value());
  CHECK_FALSE(ParseNumber("").has_value());
  CHECK_FALSE(ParseNumber("inf").has_value());
}

}  // namespace
}  // namespace drillcal::robot_export
