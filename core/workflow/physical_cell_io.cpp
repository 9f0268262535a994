#include "core/workflow/physical_cell_io.h"

#include "core/workflow/simulated_operator.h"

#include <cmath>

namespace drillcal::workflow {

Status PhysicalCellIo::AskOperator(const OperatorRequest& request) {
  return AnswerAsSimulatedOperator(cell_, request);
}

Result<physcell::PhysicalCellConfig> PhysicalCellConfigFromScene(const sim::VirtualCellConfig& v,
                                                                 const PhysicalEffects& e) {
  const sim::HeadTruth& h = v.head;
  if (!(h.camera_standoff_mm > 0))
    return MakeError(ErrorCode::kInvalidArgument,
                     "physical cell: the scene needs a perspective lens (camera_standoff_mm > 0)");
  if (h.approach_axis != ToolApproachAxis::kZ)
    return MakeError(ErrorCode::kInvalidArgument,
                     "physical cell: only a +Z approach axis is described physically");
  physcell::PhysicalCellConfig p;
  // The camera: its columns/rows turned by the mounting and its true deviation about the spindle
  // axis, its optical axis tilted against the spindle by optical_axis_tilt_deg; the optical centre
  // the standoff above the surface at the safety height, on the line through the image's principal
  // point; the focal length that gives the scene's pixel scale at the safety height.
  physcell::PinholeCamera& cam = p.head.camera;
  cam.width = h.image_width;
  cam.height = h.image_height;
  cam.fx = cam.fy = h.px_per_mm * h.camera_standoff_mm;
  cam.cx = h.principal_point_px.x();
  cam.cy = h.principal_point_px.y();
  cam.k1 = e.k1;
  cam.k2 = e.k2;
  cam.k3 = e.k3;
  cam.p1 = e.p1;
  cam.p2 = e.p2;
  cam.tau_x_deg = e.sensor_tilt_x_deg;
  cam.tau_y_deg = e.sensor_tilt_y_deg;
  const double turn = DegToRad(h.camera_mount_deg + h.camera_rotation_deg);
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double tilt_dir = DegToRad(e.optical_axis_tilt_dir_deg);
  const Eigen::Vector3d tilt_axis(-std::sin(tilt_dir), std::cos(tilt_dir), 0);
  p.head.tool_from_camera =
      Eigen::AngleAxisd(DegToRad(e.optical_axis_tilt_deg), tilt_axis).toRotationMatrix() * rz;
  // In the scene the spindle sits at spindle_from_camera (image axes, mm) from the optical axis.
  const Eigen::Vector3d axis_xy =
      -(rz * Eigen::Vector3d(h.spindle_from_camera_mm.x(), h.spindle_from_camera_mm.y(), 0));
  p.head.camera_centre_mm = axis_xy + Eigen::Vector3d(0, 0, h.safety_height_mm) -
                            h.camera_standoff_mm * p.head.tool_from_camera.col(2);
  // The laser: the emitter and the beam as the scene's elevation and azimuth put them.
  const double el = DegToRad(h.laser_beam_angle_deg), az = DegToRad(h.laser_azimuth_deg);
  const Eigen::Vector3d beam(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                             std::sin(el));
  const Eigen::Vector3d spot =
      axis_xy + Eigen::Vector3d(h.laser_spot_mm.x(), h.laser_spot_mm.y(), h.safety_height_mm);
  p.head.laser_beam = beam.normalized();
  p.head.laser_emitter_mm = spot - h.laser_spot_distance_mm * p.head.laser_beam;
  p.head.laser_reference_mm = h.laser_reference_mm;
  p.head.laser_range_mm = h.laser_range_mm;
  p.head.laser_scale = e.laser_scale;
  p.head.laser_noise_mm = v.noise.laser_noise_mm;

  p.robot.repeatability_mm = v.noise.robot_repeatability_mm;
  p.robot.orientation_deg = v.noise.robot_orientation_deg;
  p.robot.abs_position_mm = e.abs_position_mm;
  p.robot.abs_orientation_deg = e.abs_orientation_deg;
  p.robot.abs_wavelength_mm = e.abs_wavelength_mm;

  p.plate.base_from_plate = v.plate_pose;
  for (const auto& ph : v.plate.holes) {
    p.plate.holes.push_back(
        {ph.id, ph.p_mm, ph.diameter_mm > 0 ? ph.diameter_mm : v.plate.hole_diameter_mm});
  }
  p.plate.spindle_hole_mm = v.plate.spindle_hole_mm;
  p.plate.spindle_hole_diameter_mm = v.spindle_hole_diameter_mm;
  p.plate.tolerance_mm = e.plate_tolerance_mm;

  p.part.nominal_base = v.nominal_base;
  p.part.installation_error = v.installation_error;
  for (const Hole& dh : v.datum_holes)
    p.part.datum_holes.push_back({dh.id, dh.p_mm, dh.normal.value_or(Eigen::Vector3d::UnitZ())});
  p.part.program_holes = v.program_holes;
  p.part.datum_hole_diameter_mm = v.datum_hole_diameter_mm;
  p.part.tolerance_mm = e.part_tolerance_mm;
  p.part.delta_t_k = e.delta_t_k;
  p.part.alpha_per_k = e.alpha_per_k;
  p.part.bending = e.bending;

  p.imaging.noise_grey = v.noise.image_noise_grey;
  p.imaging.blur_sigma_px = v.noise.blur_sigma_px;
  p.imaging.gradient = v.noise.illumination_gradient;

  p.plate_rotation_in_view_deg = v.plate_rotation_in_view_deg;
  p.camera_mount_deg = h.camera_mount_deg;
  p.teach_lift_mm = h.safety_height_mm;
  p.teach_sigma_mm = e.teach_sigma_mm;
  p.seed = v.noise.seed;
  if (auto s = p.Validate(); !s) return s.error();
  return p;
}

void DeclareEffects(const PhysicalEffects& e, CellConfig* c) {
  c->part_delta_t_k = e.delta_t_k;
  c->part_alpha_per_k = e.delta_t_k != 0 ? e.alpha_per_k : 0.0;
  c->datum_hole_tolerance_mm = e.part_tolerance_mm;
}

void DeclareAbsoluteAccuracySurvey(const physcell::PhysicalCell& cell, CellConfig* c,
                                   double margin_mm, int n) {
  Eigen::Vector3d lo = RigidFromXyzAbc(c->plate_calibration_pose).translation(), hi = lo;
  auto extend = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const Hole& h : c->datum_holes) extend(h.p_mm);
  for (const auto& p : c->program_holes) extend(p);
  lo.array() -= margin_mm;
  hi.array() += margin_mm;
  const double step = 10.0;  // mm, for the gradient's central differences
  double rot2 = 0, grad2 = 0;
  int points = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d f(i / (n - 1.0), j / (n - 1.0), k / (n - 1.0));
        const Eigen::Vector3d p = lo + (hi - lo).cwiseProduct(f);
        rot2 += cell.AbsRotationError(p).squaredNorm();
        for (int a = 0; a < 3; ++a) {
          const Eigen::Vector3d d = Eigen::Vector3d::Unit(a) * step;
          grad2 += ((cell.AbsPositionError(p + d) - cell.AbsPositionError(p - d)) / (2 * step))
                       .squaredNorm();
        }
        ++points;
      }
  c->robot_abs_orientation_deg = RadToDeg(std::sqrt(rot2 / (3.0 * points)));
  c->robot_abs_gradient_mm_per_m = 1000.0 * std::sqrt(grad2 / (9.0 * points));
}

}  // namespace drillcal::workflow
