#include "core/uncertainty/hole_budget.h"

#include "core/geometry/rotation.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace drillcal {

namespace {

// Central difference of f at step h (3-vector valued).
Eigen::Vector3d Central(const std::function<Eigen::Vector3d(double)>& f, double h) {
  return (f(+h) - f(-h)) / (2 * h);
}

std::string Num(const char* fmt, double v) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

}  // namespace

HoleJacobian HoleInBaseJacobian(const HoleObservation& obs, const HeadCalibration& cal) {
  HoleJacobian j;
  auto with = [&](auto edit) {
    return [&, edit](double d) {
      HoleObservation o = obs;
      HeadCalibration c = cal;
      edit(o, c, d);
      return HoleInBase(o, c);
    };
  };
  for (int a = 0; a < 2; ++a) {
    j.pixel.col(a) = Central(
        with([a](HoleObservation& o, HeadCalibration&, double d) { o.pixel(a) += d; }), 1e-3);
    j.spindle.col(a) = Central(with([a](HoleObservation&, HeadCalibration& c, double d) {
                                 c.spindle_in_visual_mm(a) += d;
                               }),
                               1e-4);
  }
  j.laser =
      Central(with([](HoleObservation& o, HeadCalibration&, double d) { o.laser_mm += d; }), 1e-4);
  j.px_per_mm =
      Central(with([](HoleObservation&, HeadCalibration& c, double d) { c.px_per_mm += d; }), 1e-5);
  j.camera_rotation = Central(
      with([](HoleObservation&, HeadCalibration& c, double d) { c.camera_rotation_deg += d; }),
      1e-5);
  j.beam_angle = Central(
      with([](HoleObservation&, HeadCalibration& c, double d) { c.laser_beam_angle_deg += d; }),
      1e-5);
  j.laser_zero = Central(
      with([](HoleObservation&, HeadCalibration& c, double d) { c.laser_zero_mm += d; }), 1e-4);
  // p = t + R q: d p / d t = I; a turn exp(w) R about the TCP: d p / d w = -[R q]x.
  const Rigid3 pose = RigidFromXyzAbc(obs.base_from_tool);
  const Eigen::Vector3d rq = pose.linear() * HoleInTool(obs.pixel, obs.laser_mm, cal);
  j.robot_position = Eigen::Matrix3d::Identity();
  j.robot_orientation = -Skew(rq);
  return j;
}

Result<HoleCovariance> PropagateHoleBudget(const std::vector<BudgetHole>& holes,
                                           const HeadCalibration& cal,
                                           const RobotUncertainty& robot,
                                           const NominalUncertainty& nominal) {
  auto bad = [](const std::string& m) {
    return MakeError(ErrorCode::kInvalidArgument, "uncertainty budget: " + m);
  };
  if (holes.empty()) return bad("no measured hole");
  if (auto v = cal.Validate(); !v) return v.error();
  if (!(std::isfinite(robot.repeatability_mm) && robot.repeatability_mm >= 0 &&
        std::isfinite(robot.orientation_sigma_deg) && robot.orientation_sigma_deg >= 0))
    return bad("the robot repeatability must be zero or a positive number");
  if (!(std::isfinite(robot.abs_orientation_sigma_deg) && robot.abs_orientation_sigma_deg >= 0 &&
        std::isfinite(robot.abs_gradient_mm_per_m) && robot.abs_gradient_mm_per_m >= 0))
    return bad("the robot's absolute accuracy must be zero or a positive number");
  if (!(std::isfinite(nominal.datum_hole_tolerance_mm) && nominal.datum_hole_tolerance_mm >= 0))
    return bad("the datum hole tolerance must be zero or a positive number");
  for (const auto& h : holes) {
    if (!(std::isfinite(h.pixel_sigma_px) && h.pixel_sigma_px >= 0 &&
          std::isfinite(h.laser_sigma_mm) && h.laser_sigma_mm >= 0))
      return bad("hole '" + h.id + "' has a negative or non-finite uncertainty");
    if (!h.observation.pixel.allFinite() || !std::isfinite(h.observation.laser_mm))
      return bad("hole '" + h.id + "' has a non-finite observation");
  }

  const Eigen::Index n = static_cast<Eigen::Index>(holes.size());
  std::vector<HoleJacobian> jac;
  for (const auto& h : holes) jac.push_back(HoleInBaseJacobian(h.observation, cal));

  HoleCovariance out;
  for (const auto& h : holes) out.ids.push_back(h.id);
  // Per-hole input: block-diagonal J_i S_i J_i'.
  auto per_hole = [&](const char* input, const std::string& source, auto block) {
    CovarianceContribution c;
    c.input = input;
    c.source = source;
    c.common = false;
    c.mm2 = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (Eigen::Index i = 0; i < n; ++i) c.mm2.block<3, 3>(3 * i, 3 * i) = block(i);
    if (c.mm2.trace() > 0) out.parts.push_back(std::move(c));
  };
  // Common input: the stacked column g = [J_1; ...; J_N] (3N x k), g S g'.
  auto common = [&](const char* input, const std::string& source, auto column, int k,
                    double sigma) {
    if (!(sigma > 0)) return;
    Eigen::MatrixXd g(3 * n, k);
    for (Eigen::Index i = 0; i < n; ++i) g.block(3 * i, 0, 3, k) = column(i);
    CovarianceContribution c;
    c.input = input;
    c.source = source;
    c.common = true;
    c.mm2 = sigma * sigma * g * g.transpose();
    out.parts.push_back(std::move(c));
  };

  double max_px = 0, max_laser = 0;
  for (const auto& h : holes) {
    max_px = std::max(max_px, h.pixel_sigma_px);
    max_laser = std::max(max_laser, h.laser_sigma_mm);
  }
  per_hole(budget_input::kDetector, "detector fit, up to " + Num("%.3g px", max_px) + " per axis",
           [&](Eigen::Index i) -> Eigen::Matrix3d {
             const double s = holes[i].pixel_sigma_px;
             return s * s * jac[i].pixel * jac[i].pixel.transpose();
           });
  per_hole(budget_input::kLaserReading,
           "laser noise of the averaged reading, up to " + Num("%.3g mm", max_laser),
           [&](Eigen::Index i) -> Eigen::Matrix3d {
             const double s = holes[i].laser_sigma_mm;
             return s * s * jac[i].laser * jac[i].laser.transpose();
           });
  const double sp = robot.PositionSigmaMm();
  per_hole(budget_input::kRobotPosition,
           "declared RP " + Num("%.3g mm", robot.repeatability_mm) +
               " (ISO 9283) = " + Num("%.3g mm", sp) + " per axis",
           [&](Eigen::Index) -> Eigen::Matrix3d { return sp * sp * Eigen::Matrix3d::Identity(); });
  const double so = DegToRad(robot.orientation_sigma_deg);
  per_hole(budget_input::kRobotOrientation,
           "declared " + Num("%.3g deg", robot.orientation_sigma_deg) + " per axis",
           [&](Eigen::Index i) -> Eigen::Matrix3d {
             return so * so * jac[i].robot_orientation * jac[i].robot_orientation.transpose();
           });

  // Absolute accuracy: common to all holes (the error field is smooth over a part).
  common(
      budget_input::kRobotAbsOrientation,
      "declared absolute orientation error " + Num("%.3g deg", robot.abs_orientation_sigma_deg) +
          " per axis (1 sigma)",
      [&](Eigen::Index i) -> Eigen::MatrixXd { return jac[i].robot_orientation; }, 3,
      DegToRad(robot.abs_orientation_sigma_deg));
  // The absolute position error's gradient: a field over the part (CommonFieldContribution),
  // seen at the TCP of each capture (the measured hole moves with the TCP) and again where the
  // drill lands; the frame takes up its rigid part.
  if (robot.abs_gradient_mm_per_m > 0) {
    CommonFieldContribution f;
    f.input = budget_input::kRobotAbsGradient;
    f.source = "declared absolute error gradient " + Num("%.3g mm/m", robot.abs_gradient_mm_per_m) +
               " (1 sigma per component)";
    f.sigma = robot.abs_gradient_mm_per_m / 1000.0;
    std::vector<Eigen::Vector3d> tcp;
    for (const auto& h : holes)
      tcp.push_back(RigidFromXyzAbc(h.observation.base_from_tool).translation());
    f.origin = Eigen::Vector3d::Zero();
    for (const auto& q : tcp) f.origin += q / static_cast<double>(tcp.size());
    f.holes = Eigen::MatrixXd::Zero(3 * n, 9);
    for (Eigen::Index i = 0; i < n; ++i)
      f.holes.block(3 * i, 0, 3, 9) = -f.AtDrillPoint(tcp[static_cast<size_t>(i)]);
    out.fields.push_back(std::move(f));
  }

  const HeadUncertainty& u = cal.uncertainty;
  common(
      budget_input::kPixelScale, "plate scale: " + Num("%.3g px/mm", u.px_per_mm),
      [&](Eigen::Index i) -> Eigen::MatrixXd { return jac[i].px_per_mm; }, 1, u.px_per_mm);
  common(
      budget_input::kSpindle, "position calibration: " + Num("%.3g mm", u.spindle_mm) + " per axis",
      [&](Eigen::Index i) -> Eigen::MatrixXd { return jac[i].spindle; }, 2, u.spindle_mm);
  common(
      budget_input::kCameraRotation,
      "direction calibration: " + Num("%.3g deg", u.camera_rotation_deg),
      [&](Eigen::Index i) -> Eigen::MatrixXd { return jac[i].camera_rotation; }, 1,
      u.camera_rotation_deg);
  common(
      budget_input::kBeamAngle, "laser calibration: " + Num("%.3g deg", u.laser_beam_angle_deg),
      [&](Eigen::Index i) -> Eigen::MatrixXd { return jac[i].beam_angle; }, 1,
      u.laser_beam_angle_deg);
  common(
      budget_input::kLaserZero, "laser zero: " + Num("%.3g mm", u.laser_zero_mm),
      [&](Eigen::Index i) -> Eigen::MatrixXd { return jac[i].laser_zero; }, 1, u.laser_zero_mm);
  const double tol_sigma = nominal.datum_hole_tolerance_mm / 2.0;
  per_hole(budget_input::kDatumTolerance,
           "datum_hole_tolerance_mm = +/-" + Num("%.3g mm", nominal.datum_hole_tolerance_mm) +
               " (2 sigma per axis)",
           [&](Eigen::Index) -> Eigen::Matrix3d {
             return Eigen::Matrix3d::Identity() * tol_sigma * tol_sigma;
           });
  if (out.parts.empty() && out.fields.empty()) return bad("every input has zero uncertainty");
  return out;
}

}  // namespace drillcal
