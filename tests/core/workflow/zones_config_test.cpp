// Local compensation zones in the cell configuration (issue 15, item 6): read, written and checked
// with a specific message for every kind of bad input; a configuration without zones is what it
// was; the configuration one zone is measured with.
#include "core/sim/virtual_cell.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/cell_config_file.h"
#include "core/workflow/zones.h"

#include "bench/bench_scenes.h"
#include "bench/zone_scene.h"
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;
using nlohmann::json;

namespace {

// The long part's cell configuration with its three zones.
CellConfig ZonedConfig() {
  const sim::VirtualCell cell(bench::LongPartScene(bench::Kr500Scene()));
  CellConfig c = CellConfigForVirtualCell(cell);
  c.zones = bench::LongPartZones();
  return c;
}

std::string All(const std::vector<CellConfigProblem>& problems) {
  std::string s;
  for (const auto& p : problems) s += p.path + ": " + p.message + "\n";
  return s;
}

// The message of the problem at `path` ("" when there is none).
std::string At(const std::vector<CellConfigProblem>& problems, const std::string& path) {
  for (const auto& p : problems)
    if (p.path == path) return p.message;
  return "";
}

std::vector<CellConfigProblem> Decode(const json& j) {
  std::vector<CellConfigProblem> problems;
  DecodeCellConfig(j, CellConfigSource::kCellFile, &problems);
  return problems;
}

}  // namespace

TEST_CASE("a cell file's zones are read back as written and pass the rules") {
  const CellConfig c = ZonedConfig();
  INFO(All(CheckCellConfig(c)));
  REQUIRE(CheckCellConfig(c).empty());
  json j = CellConfigToJson(c);
  REQUIRE(j.contains("zones"));
  REQUIRE(j["zones"].size() == 3);
  j["zones"][1]["method"] = "direct";
  j["zones"][2]["nominal_base"] = {{"x", 1800}, {"y", -1000}, {"z", 520},
                                   {"a", 90},   {"b", 180},   {"c", 0}};
  std::vector<CellConfigProblem> problems;
  const auto back = DecodeCellConfig(j, CellConfigSource::kCellFile, &problems);
  INFO(All(problems));
  REQUIRE(back);
  REQUIRE(back->zones.size() == 3);
  CHECK(back->zones[0].name == "A");
  CHECK(back->zones[0].base_index == 2);
  CHECK(back->zones[0].datum_hole_ids == std::vector<std::string>{"A1", "A2", "A3", "A4"});
  CHECK(back->zones[2].program_holes.front() == 18);
  CHECK(back->zones[0].method == BaseMethod::kLeastSquares);
  CHECK(back->zones[1].method == BaseMethod::kDirect);
  CHECK_FALSE(back->zones[1].nominal_base);
  REQUIRE(back->zones[2].nominal_base);
  CHECK(back->zones[2].nominal_base->y == -1000);
  // Written again: the same JSON.
  CHECK(CellConfigToJson(*back) == j);
}

TEST_CASE("without zones the configuration is written and read as before") {
  const sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  const CellConfig c = CellConfigForVirtualCell(cell);
  REQUIRE(c.zones.empty());
  const json j = CellConfigToJson(c);
  CHECK_FALSE(j.contains("zones"));
  auto back = CellConfigFromJson(j, CellConfigSource::kCellFile);
  REQUIRE(back.ok());
  CHECK(back->zones.empty());
  CHECK(ZoneConfig(c, 0).error().message.find("there is no zone 0") != std::string::npos);
}

TEST_CASE("the configuration of one zone holds its holes, base and programmed base") {
  CellConfig c = ZonedConfig();
  c.zones[1].nominal_base = XyzAbc{1800, 0, 520, 90, 180, 0.5};
  auto b = ZoneConfig(c, 1);
  REQUIRE(b.ok());
  CHECK(b->zones.empty());
  CHECK(b->base_index == 3);
  CHECK(b->nominal_base.c == 0.5);
  REQUIRE(b->datum_holes.size() == 4);
  CHECK(b->datum_holes[0].id == "B1");
  CHECK(b->datum_holes[3].id == "B4");
  REQUIRE(b->program_holes.size() == 9);
  CHECK(b->program_holes[0] == c.program_holes[9]);
  CHECK(b->program_holes[8] == c.program_holes[17]);
  CHECK(CheckCellConfig(*b).empty());
  auto a = ZoneConfig(c, 0);
  REQUIRE(a.ok());
  CHECK(a->nominal_base.c == c.nominal_base.c);  // no programmed base of its own
  CHECK(ZoneConfig(c, 3).error().message.find("there is no zone 3") != std::string::npos);
}

TEST_CASE("bad zones are refused, each with its own message") {
  SECTION("an unknown datum hole id") {
    CellConfig c = ZonedConfig();
    c.zones[0].datum_hole_ids[2] = "A9";
    const auto p = CheckCellConfig(c);
    CHECK(At(p, "zones[0].datum_holes[2]").find("unknown datum hole 'A9'") != std::string::npos);
    // ZoneConfig refuses it too (no frame from a zone that breaks a rule).
    auto z = ZoneConfig(c, 1);
    REQUIRE_FALSE(z.ok());
    CHECK(z.error().message.find("zones[0].datum_holes[2]") != std::string::npos);
  }
  SECTION("a datum hole in two zones") {
    CellConfig c = ZonedConfig();
    c.zones[1].datum_hole_ids.push_back("A4");
    const auto p = CheckCellConfig(c);
    CHECK(At(p, "zones[1].datum_holes[4]").find("'A4' is already in zones[0] ('A')") !=
          std::string::npos);
  }
  SECTION("a datum hole twice in one zone") {
    CellConfig c = ZonedConfig();
    c.zones[2].datum_hole_ids.push_back("C1");
    CHECK(At(CheckCellConfig(c), "zones[2].datum_holes[4]").find("listed twice") !=
          std::string::npos);
  }
  SECTION("a program hole in two zones, in no zone, or not there") {
    CellConfig c = ZonedConfig();
    c.zones[1].program_holes[0] = 0;  // zone A's; program hole 9 is now in no zone
    c.zones[2].program_holes[8] = 27;
    const auto p = CheckCellConfig(c);
    INFO(All(p));
    CHECK(At(p, "zones[1].program_holes[0]").find("program hole 0 is already in zones[0] ('A')") !=
          std::string::npos);
    CHECK(At(p, "program_holes[9]").find("program hole 9 is in no zone") != std::string::npos);
    CHECK(At(p, "zones[2].program_holes[8]")
              .find("program hole 27 does not exist: program_holes has 27 entries (0..26)") !=
          std::string::npos);
  }
  SECTION("two zones with one base index, or one outside 1..32") {
    CellConfig c = ZonedConfig();
    c.zones[2].base_index = 2;
    c.zones[1].base_index = 33;
    const auto p = CheckCellConfig(c);
    CHECK(At(p, "zones[2].base_index").find("base 2 is already the base of zones[0] ('A')") !=
          std::string::npos);
    CHECK(At(p, "zones[1].base_index").find("must be 1..32") != std::string::npos);
  }
  SECTION("fewer datum holes than the zone's method needs") {
    CellConfig c = ZonedConfig();
    c.zones[0].datum_hole_ids = {"A1", "A2"};
    c.zones[1].method = BaseMethod::kTwoHole;
    c.zones[1].datum_hole_ids = {"B1"};
    // Three holes but one of them a check hole: least squares has two fit holes.
    for (Hole& h : c.datum_holes)
      if (h.id == "C2") h.role = HoleRole::kCheck;
    c.zones[2].datum_hole_ids = {"C1", "C2", "C3"};
    const auto p = CheckCellConfig(c);
    INFO(All(p));
    CHECK(At(p, "zones[0].datum_holes").find("has 2 fit holes, the lsq method needs at least 3") !=
          std::string::npos);
    CHECK(At(p, "zones[1].datum_holes")
              .find("has 1 datum holes, the two-hole method needs at least 2") !=
          std::string::npos);
    CHECK(At(p, "zones[2].datum_holes").find("has 2 fit holes, the lsq method needs at least 3") !=
          std::string::npos);
    // The direct method counts every hole.
    c.zones[2].method = BaseMethod::kDirect;
    CHECK(At(CheckCellConfig(c), "zones[2].datum_holes").empty());
  }
  SECTION("a zone's first datum hole without a normal") {
    CellConfig c = ZonedConfig();
    for (Hole& h : c.datum_holes)
      if (h.id == "B1") h.normal.reset();
    CHECK(At(CheckCellConfig(c), "zones[1].datum_holes[0]")
              .find("first datum hole 'B1' needs its nominal surface normal") != std::string::npos);
  }
  SECTION("a zone without a name, with a name used twice, or without program holes") {
    CellConfig c = ZonedConfig();
    c.zones[0].name.clear();
    c.zones[2].name = "B";
    c.zones[1].program_holes.clear();
    for (int p = 9; p < 18; ++p) c.zones[2].program_holes.push_back(p);
    const auto p = CheckCellConfig(c);
    INFO(All(p));
    CHECK(At(p, "zones[0].name").find("a zone needs a name") != std::string::npos);
    CHECK(At(p, "zones[2].name").find("'B' is already used by zones[1]") != std::string::npos);
    CHECK(At(p, "zones[1].program_holes").find("at least one program hole") != std::string::npos);
  }
  SECTION("a non-finite programmed base") {
    CellConfig c = ZonedConfig();
    c.zones[1].nominal_base = XyzAbc{1800, std::numeric_limits<double>::quiet_NaN(), 520, 0, 0, 0};
    CHECK(At(CheckCellConfig(c), "zones[1].nominal_base.y") == "must be a finite number");
    CHECK_FALSE(c.Validate().ok());  // also a stored configuration's structure
    json j = CellConfigToJson(ZonedConfig());
    j["zones"][1]["nominal_base"] = {{"x", 1800}, {"y", std::nan("")}, {"z", 520},
                                     {"a", 90},   {"b", 180},          {"c", 0}};
    CHECK(At(Decode(j), "zones[1].nominal_base.y") == "must be a finite number");
    // Metres typed as millimetres: far from the zone's holes.
    c = ZonedConfig();
    c.zones[1].nominal_base = XyzAbc{1800000, 0, 520, 90, 180, 0};
    CHECK(At(CheckCellConfig(c), "zones[1].nominal_base").find("from the zone's datum hole 'B1'") !=
          std::string::npos);
  }
  SECTION("wrong types, missing and unknown keys, an unknown method") {
    json j = CellConfigToJson(ZonedConfig());
    j["zones"][0]["datum_holes"] = "A1";
    j["zones"][1].erase("base_index");
    j["zones"][1]["program_hole"] = {9};
    j["zones"][2]["method"] = "ransac";
    j["zones"][2]["program_holes"][0] = 18.5;
    const auto p = Decode(j);
    INFO(All(p));
    CHECK(At(p, "zones[0].datum_holes").find("must be a list") != std::string::npos);
    CHECK(At(p, "zones[1].base_index").find("missing: n of the zone's BASE_DATA[n]") !=
          std::string::npos);
    CHECK(At(p, "zones[1].program_hole").find("did you mean 'program_holes'") != std::string::npos);
    CHECK(At(p, "zones[2].method").find("must be \"lsq\", \"direct\" or \"two-hole\"") !=
          std::string::npos);
    CHECK(At(p, "zones[2].program_holes[0]").find("must be a whole number") != std::string::npos);
  }
}

TEST_CASE("a cell file's zone problem is reported with its line") {
  json j = CellConfigToJson(ZonedConfig());
  j["zones"][2]["datum_holes"][0] = "B1";
  const std::string text = j.dump(2);
  const auto r = CheckCellConfigText(text, "wing.json");
  REQUIRE_FALSE(r.ok());
  bool found = false;
  for (const auto& line : r.Lines()) {
    if (line.find("zones[2].datum_holes[0]: datum hole 'B1' is already in zones[1] ('B')") !=
        std::string::npos) {
      found = true;
      CHECK(line.rfind("wing.json:", 0) == 0);
      CHECK(line.find("wing.json:0:") == std::string::npos);  // it has a line
    }
  }
  CHECK(found);
}

TEST_CASE("a zone's declared form reaches its program holes' and datum holes' budget") {
  CellConfig c = ZonedConfig();
  c.datum_hole_tolerance_mm = 0.03;
  c.zones[1].form_mm = 0.04;
  // Read and written as the other keys; a form out of range is refused with its path.
  json j = CellConfigToJson(c);
  CHECK(j["zones"][1]["form_mm"] == 0.04);
  CHECK_FALSE(j["zones"][0].contains("form_mm"));
  auto back = CellConfigFromJson(j, CellConfigSource::kCellFile);
  REQUIRE(back.ok());
  CHECK(back->zones[1].form_mm == 0.04);
  CellConfig bad = c;
  bad.zones[2].form_mm = std::numeric_limits<double>::quiet_NaN();
  CHECK(At(CheckCellConfig(bad), "zones[2].form_mm").find("must be 0..5 mm") != std::string::npos);
  bad = c;
  bad.program_hole_form_mm = -1;
  CHECK(At(CheckCellConfig(bad), "program_hole_form_mm").find("must be 0..5 mm") !=
        std::string::npos);
  // The zone's configuration carries it: its program holes' form, its datum holes' tolerance with
  // the drawing's (in quadrature); a zone without a declared form keeps the cell's values.
  auto b = ZoneConfig(c, 1);
  REQUIRE(b.ok());
  CHECK(b->program_hole_form_mm == 0.04);
  CHECK(b->datum_hole_tolerance_mm == Approx(0.05));
  auto a = ZoneConfig(c, 0);
  REQUIRE(a.ok());
  CHECK(a->program_hole_form_mm == 0);
  CHECK(a->datum_hole_tolerance_mm == 0.03);
}
