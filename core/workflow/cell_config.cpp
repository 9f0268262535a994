#include "core/workflow/cell_config.h"

#include <cmath>
#include <set>

#include "core/session/json_codec.h"
#include "core/sim/virtual_cell.h"

namespace drillcal::workflow {

Status CellConfig::Validate() const {
  auto bad = [](const std::string& m) { return Status(MakeError(ErrorCode::kInvalidArgument, "cell configuration: " + m)); };
  if (image_width < 64 || image_height < 64) return bad("the image size must be at least 64 x 64 px");
  if (!std::isfinite(camera_mount_deg)) return bad("camera_mount_deg is not finite");
  if (!(camera_standoff_mm >= 0 && std::isfinite(camera_standoff_mm))) return bad("camera_standoff_mm must be >= 0");
  if (!(safety_height_mm > 0 && std::isfinite(safety_height_mm))) return bad("safety_height_mm must be positive");
  if (auto s = plate.Validate(); !s) return bad(s.error().message);
  for (double v : plate_calibration_pose.ToArray()) {
    if (!std::isfinite(v)) return bad("plate_calibration_pose has a non-finite value");
  }
  for (double v : nominal_base.ToArray()) {
    if (!std::isfinite(v)) return bad("nominal_base has a non-finite value");
  }
  for (const auto& m : direction_moves_mm) {
    if (!m.allFinite() || m.norm() < 0.5) return bad("every direction move must be at least 0.5 mm long");
  }
  if (direction_moves_mm.empty()) return bad("direction calibration needs at least one move");
  if (!(spindle_hole_diameter_mm > 0.2)) return bad("spindle_hole_diameter_mm must be above 0.2 mm");
  if (gauge_heights_mm.size() < 2) return bad("laser calibration needs at least two gauge heights");
  for (double g : gauge_heights_mm) {
    if (!(g >= 0 && g < laser_calibration_lift_mm)) return bad("gauge heights must be >= 0 and below laser_calibration_lift_mm");
  }
  if (laser_samples < 1 || laser_samples > 1000 || zero_samples < 1 || zero_samples > 1000) return bad("laser sample counts must be 1..1000");
  if (base_index < 1 || base_index > 32) return bad("base_index must be 1..32 (KUKA BASE_DATA[1..32])");
  if (datum_holes.size() < 2) return bad("the workpiece needs at least two datum holes");
  std::set<std::string> ids;
  for (const auto& h : datum_holes) {
    if (h.id.empty() || !ids.insert(h.id).second) return bad("datum hole ids must be unique and non-empty");
    if (!h.p_mm.allFinite()) return bad("datum hole '" + h.id + "' has a non-finite position");
    if (h.normal && std::abs(h.normal->norm() - 1.0) > 1e-3) return bad("datum hole '" + h.id + "' needs a unit normal");
  }
  if (!datum_holes.front().normal) return bad("the first datum hole needs its nominal surface normal (two-hole method)");
  for (const auto& p : program_holes) {
    if (!p.allFinite()) return bad("a program hole has a non-finite coordinate");
  }
  if (!(datum_hole_diameter_mm > 0.2)) return bad("datum_hole_diameter_mm must be above 0.2 mm");
  if (!(search_step_mm > 0) || search_rings < 0 || search_rings > 10) return bad("search_step_mm must be positive and search_rings 0..10");
  if (!(centring_tolerance_mm > 0) || max_centring_moves < 0) return bad("centring settings must be positive");
  if (!(normal_probe_offset_mm > 1)) return bad("normal_probe_offset_mm must be above 1 mm");
  if (!(hole_sigma_mm > 0) || !(normal_sigma_deg >= 0)) return bad("hole_sigma_mm must be positive, normal_sigma_deg >= 0");
  if (auto s = detector.Validate(); !s) return bad(s.error().message);
  return Ok{};
}

namespace {
using nlohmann::json;

json DetectorJson(const HoleDetectorOptions& d) {
  return {{"min_radius_px", d.min_radius_px}, {"max_radius_px", d.max_radius_px},   {"polarity", HolePolarityName(d.polarity)},
          {"min_contrast_grey", d.min_contrast_grey}, {"min_axis_ratio", d.min_axis_ratio}, {"max_model_error", d.max_model_error},
          {"fit_ellipse", d.fit_ellipse}};
}

json LimitsJson(const BaseAcceptanceLimits& l) {
  json j;
  to_json(j, l);
  return j;
}

template <typename T>
Status Get(const json& j, const char* key, T& out) {
  if (!j.contains(key)) return Ok{};
  try {
    out = j.at(key).get<T>();
  } catch (const std::exception&) {
    return MakeError(ErrorCode::kParse, std::string("cell configuration: '") + key + "' has the wrong type");
  }
  return Ok{};
}
}  // namespace

nlohmann::json CellConfigToJson(const CellConfig& c) {
  json moves = json::array();
  for (const auto& m : c.direction_moves_mm) moves.push_back({m.x(), m.y()});
  json program = json::array();
  for (const auto& p : c.program_holes) program.push_back({p.x(), p.y(), p.z()});
  json holes = json::array();
  for (const auto& h : c.datum_holes) {
    json jh;
    to_json(jh, h);
    holes.push_back(jh);
  }
  json plate, plate_pose, base;
  to_json(plate, c.plate);
  to_json(plate_pose, c.plate_calibration_pose);
  to_json(base, c.nominal_base);
  return {{"cell_name", c.cell_name},
          {"workpiece_name", c.workpiece_name},
          {"approach_axis", ToolApproachAxisName(c.approach_axis)},
          {"image_width", c.image_width},
          {"image_height", c.image_height},
          {"camera_mount_deg", c.camera_mount_deg},
          {"camera_standoff_mm", c.camera_standoff_mm},
          {"safety_height_mm", c.safety_height_mm},
          {"plate", plate},
          {"plate_calibration_pose", plate_pose},
          {"plate_rotation_in_view_deg", c.plate_rotation_in_view_deg},
          {"plate_rotation_tolerance_deg", c.plate_rotation_tolerance_deg},
          {"direction_moves_mm", moves},
          {"spindle_hole_sighting", c.spindle_hole_sighting},
          {"spindle_hole_diameter_mm", c.spindle_hole_diameter_mm},
          {"gauge_heights_mm", c.gauge_heights_mm},
          {"laser_calibration_lift_mm", c.laser_calibration_lift_mm},
          {"laser_samples", c.laser_samples},
          {"zero_samples", c.zero_samples},
          {"base_index", c.base_index},
          {"nominal_base", base},
          {"datum_holes", holes},
          {"program_holes", program},
          {"datum_hole_diameter_mm", c.datum_hole_diameter_mm},
          {"search_step_mm", c.search_step_mm},
          {"search_rings", c.search_rings},
          {"centring_tolerance_mm", c.centring_tolerance_mm},
          {"max_centring_moves", c.max_centring_moves},
          {"normal_probe_offset_mm", c.normal_probe_offset_mm},
          {"hole_sigma_mm", c.hole_sigma_mm},
          {"normal_sigma_deg", c.normal_sigma_deg},
          {"detector", DetectorJson(c.detector)},
          {"limits", LimitsJson(c.limits)}};
}

Result<CellConfig> CellConfigFromJson(const nlohmann::json& j) {
  if (!j.is_object()) return MakeError(ErrorCode::kParse, "cell configuration: must be a JSON object");
  static const std::set<std::string> known = {
      "cell_name", "workpiece_name", "approach_axis", "image_width", "image_height", "camera_mount_deg", "camera_standoff_mm",
      "safety_height_mm", "plate", "plate_calibration_pose", "plate_rotation_in_view_deg", "plate_rotation_tolerance_deg",
      "direction_moves_mm", "spindle_hole_sighting", "spindle_hole_diameter_mm", "gauge_heights_mm", "laser_calibration_lift_mm",
      "laser_samples", "zero_samples", "base_index", "nominal_base", "datum_holes", "program_holes", "datum_hole_diameter_mm",
      "search_step_mm", "search_rings", "centring_tolerance_mm", "max_centring_moves", "normal_probe_offset_mm", "hole_sigma_mm",
      "normal_sigma_deg", "detector", "limits"};
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!known.count(it.key())) return MakeError(ErrorCode::kParse, "cell configuration: unknown key '" + it.key() + "'");
  }
  CellConfig c;
  std::string axis = ToolApproachAxisName(c.approach_axis);
  for (Status s : {Get(j, "cell_name", c.cell_name), Get(j, "workpiece_name", c.workpiece_name), Get(j, "approach_axis", axis),
                   Get(j, "image_width", c.image_width), Get(j, "image_height", c.image_height),
                   Get(j, "camera_mount_deg", c.camera_mount_deg), Get(j, "camera_standoff_mm", c.camera_standoff_mm),
                   Get(j, "safety_height_mm", c.safety_height_mm), Get(j, "plate_rotation_in_view_deg", c.plate_rotation_in_view_deg),
                   Get(j, "plate_rotation_tolerance_deg", c.plate_rotation_tolerance_deg),
                   Get(j, "spindle_hole_sighting", c.spindle_hole_sighting), Get(j, "spindle_hole_diameter_mm", c.spindle_hole_diameter_mm),
                   Get(j, "gauge_heights_mm", c.gauge_heights_mm), Get(j, "laser_calibration_lift_mm", c.laser_calibration_lift_mm),
                   Get(j, "laser_samples", c.laser_samples), Get(j, "zero_samples", c.zero_samples), Get(j, "base_index", c.base_index),
                   Get(j, "datum_hole_diameter_mm", c.datum_hole_diameter_mm), Get(j, "search_step_mm", c.search_step_mm),
                   Get(j, "search_rings", c.search_rings), Get(j, "centring_tolerance_mm", c.centring_tolerance_mm),
                   Get(j, "max_centring_moves", c.max_centring_moves), Get(j, "normal_probe_offset_mm", c.normal_probe_offset_mm),
                   Get(j, "hole_sigma_mm", c.hole_sigma_mm), Get(j, "normal_sigma_deg", c.normal_sigma_deg)}) {
    if (!s) return s.error();
  }
  auto a = ParseToolApproachAxis(axis);
  if (!a) return MakeError(ErrorCode::kParse, "cell configuration: approach_axis must be \"x\" or \"z\"");
  c.approach_axis = *a;
  auto decode = [&](const char* key, auto& out) -> Status {
    if (!j.contains(key)) return Ok{};
    auto v = session::FromJson<std::decay_t<decltype(out)>>(j[key], std::string("cell configuration: ") + key);
    if (!v) return v.error();
    out = *v;
    return Ok{};
  };
  if (auto s = decode("plate", c.plate); !s) return s.error();
  if (auto s = decode("plate_calibration_pose", c.plate_calibration_pose); !s) return s.error();
  if (auto s = decode("nominal_base", c.nominal_base); !s) return s.error();
  if (j.contains("datum_holes")) {
    if (!j["datum_holes"].is_array()) return MakeError(ErrorCode::kParse, "cell configuration: datum_holes must be an array");
    c.datum_holes.clear();
    for (size_t i = 0; i < j["datum_holes"].size(); ++i) {
      auto h = session::FromJson<Hole>(j["datum_holes"][i], "cell configuration: datum_holes[" + std::to_string(i) + "]");
      if (!h) return h.error();
      c.datum_holes.push_back(*h);
    }
  }
  if (auto s = decode("limits", c.limits); !s) return s.error();
  if (j.contains("direction_moves_mm")) {
    c.direction_moves_mm.clear();
    for (const auto& m : j["direction_moves_mm"]) {
      if (!m.is_array() || m.size() != 2 || !m[0].is_number() || !m[1].is_number()) {
        return MakeError(ErrorCode::kParse, "cell configuration: direction_moves_mm must be [[x, y], ...]");
      }
      c.direction_moves_mm.emplace_back(m[0].get<double>(), m[1].get<double>());
    }
  }
  if (j.contains("program_holes")) {
    c.program_holes.clear();
    for (const auto& p : j["program_holes"]) {
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number()) {
        return MakeError(ErrorCode::kParse, "cell configuration: program_holes must be [[x, y, z], ...]");
      }
      c.program_holes.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    }
  }
  if (j.contains("detector")) {
    const json& d = j["detector"];
    std::string pol = HolePolarityName(c.detector.polarity);
    for (Status s : {Get(d, "min_radius_px", c.detector.min_radius_px), Get(d, "max_radius_px", c.detector.max_radius_px),
                     Get(d, "polarity", pol), Get(d, "min_contrast_grey", c.detector.min_contrast_grey),
                     Get(d, "min_axis_ratio", c.detector.min_axis_ratio), Get(d, "max_model_error", c.detector.max_model_error),
                     Get(d, "fit_ellipse", c.detector.fit_ellipse)}) {
      if (!s) return s.error();
    }
    auto p = ParseHolePolarity(pol);
    if (!p) return MakeError(ErrorCode::kParse, "cell configuration: detector.polarity: " + p.error().message);
    c.detector.polarity = *p;
  }
  if (auto s = c.Validate(); !s) return s.error();
  return c;
}

CellConfig CellConfigForVirtualCell(const sim::VirtualCell& cell) {
  const sim::VirtualCellConfig& v = cell.config();
  CellConfig c;
  c.cell_name = "virtual cell (simulation)";
  c.workpiece_name = "demo panel, 4 datum holes";
  c.approach_axis = v.head.approach_axis;
  c.image_width = v.head.image_width;
  c.image_height = v.head.image_height;
  c.camera_mount_deg = v.head.camera_mount_deg;
  c.camera_standoff_mm = v.head.camera_standoff_mm;
  c.safety_height_mm = v.head.safety_height_mm;
  c.plate = v.plate;
  c.plate_calibration_pose = cell.PlateCalibrationPose();
  c.plate_rotation_in_view_deg = v.plate_rotation_in_view_deg;
  c.spindle_hole_diameter_mm = v.spindle_hole_diameter_mm;
  c.gauge_heights_mm = v.gauge_heights_mm;
  c.laser_calibration_lift_mm = v.laser_calibration_lift_mm;
  c.nominal_base = v.nominal_base;
  c.datum_holes = cell.NominalDatumHolesInBase();
  c.program_holes = cell.NominalProgramHolesInBase();
  c.datum_hole_diameter_mm = v.datum_hole_diameter_mm;
  c.detector.min_radius_px = 10;
  c.detector.max_radius_px = 200;
  c.detector.polarity = HolePolarity::kDark;
  return c;
}

}  // namespace drillcal::workflow
