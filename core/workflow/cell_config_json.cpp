// The JSON form of a cell configuration: writing (CellConfigToJson) and the strict reader that
// names every problem by its JSON path (DecodeCellConfig), with the table of every key.
#include "core/codec/json_codec.h"
#include "core/common/format.h"
#include "core/common/text.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/json_positions.h"

#include <algorithm>
#include <cmath>

namespace drillcal::workflow {

namespace {
using nlohmann::json;

json DetectorJson(const HoleDetectorOptions& d) {
  return {{"min_radius_px", d.min_radius_px},
          {"max_radius_px", d.max_radius_px},
          {"polarity", HolePolarityName(d.polarity)},
          {"min_contrast_grey", d.min_contrast_grey},
          {"min_axis_ratio", d.min_axis_ratio},
          {"max_model_error", d.max_model_error},
          {"fit_ellipse", d.fit_ellipse}};
}

json LimitsJson(const BaseAcceptanceLimits& l) {
  json j;
  to_json(j, l);
  return j;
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
  json via = json::array();
  for (const auto& v : c.via_poses) via.push_back(codec::ToJson(v));
  json plate, plate_pose, base;
  to_json(plate, c.plate);
  to_json(plate_pose, c.plate_calibration_pose);
  to_json(base, c.nominal_base);
  json out = {{"cell_name", c.cell_name},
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
              {"repeats_per_hole", c.repeats_per_hole},
              {"program_hole_tolerance_mm", c.program_hole_tolerance_mm},
              {"normal_probe_offset_mm", c.normal_probe_offset_mm},
              {"hole_sigma_mm", c.hole_sigma_mm},
              {"robot_orientation_deg", c.robot_orientation_deg},
              {"normal_sigma_deg", c.normal_sigma_deg},
              {"detector", DetectorJson(c.detector)},
              {"limits", LimitsJson(c.limits)},
              {"workspace_min_mm", codec::JsonFromVector3(c.workspace_min_mm)},
              {"workspace_max_mm", codec::JsonFromVector3(c.workspace_max_mm)},
              {"clearance_height_mm", c.clearance_height_mm},
              {"via_poses", via}};
  // Written only when declared: a stored session keeps "nothing declared" (the paper's gates).
  if (c.robot_repeatability_mm) out["robot_repeatability_mm"] = *c.robot_repeatability_mm;
  // The nominal data's tolerance and the part temperature likewise (0 = not declared).
  if (c.datum_hole_tolerance_mm != 0) out["datum_hole_tolerance_mm"] = c.datum_hole_tolerance_mm;
  if (c.program_hole_form_mm != 0) out["program_hole_form_mm"] = c.program_hole_form_mm;
  if (c.robot_abs_orientation_deg != 0)
    out["robot_abs_orientation_deg"] = c.robot_abs_orientation_deg;
  if (c.robot_abs_gradient_mm_per_m != 0)
    out["robot_abs_gradient_mm_per_m"] = c.robot_abs_gradient_mm_per_m;
  if (c.part_delta_t_k != 0) out["part_delta_t_k"] = c.part_delta_t_k;
  if (c.part_alpha_per_k != 0) out["part_alpha_per_k"] = c.part_alpha_per_k;
  // Written only when there are zones: a single-frame configuration stays as it was.
  if (!c.zones.empty()) {
    json zones = json::array();
    for (const CompensationZone& z : c.zones) {
      json jz = {{"name", z.name},
                 {"base_index", z.base_index},
                 {"datum_holes", z.datum_hole_ids},
                 {"program_holes", z.program_holes},
                 {"method", BaseMethodName(z.method)}};
      if (z.nominal_base) jz["nominal_base"] = codec::ToJson(*z.nominal_base);
      if (z.form_mm != 0) jz["form_mm"] = z.form_mm;
      zones.push_back(jz);
    }
    out["zones"] = zones;
  }
  return out;
}

// ------------------------------------------------------------------------------------------------
// Reading (strict, every problem named by its JSON path)
namespace {

// Whether a key must be there: always (also in a stored configuration), in a cell file, or never.
enum class Need { kAlways, kInFile, kOptional };

struct KeySpec {
  const char* path;  // "[]" stands for any array element
  Need need;
  const char* hint;  // what the value is, for the "missing" message
  bool pose = false;
};

// Every key of a cell configuration (docs/CELL_CONFIG.md documents each one).
const KeySpec kKeys[] = {
    {"cell_name", Need::kInFile, DRILLCAL_TEXT("the name of the cell this file describes")},
    {"workpiece_name", Need::kInFile,
     DRILLCAL_TEXT("the workpiece (part number) of the datum holes")},
    {"approach_axis", Need::kInFile,
     DRILLCAL_TEXT("\"z\" or \"x\": the tool axis that lies along the spindle")},
    {"image_width", Need::kInFile, DRILLCAL_TEXT("the camera's image width, px")},
    {"image_height", Need::kInFile, DRILLCAL_TEXT("the camera's image height, px")},
    {"camera_mount_deg", Need::kInFile,
     DRILLCAL_TEXT("the camera's nominal rotation about head +Z, deg")},
    {"camera_standoff_mm", Need::kInFile,
     DRILLCAL_TEXT("the optical centre's distance from the surface, mm (0: telecentric lens)")},
    {"safety_height_mm", Need::kInFile,
     DRILLCAL_TEXT("the TCP-to-surface distance when measuring, mm")},
    {"clearance_height_mm", Need::kInFile,
     DRILLCAL_TEXT("the TCP's distance from the part surface for moves between holes, mm")},
    {"workspace_min_mm", Need::kInFile,
     DRILLCAL_TEXT("the lower corner [x, y, z] of the box the TCP must stay in (robot base, mm)")},
    {"workspace_max_mm", Need::kInFile,
     DRILLCAL_TEXT("the upper corner [x, y, z] of the box the TCP must stay in (robot base, mm)")},
    {"via_poses", Need::kOptional, "poses between the plate and the part", true},
    {"plate", Need::kInFile,
     DRILLCAL_TEXT("the calibration plate {name, holes, spindle_hole_mm, ...}")},
    {"plate.name", Need::kAlways, DRILLCAL_TEXT("the plate's name")},
    {"plate.holes", Need::kAlways,
     DRILLCAL_TEXT("the plate's camera holes [{id, p_mm}, ...], P1 first")},
    {"plate.holes[].id", Need::kAlways, DRILLCAL_TEXT("the hole's id (\"P1\", ...)")},
    {"plate.holes[].p_mm", Need::kAlways,
     DRILLCAL_TEXT("the hole's position [x, y] in the plate frame, mm")},
    {"plate.holes[].diameter_mm", Need::kOptional, "the hole's diameter, mm"},
    {"plate.hole_diameter_mm", Need::kOptional, "the camera holes' diameter, mm"},
    {"plate.spindle_hole_mm", Need::kAlways,
     DRILLCAL_TEXT("the spindle centre hole's position [x, y] in the plate frame, mm")},
    {"plate.spacing_tolerance_mm", Need::kOptional, "the hole positions' tolerance, mm"},
    {"plate_calibration_pose", Need::kInFile,
     DRILLCAL_TEXT("the taught plate pose {x, y, z, a, b, c} (base_from_tool, mm/deg)"), true},
    {"plate_rotation_in_view_deg", Need::kInFile,
     DRILLCAL_TEXT("the plate's rotation in the camera image at the taught plate pose, deg")},
    {"plate_rotation_tolerance_deg", Need::kOptional, "tolerance of that rotation, deg"},
    {"direction_moves_mm", Need::kInFile,
     DRILLCAL_TEXT("the direction calibration's moves [[x, y], ...], mm")},
    {"spindle_hole_sighting", Need::kInFile,
     DRILLCAL_TEXT("true or false: also sight the spindle centre hole with the camera")},
    {"spindle_hole_diameter_mm", Need::kOptional, "the spindle centre hole's diameter, mm"},
    {"gauge_heights_mm", Need::kInFile,
     DRILLCAL_TEXT("the gauge block heights of the laser calibration, mm")},
    {"laser_calibration_lift_mm", Need::kInFile,
     DRILLCAL_TEXT("the lift above the taught plate pose for the gauge series, mm")},
    {"laser_samples", Need::kOptional, "readings averaged per laser measurement"},
    {"zero_samples", Need::kOptional, "readings averaged for the laser zero"},
    {"base_index", Need::kInFile, DRILLCAL_TEXT("n of the program's BASE_DATA[n], 1..32")},
    {"nominal_base", Need::kInFile,
     DRILLCAL_TEXT("BASE_DATA[n] of the robot program {x, y, z, a, b, c} (robot base, mm/deg)"),
     true},
    {"datum_holes", Need::kInFile,
     DRILLCAL_TEXT("the nominal datum holes [{id, p_mm, normal}, ...] in robot base coordinates")},
    {"datum_holes[].id", Need::kAlways, DRILLCAL_TEXT("the hole's id (\"P1\", ...)")},
    {"datum_holes[].p_mm", Need::kAlways,
     DRILLCAL_TEXT("the hole's position [x, y, z], robot base, mm")},
    {"datum_holes[].normal", Need::kOptional, "the unit surface normal into the part"},
    {"datum_holes[].weight", Need::kOptional, "the hole's weight in least squares"},
    {"datum_holes[].role", Need::kOptional, "\"fit\" or \"check\""},
    {"program_holes", Need::kOptional, "the program's holes [[x, y, z], ...], robot base, mm"},
    {"datum_hole_diameter_mm", Need::kOptional, "the datum holes' diameter, mm"},
    {"search_step_mm", Need::kInFile, DRILLCAL_TEXT("the spiral search's step, mm")},
    {"search_rings", Need::kInFile, DRILLCAL_TEXT("the spiral search's rings, 0..10")},
    {"centring_tolerance_mm", Need::kOptional, "re-centre until the hole is this close, mm"},
    {"max_centring_moves", Need::kOptional, "the most re-centring moves per hole"},
    {"repeats_per_hole", Need::kOptional,
     "captures of every datum hole, each from an independent approach move, 1..10"},
    {"program_hole_tolerance_mm", Need::kOptional,
     "the part's tolerance at the program holes (radial), mm: what the plan is judged against"},
    {"normal_probe_offset_mm", Need::kInFile,
     DRILLCAL_TEXT("the radius of the laser probes around the first datum hole, mm")},
    {"hole_sigma_mm", Need::kOptional,
     "a measured hole's per-axis uncertainty when the calibration has none, mm"},
    {"robot_repeatability_mm", Need::kOptional,
     "the robot's ISO 9283 pose repeatability RP (datasheet), mm"},
    {"robot_orientation_deg", Need::kOptional,
     "the robot's 1-sigma orientation scatter per axis, deg"},
    {"normal_sigma_deg", Need::kOptional, "the smallest uncertainty of a measured normal, deg"},
    {"robot_abs_orientation_deg", Need::kOptional,
     "the robot's absolute orientation error, 1 sigma per axis (laser-tracker survey), deg"},
    {"robot_abs_gradient_mm_per_m", Need::kOptional,
     "how fast the robot's absolute position error changes, 1 sigma per component, mm per m"},
    {"datum_hole_tolerance_mm", Need::kOptional,
     "the datum holes' position tolerance on the part (+/-, 2 sigma), mm"},
    {"program_hole_form_mm", Need::kOptional,
     "the part's form at the program holes, off a rigid body (+/-, 2 sigma), mm"},
    {"part_delta_t_k", Need::kOptional, "the part's temperature above 20 degC, K"},
    {"part_alpha_per_k", Need::kOptional, "the part's linear expansion coefficient, 1/K"},
    {"zones", Need::kOptional,
     "the part's local compensation zones [{name, base_index, datum_holes, program_holes}, ...]"},
    {"zones[].name", Need::kAlways, DRILLCAL_TEXT("the zone's name")},
    {"zones[].base_index", Need::kAlways, DRILLCAL_TEXT("n of the zone's BASE_DATA[n], 1..32")},
    {"zones[].datum_holes", Need::kAlways,
     DRILLCAL_TEXT("the ids of the zone's datum holes [\"P1\", ...]")},
    {"zones[].program_holes", Need::kAlways,
     DRILLCAL_TEXT("the zone's program holes as indices into program_holes [0, 1, ...]")},
    {"zones[].method", Need::kOptional, "\"lsq\", \"direct\" or \"two-hole\": the zone's frame"},
    {"zones[].nominal_base", Need::kOptional,
     "the zone's programmed base {x, y, z, a, b, c} (robot base, mm/deg)", true},
    {"zones[].form_mm", Need::kOptional,
     "the part's form inside the zone, off a rigid body (+/-, 2 sigma), mm"},
    {"detector", Need::kOptional, "the hole detector's settings"},
    {"detector.min_radius_px", Need::kOptional, "smallest hole radius, px"},
    {"detector.max_radius_px", Need::kOptional, "largest hole radius, px"},
    {"detector.polarity", Need::kOptional, "\"dark\", \"bright\" or \"auto\""},
    {"detector.min_contrast_grey", Need::kOptional, "smallest hole contrast, grey levels"},
    {"detector.min_axis_ratio", Need::kOptional, "smallest minor/major axis ratio"},
    {"detector.max_model_error", Need::kOptional, "largest model misfit"},
    {"detector.fit_ellipse", Need::kOptional, "true: fit ellipses, false: circles"},
    {"limits", Need::kOptional, "the base detection's acceptance limits"},
    // Inside `limits`: a cell file that has `limits` gives all of them.
    {"limits.rms_green_mm", Need::kInFile,
     DRILLCAL_TEXT("green limit of the fit residual RMS, mm")},
    {"limits.rms_red_mm", Need::kInFile, DRILLCAL_TEXT("red limit of the fit residual RMS, mm")},
    {"limits.max_green_mm", Need::kInFile,
     DRILLCAL_TEXT("green limit of the largest residual, mm")},
    {"limits.max_red_mm", Need::kInFile, DRILLCAL_TEXT("red limit of the largest residual, mm")},
    {"limits.distance_green_mm", Need::kInFile,
     DRILLCAL_TEXT("green limit of the hole-distance error, mm")},
    {"limits.distance_red_mm", Need::kInFile,
     DRILLCAL_TEXT("red limit of the hole-distance error, mm")},
    {"limits.target_sigma_green_mm", Need::kInFile,
     DRILLCAL_TEXT("green limit of the predicted error at the program's holes, mm")},
    {"limits.target_sigma_red_mm", Need::kInFile,
     DRILLCAL_TEXT("red limit of the predicted error at the program's holes, mm")},
    {"limits.plausible_translation_mm", Need::kInFile,
     DRILLCAL_TEXT("largest plausible correction, mm")},
    {"limits.plausible_rotation_deg", Need::kInFile,
     DRILLCAL_TEXT("largest plausible correction, deg")},
};

const KeySpec* FindSpec(const std::string& generic_path) {
  for (const KeySpec& k : kKeys) {
    if (generic_path == k.path) return &k;
  }
  return nullptr;
}

// "datum_holes[3].p_mm" -> "datum_holes[].p_mm".
std::string Generic(const std::string& path) {
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    out.push_back(path[i]);
    if (path[i] == '[') {
      while (i + 1 < path.size() && path[i + 1] != ']') ++i;
    }
  }
  return out;
}

const char* TypeName(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return DRILLCAL_TEXT("null");
    case json::value_t::boolean:
      return DRILLCAL_TEXT("true/false");
    case json::value_t::string:
      return DRILLCAL_TEXT("a string");
    case json::value_t::array:
      return DRILLCAL_TEXT("a list [...]");
    case json::value_t::object:
      return DRILLCAL_TEXT("an object {...}");
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return DRILLCAL_TEXT("a number");
    default:
      return DRILLCAL_TEXT("a value of another kind");
  }
}

// Levenshtein distance (short keys only), for "did you mean".
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

class Decoder {
 public:
  Decoder(CellConfigSource source, std::vector<CellConfigProblem>* out)
      : file_(source == CellConfigSource::kCellFile), out_(out) {}
  bool file() const { return file_; }
  std::size_t count() const { return out_->size(); }
  void Add(const std::string& path, const std::string& message) {
    out_->push_back({path, message});
  }
  bool WrongType(const std::string& path, const json& j, const std::string& expected) {
    Add(path, Format(DRILLCAL_TEXT("must be %s, found %s"), expected.c_str(), TypeName(j)));
    return false;
  }

  bool Number(const json& j, const std::string& path, double& out) {
    if (!j.is_number()) return WrongType(path, j, DRILLCAL_TEXT("a number"));
    const double v = j.get<double>();
    if (!std::isfinite(v)) {
      Add(path, DRILLCAL_TEXT("must be a finite number"));
      return false;
    }
    out = v;
    return true;
  }
  bool Integer(const json& j, const std::string& path, int& out) {
    if (!j.is_number()) return WrongType(path, j, DRILLCAL_TEXT("a whole number"));
    const double v = j.get<double>();
    if (!(std::isfinite(v) && v == std::floor(v) && std::abs(v) <= 1e9)) {
      Add(path, Format(DRILLCAL_TEXT("must be a whole number, is %s"), j.dump().c_str()));
      return false;
    }
    out = static_cast<int>(v);
    return true;
  }
  bool Bool(const json& j, const std::string& path, bool& out) {
    if (!j.is_boolean()) return WrongType(path, j, DRILLCAL_TEXT("true or false"));
    out = j.get<bool>();
    return true;
  }
  bool String(const json& j, const std::string& path, std::string& out) {
    if (!j.is_string()) return WrongType(path, j, DRILLCAL_TEXT("a string in double quotes"));
    out = j.get<std::string>();
    return true;
  }
  // [n numbers].
  template <int N>
  bool Vector(const json& j, const std::string& path, Eigen::Matrix<double, N, 1>& out) {
    if (!j.is_array() || j.size() != N)
      return WrongType(
          path, j,
          Format(N == 2 ? DRILLCAL_TEXT("a list of %d numbers [x, y]")
                        : DRILLCAL_TEXT("a list of %d numbers [x, y, z]"),
                 N) +
              (j.is_array() ? Format(DRILLCAL_TEXT(" (it has %zu)"), j.size()) : std::string()));
    Eigen::Matrix<double, N, 1> v;
    bool ok = true;
    for (int k = 0; k < N; ++k) ok = Number(j[k], JsonElementPath(path, k), v[k]) && ok;
    if (ok) out = v;
    return ok;
  }
  // {x, y, z, a, b, c}, every key required.
  bool Pose(const json& j, const std::string& path, XyzAbc& out) {
    if (!j.is_object())
      return WrongType(path, j,
                       DRILLCAL_TEXT("a pose {\"x\": .., \"y\": .., \"z\": .., \"a\": .., \"b\": "
                                     ".., \"c\": ..}"));
    static const char* kNames[6] = {"x", "y", "z", "a", "b", "c"};
    double v[6] = {0, 0, 0, 0, 0, 0};
    bool ok = true;
    for (int k = 0; k < 6; ++k) {
      const std::string at = JsonChildPath(path, kNames[k]);
      auto it = j.find(kNames[k]);
      if (it == j.end()) {
        Add(at, Format(k < 3 ? DRILLCAL_TEXT("missing: the pose's %s (mm); a pose has x, y, z, a, "
                                             "b, c")
                             : DRILLCAL_TEXT("missing: the pose's %s (deg); a pose has x, y, z, "
                                             "a, b, c"),
                       kNames[k]));
        ok = false;
      } else {
        ok = Number(*it, at, v[k]) && ok;
      }
    }
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (std::string("xyzabc").find(it.key()) == std::string::npos || it.key().size() != 1) {
        Add(JsonChildPath(path, it.key()),
            Format(DRILLCAL_TEXT("unknown key '%s': a pose has x, y, z (mm) and a, b, c (deg)"),
                   it.key().c_str()));
        ok = false;
      }
    }
    if (ok) out = XyzAbc{v[0], v[1], v[2], v[3], v[4], v[5]};
    return ok;
  }

 private:
  bool file_;
  std::vector<CellConfigProblem>* out_;
};

// The keys of one JSON object: missing required ones and unknown ones are problems.
class Fields {
 public:
  Fields(Decoder& d, const json& j, std::string path)
      : d_(d), j_(j), path_(std::move(path)), generic_(Generic(path_)) {
    ok_ = j.is_object();
    if (!ok_)
      d_.WrongType(path_.empty() ? std::string("(file)") : path_, j,
                   DRILLCAL_TEXT("an object {...}"));
  }
  ~Fields() {
    if (!ok_) return;
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (FindSpec(JsonChildPath(generic_, it.key()))) continue;
      d_.Add(JsonChildPath(path_, it.key()),
             Format(DRILLCAL_TEXT("unknown key '%s'"), it.key().c_str()) + Suggest(it.key()));
    }
  }
  bool ok() const { return ok_; }
  std::string Path(const char* key) const { return JsonChildPath(path_, key); }
  // The value of `key`, or nullptr (reported when the key is required).
  const json* Get(const char* key) {
    const KeySpec* spec = FindSpec(JsonChildPath(generic_, key));
    DRILLCAL_CHECK(spec != nullptr);
    if (!ok_) return nullptr;
    auto it = j_.find(key);
    if (it != j_.end()) return &*it;
    if (spec->need == Need::kAlways || (spec->need == Need::kInFile && d_.file())) {
      d_.Add(Path(key), Format(d_.file() ? DRILLCAL_TEXT("missing: %s; a cell file must give it "
                                                         "(docs/CELL_CONFIG.md)")
                                         : DRILLCAL_TEXT("missing: %s"),
                               spec->hint));
    }
    return nullptr;
  }
  // Decodes `key` with `decode(value, path)` when present.
  template <typename F>
  void Read(const char* key, F&& decode) {
    if (const json* v = Get(key)) decode(*v, Path(key));
  }

 private:
  std::string Suggest(const std::string& key) const {
    std::string best;
    std::size_t best_d = 4;
    const std::string prefix = generic_.empty() ? "" : generic_ + ".";
    for (const KeySpec& k : kKeys) {
      const std::string p = k.path;
      if (p.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string rest = p.substr(prefix.size());
      if (rest.find_first_of(".[") != std::string::npos) continue;
      const std::size_t d = EditDistance(key.substr(0, 64), rest);
      if (d < best_d) best_d = d, best = rest;
    }
    return best.empty() ? std::string(DRILLCAL_TEXT(" (docs/CELL_CONFIG.md lists every key)"))
                        : Format(DRILLCAL_TEXT(" (did you mean '%s'?)"), best.c_str());
  }
  Decoder& d_;
  const json& j_;
  std::string path_, generic_;
  bool ok_ = false;
};

// [item, ...] decoded by `item(value, path, out)`.
template <typename T, typename F>
bool List(Decoder& d, const json& j, const std::string& path, std::vector<T>& out, F&& item) {
  if (!j.is_array()) return d.WrongType(path, j, DRILLCAL_TEXT("a list [...]"));
  std::vector<T> v;
  bool ok = true;
  for (std::size_t i = 0; i < j.size(); ++i) {
    T x{};
    if (item(j[i], JsonElementPath(path, i), x)) {
      v.push_back(std::move(x));
    } else {
      ok = false;
    }
  }
  if (ok) out = std::move(v);
  return ok;
}

bool DecodeHole(Decoder& d, const json& j, const std::string& path, Hole& h) {
  const std::size_t before = d.count();
  Fields f(d, j, path);
  f.Read("id", [&](const json& v, const std::string& p) { d.String(v, p, h.id); });
  f.Read("p_mm", [&](const json& v, const std::string& p) { d.Vector<3>(v, p, h.p_mm); });
  f.Read("normal", [&](const json& v, const std::string& p) {
    if (v.is_null()) return;
    Eigen::Vector3d n;
    if (d.Vector<3>(v, p, n)) h.normal = n;
  });
  f.Read("weight", [&](const json& v, const std::string& p) { d.Number(v, p, h.weight); });
  f.Read("role", [&](const json& v, const std::string& p) {
    std::string r;
    if (!d.String(v, p, r)) return;
    if (r == HoleRoleName(HoleRole::kFit)) {
      h.role = HoleRole::kFit;
    } else if (r == HoleRoleName(HoleRole::kCheck)) {
      h.role = HoleRole::kCheck;
    } else {
      d.Add(p, Format(DRILLCAL_TEXT("must be \"fit\" or \"check\", is \"%s\""), r.c_str()));
    }
  });
  return f.ok() && d.count() == before;
}

bool DecodePlateHole(Decoder& d, const json& j, const std::string& path, PlateHole& h) {
  const std::size_t before = d.count();
  Fields f(d, j, path);
  f.Read("id", [&](const json& v, const std::string& p) { d.String(v, p, h.id); });
  f.Read("p_mm", [&](const json& v, const std::string& p) { d.Vector<2>(v, p, h.p_mm); });
  f.Read("diameter_mm",
         [&](const json& v, const std::string& p) { d.Number(v, p, h.diameter_mm); });
  return f.ok() && d.count() == before;
}

void DecodePlate(Decoder& d, const json& j, const std::string& path, PlateDefinition& plate) {
  Fields f(d, j, path);
  f.Read("name", [&](const json& v, const std::string& p) { d.String(v, p, plate.name); });
  f.Read("holes", [&](const json& v, const std::string& p) {
    List(d, v, p, plate.holes, [&](const json& e, const std::string& ep, PlateHole& h) {
      return DecodePlateHole(d, e, ep, h);
    });
  });
  f.Read("hole_diameter_mm",
         [&](const json& v, const std::string& p) { d.Number(v, p, plate.hole_diameter_mm); });
  f.Read("spindle_hole_mm",
         [&](const json& v, const std::string& p) { d.Vector<2>(v, p, plate.spindle_hole_mm); });
  f.Read("spacing_tolerance_mm",
         [&](const json& v, const std::string& p) { d.Number(v, p, plate.spacing_tolerance_mm); });
}

bool DecodeZone(Decoder& d, const json& j, const std::string& path, CompensationZone& z) {
  const std::size_t before = d.count();
  Fields f(d, j, path);
  f.Read("name", [&](const json& v, const std::string& p) { d.String(v, p, z.name); });
  f.Read("base_index", [&](const json& v, const std::string& p) { d.Integer(v, p, z.base_index); });
  f.Read("datum_holes", [&](const json& v, const std::string& p) {
    List(d, v, p, z.datum_hole_ids, [&](const json& e, const std::string& ep, std::string& id) {
      return d.String(e, ep, id);
    });
  });
  f.Read("program_holes", [&](const json& v, const std::string& p) {
    List(d, v, p, z.program_holes,
         [&](const json& e, const std::string& ep, int& i) { return d.Integer(e, ep, i); });
  });
  f.Read("method", [&](const json& v, const std::string& p) {
    std::string s;
    if (!d.String(v, p, s)) return;
    auto m = ParseBaseMethod(s);
    if (!m) {
      d.Add(p, Format(DRILLCAL_TEXT("must be \"lsq\", \"direct\" or \"two-hole\", is \"%s\""),
                      s.c_str()));
    } else {
      z.method = *m;
    }
  });
  f.Read("nominal_base", [&](const json& v, const std::string& p) {
    XyzAbc b;
    if (d.Pose(v, p, b)) z.nominal_base = b;
  });
  f.Read("form_mm", [&](const json& v, const std::string& p) { d.Number(v, p, z.form_mm); });
  return f.ok() && d.count() == before;
}

void DecodeDetector(Decoder& d, const json& j, const std::string& path, HoleDetectorOptions& o) {
  Fields f(d, j, path);
  const auto num = [&](const char* key, double& out) {
    f.Read(key, [&](const json& v, const std::string& p) { d.Number(v, p, out); });
  };
  num("min_radius_px", o.min_radius_px);
  num("max_radius_px", o.max_radius_px);
  f.Read("polarity", [&](const json& v, const std::string& p) {
    std::string s;
    if (!d.String(v, p, s)) return;
    auto pol = ParseHolePolarity(s);
    if (!pol) {
      d.Add(p, Format(DRILLCAL_TEXT("must be \"dark\", \"bright\" or \"auto\", is \"%s\""),
                      s.c_str()));
    } else {
      o.polarity = *pol;
    }
  });
  num("min_contrast_grey", o.min_contrast_grey);
  num("min_axis_ratio", o.min_axis_ratio);
  num("max_model_error", o.max_model_error);
  f.Read("fit_ellipse", [&](const json& v, const std::string& p) { d.Bool(v, p, o.fit_ellipse); });
}

void DecodeLimits(Decoder& d, const json& j, const std::string& path, BaseAcceptanceLimits& l) {
  Fields f(d, j, path);
  const auto num = [&](const char* key, double& out) {
    f.Read(key, [&](const json& v, const std::string& p) { d.Number(v, p, out); });
  };
  num("rms_green_mm", l.rms_green_mm);
  num("rms_red_mm", l.rms_red_mm);
  num("max_green_mm", l.max_green_mm);
  num("max_red_mm", l.max_red_mm);
  num("distance_green_mm", l.distance_green_mm);
  num("distance_red_mm", l.distance_red_mm);
  num("target_sigma_green_mm", l.target_sigma_green_mm);
  num("target_sigma_red_mm", l.target_sigma_red_mm);
  num("plausible_translation_mm", l.plausible_translation_mm);
  num("plausible_rotation_deg", l.plausible_rotation_deg);
}

// Every top-level field; returns false when a problem was found.
bool DecodeTop(Decoder& d, const json& j, CellConfig& c) {
  const std::size_t before = d.count();
  bool has_clearance = false;
  {
    Fields f(d, j, "");
    if (!f.ok()) return false;
    const auto num = [&](const char* key, double& out) {
      f.Read(key, [&](const json& v, const std::string& p) { d.Number(v, p, out); });
    };
    const auto integer = [&](const char* key, int& out) {
      f.Read(key, [&](const json& v, const std::string& p) { d.Integer(v, p, out); });
    };
    const auto pose = [&](const char* key, XyzAbc& out) {
      f.Read(key, [&](const json& v, const std::string& p) { d.Pose(v, p, out); });
    };
    f.Read("cell_name", [&](const json& v, const std::string& p) { d.String(v, p, c.cell_name); });
    f.Read("workpiece_name",
           [&](const json& v, const std::string& p) { d.String(v, p, c.workpiece_name); });
    f.Read("approach_axis", [&](const json& v, const std::string& p) {
      std::string s;
      if (!d.String(v, p, s)) return;
      auto a = ParseToolApproachAxis(s);
      if (!a) {
        d.Add(p, Format(DRILLCAL_TEXT("must be \"z\" or \"x\", is \"%s\""), s.c_str()));
      } else {
        c.approach_axis = *a;
      }
    });
    integer("image_width", c.image_width);
    integer("image_height", c.image_height);
    num("camera_mount_deg", c.camera_mount_deg);
    num("camera_standoff_mm", c.camera_standoff_mm);
    num("safety_height_mm", c.safety_height_mm);
    f.Read("clearance_height_mm", [&](const json& v, const std::string& p) {
      has_clearance = true;
      d.Number(v, p, c.clearance_height_mm);
    });
    f.Read("workspace_min_mm",
           [&](const json& v, const std::string& p) { d.Vector<3>(v, p, c.workspace_min_mm); });
    f.Read("workspace_max_mm",
           [&](const json& v, const std::string& p) { d.Vector<3>(v, p, c.workspace_max_mm); });
    f.Read("via_poses", [&](const json& v, const std::string& p) {
      List(d, v, p, c.via_poses,
           [&](const json& e, const std::string& ep, XyzAbc& x) { return d.Pose(e, ep, x); });
    });
    f.Read("plate", [&](const json& v, const std::string& p) { DecodePlate(d, v, p, c.plate); });
    pose("plate_calibration_pose", c.plate_calibration_pose);
    num("plate_rotation_in_view_deg", c.plate_rotation_in_view_deg);
    num("plate_rotation_tolerance_deg", c.plate_rotation_tolerance_deg);
    f.Read("direction_moves_mm", [&](const json& v, const std::string& p) {
      List(d, v, p, c.direction_moves_mm,
           [&](const json& e, const std::string& ep, Eigen::Vector2d& m) {
             return d.Vector<2>(e, ep, m);
           });
    });
    f.Read("spindle_hole_sighting",
           [&](const json& v, const std::string& p) { d.Bool(v, p, c.spindle_hole_sighting); });
    num("spindle_hole_diameter_mm", c.spindle_hole_diameter_mm);
    f.Read("gauge_heights_mm", [&](const json& v, const std::string& p) {
      List(d, v, p, c.gauge_heights_mm,
           [&](const json& e, const std::string& ep, double& g) { return d.Number(e, ep, g); });
    });
    num("laser_calibration_lift_mm", c.laser_calibration_lift_mm);
    integer("laser_samples", c.laser_samples);
    integer("zero_samples", c.zero_samples);
    integer("base_index", c.base_index);
    pose("nominal_base", c.nominal_base);
    f.Read("datum_holes", [&](const json& v, const std::string& p) {
      List(d, v, p, c.datum_holes,
           [&](const json& e, const std::string& ep, Hole& h) { return DecodeHole(d, e, ep, h); });
    });
    f.Read("program_holes", [&](const json& v, const std::string& p) {
      List(d, v, p, c.program_holes, [&](const json& e, const std::string& ep, Eigen::Vector3d& q) {
        return d.Vector<3>(e, ep, q);
      });
    });
    num("datum_hole_diameter_mm", c.datum_hole_diameter_mm);
    num("search_step_mm", c.search_step_mm);
    integer("search_rings", c.search_rings);
    num("centring_tolerance_mm", c.centring_tolerance_mm);
    integer("max_centring_moves", c.max_centring_moves);
    integer("repeats_per_hole", c.repeats_per_hole);
    num("program_hole_tolerance_mm", c.program_hole_tolerance_mm);
    num("normal_probe_offset_mm", c.normal_probe_offset_mm);
    num("hole_sigma_mm", c.hole_sigma_mm);
    f.Read("robot_repeatability_mm", [&](const json& v, const std::string& p) {
      double rp = 0;
      if (d.Number(v, p, rp)) c.robot_repeatability_mm = rp;
    });
    num("robot_orientation_deg", c.robot_orientation_deg);
    num("normal_sigma_deg", c.normal_sigma_deg);
    num("robot_abs_orientation_deg", c.robot_abs_orientation_deg);
    num("robot_abs_gradient_mm_per_m", c.robot_abs_gradient_mm_per_m);
    num("datum_hole_tolerance_mm", c.datum_hole_tolerance_mm);
    num("program_hole_form_mm", c.program_hole_form_mm);
    num("part_delta_t_k", c.part_delta_t_k);
    num("part_alpha_per_k", c.part_alpha_per_k);
    f.Read("zones", [&](const json& v, const std::string& p) {
      List(d, v, p, c.zones, [&](const json& e, const std::string& ep, CompensationZone& z) {
        return DecodeZone(d, e, ep, z);
      });
    });
    f.Read("detector",
           [&](const json& v, const std::string& p) { DecodeDetector(d, v, p, c.detector); });
    f.Read("limits", [&](const json& v, const std::string& p) { DecodeLimits(d, v, p, c.limits); });
  }
  // A session stored before clearance_height_mm existed: the smallest allowed clearance.
  if (!has_clearance && !d.file())
    c.clearance_height_mm = c.safety_height_mm + kMinClearanceMarginMm;
  return d.count() == before;
}

}  // namespace

const std::vector<CellConfigKey>& CellConfigKeys() {
  static const std::vector<CellConfigKey> keys = [] {
    std::vector<CellConfigKey> out;
    for (const KeySpec& k : kKeys) out.push_back({k.path, k.need != Need::kOptional, k.pose});
    return out;
  }();
  return keys;
}

namespace {
// DecodeCellConfig; *decoded tells whether every field read (the problems are the rules').
std::optional<CellConfig> Decode(const nlohmann::json& j, CellConfigSource source,
                                 std::vector<CellConfigProblem>* problems, bool* decoded) {
  const std::size_t before = problems->size();
  Decoder d(source, problems);
  CellConfig c;
  *decoded = DecodeTop(d, j, c);
  if (!*decoded) return std::nullopt;
  // The rules need every field: they run once all of them read.
  for (auto& p :
       source == CellConfigSource::kCellFile ? CheckCellConfig(c) : CheckCellConfigStructure(c))
    problems->push_back(std::move(p));
  if (problems->size() != before) return std::nullopt;
  return c;
}
}  // namespace

std::optional<CellConfig> DecodeCellConfig(const nlohmann::json& j, CellConfigSource source,
                                           std::vector<CellConfigProblem>* problems) {
  bool decoded = false;
  return Decode(j, source, problems, &decoded);
}

Result<CellConfig> CellConfigFromJson(const nlohmann::json& j, CellConfigSource source) {
  std::vector<CellConfigProblem> problems;
  bool decoded = false;
  auto c = Decode(j, source, &problems, &decoded);
  if (c) return *c;
  const CellConfigProblem& p = problems.front();
  return MakeError(decoded ? ErrorCode::kInvalidArgument : ErrorCode::kParse,
                   "cell configuration: " + (p.path.empty() ? "" : p.path + ": ") + p.message);
}

}  // namespace drillcal::workflow
