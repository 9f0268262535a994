#pragma once

#include "core/basedetect/acceptance.h"
#include "core/basedetect/hole.h"
#include "core/calibration/plate.h"
#include "core/common/result.h"
#include "core/geometry/pose.h"
#include "core/model/measurement_model.h"
#include "core/vision/hole_detector.h"
#include "core/workflow/compensation_zone.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace drillcal::sim {
class VirtualCell;
}

namespace drillcal::workflow {

// workspace_min_mm / workspace_max_mm of a configuration without a workspace box (a session
// stored before the box existed): +/- this many mm on every axis, i.e. no limit.
inline constexpr double kNoWorkspaceBoxMm = 1e6;
// The budget's robot repeatability (ISO 9283 RP) when a cell file declares none: a KR 210-class
// datasheet value.
inline constexpr double kDefaultRobotRepeatabilityMm = 0.06;
// clearance_height_mm must be at least safety_height_mm + this margin, mm (docs/CELL_CONFIG.md).
inline constexpr double kMinClearanceMarginMm = 20.0;
// A datum or program hole farther than this from the nominal base's origin is a unit or frame
// mistake (the base is taught on the part or its fixture), mm.
inline constexpr double kMaxHoleDistanceFromBaseMm = 3000.0;
// The most captures per datum hole a cell may ask for (repeats_per_hole).
inline constexpr int kMaxRepeatsPerHole = 10;

// What the software knows about a cell: plate, taught poses, head mounting, procedure settings and
// the workpiece's nominal datum holes (robot base coordinates). Stored in every session.
struct CellConfig {
  std::string cell_name = "virtual cell";
  std::string workpiece_name = "demo panel";
  // Head mounting (known by design) -----------------------------------------------------------
  ToolApproachAxis approach_axis = ToolApproachAxis::kZ;  // tool axis along the spindle
  int image_width = 1600,
      image_height = 1200;          // camera resolution; the visual origin is its centre
  double camera_mount_deg = 90.0;   // nominal visual-frame rotation about head +Z
  double camera_standoff_mm = 0.0;  // optical centre to surface; 0 = telecentric
  double safety_height_mm = 45.0;   // programmed TCP-to-surface distance when measuring
  // Calibration plate ---------------------------------------------------------------------------
  PlateDefinition plate;
  // Taught plate pose (base_from_tool, mm/deg): the spindle axis through the plate's spindle centre
  // hole and the pressure foot at safety_height_mm above the plate. Teach it by bringing the cutter
  // into the spindle centre hole, then lifting by the safety height along the tool axis.
  XyzAbc plate_calibration_pose;
  double plate_rotation_in_view_deg = 30.0;  // hint for identifying the symmetric plate
  double plate_rotation_tolerance_deg = 30.0;
  // Direction calibration -----------------------------------------------------------------------
  std::vector<Eigen::Vector2d> direction_moves_mm{{5, 0}, {0, 5}, {-5, 0}, {0, -5}};  // head XY
  bool spindle_hole_sighting =
      true;  // also look at the spindle hole from the camera (long baseline)
  double spindle_hole_diameter_mm = 6.0;  // diameter of the spindle centre hole
  // Laser -----------------------------------------------------------------------------------------
  std::vector<double> gauge_heights_mm{0, 10, 20, 30, 40, 50, 60, 70};
  double laser_calibration_lift_mm = 80.0;  // extra standoff for the gauge series
  int laser_samples = 8;                    // readings averaged per laser measurement
  int zero_samples = 16;                    // readings for the laser zero
  // Base detection --------------------------------------------------------------------------------
  int base_index = 1;    // BASE_DATA[n] the program uses
  XyzAbc nominal_base;   // BASE_DATA[n] nominal, robot base coordinates
  HoleList datum_holes;  // nominal, robot base; normals point into the part
  std::vector<Eigen::Vector3d>
      program_holes;  // nominal holes the program drills (error prediction)
  double datum_hole_diameter_mm = 1.5;
  double search_step_mm = 12.0;        // spiral search step when a hole is not in view
  int search_rings = 2;                // rings of the spiral (8 positions per ring)
  double centring_tolerance_mm = 0.2;  // re-centre until the hole is this close to the view centre
  int max_centring_moves = 3;
  // Captures of every datum hole, each from an independent approach move (up to the clearance
  // height and down again), averaged by the solver; 1..kMaxRepeatsPerHole. Repeats reduce the
  // random inputs of the budget (robot repeatability, laser and detector noise), not the
  // systematic ones (calibration, datum tolerance): docs/UNCERTAINTY.md "Plan for the tolerance".
  int repeats_per_hole = 1;
  // The part's tolerance at the program holes, mm (radial): what the base page's plan is judged
  // against (its predicted 99 % radius at the worst program hole).
  double program_hole_tolerance_mm = 0.1;
  double normal_probe_offset_mm =
      40.0;  // radius of the 8 laser probes around P1 for its surface normal
  // Local compensation zones (docs/CELL_CONFIG.md, "Zones"); empty: one frame for the whole part.
  std::vector<CompensationZone> zones;
  // Per-axis uncertainty of a datum hole, used only when the head calibration carries no
  // uncertainty (one stored before the budget existed); otherwise the budget gives it.
  double hole_sigma_mm = 0.01;
  // The robot as declared (datasheet or acceptance test): ISO 9283 pose repeatability RP and the
  // 1-sigma orientation scatter per base axis. Inputs of the uncertainty budget
  // (docs/UNCERTAINTY.md). Empty when the cell file declares none: the budget then uses
  // kDefaultRobotRepeatabilityMm and the step gates the paper's fixed limits (docs/UNCERTAINTY.md
  // "Gates").
  std::optional<double> robot_repeatability_mm;
  double robot_orientation_deg = 0.002;
  // The declared RP, or kDefaultRobotRepeatabilityMm when none is declared.
  double RobotRepeatabilityMm() const {
    return robot_repeatability_mm.value_or(kDefaultRobotRepeatabilityMm);
  }
  // The robot's absolute accuracy as a laser-tracker survey gives it (budget inputs, common to the
  // holes; RobotUncertainty says how they enter): the absolute orientation error, 1 sigma per base
  // axis, deg, and the gradient of the absolute position error, 1 sigma per component, mm per m.
  // 0 = not declared (not in the budget).
  double robot_abs_orientation_deg = 0.0;
  double robot_abs_gradient_mm_per_m = 0.0;
  double normal_sigma_deg = 0.005;  // smallest uncertainty claimed for a measured normal
  // The nominal data's own error (docs/UNCERTAINTY.md, "The independent cell"). Position tolerance
  // of every datum hole on the part (+/-, taken as 2 sigma per axis), mm: a per-hole budget input.
  double datum_hole_tolerance_mm = 0.0;
  // The part's form at the program holes (+/-, taken as 2 sigma per axis), mm: how far a program
  // hole may lie from the rigid body fitted to the datum holes (a long skin's bend; with zones,
  // each zone's `form_mm`). A per-program-hole budget input; 0 = a rigid part.
  double program_hole_form_mm = 0.0;
  // The part's temperature above the 20 degC of its CAD data, K, and its linear expansion
  // coefficient, 1/K: the solver scales the nominal datum and program holes by 1 + alpha dT about
  // the nominal base's origin (ThermalScale). 0 = not declared, no scaling.
  double part_delta_t_k = 0.0;
  double part_alpha_per_k = 0.0;
  double ThermalScale() const { return 1.0 + part_alpha_per_k * part_delta_t_k; }
  // Robot workspace and paths (robot base frame, mm) ------------------------------------------
  // Lower corner of the axis-aligned box the TCP must stay in (x, y, z), mm; with
  // workspace_max_mm required in a cell file (a stored session without it: no box).
  Eigen::Vector3d workspace_min_mm = Eigen::Vector3d::Constant(-kNoWorkspaceBoxMm);
  // Upper corner of that box (x, y, z), mm.
  Eigen::Vector3d workspace_max_mm = Eigen::Vector3d::Constant(kNoWorkspaceBoxMm);
  // TCP distance from the part surface, along each hole's approach, for moves between holes, mm;
  // at least safety_height_mm + kMinClearanceMarginMm.
  double clearance_height_mm = 65.0;
  // Poses the robot passes in this order from the plate to the part (reverse order back),
  // base_from_tool, mm/deg; empty: no via pose is needed.
  std::vector<XyzAbc> via_poses;
  // Vision
  // -----------------------------------------------------------------------------------------
  HoleDetectorOptions detector;
  // Acceptance limits of base detection: the cell file's when it has `limits`, else the caller
  // sets the operator's (Settings > Tolerances); see LoadedCellConfig::limits_from_file.
  BaseAcceptanceLimits limits;

  // The image centre in px: ((w - 1) / 2, (h - 1) / 2).
  Eigen::Vector2d ImageCentre() const {
    return {(image_width - 1) / 2.0, (image_height - 1) / 2.0};
  }
  // True when p_mm (robot base, mm) lies inside the workspace box (bounds included).
  bool InWorkspace(const Eigen::Vector3d& p_mm) const;
  // False for a configuration without a workspace box (kNoWorkspaceBoxMm).
  bool HasWorkspaceBox() const;
  // Checks the structure of every field (what any stored configuration must satisfy); the message
  // names the bad one. A cell file must also pass CheckCellConfig.
  Status Validate() const;
};

// One problem of a cell configuration: the JSON path of the field ("datum_holes[2].p_mm[2]", ""
// for the whole configuration) and a sentence saying what is wrong and what to do.
struct CellConfigProblem {
  std::string path;
  std::string message;
};

// Every problem of a configuration read from a cell file: the structure (Validate) and the range
// and consistency rules of docs/CELL_CONFIG.md (workspace box, distances, clearance, ...).
std::vector<CellConfigProblem> CheckCellConfig(const CellConfig& c);
// The structure alone (every problem Validate would find first).
std::vector<CellConfigProblem> CheckCellConfigStructure(const CellConfig& c);

// Where a configuration comes from, which decides what a missing field means.
enum class CellConfigSource {
  // Written by CellConfigToJson into a session: complete when written by this version; a field
  // added since (workspace box, clearance_height_mm, via_poses) keeps its documented default.
  kStoredSession,
  // A cell configuration file written by a person: every field that can become a robot target or
  // a measured position is required, and CheckCellConfig runs.
  kCellFile,
};

// One key a cell configuration's JSON may hold: its path with "[]" for any array element
// ("datum_holes[].p_mm"; the keys x..c of a pose object are not listed), and whether a cell file
// must give it. The parser's own table: docs/CELL_CONFIG.md documents every entry.
struct CellConfigKey {
  std::string path;
  bool required_in_file = false;
  bool pose = false;  // an {x, y, z, a, b, c} object (mm/deg), or a list of them
};
const std::vector<CellConfigKey>& CellConfigKeys();

// JSON of a cell configuration (all fields).
nlohmann::json CellConfigToJson(const CellConfig& c);
// Decodes `j`, appending every problem found (unknown keys, wrong types, missing required fields,
// then the checks of `source`) to `problems`; the configuration when there was none.
std::optional<CellConfig> DecodeCellConfig(const nlohmann::json& j, CellConfigSource source,
                                           std::vector<CellConfigProblem>* problems);
// DecodeCellConfig as a Result: the first problem ("cell configuration: path: message").
Result<CellConfig> CellConfigFromJson(const nlohmann::json& j,
                                      CellConfigSource source = CellConfigSource::kStoredSession);

// The configuration an operator of the virtual cell would have: its taught plate pose, nominal
// holes and mounting (nothing of its hidden truth).
CellConfig CellConfigForVirtualCell(const sim::VirtualCell& cell);

}  // namespace drillcal::workflow
