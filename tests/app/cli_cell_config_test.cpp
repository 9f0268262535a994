// drillcal-cli cell-config check against docs/CELL_CONFIG.md: "FILE: OK (...)" and exit 0 for a
// good file, every problem as "FILE:LINE: path: message" on stderr and exit 2 otherwise; the three
// mistakes an integrator made on a real cell; the template `sim cell-config` prints passes.
#include "core/sim/virtual_cell.h"
#include "core/workflow/cell_config.h"
#include "tests/app/run_process.h"
#include "tests/app/scenario_doc.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

using drillcal::testing::RunProgram;
using drillcal::testing::TempFile;
using nlohmann::json;

namespace {

json Template() {
  const drillcal::sim::VirtualCell cell(drillcal::sim::VirtualCellConfig::Default());
  return drillcal::workflow::CellConfigToJson(drillcal::workflow::CellConfigForVirtualCell(cell));
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Runs the check on `j`; expects exit 2 and only "FILE:LINE: path: message" lines on stderr.
std::vector<std::string> Problems(const json& j) {
  const std::string file = TempFile(j.dump(2), ".json");
  const auto r = RunProgram("drillcal-cli", {"cell-config", "check", file});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  const std::regex line("^" + file + ":[0-9]+: [A-Za-z_0-9.\\[\\]]+: .+$");
  const auto lines = Lines(r.err);
  CHECK_FALSE(lines.empty());
  for (const auto& l : lines) {
    INFO(l);
    CHECK(std::regex_match(l, line));
  }
  std::remove(file.c_str());
  return lines;
}

bool Mentions(const std::vector<std::string>& lines, const std::string& what) {
  for (const auto& l : lines) {
    if (l.find(what) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("cell-config check: the template is OK, with where its limits come from") {
  json t = Template();
  std::string file = TempFile(t.dump(2), ".json");
  auto r = RunProgram("drillcal-cli", {"cell-config", "check", file});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(r.out == file + ": OK (4 datum holes, 12 program holes, base 1, limits from file)\n");
  t.erase("limits");
  t["base_index"] = 3;
  file = TempFile(t.dump(), ".json");
  r = RunProgram("drillcal-cli", {"cell-config", "check", file});
  CHECK(r.exit_code == 0);
  CHECK(r.out == file + ": OK (4 datum holes, 12 program holes, base 3, limits from settings)\n");
}

TEST_CASE("cell-config check: the three reported mistakes, each named with its line") {
  json t = Template();
  t.erase("plate_calibration_pose");
  t.erase("nominal_base");
  auto lines = Problems(t);
  CHECK(lines.size() == 2);
  CHECK(Mentions(lines, ":1: plate_calibration_pose: missing: "));
  CHECK(Mentions(lines, ":1: nominal_base: missing: "));

  t = Template();
  t["datum_holes"][1]["p_mm"][2] = 5200.0;
  lines = Problems(t);
  CHECK(Mentions(lines,
                 ": datum_holes[1].p_mm[2]: z = 5200 mm of datum hole 'P2' is above the "
                 "workspace box"));

  t = Template();
  t["datum_holes"][3]["p_mm"] = t["datum_holes"][1]["p_mm"];
  lines = Problems(t);
  CHECK(Mentions(lines, ": datum_holes[3].p_mm: datum hole 'P4' is 0.000 mm from datum hole 'P2'"));
}

TEST_CASE("cell-config check: every problem is listed, syntax errors give line and column") {
  json t = Template();
  t["base_index"] = 0;
  t["image_width"] = "1600";
  t["clearance_height_mm"] = 50.0;
  t["datum_holes"][0]["normal"] = {0, 0, 0.5};
  t["workpiece"] = "typo";
  const auto lines = Problems(t);
  CHECK(Mentions(lines, ": image_width: must be a whole number"));
  CHECK(Mentions(lines, ": workpiece: unknown key 'workpiece'"));
  // The decoding problems come first; the value rules run once every field reads.
  t.erase("workpiece");
  t["image_width"] = 1600;
  const auto rules = Problems(t);
  CHECK(rules.size() == 3);
  CHECK(Mentions(rules, ": base_index: must be 1..32"));
  CHECK(Mentions(rules, ": clearance_height_mm: is 50 mm, must be at least"));
  CHECK(Mentions(rules, ": datum_holes[0].normal: datum hole 'P1' needs a unit normal"));

  const std::string bad = TempFile("{\n  \"cell_name\": \"x\"\n  \"base_index\": 1\n}\n", ".json");
  auto r = RunProgram("drillcal-cli", {"cell-config", "check", bad});
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind(bad + ":3:3: JSON syntax error: ", 0) == 0);
  CHECK(drillcal::testing::CountLines(r.err) == 1);

  r = RunProgram("drillcal-cli", {"cell-config", "check", "/nonexistent/cell.json"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("/nonexistent/cell.json: cannot read", 0) == 0);
  r = RunProgram("drillcal-cli", {"cell-config"});
  CHECK(r.exit_code == 2);
  r = RunProgram("drillcal-cli", {"cell-config", "check", "--help"});
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("FILE:LINE: path: message") != std::string::npos);
}

#ifdef DRILLCAL_HAVE_DEVICES
TEST_CASE("the template `sim cell-config` prints passes cell-config check, for every scenario") {
  std::vector<std::vector<std::string>> runs = {{"sim", "cell-config"}};
  for (const auto& block : drillcal::testing::JsonBlocks(drillcal::testing::ReadScenarioDoc())) {
    runs.push_back({"sim", "cell-config", "--scenario", TempFile(block, ".json")});
  }
  REQUIRE(runs.size() >= 3);
  for (const auto& args : runs) {
    INFO(args.back());
    const auto printed = RunProgram("drillcal-cli", args);
    REQUIRE(printed.exit_code == 0);
    const std::string file = TempFile(printed.out, ".json");
    const auto r = RunProgram("drillcal-cli", {"cell-config", "check", file});
    INFO(r.err);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find(": OK (") != std::string::npos);
    CHECK(r.out.find("limits from file)") != std::string::npos);
    // The new fields are in the template.
    const json j = json::parse(printed.out);
    for (const char* k :
         {"workspace_min_mm", "workspace_max_mm", "clearance_height_mm", "via_poses"})
      CHECK(j.contains(k));
    std::remove(file.c_str());
  }
}
#endif
