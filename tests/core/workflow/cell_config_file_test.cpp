// The cell configuration file reader: strict fields, every problem with its line and JSON path,
// the range and consistency rules, the three mistakes an integrator made on a real cell, stored
// sessions of older versions, and safety on any input.
#include "core/workflow/cell_config_file.h"

#include "core/sim/virtual_cell.h"
#include "core/workflow/cell_config.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <random>
#include <string>
#include <vector>

using namespace drillcal;
using namespace drillcal::workflow;
using nlohmann::json;

namespace {

// The template `drillcal-cli sim cell-config` prints.
json Template() {
  const sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  return CellConfigToJson(CellConfigForVirtualCell(cell));
}

CellConfigFileReport Check(const json& j) { return CheckCellConfigText(j.dump(2), "cell.json"); }

std::string AllLines(const CellConfigFileReport& r) {
  std::string s;
  for (const auto& l : r.Lines()) s += l + "\n";
  return s;
}

// The problem at `path`, or nullptr.
const CellConfigFileProblem* At(const CellConfigFileReport& r, const std::string& path) {
  for (const auto& p : r.problems) {
    if (p.path == path) return &p;
  }
  return nullptr;
}

// 1-based line of the first occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

}  // namespace

TEST_CASE("the virtual cell's template is a valid cell file, and round-trips") {
  const json t = Template();
  const auto r = Check(t);
  INFO(AllLines(r));
  REQUIRE(r.ok());
  CHECK(r.problems.empty());
  CHECK(r.loaded->path == "cell.json");
  CHECK(r.loaded->cell_name == "virtual cell (simulation)");
  CHECK(r.loaded->limits_from_file);  // CellConfigToJson writes the limits
  CHECK(CellConfigToJson(r.loaded->config) == t);
  CHECK(r.loaded->config.HasWorkspaceBox());
  CHECK(r.loaded->config.clearance_height_mm >=
        r.loaded->config.safety_height_mm + kMinClearanceMarginMm);
  auto parsed = ParseCellConfig(t.dump(), "cell.json");
  REQUIRE(parsed.ok());
  CHECK(parsed->config.datum_holes.size() == 4);
  // The virtual cell declares its robot; a file without the key declares none, and stays so.
  REQUIRE(parsed->config.robot_repeatability_mm);
  json undeclared = t;
  undeclared.erase("robot_repeatability_mm");
  auto none = ParseCellConfig(undeclared.dump(), "cell.json");
  REQUIRE(none.ok());
  CHECK_FALSE(none->config.robot_repeatability_mm);
  CHECK(none->config.RobotRepeatabilityMm() == kDefaultRobotRepeatabilityMm);
  CHECK_FALSE(CellConfigToJson(none->config).contains("robot_repeatability_mm"));
}

TEST_CASE("a cell file's limits are the cell's, without them the settings' are used") {
  json t = Template();
  t["limits"]["max_green_mm"] = 0.07;
  auto r = ParseCellConfig(t.dump(), "cell.json");
  REQUIRE(r.ok());
  BaseAcceptanceLimits settings;
  settings.max_green_mm = 0.0777;
  const std::string from_file = UseSettingsLimits(&*r, settings);
  CHECK(r->limits_from_file);
  CHECK(r->config.limits.max_green_mm == 0.07);
  CHECK(from_file.find("from the cell file cell.json") != std::string::npos);

  t.erase("limits");
  r = ParseCellConfig(t.dump(), "cell.json");
  REQUIRE(r.ok());
  CHECK_FALSE(r->limits_from_file);
  const std::string from_settings = UseSettingsLimits(&*r, settings);
  CHECK(r->config.limits.max_green_mm == 0.0777);
  CHECK(from_settings.find("Settings > Tolerances") != std::string::npos);

  // Limits in a file are complete and consistent.
  t = Template();
  t["limits"].erase("rms_red_mm");
  t["limits"]["max_green_mm"] = 0.5;
  const auto c = Check(t);
  CHECK_FALSE(c.ok());
  CHECK(At(c, "limits.rms_red_mm"));
}

TEST_CASE("the session's cell name is the start page's: the loader says when the file differs") {
  auto r = ParseCellConfig(Template().dump(), "cell.json");
  REQUIRE(r.ok());
  CHECK(CheckCellName(*r, " virtual cell (simulation) ").ok());
  const auto s = CheckCellName(*r, "Cell 3");
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().message.find("'virtual cell (simulation)'") != std::string::npos);
  CHECK(s.error().message.find("'Cell 3'") != std::string::npos);
  CHECK(s.error().message.find("start page") != std::string::npos);
}

TEST_CASE("reported mistake 1: no plate_calibration_pose and no nominal_base is refused") {
  json t = Template();
  t.erase("plate_calibration_pose");
  t.erase("nominal_base");
  const auto r = Check(t);
  INFO(AllLines(r));
  REQUIRE_FALSE(r.ok());
  const auto* pose = At(r, "plate_calibration_pose");
  const auto* base = At(r, "nominal_base");
  REQUIRE(pose);
  REQUIRE(base);
  CHECK(pose->message.rfind("missing: ", 0) == 0);
  CHECK(pose->line == 1);  // a missing key is reported at its object
  CHECK(pose->Describe("cell.json").rfind("cell.json:1: plate_calibration_pose: missing: ", 0) ==
        0);
  // Both reported at once, and nothing else (no rule runs on a half-read file).
  CHECK(r.problems.size() == 2);
  auto res = LoadCellConfigFile("/nonexistent/cell.json");
  REQUIRE_FALSE(res.ok());
  CHECK(res.error().code == ErrorCode::kIo);
  auto p = ParseCellConfig(t.dump(2), "cell.json");
  REQUIRE_FALSE(p.ok());
  CHECK(p.error().code == ErrorCode::kParse);
  CHECK(p.error().message.find("nominal_base") != std::string::npos);
  CHECK(p.error().message.find("plate_calibration_pose") != std::string::npos);

  // A stored session is read leniently (its configuration is complete when written).
  CHECK(CellConfigFromJson(t).ok());
}

TEST_CASE("reported mistake 2: a datum hole at Z 5200 instead of 520 is refused with its line") {
  json t = Template();
  t["datum_holes"][1]["p_mm"][2] = 5200.0;
  const std::string text = t.dump(2);
  const auto r = CheckCellConfigText(text, "cell.json");
  INFO(AllLines(r));
  REQUIRE_FALSE(r.ok());
  const auto* z = At(r, "datum_holes[1].p_mm[2]");
  REQUIRE(z);
  CHECK(z->line == LineOf(text, "5200"));
  CHECK(z->message.find("5200") != std::string::npos);
  CHECK(z->message.find("workspace box") != std::string::npos);
  CHECK(z->message.find("'P2'") != std::string::npos);
  // The distance rule names it too.
  const auto* far = At(r, "datum_holes[1].p_mm");
  REQUIRE(far);
  CHECK(far->message.find("from the nominal base") != std::string::npos);
  CHECK(z->Describe("cell.json") ==
        "cell.json:" + std::to_string(z->line) + ": datum_holes[1].p_mm[2]: " + z->message);
}

TEST_CASE("reported mistake 3: two datum holes at one spot name both ids and the distance") {
  json t = Template();
  t["datum_holes"][3]["p_mm"] = t["datum_holes"][1]["p_mm"];
  const auto r = Check(t);
  INFO(AllLines(r));
  REQUIRE_FALSE(r.ok());
  const auto* d = At(r, "datum_holes[3].p_mm");
  REQUIRE(d);
  CHECK(d->message.find("'P4'") != std::string::npos);
  CHECK(d->message.find("'P2'") != std::string::npos);
  CHECK(d->message.find("0.000 mm") != std::string::npos);
  CHECK(d->line > 1);
  // Closer than 2 x the hole diameter is one hole twice; 2 x diameter apart is fine.
  t = Template();
  Eigen::Vector3d p1(t["datum_holes"][1]["p_mm"][0].get<double>(),
                     t["datum_holes"][1]["p_mm"][1].get<double>(),
                     t["datum_holes"][1]["p_mm"][2].get<double>());
  t["datum_holes"][3]["p_mm"] = {p1.x() + 2.9, p1.y(), p1.z()};
  CHECK(At(Check(t), "datum_holes[3].p_mm"));
  t["datum_holes"][3]["p_mm"] = {p1.x() + 3.1, p1.y(), p1.z()};
  CHECK_FALSE(At(Check(t), "datum_holes[3].p_mm"));
  // Program holes likewise.
  t = Template();
  t["program_holes"][5] = t["program_holes"][2];
  const auto pr = Check(t);
  REQUIRE(At(pr, "program_holes[5]"));
  CHECK(At(pr, "program_holes[5]")->message.find("program hole 2") != std::string::npos);
}

TEST_CASE("a JSON syntax error gives the file, the line and the column") {
  json t = Template();
  std::string text = t.dump(2);
  const int line = LineOf(text, "\"camera_mount_deg\"");
  // Drop the comma at the end of that line.
  const auto at = text.find("\"camera_mount_deg\"");
  const auto comma = text.find(",\n", at);
  text.erase(comma, 1);
  const auto r = CheckCellConfigText(text, "cell.json");
  REQUIRE(r.problems.size() == 1);
  const auto& p = r.problems.front();
  CHECK(p.line == line + 1);  // where the next key starts
  CHECK(p.column == 3);
  const std::string d = p.Describe("cell.json");
  INFO(d);
  CHECK(d.rfind("cell.json:" + std::to_string(line + 1) + ":3: JSON syntax error: ", 0) == 0);
  CHECK(d.find("'camera_mount_deg'") != std::string::npos);
  CHECK(d.find("end of line " + std::to_string(line)) != std::string::npos);

  auto e = ParseCellConfig("{\n  \"cell_name\": \"a\",\n}\n", "c.json");
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().code == ErrorCode::kParse);
  CHECK(e.error().message.rfind("c.json:3:1: JSON syntax error: ", 0) == 0);
  CHECK(ParseCellConfig("", "c.json").error().message.rfind("c.json:1:1: ", 0) == 0);
  CHECK(ParseCellConfig("{\"a\": NaN}", "c.json").error().message.find("NaN") != std::string::npos);
  CHECK(ParseCellConfig("{\"a\": 1e999}", "c.json").error().message.find("too large") !=
        std::string::npos);
  CHECK(ParseCellConfig("{\"a\": \"x\xff\"}", "c.json").error().message.rfind("c.json:1:", 0) == 0);
}

TEST_CASE("every field a cell file must give is refused when missing, naming it") {
  const json t = Template();
  int required = 0;
  for (const auto& k : CellConfigKeys()) {
    if (!k.required_in_file || k.path.find('.') != std::string::npos ||
        k.path.find('[') != std::string::npos)
      continue;
    ++required;
    json j = t;
    j.erase(k.path);
    const auto r = Check(j);
    INFO(k.path << "\n" << AllLines(r));
    CHECK_FALSE(r.ok());
    REQUIRE(At(r, k.path));
    CHECK(At(r, k.path)->message.rfind("missing: ", 0) == 0);
  }
  CHECK(required >= 20);
  // Nested required keys.
  for (const char* path : {"plate.spindle_hole_mm", "plate.holes"}) {
    json j = t;
    j["plate"].erase(std::string(path).substr(6));
    CHECK(At(Check(j), path));
  }
  json j = t;
  j["datum_holes"][2].erase("p_mm");
  CHECK(At(Check(j), "datum_holes[2].p_mm"));
  j = t;
  j["datum_holes"][0].erase("normal");
  CHECK(At(Check(j), "datum_holes[0].normal"));
  j = t;
  j["nominal_base"].erase("c");
  CHECK(At(Check(j), "nominal_base.c"));
  // Optional fields may be left out: their documented defaults do not move the robot.
  j = t;
  for (const auto& k : CellConfigKeys()) {
    if (!k.required_in_file && k.path.find_first_of(".[") == std::string::npos) j.erase(k.path);
  }
  const auto r = Check(j);
  INFO(AllLines(r));
  CHECK(r.ok());
}

TEST_CASE("wrong types and unknown keys are refused with the JSON path and line") {
  json t = Template();
  t["image_width"] = "1600";
  t["datum_holes"][2]["p_mm"][2] = "520";
  t["search_rings"] = 2.5;
  t["spindle_hole_sighting"] = 1;
  t["plate_calibration_pos"] = t["plate_calibration_pose"];
  t["datum_holes"][0]["normall"] = {0, 0, 1};
  t["nominal_base"]["d"] = 0;
  t["workspace_min_mm"] = {0, 0};
  const std::string text = t.dump(2);
  const auto r = CheckCellConfigText(text, "cell.json");
  INFO(AllLines(r));
  REQUIRE_FALSE(r.ok());
  for (const char* path :
       {"image_width", "datum_holes[2].p_mm[2]", "search_rings", "spindle_hole_sighting",
        "plate_calibration_pos", "datum_holes[0].normall", "nominal_base.d", "workspace_min_mm"}) {
    INFO(path);
    REQUIRE(At(r, path));
    CHECK(At(r, path)->line > 1);
  }
  CHECK(At(r, "image_width")->message == "must be a whole number, found a string");
  CHECK(At(r, "plate_calibration_pos")->message.find("did you mean 'plate_calibration_pose'") !=
        std::string::npos);
  CHECK(At(r, "datum_holes[0].normall")->message.find("did you mean 'normal'") !=
        std::string::npos);
  CHECK(At(r, "image_width")->line == LineOf(text, "\"image_width\""));
  // Problems come in file order.
  for (std::size_t i = 1; i < r.problems.size(); ++i)
    CHECK(r.problems[i - 1].line <= r.problems[i].line);
  // A key given twice is a problem (JSON readers keep the last silently).
  const auto dup = CheckCellConfigText("{\n\"safety_height_mm\": 45,\n\"safety_height_mm\": 450\n}",
                                       "cell.json");
  REQUIRE(At(dup, "safety_height_mm"));
  CHECK(At(dup, "safety_height_mm")->message.find("lines 2 and 3") != std::string::npos);
}

TEST_CASE("range and consistency rules: each names the field, the value and what to do") {
  const json t = Template();
  const auto problem = [&](const std::function<void(json&)>& edit, const std::string& path,
                           const std::string& says) {
    json j = t;
    edit(j);
    const auto r = Check(j);
    INFO(path << "\n" << AllLines(r));
    CHECK_FALSE(r.ok());
    const auto* p = At(r, path);
    REQUIRE(p);
    CHECK(p->message.find(says) != std::string::npos);
  };
  problem([](json& j) { j["base_index"] = 0; }, "base_index", "1..32");
  problem([](json& j) { j["base_index"] = 33; }, "base_index", "is 33");
  problem([](json& j) { j["image_width"] = 16; }, "image_width", "at least 64");
  problem([](json& j) { j["image_height"] = 120000; }, "image_height", "more than 20000");
  problem([](json& j) { j["clearance_height_mm"] = 50; }, "clearance_height_mm",
          "at least safety_height_mm + 20 mm = 65 mm");
  problem([](json& j) { j["safety_height_mm"] = 0; }, "safety_height_mm", "positive");
  problem(
      [](json& j) {
        j["datum_holes"][1]["normal"] = {0, 0, 0.5};
      },
      "datum_holes[1].normal", "unit normal");
  problem([](json& j) { j["plate_calibration_pose"]["x"] = 9000.0; }, "plate_calibration_pose.x",
          "x = 9000 mm of the taught plate pose is above the workspace box");
  problem([](json& j) { j["nominal_base"]["y"] = -5000.0; }, "nominal_base.y", "below");
  problem([](json& j) { j["program_holes"][3][0] = 100.0; }, "program_holes[3][0]", "below");
  problem(
      [](json& j) {
        j["via_poses"] = {{{"x", 0}, {"y", 0}, {"z", 0}, {"a", 0}, {"b", 0}, {"c", 0}}};
      },
      "via_poses[0].x", "via pose 0");
  problem([](json& j) { j["workspace_max_mm"][2] = 100.0; }, "workspace_max_mm[2]",
          "above the lower corner");
  problem([](json& j) { j["workspace_max_mm"][0] = 1e7; }, "workspace_max_mm[0]", "beyond");
  problem([](json& j) { j["laser_calibration_lift_mm"] = 2000.0; }, "laser_calibration_lift_mm",
          "outside");
  problem([](json& j) { j["plate_rotation_tolerance_deg"] = 60.0; }, "plate_rotation_tolerance_deg",
          "(0, 45]");
  problem(
      [](json& j) {
        j["direction_moves_mm"][0] = {80, 0};
      },
      "direction_moves_mm[0]", "in view");
  problem([](json& j) { j["datum_holes"][2]["id"] = "P1"; }, "datum_holes[2].id",
          "already used by datum_holes[0]");
  problem([](json& j) { j["gauge_heights_mm"][7] = 90.0; }, "gauge_heights_mm[7]",
          "below laser_calibration_lift_mm");
  problem([](json& j) { j["cell_name"] = ""; }, "cell_name", "must not be empty");
  problem([](json& j) { j["datum_holes"][0]["role"] = "fitt"; }, "datum_holes[0].role",
          "\"fit\" or \"check\"");
  problem([](json& j) { j["approach_axis"] = "y"; }, "approach_axis", "\"z\" or \"x\"");

  // A datum hole in the box but far from its base (a frame mistake).
  json far = t;
  CellConfig c = *CellConfigFromJson(t);
  c.workspace_min_mm = {-5000, -5000, -5000};
  c.workspace_max_mm = {5000, 5000, 5000};
  c.datum_holes[2].p_mm.x() -= 3500;
  bool found = false;
  for (const auto& p : CheckCellConfig(c)) {
    if (p.path == "datum_holes[2].p_mm" && p.message.find("more than 3000 mm") != std::string::npos)
      found = true;
  }
  CHECK(found);

  // Several problems are all reported, not only the first.
  json many = t;
  many["base_index"] = 40;
  many["image_width"] = 10;
  many["datum_holes"][1]["p_mm"][2] = 5200.0;
  CHECK(Check(many).problems.size() >= 3);
}

TEST_CASE("a session stored by older code (no workspace box, clearance, via poses) still loads") {
  json old = Template();
  for (const char* k : {"workspace_min_mm", "workspace_max_mm", "clearance_height_mm", "via_poses"})
    old.erase(k);
  auto c = CellConfigFromJson(old, CellConfigSource::kStoredSession);
  INFO((c.ok() ? "" : c.error().message));
  REQUIRE(c.ok());
  CHECK_FALSE(c->HasWorkspaceBox());
  CHECK(c->InWorkspace({1e5, -1e5, 3e5}));
  CHECK(c->clearance_height_mm == c->safety_height_mm + kMinClearanceMarginMm);
  CHECK(c->via_poses.empty());
  CHECK(c->Validate().ok());
  // The same text as a cell file: the new fields are required.
  const auto r = Check(old);
  CHECK_FALSE(r.ok());
  for (const char* k : {"workspace_min_mm", "workspace_max_mm", "clearance_height_mm"})
    CHECK(At(r, k));
  CHECK_FALSE(At(r, "via_poses"));
  // A stored configuration with a wrong type is still refused, with the path.
  old["datum_holes"][1]["p_mm"] = "here";
  auto bad = CellConfigFromJson(old);
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.find("datum_holes[1].p_mm") != std::string::npos);
}

TEST_CASE("the virtual cell's workspace box holds every pose the procedure commands") {
  // See cell_config_virtual_test.cpp (the whole procedure); here: the box is tight.
  const sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  const CellConfig c = CellConfigForVirtualCell(cell);
  CHECK(CheckCellConfig(c).empty());
  for (int k = 0; k < 3; ++k) CHECK(c.workspace_max_mm[k] - c.workspace_min_mm[k] < 2000.0);
}

TEST_CASE(
    "the part's temperature, datum tolerance and the robot's absolute accuracy: read, written, "
    "range-checked") {
  json t = Template();
  CHECK_FALSE(t.contains("part_delta_t_k"));  // none declared: not written
  t["datum_hole_tolerance_mm"] = 0.05;
  t["part_delta_t_k"] = 4.5;
  t["part_alpha_per_k"] = 23.1e-6;
  t["robot_abs_orientation_deg"] = 0.008;
  t["robot_abs_gradient_mm_per_m"] = 0.5;
  auto r = Check(t);
  INFO(AllLines(r));
  REQUIRE(r.ok());
  const CellConfig& c = r.loaded->config;
  CHECK(c.datum_hole_tolerance_mm == 0.05);
  CHECK(c.part_delta_t_k == 4.5);
  CHECK(c.part_alpha_per_k == 23.1e-6);
  CHECK(c.ThermalScale() == Approx(1 + 4.5 * 23.1e-6).epsilon(1e-15));
  CHECK(c.robot_abs_orientation_deg == 0.008);
  CHECK(c.robot_abs_gradient_mm_per_m == 0.5);
  CHECK(CellConfigToJson(c) == t);

  for (const auto& [key, value] :
       {std::pair{"datum_hole_tolerance_mm", -0.01}, std::pair{"part_delta_t_k", 250.0},
        std::pair{"part_alpha_per_k", 0.01}, std::pair{"robot_abs_orientation_deg", -1.0},
        std::pair{"robot_abs_gradient_mm_per_m", 50.0}}) {
    json bad = t;
    bad[key] = value;
    const auto b = Check(bad);
    INFO(key << ": " << AllLines(b));
    CHECK_FALSE(b.ok());
    REQUIRE(At(b, key));
  }
}
