#include "core/calibration/calibration.h"
#include "core/geometry/rotation.h"
#include "core/geometry/similarity2d.h"

#include <Eigen/Geometry>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>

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
  if (!image_centre_px.allFinite() || !spindle_in_visual_mm.allFinite() ||
      !std::isfinite(surface_depth_mm))
    return MakeError(ErrorCode::kInvalidArgument,
                     "direction calibration: the image centre, spindle position or surface depth "
                     "is not finite");
  if (!(std::isfinite(robot_sigma_mm) && robot_sigma_mm >= 0))
    return MakeError(ErrorCode::kInvalidArgument,
                     "direction calibration: the robot's position sigma must be >= 0 mm");
  if (!(std::isfinite(robot_orientation_sigma_deg) && robot_orientation_sigma_deg >= 0))
    return MakeError(ErrorCode::kInvalidArgument,
                     "direction calibration: the robot's orientation sigma must be >= 0 deg");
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
// The upper `alpha` quantile of the F distribution with (d1, d2) degrees of freedom.
double FCritical(int d1, int d2, double alpha) {
  const boost::math::fisher_f f(d1, d2);
  return boost::math::quantile(boost::math::complement(f, alpha));
}
// A direction move that turns the head more than this is not a translation.
constexpr double kMaxDirectionTurnDeg = 1.0;
}  // namespace

Result<DirectionCalibrationSummary> CalibrateDirection(const std::vector<DirectionMove>& moves,
                                                       const DirectionCalibrationOptions& o) {
  if (auto s = o.Validate(); !s) return s.error();
  if (moves.empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     "direction calibration needs at least one robot move");
  struct Obs {
    int move;
    std::string id;
    Eigen::Vector2d before_px, dv, e;
  };
  std::vector<Obs> obs;
  for (size_t k = 0; k < moves.size(); ++k) {
    const auto& mv = moves[k];
    if (!mv.move_in_tool_mm.allFinite() || !mv.turn_in_head_deg.allFinite())
      return MakeError(ErrorCode::kInvalidArgument,
                       "move " + std::to_string(k + 1) + " has a non-finite length or turn");
    if (mv.move_in_tool_mm.norm() < 0.1) {
      return MakeError(
          ErrorCode::kInvalidArgument,
          "move " + std::to_string(k + 1) + " is shorter than 0.1 mm; use a move of several mm");
    }
    if (mv.turn_in_head_deg.norm() > kMaxDirectionTurnDeg) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "the head turned " + std::to_string(mv.turn_in_head_deg.norm()) +
                           " deg during move " + std::to_string(k + 1) +
                           ": direction moves must be translations of the head (check the "
                           "taught pose and the move definitions)");
    }
    int used = 0;
    for (const auto& [id, before] : mv.before) {
      auto it = mv.after.find(id);
      if (it == mv.after.end()) continue;
      if (!before.allFinite() || !it->second.allFinite()) {
        return MakeError(ErrorCode::kInvalidArgument, "hole '" + id + "' of move " +
                                                          std::to_string(k + 1) +
                                                          " has a non-finite pixel position");
      }
      obs.push_back({static_cast<int>(k), id, before, (it->second - before) / o.px_per_mm,
                     Eigen::Vector2d::Zero()});
      ++used;
    }
    if (used == 0) {
      return MakeError(
          ErrorCode::kNotFound,
          "move " + std::to_string(k + 1) + ": no hole was found both before and after the move");
    }
  }
  // A fixed hole at q (head coordinates, before) is at R^T (q - t) after a move (R, t) =
  // head_before_from_head_after, so the head sees it move by -d with d = q - R^T (q - t) (= t
  // without a turn). In the visual frame: dv = -R(mount + theta)^T d = R(-theta) * e with
  // e = -R(mount)^T d, the displacement expected for theta = 0. q needs theta (the hole's place
  // relative to the spindle axis), so the fit is repeated once with the first estimate.
  const Eigen::Matrix2d r_mount_t = Rot2(DegToRad(o.camera_mount_deg)).transpose();
  // The hole relative to the TCP in head axes before the move (q) and after it (R^T (q - t)).
  struct HeadPlaces {
    Eigen::Vector3d before, after;
  };
  const auto places = [&](const Obs& ob, double theta_deg) -> HeadPlaces {
    const DirectionMove& mv = moves[static_cast<size_t>(ob.move)];
    const Eigen::Vector2d v = VisualFromPixel(ob.before_px, o.image_centre_px, o.px_per_mm);
    const Eigen::Vector2d q_xy =
        Rot2(DegToRad(o.camera_mount_deg + theta_deg)) * (v - o.spindle_in_visual_mm);
    const Eigen::Vector3d q(q_xy.x(), q_xy.y(), o.surface_depth_mm);
    const Eigen::Vector3d t(mv.move_in_tool_mm.x(), mv.move_in_tool_mm.y(), 0);
    const Eigen::Vector3d w = mv.turn_in_head_deg * DegToRad(1.0);
    if (!(w.norm() > 0)) return {q, q - t};
    const Eigen::Matrix3d r = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    return {q, r.transpose() * (q - t)};
  };
  const auto expected = [&](const Obs& ob, double theta_deg) -> Eigen::Vector2d {
    const DirectionMove& mv = moves[static_cast<size_t>(ob.move)];
    if (!(mv.turn_in_head_deg.norm() > 0)) return -(r_mount_t * mv.move_in_tool_mm);
    const HeadPlaces h = places(ob, theta_deg);
    return -(r_mount_t * (h.before - h.after).head<2>());
  };
  double theta_deg = 0;
  Result<Similarity2> fit = MakeError(ErrorCode::kInternal, "direction fit not run");
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Eigen::Vector2d> e, seen;
    for (Obs& ob : obs) {
      ob.e = expected(ob, theta_deg);
      e.push_back(ob.e);
      seen.push_back(ob.dv);
    }
    // dv = R(-theta) e: the rotation of the least-squares similarity of the displacements (about
    // the origin: displacements have no translation).
    fit = FitSimilarity2d(e, seen, SimilarityCentre::kOrigin);
    if (!fit) return fit.error();
    theta_deg = -RadToDeg(fit->angle_rad);
  }
  const double see = fit->spread;
  DirectionCalibrationSummary out;
  out.camera_rotation_deg = theta_deg;
  const Eigen::Matrix2d r = fit->Rotation();
  double sproj = 0, ss = 0;
  // Per move: the holes' perpendicular residuals p (what the angle is fitted from), their levers
  // |e| and counts, for the two-level variance below.
  struct MoveSums {
    int n = 0;
    double sum_p = 0, sum_p2 = 0, sum_l = 0, sum_l2 = 0;
    // sum L_i u_i and sum L_i (q_i x u_i) at the poses before and after: what the robot's error
    // at the move's two poses does to sum L_i p_i (head axes; u_i the residual's direction, q_i
    // the hole relative to the TCP).
    Eigen::Vector3d lu = Eigen::Vector3d::Zero(), lqb = Eigen::Vector3d::Zero(),
                    lqa = Eigen::Vector3d::Zero();
  };
  std::vector<MoveSums> per_move(moves.size());
  const Eigen::Matrix2d head_from_visual = Rot2(DegToRad(o.camera_mount_deg + theta_deg));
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
    MoveSums& m = per_move[static_cast<size_t>(ob.move)];
    ++m.n;
    m.sum_p += perp;
    m.sum_p2 += perp * perp;
    m.sum_l += ob.e.norm();
    m.sum_l2 += ob.e.squaredNorm();
    {
      const Eigen::Vector2d n_vis = (r * ob.e).normalized();
      const Eigen::Vector2d u_xy = head_from_visual * Eigen::Vector2d(-n_vis.y(), n_vis.x());
      const Eigen::Vector3d u(u_xy.x(), u_xy.y(), 0);
      const HeadPlaces h = places(ob, theta_deg);
      const double l = ob.e.norm();
      m.lu += l * u;
      m.lqb += l * h.before.cross(u);
      m.lqa += l * h.after.cross(u);
    }
    out.max_length_error_mm = std::max(out.max_length_error_mm, std::abs(res.length_error_mm));
    out.residuals.push_back(res);
  }
  const double n = static_cast<double>(obs.size());
  out.scale_ratio = sproj / see;
  out.rms_mm = std::sqrt(ss / n);
  if (obs.size() < 2) {
    out.message = "camera rotation from a single hole displacement: no uncertainty estimate";
    return out;
  }
  // Two levels of error in each perpendicular residual: per hole (detection) and per move (the
  // robot's error at the move's two poses, shared by all its holes). theta's estimate is
  // sum(L_i p_i) / sum(L_i^2), so Var(theta) = sum over moves of (S_m^2 s_move^2 + Q_m s_w^2) /
  // see^2 with S_m = sum L_i, Q_m = sum L_i^2 of the move's holes.
  double ss_within = 0, ss_means = 0, within_share = 0;
  int df_within = 0, m_used = 0;
  for (const MoveSums& m : per_move) {
    if (m.n == 0) continue;
    ++m_used;
    const double mean = m.sum_p / m.n;
    ss_within += m.sum_p2 - m.n * mean * mean;
    df_within += m.n - 1;
    ss_means += mean * mean;
    within_share += 1.0 / m.n;
  }
  double var_w = 0, var_move = 0;
  if (df_within > 0) {
    var_w = std::max(ss_within, 0.0) / df_within;
    if (m_used >= 2) {
      // The moves' mean residuals scatter by s_move^2 + s_w^2 / n_m; s_move^2 is kept only when
      // that scatter is significantly above what detection alone gives (F test, 5 %): otherwise
      // it is noise of the estimate (the pooling rule of a random-effects analysis).
      const double var_means = ss_means / (m_used - 1);
      const double expected_means = var_w * within_share / m_used;
      const double f_crit = FCritical(m_used - 1, df_within, 0.05);
      if (expected_means > 0 && var_means / expected_means > f_crit)
        var_move = var_means - expected_means;
      else if (expected_means <= 0 && var_means > 0)
        var_move = var_means;
    }
  } else {
    // One hole per move: every residual carries both levels; they cannot be told apart.
    var_move = ss_means / std::max(m_used - 1, 1);
  }
  // What the declared robot gives per move: its position error at the two poses along each
  // hole's residual direction, and its turn about the TCP at each hole's place. When the robot is
  // declared, that is the move's variance unless the moves' mean residuals scatter significantly
  // more than it says (chi-square over the moves, 5 %): a 4-move estimate taken whenever it is
  // larger would raise the stated sigma by ~10 % on average for nothing.
  const double sp2 = o.robot_sigma_mm * o.robot_sigma_mm,
               so2 = std::pow(DegToRad(o.robot_orientation_sigma_deg), 2);
  std::vector<double> robot_var(per_move.size(), 0.0);
  double chi2 = 0;
  bool declared = false;
  for (size_t k = 0; k < per_move.size(); ++k) {
    const MoveSums& m = per_move[k];
    if (m.n == 0) continue;
    robot_var[k] =
        2.0 * sp2 * m.lu.squaredNorm() + so2 * (m.lqb.squaredNorm() + m.lqa.squaredNorm());
    declared = declared || robot_var[k] > 0;
    const double mean = m.sum_p / m.n;
    const double expected = (m.sum_l > 0 ? robot_var[k] / (m.sum_l * m.sum_l) : 0.0) + var_w / m.n;
    if (expected > 0) chi2 += mean * mean / expected;
  }
  if (declared && m_used >= 2) {
    const boost::math::chi_squared dist(m_used - 1);
    if (chi2 <= boost::math::quantile(boost::math::complement(dist, 0.05))) var_move = 0;
  }
  double var_theta = 0, var_robot = 0, var_move_shown = var_move;
  for (size_t k = 0; k < per_move.size(); ++k) {
    const MoveSums& m = per_move[k];
    if (m.n == 0) continue;
    const double robot = robot_var[k];
    const double move = std::max(m.sum_l * m.sum_l * var_move, robot);
    var_theta += move + m.sum_l2 * var_w;
    var_robot += robot;
    if (m.sum_l > 0) var_move_shown = std::max(var_move_shown, move / (m.sum_l * m.sum_l));
  }
  var_theta /= see * see;
  out.sigma_rotation_robot_deg = RadToDeg(std::sqrt(var_robot) / see);
  out.sigma_rotation_deg = RadToDeg(std::sqrt(var_theta));
  out.sigma_within_mm = std::sqrt(var_w);
  out.sigma_move_mm = std::sqrt(var_move_shown);
  out.message = "camera rotation from " + std::to_string(obs.size()) + " hole displacements in " +
                std::to_string(moves.size()) + " move(s)";
  return out;
}

}  // namespace drillcal
