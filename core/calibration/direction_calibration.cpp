#include "core/calibration/calibration.h"
#include "core/geometry/rotation.h"
#include "core/geometry/similarity2d.h"

#include <algorithm>
#include <cmath>

namespace drillcal {

Status DirectionCalibrationOptions::Validate() const {
  if (!(std::isfinite(px_per_mm) && px_per_mm > 0)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "direction calibration needs the pixel scale (px/mm > 0)");
  }
  if (!std::isfinite(camera_mount_deg))
    return MakeError(ErrorCode::kInvalidArgument, "the camera mount angle is not finite");
  return Ok{};
}

Eigen::Vector3d MoveInTool(const XyzAbc& before, const XyzAbc& after) {
  const Rigid3 b = RigidFromXyzAbc(before);
  return b.linear().transpose() * (Eigen::Vector3d(after.x, after.y, after.z) - b.translation());
}

namespace {
Eigen::Matrix2d Rot2(double rad) {
  Eigen::Matrix2d r;
  r << std::cos(rad), -std::sin(rad), std::sin(rad), std::cos(rad);
  return r;
}
double Cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
}  // namespace

Result<DirectionCalibrationSummary> CalibrateDirection(const std::vector<DirectionMove>& moves,
                                                       const DirectionCalibrationOptions& o) {
  if (auto s = o.Validate(); !s) return s.error();
  if (moves.empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     "direction calibration needs at least one robot move");
  // A fixed hole moves opposite to the camera: dv = -R(mount + theta)^T * d_tool = R(-theta) * e,
  // with e = -R(mount)^T * d_tool the displacement expected for theta = 0.
  const Eigen::Matrix2d r_mount_t = Rot2(DegToRad(o.camera_mount_deg)).transpose();
  struct Obs {
    int move;
    std::string id;
    Eigen::Vector2d e, dv;
  };
  std::vector<Obs> obs;
  for (size_t k = 0; k < moves.size(); ++k) {
    const auto& mv = moves[k];
    if (!mv.move_in_tool_mm.allFinite())
      return MakeError(ErrorCode::kInvalidArgument,
                       "move " + std::to_string(k + 1) + " has a non-finite length");
    if (mv.move_in_tool_mm.norm() < 0.1) {
      return MakeError(
          ErrorCode::kInvalidArgument,
          "move " + std::to_string(k + 1) + " is shorter than 0.1 mm; use a move of several mm");
    }
    const Eigen::Vector2d e = -(r_mount_t * mv.move_in_tool_mm);
    int used = 0;
    for (const auto& [id, before] : mv.before) {
      auto it = mv.after.find(id);
      if (it == mv.after.end()) continue;
      if (!before.allFinite() || !it->second.allFinite()) {
        return MakeError(ErrorCode::kInvalidArgument, "hole '" + id + "' of move " +
                                                          std::to_string(k + 1) +
                                                          " has a non-finite pixel position");
      }
      obs.push_back({static_cast<int>(k), id, e, (it->second - before) / o.px_per_mm});
      ++used;
    }
    if (used == 0) {
      return MakeError(
          ErrorCode::kNotFound,
          "move " + std::to_string(k + 1) + ": no hole was found both before and after the move");
    }
  }
  // dv = R(-theta) e: the rotation of the least-squares similarity of the displacements (about
  // the origin: displacements have no translation).
  std::vector<Eigen::Vector2d> expected, seen;
  for (const auto& ob : obs) {
    expected.push_back(ob.e);
    seen.push_back(ob.dv);
  }
  auto fit = FitSimilarity2d(expected, seen, SimilarityCentre::kOrigin);
  if (!fit) return fit.error();
  const double see = fit->spread;
  DirectionCalibrationSummary out;
  out.camera_rotation_deg = -RadToDeg(fit->angle_rad);
  const Eigen::Matrix2d r = fit->Rotation();
  double sproj = 0, ss = 0, sperp = 0;
  for (const auto& ob : obs) {
    DirectionResidual res;
    res.move_index = ob.move;
    res.id = ob.id;
    res.measured_mm = ob.dv;
    res.residual_mm = ob.dv - r * ob.e;
    res.length_error_mm = ob.dv.norm() - ob.e.norm();
    sproj += (r * ob.e).dot(ob.dv);
    ss += res.residual_mm.squaredNorm();
    const double perp = Cross2((r * ob.e).normalized(), res.residual_mm);
    sperp += perp * perp;
    out.max_length_error_mm = std::max(out.max_length_error_mm, std::abs(res.length_error_mm));
    out.residuals.push_back(res);
  }
  const double n = static_cast<double>(obs.size());
  out.scale_ratio = sproj / see;
  out.rms_mm = std::sqrt(ss / n);
  if (obs.size() >= 2) {
    out.sigma_rotation_deg = RadToDeg(std::sqrt(sperp / (n - 1) / see));
    out.message = "camera rotation from " + std::to_string(obs.size()) + " hole displacements in " +
                  std::to_string(moves.size()) + " move(s)";
  } else {
    out.message = "camera rotation from a single hole displacement: no uncertainty estimate";
  }
  return out;
}

}  // namespace drillcal
