#include "core/calibration/calibration.h"
#include "core/geometry/rotation.h"
#include "core/geometry/similarity2d.h"

#include <cmath>
#include <vector>

namespace drillcal {

Status PositionCalibrationOptions::Validate() const {
  if (auto s = plate.Validate(); !s) return s;
  if (!image_centre_px.allFinite())
    return MakeError(ErrorCode::kInvalidArgument, "the image centre is not finite");
  if (!(std::isfinite(px_per_mm) && px_per_mm > 0)) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        "position calibration needs the pixel scale (px/mm > 0) from the plate-scale step");
  }
  return Ok{};
}

Result<PositionCalibrationSummary> CalibratePosition(const PixelHoles& holes,
                                                     const PositionCalibrationOptions& o) {
  if (auto s = o.Validate(); !s) return s.error();
  std::vector<Eigen::Vector2d> p, v;
  std::vector<std::string> ids;
  for (const auto& ph : o.plate.holes) {
    auto it = holes.find(ph.id);
    if (it == holes.end()) continue;
    if (!it->second.allFinite())
      return MakeError(ErrorCode::kInvalidArgument,
                       "hole '" + ph.id + "' has a non-finite pixel position");
    p.push_back(ph.p_mm);
    v.push_back(VisualFromPixel(it->second, o.image_centre_px, o.px_per_mm));
    ids.push_back(ph.id);
  }
  if (p.size() < 2)
    return MakeError(ErrorCode::kNotFound,
                     "position calibration needs at least two identified plate holes");
  const double n = static_cast<double>(p.size());
  // The rotation of the least-squares similarity is that of the rigid fit (the scale is known).
  auto fit = FitSimilarity2d(p, v);
  if (!fit) return MakeError(ErrorCode::kDegenerateGeometry, "the identified plate holes coincide");
  const double spread = fit->spread;
  const Eigen::Vector2d pc = fit->centre_p;
  const Eigen::Matrix2d r = fit->Rotation();
  const Eigen::Vector2d t = fit->centre_q - r * pc;

  PositionCalibrationSummary out;
  out.plate_rotation_deg = RadToDeg(fit->angle_rad);
  out.spindle_in_visual_mm = r * o.plate.spindle_hole_mm + t;
  double ss = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d res = (r * p[i] + t) - v[i];
    out.hole_residuals_mm[ids[i]] = res;
    ss += res.squaredNorm();
  }
  out.rms_mm = std::sqrt(ss / n);
  // Per-axis noise from the residuals (2n equations, 3 unknowns); the spindle prediction error is
  // the translation error plus the rotation error times the lever arm from the hole centroid.
  const double dof = 2.0 * n - 3.0;
  if (dof > 0) {
    const double s2 = ss / dof;
    const double s2_rot = s2 / spread;
    const double lever = (o.plate.spindle_hole_mm - pc).norm();
    out.sigma_spindle_mm = std::sqrt(2.0 * s2 / n + s2_rot * lever * lever);
    out.message = "spindle position from " + std::to_string(p.size()) + " holes";
  } else {
    out.message = "spindle position from two holes: exactly determined, no uncertainty estimate";
  }

  // The paper's equation 1 when P1, P2 and P4 are present: OP1 + u(P1P4) l1 + u(P1P2) l2.
  const int i1 = o.plate.IndexOf("P1"), i2 = o.plate.IndexOf("P2"), i4 = o.plate.IndexOf("P4");
  if (i1 >= 0 && i2 >= 0 && i4 >= 0 && holes.count("P1") && holes.count("P2") &&
      holes.count("P4")) {
    const auto& ph = o.plate.holes;
    const Eigen::Vector2d u14p = (ph[i4].p_mm - ph[i1].p_mm).normalized(),
                          u12p = (ph[i2].p_mm - ph[i1].p_mm).normalized();
    const double l1 = (o.plate.spindle_hole_mm - ph[i1].p_mm).dot(u14p);
    const double l2 = (o.plate.spindle_hole_mm - ph[i1].p_mm).dot(u12p);
    const Eigen::Vector2d v1 = VisualFromPixel(holes.at("P1"), o.image_centre_px, o.px_per_mm);
    const Eigen::Vector2d v2 = VisualFromPixel(holes.at("P2"), o.image_centre_px, o.px_per_mm);
    const Eigen::Vector2d v4 = VisualFromPixel(holes.at("P4"), o.image_centre_px, o.px_per_mm);
    out.equation1_mm = v1 + (v4 - v1).normalized() * l1 + (v2 - v1).normalized() * l2;
  } else {
    out.equation1_mm = out.spindle_in_visual_mm;
  }
  return out;
}

}  // namespace drillcal
