#include "core/workflow/cell_config.h"

#include "core/sim/virtual_cell.h"
#include "core/workflow/physical_cell_io.h"
#include "core/workflow/procedure.h"

#include <cmath>
#include <vector>

namespace drillcal::workflow {

CellConfig CellConfigForVirtualCell(const sim::VirtualCell& cell) {
  return CellConfigForScene(cell.config(), cell.PlateCalibrationPose());
}

CellConfig CellConfigForScene(const sim::VirtualCellConfig& v, const XyzAbc& taught_plate_pose) {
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
  c.plate_calibration_pose = taught_plate_pose;
  c.plate_rotation_in_view_deg = v.plate_rotation_in_view_deg;
  c.spindle_hole_diameter_mm = v.spindle_hole_diameter_mm;
  c.gauge_heights_mm = v.gauge_heights_mm;
  c.laser_calibration_lift_mm = v.laser_calibration_lift_mm;
  c.nominal_base = v.nominal_base;
  const Rigid3 base = RigidFromXyzAbc(v.nominal_base);
  c.datum_holes = v.datum_holes;
  for (Hole& h : c.datum_holes) {
    h.p_mm = base * h.p_mm;
    if (h.normal) h.normal = base.linear() * *h.normal;
  }
  for (const auto& p : v.program_holes) c.program_holes.push_back(base * p);
  c.datum_hole_diameter_mm = v.datum_hole_diameter_mm;
  // The virtual robot's declared repeatability is its true one (a real cell declares the
  // datasheet's; docs/UNCERTAINTY.md says what a wrong declaration does).
  c.robot_repeatability_mm = v.noise.robot_repeatability_mm;
  c.robot_orientation_deg = v.noise.robot_orientation_deg;
  c.detector.min_radius_px = 10;
  c.detector.max_radius_px = 200;
  c.detector.polarity = HolePolarity::kDark;
  // Nothing stands above the virtual part: 55 mm more than the smallest allowed clearance margin.
  c.clearance_height_mm = c.safety_height_mm + 55.0;
  // The workspace box: around every place the procedure goes to or near (the taught plate pose,
  // its lift for the gauge series, the robot's start pose 200 mm above it, the nominal base, the
  // datum holes and the points clearance_height_mm above them, the program holes), grown by a
  // margin for the head: horizontally 400 mm, as the measuring poses put the spindle beside the
  // hole the camera sees (the virtual head's camera is about 215 mm from its spindle), plus the
  // spiral search, the normal probes around P1 and the part's installation error (accepted up to
  // 50 mm); 400 mm up, and 100 mm below the lowest of those points (the virtual plate and part face
  // up, +z). Rounded out to 10 mm.
  constexpr double kHeadMarginMm = 400.0, kBelowMarginMm = 100.0;
  const XyzAbc& pp = c.plate_calibration_pose;
  const XyzAbc lifted =
      OffsetInHead(pp, Eigen::Vector3d(0, 0, -c.laser_calibration_lift_mm), c.approach_axis);
  std::vector<Eigen::Vector3d> pts = {{pp.x, pp.y, pp.z},
                                      {lifted.x, lifted.y, lifted.z},
                                      {pp.x, pp.y, pp.z + 200.0},
                                      {c.nominal_base.x, c.nominal_base.y, c.nominal_base.z}};
  for (const Hole& h : c.datum_holes) {
    pts.push_back(h.p_mm);
    const Eigen::Vector3d n =
        h.normal ? *h.normal : RigidFromXyzAbc(c.nominal_base).linear().col(2).eval();
    pts.push_back(h.p_mm - c.clearance_height_mm * n);
  }
  for (const auto& q : c.program_holes) pts.push_back(q);
  Eigen::Vector3d lo = pts.front(), hi = pts.front();
  for (const auto& q : pts) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  for (int k = 0; k < 3; ++k) {
    c.workspace_min_mm[k] =
        10.0 * std::floor((lo[k] - (k == 2 ? kBelowMarginMm : kHeadMarginMm)) / 10.0);
    c.workspace_max_mm[k] = 10.0 * std::ceil((hi[k] + kHeadMarginMm) / 10.0);
  }
  return c;
}

}  // namespace drillcal::workflow
