// The rules a cell configuration must satisfy: the structure every stored configuration has
// (CellConfig::Validate) and the range and consistency rules of a cell file (CheckCellConfig),
// each problem named by its JSON path. docs/CELL_CONFIG.md states every rule.
#include "core/common/format.h"
#include "core/common/text.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/json_positions.h"
#include "core/workflow/procedure.h"
#include "core/workflow/zones.h"

#include <cmath>
#include <functional>
#include <set>

namespace drillcal::workflow {
namespace {

// Upper bounds of a plausible cell file (docs/CELL_CONFIG.md, "Validation rules").
constexpr int kMaxImagePx = 20000;                // the largest industrial camera sensors
constexpr double kMaxCoordinateMm = 50000.0;      // a robot on a long linear track
constexpr double kMinWorkspaceExtentMm = 100.0;   // a box that holds a plate and a part
constexpr double kMaxSafetyHeightMm = 500.0;      // as the virtual head's limit
constexpr double kMaxClearanceHeightMm = 1000.0;  // moves between holes stay near the part
constexpr double kMaxDirectionMoveMm = 50.0;      // the plate must stay in view
constexpr double kMaxLaserLiftMm = 500.0;         // gauge blocks are shorter
constexpr double kMaxSearchStepMm = 100.0;        // a spiral step is a fraction of the view
constexpr double kMaxProbeOffsetMm = 500.0;       // the normal probes stay on the part
constexpr double kMaxHoleDiameterMm = 50.0;       // datum and spindle centre holes
constexpr double kMaxStandoffMm = 5000.0;         // optical centre to surface
constexpr double kUnitNormalTolerance = 1e-3;     // | |n| - 1 | of a datum hole normal

const char* kAxis[3] = {"x", "y", "z"};

class Collector {
 public:
  explicit Collector(std::vector<CellConfigProblem>* out) : out_(out) {}
  void Add(std::string path, std::string message) {
    out_->push_back({std::move(path), std::move(message)});
  }
  // A problem formatted from a marked template (docs/TRANSLATION.md).
  template <typename... Args>
  void Addf(std::string path, const char* format, Args... args) {
    Add(std::move(path), Format(format, args...));
  }
  bool Finite(const std::string& path, double v) {
    if (std::isfinite(v)) return true;
    Add(path, DRILLCAL_TEXT("must be a finite number"));
    return false;
  }

 private:
  std::vector<CellConfigProblem>* out_;
};

std::string DatumHoleName(const Hole& h) {
  return Format(DRILLCAL_TEXT("datum hole '%s'"), h.id.c_str());
}
std::string ProgramHoleName(std::size_t i) { return Format(DRILLCAL_TEXT("program hole %zu"), i); }
double D(int v) { return static_cast<double>(v); }

// The structure: what any configuration, stored or read from a file, must satisfy.
void CheckStructure(const CellConfig& c, Collector& p) {
  const char* kAtLeast64 = DRILLCAL_TEXT("must be at least 64 px, is %.6g");
  if (c.image_width < 64) p.Addf("image_width", kAtLeast64, D(c.image_width));
  if (c.image_height < 64) p.Addf("image_height", kAtLeast64, D(c.image_height));
  const char* kPositive = DRILLCAL_TEXT("must be positive, is %.6g");
  p.Finite("camera_mount_deg", c.camera_mount_deg);
  if (!(c.camera_standoff_mm >= 0 && std::isfinite(c.camera_standoff_mm)))
    p.Addf("camera_standoff_mm", DRILLCAL_TEXT("must be >= 0 (0: telecentric lens), is %.6g"),
           c.camera_standoff_mm);
  if (!(c.safety_height_mm > 0 && std::isfinite(c.safety_height_mm)))
    p.Addf("safety_height_mm", kPositive, c.safety_height_mm);
  if (auto s = c.plate.Validate(); !s) p.Add("plate", s.error().message);
  const auto pose_finite = [&](const std::string& path, const XyzAbc& x) {
    const auto a = x.ToArray();
    for (int k = 0; k < 6; ++k) p.Finite(path + "." + "xyzabc"[k], a[k]);
  };
  pose_finite("plate_calibration_pose", c.plate_calibration_pose);
  pose_finite("nominal_base", c.nominal_base);
  if (c.direction_moves_mm.empty())
    p.Add("direction_moves_mm", DRILLCAL_TEXT("direction calibration needs at least one move"));
  for (std::size_t i = 0; i < c.direction_moves_mm.size(); ++i) {
    const auto& m = c.direction_moves_mm[i];
    if (!m.allFinite() || m.norm() < 0.5)
      p.Add(JsonElementPath("direction_moves_mm", i),
            DRILLCAL_TEXT("every move must be at least 0.5 mm long"));
  }
  if (!(c.spindle_hole_diameter_mm > 0.2))
    p.Addf("spindle_hole_diameter_mm", DRILLCAL_TEXT("must be above 0.2 mm, is %.6g"),
           c.spindle_hole_diameter_mm);
  if (c.gauge_heights_mm.size() < 2)
    p.Add("gauge_heights_mm", DRILLCAL_TEXT("laser calibration needs at least two gauge heights"));
  for (std::size_t i = 0; i < c.gauge_heights_mm.size(); ++i) {
    const double g = c.gauge_heights_mm[i];
    if (!(g >= 0 && g < c.laser_calibration_lift_mm))
      p.Addf(JsonElementPath("gauge_heights_mm", i),
             DRILLCAL_TEXT("a gauge height must be >= 0 and below laser_calibration_lift_mm (%.6g "
                           "mm), is %.6g"),
             c.laser_calibration_lift_mm, g);
  }
  const char* k1To1000 = DRILLCAL_TEXT("must be 1..1000, is %.6g");
  if (c.laser_samples < 1 || c.laser_samples > 1000)
    p.Addf("laser_samples", k1To1000, D(c.laser_samples));
  if (c.zero_samples < 1 || c.zero_samples > 1000)
    p.Addf("zero_samples", k1To1000, D(c.zero_samples));
  if (c.base_index < 1 || c.base_index > 32)
    p.Addf("base_index", DRILLCAL_TEXT("must be 1..32 (KUKA BASE_DATA[1..32]), is %.6g"),
           D(c.base_index));
  if (c.datum_holes.size() < 2)
    p.Addf("datum_holes", DRILLCAL_TEXT("the workpiece needs at least two datum holes, has %.6g"),
           static_cast<double>(c.datum_holes.size()));
  std::set<std::string> ids;
  for (std::size_t i = 0; i < c.datum_holes.size(); ++i) {
    const Hole& h = c.datum_holes[i];
    const std::string at = JsonElementPath("datum_holes", i);
    if (h.id.empty()) {
      p.Add(at + ".id", DRILLCAL_TEXT("a datum hole needs an id (\"P1\", ...)"));
    } else if (!ids.insert(h.id).second) {
      std::size_t first = 0;
      while (c.datum_holes[first].id != h.id) ++first;
      p.Addf(at + ".id",
             DRILLCAL_TEXT("the id '%s' is already used by datum_holes[%zu]: every datum hole "
                           "needs its own id"),
             h.id.c_str(), first);
    }
    for (int k = 0; k < 3; ++k) p.Finite(JsonElementPath(at + ".p_mm", k), h.p_mm[k]);
    if (h.normal && !(std::abs(h.normal->norm() - 1.0) <= kUnitNormalTolerance))
      p.Addf(at + ".normal",
             DRILLCAL_TEXT("datum hole '%s' needs a unit normal, |n| = %.6g (divide by the "
                           "length)"),
             h.id.c_str(), h.normal->norm());
    if (!(h.weight > 0 && std::isfinite(h.weight))) p.Addf(at + ".weight", kPositive, h.weight);
  }
  if (!c.datum_holes.empty() && !c.datum_holes.front().normal)
    p.Add("datum_holes[0].normal",
          DRILLCAL_TEXT("the first datum hole needs its nominal surface normal (unit vector into "
                        "the part, robot base; the two-hole method and the normal probe use it)"));
  for (std::size_t i = 0; i < c.program_holes.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      p.Finite(JsonElementPath(JsonElementPath("program_holes", i), k), c.program_holes[i][k]);
  }
  if (!(c.datum_hole_diameter_mm > 0.2))
    p.Addf("datum_hole_diameter_mm", DRILLCAL_TEXT("must be above 0.2 mm, is %.6g"),
           c.datum_hole_diameter_mm);
  if (!(c.search_step_mm > 0)) p.Addf("search_step_mm", kPositive, c.search_step_mm);
  if (c.search_rings < 0 || c.search_rings > 10)
    p.Addf("search_rings", DRILLCAL_TEXT("must be 0..10, is %.6g"), D(c.search_rings));
  if (!(c.centring_tolerance_mm > 0))
    p.Addf("centring_tolerance_mm", kPositive, c.centring_tolerance_mm);
  const char* kNotNegative = DRILLCAL_TEXT("must be >= 0, is %.6g");
  if (c.max_centring_moves < 0) p.Addf("max_centring_moves", kNotNegative, D(c.max_centring_moves));
  if (c.repeats_per_hole < 1 || c.repeats_per_hole > kMaxRepeatsPerHole)
    p.Addf("repeats_per_hole", DRILLCAL_TEXT("must be 1..%.6g, is %.6g"), D(kMaxRepeatsPerHole),
           D(c.repeats_per_hole));
  if (!(c.program_hole_tolerance_mm > 0) || !std::isfinite(c.program_hole_tolerance_mm))
    p.Addf("program_hole_tolerance_mm", DRILLCAL_TEXT("must be a positive number of mm, is %.6g"),
           c.program_hole_tolerance_mm);
  if (!(c.normal_probe_offset_mm > 1))
    p.Addf("normal_probe_offset_mm", DRILLCAL_TEXT("must be above 1 mm, is %.6g"),
           c.normal_probe_offset_mm);
  if (!(c.hole_sigma_mm > 0)) p.Addf("hole_sigma_mm", kPositive, c.hole_sigma_mm);
  if (c.robot_repeatability_mm &&
      !(*c.robot_repeatability_mm >= 0 && *c.robot_repeatability_mm <= 5))
    p.Addf("robot_repeatability_mm",
           DRILLCAL_TEXT("must be 0..5 mm (ISO 9283 RP from the robot's datasheet), is %.6g"),
           *c.robot_repeatability_mm);
  if (!(c.robot_orientation_deg >= 0 && c.robot_orientation_deg <= 1))
    p.Addf("robot_orientation_deg", DRILLCAL_TEXT("must be 0..1 deg, is %.6g"),
           c.robot_orientation_deg);
  if (!(c.normal_sigma_deg >= 0)) p.Addf("normal_sigma_deg", kNotNegative, c.normal_sigma_deg);
  if (!(c.robot_abs_orientation_deg >= 0 && c.robot_abs_orientation_deg <= 1))
    p.Addf("robot_abs_orientation_deg",
           DRILLCAL_TEXT("must be 0..1 deg (1 sigma, from a laser-tracker survey), is %.6g"),
           c.robot_abs_orientation_deg);
  if (!(c.robot_abs_gradient_mm_per_m >= 0 && c.robot_abs_gradient_mm_per_m <= 10))
    p.Addf("robot_abs_gradient_mm_per_m",
           DRILLCAL_TEXT("must be 0..10 mm per m (1 sigma, from a laser-tracker survey), is %.6g"),
           c.robot_abs_gradient_mm_per_m);
  if (!(c.datum_hole_tolerance_mm >= 0 && c.datum_hole_tolerance_mm <= 5))
    p.Addf("datum_hole_tolerance_mm",
           DRILLCAL_TEXT("must be 0..5 mm (the drawing's position tolerance, +/-), is %.6g"),
           c.datum_hole_tolerance_mm);
  if (!(c.program_hole_form_mm >= 0 && c.program_hole_form_mm <= 5))
    p.Addf("program_hole_form_mm",
           DRILLCAL_TEXT("must be 0..5 mm (the part's form deviation from a rigid body, +/-), is "
                         "%.6g"),
           c.program_hole_form_mm);
  if (!(c.part_delta_t_k >= -40 && c.part_delta_t_k <= 60))
    p.Addf("part_delta_t_k",
           DRILLCAL_TEXT("must be -40..60 K (the part's temperature minus 20 degC), is %.6g"),
           c.part_delta_t_k);
  if (!(c.part_alpha_per_k >= 0 && c.part_alpha_per_k <= 1e-4))
    p.Addf("part_alpha_per_k",
           DRILLCAL_TEXT("must be 0..1e-4 per K (aluminium 23e-6, steel 12e-6, CFRP about 2e-6), "
                         "is %.6g"),
           c.part_alpha_per_k);
  if (auto s = c.detector.Validate(); !s) p.Add("detector", s.error().message);
  for (int k = 0; k < 3; ++k) {
    const bool a = p.Finite(JsonElementPath("workspace_min_mm", k), c.workspace_min_mm[k]);
    const bool b = p.Finite(JsonElementPath("workspace_max_mm", k), c.workspace_max_mm[k]);
    if (a && b && !(c.workspace_min_mm[k] < c.workspace_max_mm[k]))
      p.Addf(JsonElementPath("workspace_max_mm", k),
             DRILLCAL_TEXT("%s of the upper corner (%.6g mm) must be above the lower corner's "
                           "(workspace_min_mm[%d] = %.6g mm)"),
             kAxis[k], c.workspace_max_mm[k], k, c.workspace_min_mm[k]);
  }
  if (!(c.clearance_height_mm > 0 && std::isfinite(c.clearance_height_mm)))
    p.Addf("clearance_height_mm", kPositive, c.clearance_height_mm);
  for (std::size_t i = 0; i < c.via_poses.size(); ++i)
    pose_finite(JsonElementPath("via_poses", i), c.via_poses[i]);
  for (auto& z : CheckZones(c)) p.Add(std::move(z.path), std::move(z.message));
}

// `value` at most `hi` (a plausibility bound of a cell file; the lower bound is structural).
// Every bound in mm; `why` is a marked phrase.
void AtMost(Collector& p, const std::string& path, double value, double hi, const char* why) {
  if (std::isfinite(value) && value > hi)
    p.Add(path, Format(DRILLCAL_TEXT("is %.6g mm, more than %.6g mm: "), value, hi) + why);
}

// `value` inside [lo, hi] (a plausibility bound of a cell file).
// `deg`: the value is an angle in degrees, else a length in mm; `why` is a marked phrase.
void InRange(Collector& p, const std::string& path, double value, double lo, double hi, bool deg,
             const char* why) {
  if (std::isfinite(value) && !(value >= lo && value <= hi))
    p.Add(path, Format(deg ? DRILLCAL_TEXT("is %.6g deg, outside %.6g..%.6g deg: ")
                           : DRILLCAL_TEXT("is %.6g mm, outside %.6g..%.6g mm: "),
                       value, lo, hi) +
                    why);
}

// The point `p_mm` (robot base) inside the workspace box; a problem per axis outside.
void InBox(const CellConfig& c, Collector& p, const std::string& what, const Eigen::Vector3d& p_mm,
           const std::function<std::string(int)>& path_of) {
  for (int k = 0; k < 3; ++k) {
    const double v = p_mm[k];
    if (!std::isfinite(v)) continue;
    const bool low = v<c.workspace_min_mm[k], high = v> c.workspace_max_mm[k];
    if (!low && !high) continue;
    // `what` names the point in words (a marked phrase): it stands between two templates.
    p.Add(path_of(k),
          Format(DRILLCAL_TEXT("%s = %.6g mm of "), kAxis[k], v) + what +
              Format(low ? DRILLCAL_TEXT(" is below the workspace box (workspace_min_mm[%d] = "
                                         "%.6g mm): check the value (mm, robot base coordinates) "
                                         "or the box")
                         : DRILLCAL_TEXT(" is above the workspace box (workspace_max_mm[%d] = "
                                         "%.6g mm): check the value (mm, robot base coordinates) "
                                         "or the box"),
                     k, low ? c.workspace_min_mm[k] : c.workspace_max_mm[k]));
  }
}

// The approach of a datum hole (into the part): its normal, else the nominal base's z axis (as the
// procedure does).
Eigen::Vector3d Approach(const CellConfig& c, const Hole& h) {
  if (h.normal && h.normal->norm() > 0.5) return h.normal->normalized();
  return RigidFromXyzAbc(c.nominal_base).linear().col(2);
}

// Pairs of points closer than `min_mm`.
void Spacing(Collector& p, const std::vector<Eigen::Vector3d>& pts,
             const std::function<std::string(std::size_t)>& name,
             const std::function<std::string(std::size_t)>& path, double min_mm) {
  for (std::size_t j = 1; j < pts.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      if (!pts[i].allFinite() || !pts[j].allFinite()) continue;
      const double d = (pts[i] - pts[j]).norm();
      if (d < min_mm)
        p.Add(path(j), name(j) + Format(DRILLCAL_TEXT(" is %.3f mm from "), d) + name(i) +
                           Format(DRILLCAL_TEXT(" (%s), less than 2 x datum_hole_diameter_mm = "
                                                "%.6g mm: one hole entered twice, or a typing "
                                                "error in a position"),
                                  path(i).c_str(), min_mm));
    }
  }
}

// The range and consistency rules of a cell file (docs/CELL_CONFIG.md).
void CheckRanges(const CellConfig& c, Collector& p) {
  if (c.cell_name.empty())
    p.Add("cell_name",
          DRILLCAL_TEXT("must not be empty: the name of the cell this file describes"));
  if (c.workpiece_name.empty())
    p.Add("workpiece_name",
          DRILLCAL_TEXT("must not be empty: the workpiece (part number) of the datum holes"));
  const char* kResolution =
      DRILLCAL_TEXT("is %.6g px, more than %.6g px: the camera's resolution in pixels");
  if (c.image_width > kMaxImagePx)
    p.Addf("image_width", kResolution, D(c.image_width), D(kMaxImagePx));
  if (c.image_height > kMaxImagePx)
    p.Addf("image_height", kResolution, D(c.image_height), D(kMaxImagePx));
  const char* kAngle = DRILLCAL_TEXT("an angle in degrees");
  InRange(p, "camera_mount_deg", c.camera_mount_deg, -360, 360, true, kAngle);
  AtMost(p, "camera_standoff_mm", c.camera_standoff_mm, kMaxStandoffMm,
         DRILLCAL_TEXT("the optical centre's distance from the surface (0: telecentric)"));
  AtMost(p, "safety_height_mm", c.safety_height_mm, kMaxSafetyHeightMm,
         DRILLCAL_TEXT("the pressure foot's distance from the surface when measuring"));
  InRange(p, "plate_rotation_in_view_deg", c.plate_rotation_in_view_deg, -360, 360, true, kAngle);
  if (std::isfinite(c.plate_rotation_tolerance_deg) &&
      !(c.plate_rotation_tolerance_deg > 0 && c.plate_rotation_tolerance_deg <= 45))
    p.Addf("plate_rotation_tolerance_deg",
           DRILLCAL_TEXT("is %.6g deg, must be in (0, 45]: more than 45 deg cannot tell the holes "
                         "of a symmetric plate apart"),
           c.plate_rotation_tolerance_deg);
  for (std::size_t i = 0; i < c.direction_moves_mm.size(); ++i)
    AtMost(p, JsonElementPath("direction_moves_mm", i), c.direction_moves_mm[i].norm(),
           kMaxDirectionMoveMm, DRILLCAL_TEXT("a direction move must keep the plate in view"));
  InRange(p, "laser_calibration_lift_mm", c.laser_calibration_lift_mm, 1, kMaxLaserLiftMm, false,
          DRILLCAL_TEXT("the lift above the taught plate pose for the gauge series"));
  AtMost(p, "search_step_mm", c.search_step_mm, kMaxSearchStepMm,
         DRILLCAL_TEXT("a spiral search step is a fraction of the camera's view"));
  AtMost(p, "normal_probe_offset_mm", c.normal_probe_offset_mm, kMaxProbeOffsetMm,
         DRILLCAL_TEXT("the probes around the first datum hole must stay on the part"));
  AtMost(p, "datum_hole_diameter_mm", c.datum_hole_diameter_mm, kMaxHoleDiameterMm,
         DRILLCAL_TEXT("the datum holes' diameter"));
  AtMost(p, "spindle_hole_diameter_mm", c.spindle_hole_diameter_mm, kMaxHoleDiameterMm,
         DRILLCAL_TEXT("the plate's spindle centre hole's diameter"));

  // The workspace box.
  bool box_ok = true;
  for (int k = 0; k < 3; ++k) {
    for (const auto& [name, v] : {std::pair{"workspace_min_mm", c.workspace_min_mm[k]},
                                  std::pair{"workspace_max_mm", c.workspace_max_mm[k]}}) {
      if (std::isfinite(v) && std::abs(v) > kMaxCoordinateMm) {
        box_ok = false;
        p.Addf(JsonElementPath(name, k),
               DRILLCAL_TEXT("is %.6g mm, beyond +/-%.6g mm: give the box the robot's TCP must "
                             "stay in (robot base coordinates, mm)"),
               v, kMaxCoordinateMm);
      }
    }
    const double extent = c.workspace_max_mm[k] - c.workspace_min_mm[k];
    if (std::isfinite(extent) && extent > 0 && extent < kMinWorkspaceExtentMm) {
      box_ok = false;
      p.Addf(JsonElementPath("workspace_max_mm", k),
             DRILLCAL_TEXT("the box is only %.6g mm long in %s, less than %.6g mm: it cannot hold "
                           "the plate and the part"),
             extent, kAxis[k], kMinWorkspaceExtentMm);
    }
    if (!(extent > 0)) box_ok = false;
  }

  // Safety and clearance heights.
  if (std::isfinite(c.clearance_height_mm) && std::isfinite(c.safety_height_mm)) {
    if (c.clearance_height_mm < c.safety_height_mm + kMinClearanceMarginMm)
      p.Addf("clearance_height_mm",
             DRILLCAL_TEXT("is %.6g mm, must be at least safety_height_mm + %.6g mm = %.6g mm: "
                           "moves between holes pass this high above the part"),
             c.clearance_height_mm, kMinClearanceMarginMm,
             c.safety_height_mm + kMinClearanceMarginMm);
    else if (c.clearance_height_mm > kMaxClearanceHeightMm)
      p.Addf("clearance_height_mm", DRILLCAL_TEXT("is %.6g mm, more than %.6g mm above the part"),
             c.clearance_height_mm, kMaxClearanceHeightMm);
  }

  // Everything the robot goes to or near lies in the box.
  if (box_ok) {
    const auto pose_path = [](const std::string& base) {
      return [base](int k) { return base + "." + kAxis[k]; };
    };
    const auto& pp = c.plate_calibration_pose;
    InBox(c, p, DRILLCAL_TEXT("the taught plate pose"), {pp.x, pp.y, pp.z},
          pose_path("plate_calibration_pose"));
    if (std::isfinite(c.laser_calibration_lift_mm)) {
      const XyzAbc lifted =
          OffsetInHead(pp, Eigen::Vector3d(0, 0, -c.laser_calibration_lift_mm), c.approach_axis);
      InBox(c, p, DRILLCAL_TEXT("the plate pose lifted by laser_calibration_lift_mm"),
            {lifted.x, lifted.y, lifted.z}, [](int) { return "laser_calibration_lift_mm"; });
    }
    const auto& nb = c.nominal_base;
    InBox(c, p, DRILLCAL_TEXT("the nominal base's origin"), {nb.x, nb.y, nb.z},
          pose_path("nominal_base"));
    for (std::size_t i = 0; i < c.datum_holes.size(); ++i) {
      const Hole& h = c.datum_holes[i];
      const std::string at = JsonElementPath("datum_holes", i) + ".p_mm";
      InBox(c, p, DatumHoleName(h), h.p_mm, [&](int k) { return JsonElementPath(at, k); });
      if (std::isfinite(c.clearance_height_mm) && c.InWorkspace(h.p_mm)) {
        const Eigen::Vector3d above = h.p_mm - c.clearance_height_mm * Approach(c, h);
        InBox(c, p,
              Format(DRILLCAL_TEXT("the point clearance_height_mm above datum hole '%s'"),
                     h.id.c_str()),
              above, [&](int) { return at; });
      }
    }
    for (std::size_t i = 0; i < c.program_holes.size(); ++i) {
      const std::string at = JsonElementPath("program_holes", i);
      InBox(c, p, ProgramHoleName(i), c.program_holes[i],
            [&](int k) { return JsonElementPath(at, k); });
    }
    for (std::size_t i = 0; i < c.via_poses.size(); ++i) {
      const auto& v = c.via_poses[i];
      InBox(c, p, Format(DRILLCAL_TEXT("via pose %zu"), i), {v.x, v.y, v.z},
            pose_path(JsonElementPath("via_poses", i)));
    }
  }

  // The part is near its base.
  const Eigen::Vector3d base(c.nominal_base.x, c.nominal_base.y, c.nominal_base.z);
  const auto near_base = [&](const std::string& path, const std::string& what,
                             const Eigen::Vector3d& q) {
    const double d = (q - base).norm();
    if (std::isfinite(d) && d > kMaxHoleDistanceFromBaseMm)
      p.Add(path, what + Format(DRILLCAL_TEXT(" is %.1f mm from the nominal base's origin, more "
                                              "than %.6g mm: the holes lie on the part near its "
                                              "base; check the units (mm) and that the hole and "
                                              "nominal_base are both in robot base coordinates"),
                                d, kMaxHoleDistanceFromBaseMm));
  };
  for (std::size_t i = 0; i < c.datum_holes.size(); ++i)
    near_base(JsonElementPath("datum_holes", i) + ".p_mm", DatumHoleName(c.datum_holes[i]),
              c.datum_holes[i].p_mm);
  for (std::size_t i = 0; i < c.program_holes.size(); ++i)
    near_base(JsonElementPath("program_holes", i), ProgramHoleName(i), c.program_holes[i]);

  // Distinct holes.
  if (std::isfinite(c.datum_hole_diameter_mm) && c.datum_hole_diameter_mm > 0) {
    const double min_mm = 2 * c.datum_hole_diameter_mm;
    std::vector<Eigen::Vector3d> pts;
    for (const auto& h : c.datum_holes) pts.push_back(h.p_mm);
    Spacing(
        p, pts, [&](std::size_t i) { return DatumHoleName(c.datum_holes[i]); },
        [](std::size_t i) { return JsonElementPath("datum_holes", i) + ".p_mm"; }, min_mm);
    Spacing(
        p, c.program_holes, [](std::size_t i) { return ProgramHoleName(i); },
        [](std::size_t i) { return JsonElementPath("program_holes", i); }, min_mm);
  }

  // Acceptance limits (the file's, when it has them).
  const BaseAcceptanceLimits& l = c.limits;
  const auto pair = [&](const char* green, double g, const char* red, double r) {
    for (const auto& [name, v] : {std::pair{green, g}, std::pair{red, r}}) {
      if (!(v > 0 && std::isfinite(v)))
        p.Addf(std::string("limits.") + name, DRILLCAL_TEXT("must be positive, is %.6g"), v);
    }
    if (g > 0 && r > 0 && g > r)
      p.Addf(std::string("limits.") + green,
             DRILLCAL_TEXT("is %.6g mm, above limits.%s (%.6g mm): green must not exceed red"), g,
             red, r);
  };
  pair("rms_green_mm", l.rms_green_mm, "rms_red_mm", l.rms_red_mm);
  pair("max_green_mm", l.max_green_mm, "max_red_mm", l.max_red_mm);
  pair("distance_green_mm", l.distance_green_mm, "distance_red_mm", l.distance_red_mm);
  pair("target_sigma_green_mm", l.target_sigma_green_mm, "target_sigma_red_mm",
       l.target_sigma_red_mm);
  if (!(l.plausible_translation_mm > 0 && std::isfinite(l.plausible_translation_mm)))
    p.Addf("limits.plausible_translation_mm", DRILLCAL_TEXT("must be positive, is %.6g"),
           l.plausible_translation_mm);
  if (!(l.plausible_rotation_deg > 0 && std::isfinite(l.plausible_rotation_deg)))
    p.Addf("limits.plausible_rotation_deg", DRILLCAL_TEXT("must be positive, is %.6g"),
           l.plausible_rotation_deg);
}

}  // namespace

bool CellConfig::InWorkspace(const Eigen::Vector3d& p_mm) const {
  return (p_mm.array() >= workspace_min_mm.array()).all() &&
         (p_mm.array() <= workspace_max_mm.array()).all();
}

bool CellConfig::HasWorkspaceBox() const {
  return !((workspace_min_mm.array() <= -kNoWorkspaceBoxMm).all() &&
           (workspace_max_mm.array() >= kNoWorkspaceBoxMm).all());
}

Status CellConfig::Validate() const {
  std::vector<CellConfigProblem> problems;
  Collector p(&problems);
  CheckStructure(*this, p);
  if (problems.empty()) return Ok{};
  const auto& first = problems.front();
  return MakeError(ErrorCode::kInvalidArgument,
                   DRILLCAL_TEXT("cell configuration: ") + first.path + ": " + first.message);
}

std::vector<CellConfigProblem> CheckCellConfigStructure(const CellConfig& c) {
  std::vector<CellConfigProblem> problems;
  Collector p(&problems);
  CheckStructure(c, p);
  return problems;
}

std::vector<CellConfigProblem> CheckCellConfig(const CellConfig& c) {
  std::vector<CellConfigProblem> problems;
  Collector p(&problems);
  CheckStructure(c, p);
  CheckRanges(c, p);
  return problems;
}

}  // namespace drillcal::workflow
