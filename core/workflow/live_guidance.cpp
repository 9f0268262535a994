#include "core/workflow/live_guidance.h"

#include "core/calibration/calibration.h"
#include "core/geometry/rotation.h"

#include <cmath>

namespace drillcal::workflow {

Eigen::Vector2d SpindlePixel(const HeadCalibration& cal) {
  return PixelFromVisual(cal.spindle_in_visual_mm, cal.image_centre_px, cal.px_per_mm);
}

Eigen::Vector2d PixelOfPoint(const Eigen::Vector3d& p_base, const XyzAbc& pose,
                             const HeadCalibration& cal) {
  return PredictObservation(p_base, RigidFromXyzAbc(pose), cal).pixel;
}

LiveGuidance DatumGuidance(const HeadCalibration& cal, const XyzAbc& pose,
                           const Eigen::Vector3d& p_base, double hole_diameter_mm,
                           const std::string& label) {
  LiveGuidance g;
  g.spindle_px = SpindlePixel(cal);
  g.target_px = PixelOfPoint(p_base, pose, cal);
  g.target_radius_px = 0.5 * hole_diameter_mm * cal.px_per_mm;
  g.target_label = label;
  return g;
}

Eigen::Vector2d PixelAfterHeadMove(const Eigen::Vector2d& before_px,
                                   const Eigen::Vector2d& move_in_head_mm, double px_per_mm,
                                   double camera_mount_deg, double rotation_deg) {
  // A hole fixed in the cell moves in the head frame by -move; visual = R^T head (R: visual to
  // head, Rz(mount + rotation)), pixels along the visual axes at px_per_mm.
  const double a = DegToRad(camera_mount_deg + rotation_deg);
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return before_px - px_per_mm * (r.transpose() * move_in_head_mm);
}

bool NearestHole(const std::map<std::string, Eigen::Vector2d>& holes, const Eigen::Vector2d& centre,
                 std::string* id, Eigen::Vector2d* px) {
  bool found = false;
  for (const auto& [name, p] : holes) {
    if (!found || (p - centre).norm() < (*px - centre).norm()) {
      *id = name;
      *px = p;
      found = true;
    }
  }
  return found;
}

}  // namespace drillcal::workflow
