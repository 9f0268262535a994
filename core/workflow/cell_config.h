#pragma once

#include "core/basedetect/acceptance.h"
#include "core/basedetect/hole.h"
#include "core/calibration/plate.h"
#include "core/common/result.h"
#include "core/geometry/pose.h"
#include "core/model/measurement_model.h"
#include "core/vision/hole_detector.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace drillcal::sim {
class VirtualCell;
}

namespace drillcal::workflow {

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
  double normal_probe_offset_mm =
      40.0;                         // radius of the 8 laser probes around P1 for its surface normal
  double hole_sigma_mm = 0.01;      // per-axis measurement uncertainty of a datum hole
  double normal_sigma_deg = 0.005;  // smallest uncertainty claimed for a measured normal
  // Vision
  // -----------------------------------------------------------------------------------------
  HoleDetectorOptions detector;
  BaseAcceptanceLimits limits;

  // The image centre in px: ((w - 1) / 2, (h - 1) / 2).
  Eigen::Vector2d ImageCentre() const {
    return {(image_width - 1) / 2.0, (image_height - 1) / 2.0};
  }
  // Checks every field; the message names the bad one.
  Status Validate() const;
};

// JSON of a cell configuration (all fields), and back (missing fields keep their defaults, unknown
// fields are errors).
nlohmann::json CellConfigToJson(const CellConfig& c);
Result<CellConfig> CellConfigFromJson(const nlohmann::json& j);

// The configuration an operator of the virtual cell would have: its taught plate pose, nominal
// holes and mounting (nothing of its hidden truth).
CellConfig CellConfigForVirtualCell(const sim::VirtualCell& cell);

}  // namespace drillcal::workflow
