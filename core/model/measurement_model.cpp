#include "core/model/measurement_model.h"

#include "core/calibration/calibration.h"

#include <cmath>

namespace drillcal {

bool HeadUncertainty::Known() const {
  return px_per_mm > 0 || spindle_mm > 0 || camera_rotation_deg > 0 || laser_beam_angle_deg > 0 ||
         laser_zero_mm > 0 || laser_reading_mm > 0;
}

Status HeadCalibration::Validate() const {
  auto bad = [](const char* m) { return Status(MakeError(ErrorCode::kInvalidArgument, m)); };
  if (!(std::isfinite(px_per_mm) && px_per_mm > 0))
    return bad("head calibration: the pixel scale must be positive");
  if (!image_centre_px.allFinite() || !spindle_in_visual_mm.allFinite())
    return bad("head calibration: the image centre or spindle position is not finite");
  if (!std::isfinite(camera_mount_deg) || !std::isfinite(camera_rotation_deg))
    return bad("head calibration: a camera angle is not finite");
  if (!(std::isfinite(laser_beam_angle_deg) && laser_beam_angle_deg > 0 &&
        laser_beam_angle_deg <= 90)) {
    return bad("head calibration: the laser beam angle must be in (0, 90] degrees");
  }
  if (!(laser_reading_sign == 1.0 || laser_reading_sign == -1.0))
    return bad("head calibration: the laser reading sign must be +1 or -1");
  if (!std::isfinite(laser_zero_mm) || !std::isfinite(safety_height_mm))
    return bad("head calibration: the laser zero or safety height is not finite");
  if (!(std::isfinite(camera_standoff_mm) && camera_standoff_mm >= 0))
    return bad("head calibration: the camera standoff must be >= 0");
  const HeadUncertainty& u = uncertainty;
  for (double v : {u.px_per_mm, u.spindle_mm, u.camera_rotation_deg, u.laser_beam_angle_deg,
                   u.laser_zero_mm, u.laser_zero_tilt_mm, u.laser_reading_mm}) {
    if (!(std::isfinite(v) && v >= 0))
      return bad("head calibration: an uncertainty is negative or not finite");
  }
  return Ok{};
}

const char* ToolApproachAxisName(ToolApproachAxis a) {
  return a == ToolApproachAxis::kX ? "x" : "z";
}

std::optional<ToolApproachAxis> ParseToolApproachAxis(const std::string& name) {
  if (name == "x") return ToolApproachAxis::kX;
  if (name == "z") return ToolApproachAxis::kZ;
  return std::nullopt;
}

Eigen::Matrix3d ToolFromHeadRotation(ToolApproachAxis a) {
  if (a == ToolApproachAxis::kZ) return Eigen::Matrix3d::Identity();
  Eigen::Matrix3d r;
  // columns: head x -> tool y, head y -> tool z, head z -> tool x
  r << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return r;
}

Eigen::Vector3d MoveInHead(const XyzAbc& before, const XyzAbc& after, ToolApproachAxis axis) {
  const Rigid3 b = RigidFromXyzAbc(before);
  const Eigen::Vector3d d_tool =
      b.linear().transpose() * (Eigen::Vector3d(after.x, after.y, after.z) - b.translation());
  return ToolFromHeadRotation(axis).transpose() * d_tool;
}

Eigen::Vector3d TurnInHeadDeg(const XyzAbc& before, const XyzAbc& after, ToolApproachAxis axis) {
  const Eigen::Matrix3d th = ToolFromHeadRotation(axis);
  const Eigen::Matrix3d turn = th.transpose() * RigidFromXyzAbc(before).linear().transpose() *
                               RigidFromXyzAbc(after).linear() * th;
  const Eigen::AngleAxisd aa(turn);
  return aa.axis() * RadToDeg(aa.angle());
}

Eigen::Matrix2d HeadFromVisualRotation(const HeadCalibration& cal) {
  const double a = DegToRad(cal.camera_mount_deg + cal.camera_rotation_deg);
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

double SurfaceDepthMm(double laser_mm, const HeadCalibration& cal) {
  // reading slope vs surface approach is sign / sin(theta_z); approach = -(depth change).
  return cal.safety_height_mm - cal.laser_reading_sign * (laser_mm - cal.laser_zero_mm) *
                                    std::sin(DegToRad(cal.laser_beam_angle_deg));
}

namespace {
// Pixel scale at a surface depth: perspective camera with optical centre camera_standoff_mm from
// the surface at the safety height; telecentric when camera_standoff_mm == 0.
double ScaleAtDepth(double depth_mm, const HeadCalibration& cal) {
  if (cal.camera_standoff_mm <= 0) return cal.px_per_mm;
  return cal.px_per_mm * cal.camera_standoff_mm /
         (cal.camera_standoff_mm + (depth_mm - cal.safety_height_mm));
}
}  // namespace

Eigen::Vector3d HoleInHead(const Eigen::Vector2d& pixel, double laser_mm,
                           const HeadCalibration& cal) {
  const double depth = SurfaceDepthMm(laser_mm, cal);
  const Eigen::Vector2d v = VisualFromPixel(pixel, cal.image_centre_px, ScaleAtDepth(depth, cal));
  const Eigen::Vector2d xy = HeadFromVisualRotation(cal) * (v - cal.spindle_in_visual_mm);
  return Eigen::Vector3d(xy.x(), xy.y(), depth);
}

Eigen::Vector3d HoleInTool(const Eigen::Vector2d& pixel, double laser_mm,
                           const HeadCalibration& cal) {
  return ToolFromHeadRotation(cal.approach_axis) * HoleInHead(pixel, laser_mm, cal);
}

Eigen::Vector3d HoleInBase(const HoleObservation& obs, const HeadCalibration& cal) {
  return RigidFromXyzAbc(obs.base_from_tool) * HoleInTool(obs.pixel, obs.laser_mm, cal);
}

PredictedObservation PredictObservation(const Eigen::Vector3d& p_in_base,
                                        const Rigid3& base_from_tool, const HeadCalibration& cal) {
  const Eigen::Vector3d p_head =
      ToolFromHeadRotation(cal.approach_axis).transpose() * (base_from_tool.inverse() * p_in_base);
  PredictedObservation out;
  out.laser_mm = cal.laser_zero_mm +
                 (cal.safety_height_mm - p_head.z()) /
                     (cal.laser_reading_sign * std::sin(DegToRad(cal.laser_beam_angle_deg)));
  const Eigen::Vector2d v =
      HeadFromVisualRotation(cal).transpose() * p_head.head<2>() + cal.spindle_in_visual_mm;
  out.pixel = PixelFromVisual(v, cal.image_centre_px, ScaleAtDepth(p_head.z(), cal));
  return out;
}

}  // namespace drillcal
