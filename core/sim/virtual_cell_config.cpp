#include "core/sim/virtual_cell_config.h"

#include "core/basedetect/hole.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <type_traits>

namespace drillcal::sim {

Status HeadTruth::Validate() const {
  auto bad = [](const std::string& m) {
    return Status(MakeError(ErrorCode::kInvalidArgument, "scenario: head: " + m));
  };
  if (image_width < 64 || image_height < 64 || image_width > 10000 || image_height > 10000)
    return bad("image size must be 64..10000 px");
  if (!(px_per_mm > 1 && px_per_mm < 1000)) return bad("px_per_mm must be in (1, 1000)");
  if (!principal_point_px.allFinite() || !spindle_from_camera_mm.allFinite() ||
      !laser_spot_mm.allFinite())
    return bad("a position is not finite");
  if (!std::isfinite(camera_mount_deg) || !(std::abs(camera_rotation_deg) < 20))
    return bad("camera rotation must be within +/-20 deg");
  if (!(camera_standoff_mm >= 0 && std::isfinite(camera_standoff_mm)))
    return bad("camera_standoff_mm must be >= 0");
  if (!(laser_beam_angle_deg > 30 && laser_beam_angle_deg <= 90))
    return bad("laser_beam_angle_deg must be in (30, 90]");
  if (!std::isfinite(laser_azimuth_deg)) return bad("laser_azimuth_deg is not finite");
  if (!(laser_spot_distance_mm > 10 && laser_reference_mm > 10 && laser_range_mm > 1))
    return bad("laser distances must be positive");
  if (!(safety_height_mm > 0 && safety_height_mm < 500))
    return bad("safety_height_mm must be in (0, 500)");
  return Ok{};
}

namespace {

HoleList DefaultDatumHoles() {
  // A flat panel (workpiece z = 0, normals into the part) with a 1.5 mm step under P4.
  HoleList h;
  auto add = [&](const char* id, double x, double y, double z, HoleRole role) {
    Hole hole;
    hole.id = id;
    hole.p_mm = {x, y, z};
    hole.normal = Eigen::Vector3d(0, 0, 1);
    hole.role = role;
    h.push_back(hole);
  };
  add("P1", 0, 0, 0, HoleRole::kFit);
  add("P2", 600, 0, 0, HoleRole::kFit);
  add("P3", 0, 400, 0, HoleRole::kFit);
  add("P4", 600, 400, 1.5, HoleRole::kCheck);
  return h;
}

std::vector<Eigen::Vector3d> DefaultProgramHoles() {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 3; ++j) p.emplace_back(100.0 + 133.0 * i, 80.0 + 120.0 * j, 0.0);
  }
  return p;
}

}  // namespace

VirtualCellConfig VirtualCellConfig::Default() {
  VirtualCellConfig c;
  c.plate = PaperFiveHolePlate();
  c.plate.hole_diameter_mm = 1.5;  // 37.6 px radius at 50.11 px/mm
  c.datum_holes = DefaultDatumHoles();
  c.program_holes = DefaultProgramHoles();
  return c;
}

Status VirtualCellConfig::Validate() const {
  if (auto s = head.Validate(); !s) return s;
  if (auto s = plate.Validate(); !s)
    return MakeError(s.error().code, "scenario: " + s.error().message);
  auto bad = [](const std::string& m) {
    return Status(MakeError(ErrorCode::kInvalidArgument, "scenario: " + m));
  };
  for (const auto& a : {plate_pose, nominal_base, installation_error}) {
    for (double v : a.ToArray()) {
      if (!std::isfinite(v)) return bad("a pose has a non-finite value");
    }
  }
  if (datum_holes.size() < 3) return bad("the workpiece needs at least three datum holes");
  std::set<std::string> ids;
  for (const auto& h : datum_holes) {
    if (h.id.empty() || !ids.insert(h.id).second)
      return bad("datum hole ids must be unique and non-empty");
    if (!h.p_mm.allFinite() || !h.normal || std::abs(h.normal->norm() - 1) > 1e-6)
      return bad("datum hole '" + h.id + "' needs a finite position and a unit normal");
  }
  for (const auto& p : program_holes) {
    if (!p.allFinite()) return bad("a program hole is not finite");
  }
  if (!(datum_hole_diameter_mm > 0.2 && datum_hole_diameter_mm < 20))
    return bad("datum_hole_diameter_mm must be in (0.2, 20)");
  // Two datum holes closer than a hole diameter would overlap: not two holes of a real part.
  for (size_t i = 0; i < datum_holes.size(); ++i) {
    for (size_t k = i + 1; k < datum_holes.size(); ++k) {
      const double d = (datum_holes[i].p_mm - datum_holes[k].p_mm).norm();
      if (d < datum_hole_diameter_mm) {
        char text[64];
        std::snprintf(text, sizeof(text), "%.3g mm", d);
        return bad("datum holes '" + datum_holes[i].id + "' and '" + datum_holes[k].id + "' are " +
                   text + " apart, less than a hole diameter: they would overlap");
      }
    }
  }
  if (!(spindle_hole_diameter_mm > 0.2 && spindle_hole_diameter_mm < 30))
    return bad("spindle_hole_diameter_mm must be in (0.2, 30)");
  if (gauge_heights_mm.size() < 2)
    return bad("the laser calibration needs at least two gauge heights");
  for (double g : gauge_heights_mm) {
    if (!(g >= 0 && g < laser_calibration_lift_mm))
      return bad("gauge heights must be >= 0 and below laser_calibration_lift_mm");
  }
  if (!(noise.robot_repeatability_mm >= 0 && noise.robot_orientation_deg >= 0 &&
        noise.image_noise_grey >= 0 && noise.blur_sigma_px >= 0 && noise.laser_noise_mm >= 0 &&
        noise.illumination_gradient >= 0 && noise.illumination_gradient < 0.9)) {
    return bad("noise values must be >= 0 (illumination gradient below 0.9)");
  }
  return Ok{};
}

HeadCalibration TrueHeadCalibration(const VirtualCellConfig& c) {
  const HeadTruth& h = c.head;
  HeadCalibration cal;
  cal.approach_axis = h.approach_axis;
  cal.px_per_mm = h.px_per_mm;
  cal.image_centre_px = {(h.image_width - 1) / 2.0, (h.image_height - 1) / 2.0};
  // Visual coordinates are measured from the configured image centre, so the principal point's
  // offset from it is part of the spindle position.
  cal.spindle_in_visual_mm =
      h.spindle_from_camera_mm + (h.principal_point_px - cal.image_centre_px) / h.px_per_mm;
  cal.camera_mount_deg = h.camera_mount_deg;
  cal.camera_rotation_deg = h.camera_rotation_deg;
  cal.laser_beam_angle_deg = h.laser_beam_angle_deg;
  cal.laser_reading_sign = -1.0;
  cal.laser_zero_mm = h.laser_spot_distance_mm - h.laser_reference_mm;
  cal.safety_height_mm = h.safety_height_mm;
  cal.camera_standoff_mm = h.camera_standoff_mm;
  return cal;
}

Rigid3 TrueActualFromNominal(const VirtualCellConfig& c) {
  const Rigid3 b = RigidFromXyzAbc(c.nominal_base);
  return b * RigidFromXyzAbc(c.installation_error) * b.inverse();
}

// ------------------------------------------------------------------------------------------------
// JSON
namespace {

using nlohmann::json;

// Reads fields of one JSON object and reports unknown keys.
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string where) : j_(j), where_(std::move(where)) {}
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  template <typename T>
  void Num(const char* key, T& v) {
    if (!Has(key)) return;
    if (!j_[key].is_number()) return Fail(std::string(key) + " must be a number");
    if constexpr (std::is_integral_v<T>) {
      // Whole numbers are checked against T's range: casting 1e111 or -1 to the int image size or
      // the unsigned seed is undefined behaviour, and a seed of 2^63 + 1 must keep its digits.
      const json& n = j_[key];
      const std::string out_of_range = std::string(key) + " is out of range";
      if (n.is_number_unsigned()) {
        const uint64_t u = n.get<uint64_t>();
        if (u > static_cast<uint64_t>(std::numeric_limits<T>::max())) return Fail(out_of_range);
        v = static_cast<T>(u);
      } else if (n.is_number_integer()) {
        const int64_t i = n.get<int64_t>();
        if (i < static_cast<int64_t>(std::numeric_limits<T>::min()) ||
            (i > 0 &&
             static_cast<uint64_t>(i) > static_cast<uint64_t>(std::numeric_limits<T>::max())))
          return Fail(out_of_range);
        v = static_cast<T>(i);
      } else {
        const double d = n.get<double>();
        if (!(std::isfinite(d) && d == std::floor(d)))
          return Fail(std::string(key) + " must be a whole number");
        // [min, max + 1): both bounds are powers of two (or 0), exact as doubles.
        const double low = static_cast<double>(std::numeric_limits<T>::min());
        const double high = (static_cast<double>(std::numeric_limits<T>::max() / 2) + 1.0) * 2.0;
        if (!(d >= low && d < high)) return Fail(out_of_range);
        v = static_cast<T>(d);
      }
    } else {
      const double d = j_[key].get<double>();
      if (!std::isfinite(d)) return Fail(std::string(key) + " is not finite");
      v = static_cast<T>(d);
    }
  }
  void Vec(const char* key, Eigen::Ref<Eigen::VectorXd> v) {
    if (!Has(key)) return;
    const json& a = j_[key];
    if (!a.is_array() || static_cast<long>(a.size()) != v.size())
      return Fail(std::string(key) + " must be an array of " + std::to_string(v.size()) +
                  " numbers");
    for (long i = 0; i < v.size(); ++i) {
      if (!a[i].is_number()) return Fail(std::string(key) + " must contain numbers");
      v(i) = a[i].get<double>();
    }
  }
  void Pose(const char* key, XyzAbc& p) {
    Eigen::Matrix<double, 6, 1> v;
    const auto a = p.ToArray();
    for (int i = 0; i < 6; ++i) v(i) = a[i];
    Vec(key, v);
    p = XyzAbc{v(0), v(1), v(2), v(3), v(4), v(5)};
  }
  bool Has(const char* key) {
    used_.insert(key);
    return j_.contains(key);
  }
  void Fail(const std::string& m) {
    if (error_.empty()) error_ = where_ + ": " + m;
  }
  void CheckUnknown() {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!used_.count(it.key())) Fail("unknown key '" + it.key() + "'");
    }
  }
  const json& j() const { return j_; }

 private:
  const json& j_;
  std::string where_;
  std::string error_;
  std::set<std::string> used_;
};

json Arr(const Eigen::VectorXd& v) {
  json a = json::array();
  for (long i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}
json PoseJson(const XyzAbc& p) {
  const auto a = p.ToArray();
  return json(std::vector<double>(a.begin(), a.end()));
}

}  // namespace

nlohmann::json VirtualCellConfigToJson(const VirtualCellConfig& c) {
  const HeadTruth& h = c.head;
  json head = {{"approach_axis", ToolApproachAxisName(h.approach_axis)},
               {"image_width", h.image_width},
               {"image_height", h.image_height},
               {"px_per_mm", h.px_per_mm},
               {"principal_point_px", Arr(h.principal_point_px)},
               {"spindle_from_camera_mm", Arr(h.spindle_from_camera_mm)},
               {"camera_mount_deg", h.camera_mount_deg},
               {"camera_rotation_deg", h.camera_rotation_deg},
               {"camera_standoff_mm", h.camera_standoff_mm},
               {"laser_beam_angle_deg", h.laser_beam_angle_deg},
               {"laser_azimuth_deg", h.laser_azimuth_deg},
               {"laser_spot_mm", Arr(h.laser_spot_mm)},
               {"laser_spot_distance_mm", h.laser_spot_distance_mm},
               {"laser_reference_mm", h.laser_reference_mm},
               {"laser_range_mm", h.laser_range_mm},
               {"safety_height_mm", h.safety_height_mm}};
  const NoiseModel& n = c.noise;
  json noise = {{"robot_repeatability_mm", n.robot_repeatability_mm},
                {"robot_orientation_deg", n.robot_orientation_deg},
                {"image_noise_grey", n.image_noise_grey},
                {"blur_sigma_px", n.blur_sigma_px},
                {"illumination_gradient", n.illumination_gradient},
                {"laser_noise_mm", n.laser_noise_mm},
                {"seed", n.seed}};
  json holes = json::array();
  for (const auto& d : c.datum_holes) {
    holes.push_back({{"id", d.id},
                     {"p_mm", Arr(d.p_mm)},
                     {"normal", Arr(*d.normal)},
                     {"role", HoleRoleName(d.role)}});
  }
  json program = json::array();
  for (const auto& p : c.program_holes) program.push_back(Arr(p));
  return {{"head", head},
          {"noise", noise},
          {"plate_pose", PoseJson(c.plate_pose)},
          {"plate_rotation_in_view_deg", c.plate_rotation_in_view_deg},
          {"spindle_hole_diameter_mm", c.spindle_hole_diameter_mm},
          {"nominal_base", PoseJson(c.nominal_base)},
          {"installation_error", PoseJson(c.installation_error)},
          {"datum_holes", holes},
          {"program_holes", program},
          {"datum_hole_diameter_mm", c.datum_hole_diameter_mm},
          {"gauge_heights_mm", c.gauge_heights_mm},
          {"laser_calibration_lift_mm", c.laser_calibration_lift_mm}};
}

Result<VirtualCellConfig> VirtualCellConfigFromJson(const nlohmann::json& j) {
  if (!j.is_object())
    return MakeError(ErrorCode::kParse, "scenario: the top level must be a JSON object");
  VirtualCellConfig c = VirtualCellConfig::Default();
  ObjectReader top(j, "scenario");
  if (top.Has("head")) {
    if (!j["head"].is_object())
      return MakeError(ErrorCode::kParse, "scenario: head must be an object");
    ObjectReader r(j["head"], "scenario: head");
    HeadTruth& h = c.head;
    if (r.Has("approach_axis")) {
      auto a = j["head"]["approach_axis"].is_string()
                   ? ParseToolApproachAxis(j["head"]["approach_axis"].get<std::string>())
                   : std::nullopt;
      if (!a)
        r.Fail("approach_axis must be \"x\" or \"z\"");
      else
        h.approach_axis = *a;
    }
    r.Num("image_width", h.image_width);
    r.Num("image_height", h.image_height);
    r.Num("px_per_mm", h.px_per_mm);
    r.Vec("principal_point_px", h.principal_point_px);
    r.Vec("spindle_from_camera_mm", h.spindle_from_camera_mm);
    r.Num("camera_mount_deg", h.camera_mount_deg);
    r.Num("camera_rotation_deg", h.camera_rotation_deg);
    r.Num("camera_standoff_mm", h.camera_standoff_mm);
    r.Num("laser_beam_angle_deg", h.laser_beam_angle_deg);
    r.Num("laser_azimuth_deg", h.laser_azimuth_deg);
    r.Vec("laser_spot_mm", h.laser_spot_mm);
    r.Num("laser_spot_distance_mm", h.laser_spot_distance_mm);
    r.Num("laser_reference_mm", h.laser_reference_mm);
    r.Num("laser_range_mm", h.laser_range_mm);
    r.Num("safety_height_mm", h.safety_height_mm);
    r.CheckUnknown();
    if (!r.ok()) return MakeError(ErrorCode::kParse, r.error());
  }
  if (top.Has("noise")) {
    if (!j["noise"].is_object())
      return MakeError(ErrorCode::kParse, "scenario: noise must be an object");
    ObjectReader r(j["noise"], "scenario: noise");
    NoiseModel& n = c.noise;
    r.Num("robot_repeatability_mm", n.robot_repeatability_mm);
    r.Num("robot_orientation_deg", n.robot_orientation_deg);
    r.Num("image_noise_grey", n.image_noise_grey);
    r.Num("blur_sigma_px", n.blur_sigma_px);
    r.Num("illumination_gradient", n.illumination_gradient);
    r.Num("laser_noise_mm", n.laser_noise_mm);
    r.Num("seed", n.seed);
    r.CheckUnknown();
    if (!r.ok()) return MakeError(ErrorCode::kParse, r.error());
  }
  top.Pose("plate_pose", c.plate_pose);
  top.Num("plate_rotation_in_view_deg", c.plate_rotation_in_view_deg);
  top.Num("spindle_hole_diameter_mm", c.spindle_hole_diameter_mm);
  top.Pose("nominal_base", c.nominal_base);
  top.Pose("installation_error", c.installation_error);
  top.Num("datum_hole_diameter_mm", c.datum_hole_diameter_mm);
  top.Num("laser_calibration_lift_mm", c.laser_calibration_lift_mm);
  if (top.Has("gauge_heights_mm")) {
    const json& g = j["gauge_heights_mm"];
    if (!g.is_array())
      return MakeError(ErrorCode::kParse, "scenario: gauge_heights_mm must be an array of numbers");
    c.gauge_heights_mm.clear();
    for (const auto& v : g) {
      if (!v.is_number())
        return MakeError(ErrorCode::kParse,
                         "scenario: gauge_heights_mm must be an array of numbers");
      c.gauge_heights_mm.push_back(v.get<double>());
    }
  }
  if (top.Has("datum_holes")) {
    const json& a = j["datum_holes"];
    if (!a.is_array())
      return MakeError(ErrorCode::kParse, "scenario: datum_holes must be an array");
    c.datum_holes.clear();
    for (size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_object())
        return MakeError(ErrorCode::kParse,
                         "scenario: datum_holes[" + std::to_string(i) + "] must be an object");
      ObjectReader r(a[i], "scenario: datum_holes[" + std::to_string(i) + "]");
      Hole h;
      if (r.Has("id") && a[i]["id"].is_string()) h.id = a[i]["id"].get<std::string>();
      Eigen::Vector3d p = Eigen::Vector3d::Zero(), n(0, 0, 1);
      r.Vec("p_mm", p);
      r.Vec("normal", n);
      h.p_mm = p;
      if (n.norm() > 0) h.normal = n.normalized();
      if (r.Has("role")) {
        const std::string role = a[i]["role"].is_string() ? a[i]["role"].get<std::string>() : "";
        if (role == "check")
          h.role = HoleRole::kCheck;
        else if (role != "fit")
          r.Fail("role must be \"fit\" or \"check\"");
      }
      r.CheckUnknown();
      if (!r.ok()) return MakeError(ErrorCode::kParse, r.error());
      c.datum_holes.push_back(h);
    }
  }
  if (top.Has("program_holes")) {
    const json& a = j["program_holes"];
    if (!a.is_array())
      return MakeError(ErrorCode::kParse, "scenario: program_holes must be an array of [x, y, z]");
    c.program_holes.clear();
    for (const auto& p : a) {
      if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
          !p[2].is_number()) {
        return MakeError(ErrorCode::kParse,
                         "scenario: program_holes must be an array of [x, y, z]");
      }
      c.program_holes.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    }
  }
  top.CheckUnknown();
  if (!top.ok()) return MakeError(ErrorCode::kParse, top.error());
  if (auto s = c.Validate(); !s) return s.error();
  return c;
}

Result<VirtualCellConfig> LoadScenarioFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return MakeError(ErrorCode::kIo, path + ": cannot open the scenario file");
  std::stringstream ss;
  ss << f.rdbuf();
  json j = json::parse(ss.str(), nullptr, false);
  if (j.is_discarded()) return MakeError(ErrorCode::kParse, path + ": is not valid JSON");
  auto c = VirtualCellConfigFromJson(j);
  if (!c) return MakeError(c.error().code, path + ": " + c.error().message);
  return c;
}

}  // namespace drillcal::sim
