#pragma once

// The live view's guidance marks (CellIo::ShowGuidance), predicted from the calibration a step
// measures with: the procedure says where it expects things, the view only draws them.
#include "core/geometry/pose.h"
#include "core/model/measurement_model.h"
#include "core/workflow/cell_io.h"

#include <Eigen/Core>

#include <map>
#include <string>

namespace drillcal::workflow {

// Where the spindle axis meets a surface at the safety height, image px: the spindle position in
// visual coordinates (step 1) at that height's pixel scale.
Eigen::Vector2d SpindlePixel(const HeadCalibration& cal);

// Where a point of the robot base frame appears in the image with the robot at `pose`
// (base_from_tool), image px.
Eigen::Vector2d PixelOfPoint(const Eigen::Vector3d& p_base, const XyzAbc& pose,
                             const HeadCalibration& cal);

// A datum hole the robot searches for or centres on: expected at `p_base`, the robot going to
// `pose`; the mark's radius is the hole's at the calibrated pixel scale.
LiveGuidance DatumGuidance(const HeadCalibration& cal, const XyzAbc& pose,
                           const Eigen::Vector3d& p_base, double hole_diameter_mm,
                           const std::string& label);

// Step 2 before its calibration is known: after a move of the head by `move_in_head_mm` (head XY),
// a plate hole seen at `before_px` is expected where the image shifts it with the nominal camera
// mount and `rotation_deg` (0 before any move was measured), at step 1's pixel scale.
Eigen::Vector2d PixelAfterHeadMove(const Eigen::Vector2d& before_px,
                                   const Eigen::Vector2d& move_in_head_mm, double px_per_mm,
                                   double camera_mount_deg, double rotation_deg);

// The hole of `holes` nearest `centre` (its id in `id`); false when there is none.
bool NearestHole(const std::map<std::string, Eigen::Vector2d>& holes, const Eigen::Vector2d& centre,
                 std::string* id, Eigen::Vector2d* px);

}  // namespace drillcal::workflow
