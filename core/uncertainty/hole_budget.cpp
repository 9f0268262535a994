#include "core/uncertainty/hole_budget.h"

#include "core/common/format.h"
#include "core/common/text.h"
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
    return MakeError(ErrorCode::kInvalidArgument, DRILLCAL_TEXT("uncertainty budget: ") + m);
  };
  if (holes.empty()) return bad(DRILLCAL_TEXT("no measured hole"));
  if (auto v = cal.Validate(); !v) return v.error();
  if (!(std::isfinite(robot.repeatability_mm) && robot.repeatability_mm >= 0 &&
        std::isfinite(robot.orientation_sigma_deg) && robot.orientation_sigma_deg >= 0))
    return bad(DRILLCAL_TEXT("the robot repeatability must be zero or a positive number"));
  if (!(std::isfinite(robot.abs_orientation_sigma_deg) && robot.abs_orientation_sigma_deg >= 0 &&
        std::isfinite(robot.abs_gradient_mm_per_m) && robot.abs_gradient_mm_per_m >= 0))
    return bad(DRILLCAL_TEXT("the robot's absolute accuracy must be zero or a positive number"));
  if (!(std::isfinite(nominal.datum_hole_tolerance_mm) && nominal.datum_hole_tolerance_mm >= 0))
    return bad(DRILLCAL_TEXT("the datum hole tolerance must be zero or a positive number"));
  // Every capture of every hole: the first, then its repeats.
  std::vector<std::vector<BudgetCapture>> caps;
  for (const auto& h : holes) {
    std::vector<BudgetCapture> c{{h.observation, h.pixel_sigma_px, h.laser_sigma_mm}};
    c.insert(c.end(), h.repeats.begin(), h.repeats.end());
    for (const auto& k : c) {
      if (!(std::isfinite(k.pixel_sigma_px) && k.pixel_sigma_px >= 0 &&
            std::isfinite(k.laser_sigma_mm) && k.laser_sigma_mm >= 0))
        return bad(Format(DRILLCAL_TEXT("hole '%s' has a negative or non-finite uncertainty"),
                          h.id.c_str()));
      if (!k.observation.pixel.allFinite() || !std::isfinite(k.observation.laser_mm))
        return bad(Format(DRILLCAL_TEXT("hole '%s' has a non-finite observation"), h.id.c_str()));
    }
    caps.push_back(std::move(c));
  }

  const Eigen::Index n = static_cast<Eigen::Index>(holes.size());
  std::vector<std::vector<HoleJacobian>> jac(holes.size());
  for (size_t i = 0; i < holes.size(); ++i)
    for (const auto& c : caps[i]) jac[i].push_back(HoleInBaseJacobian(c.observation, cal));

  HoleCovariance out;
  for (const auto& h : holes) out.ids.push_back(h.id);
  // Per-capture input (independent from capture to capture and hole to hole): block-diagonal; the
  // mean of a hole's K captures has (1 / K^2) sum_c J_c S_c J_c'.
  auto per_capture = [&](const char* input, const std::string& source, auto block) {
    CovarianceContribution c;
    c.input = input;
    c.source = source;
    c.common = false;
    c.mm2 = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& ci = caps[static_cast<size_t>(i)];
      const double k = static_cast<double>(ci.size());
      Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
      for (size_t q = 0; q < ci.size(); ++q) sum += block(ci[q], jac[static_cast<size_t>(i)][q]);
      c.mm2.block<3, 3>(3 * i, 3 * i) = sum / (k * k);
    }
    if (c.mm2.trace() > 0) out.parts.push_back(std::move(c));
  };
  // Common input: the stacked column g = [J_1; ...; J_N] (3N x k), g S g', each hole's J the mean
  // over its captures (the input moves every capture alike).
  auto common = [&](const char* input, const std::string& source, auto column, int k,
                    double sigma) {
    if (!(sigma > 0)) return;
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(3 * n, k);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& ji = jac[static_cast<size_t>(i)];
      for (const auto& j : ji)
        g.block(3 * i, 0, 3, k) += column(j) / static_cast<double>(ji.size());
    }
    CovarianceContribution c;
    c.input = input;
    c.source = source;
    c.common = true;
    c.mm2 = sigma * sigma * g * g.transpose();
    out.parts.push_back(std::move(c));
  };

  double max_px = 0, max_laser = 0;
  for (const auto& ci : caps)
    for (const auto& c : ci) {
      max_px = std::max(max_px, c.pixel_sigma_px);
      max_laser = std::max(max_laser, c.laser_sigma_mm);
    }
  per_capture(budget_input::kDetector,
              Format(DRILLCAL_TEXT("detector fit, up to %.3g px per axis"), max_px),
              [&](const BudgetCapture& c, const HoleJacobian& j) -> Eigen::Matrix3d {
                const double s = c.pixel_sigma_px;
                return s * s * j.pixel * j.pixel.transpose();
              });
  per_capture(
      budget_input::kLaserReading,
      Format(DRILLCAL_TEXT("laser noise of the averaged reading, up to %.3g mm"), max_laser),
      [&](const BudgetCapture& c, const HoleJacobian& j) -> Eigen::Matrix3d {
        const double s = c.laser_sigma_mm;
        return s * s * j.laser * j.laser.transpose();
      });
  const double sp = robot.PositionSigmaMm();
  per_capture(budget_input::kRobotPosition,
              Format(DRILLCAL_TEXT("declared RP %.3g mm (ISO 9283) = %.3g mm per axis"),
                     robot.repeatability_mm, sp),
              [&](const BudgetCapture&, const HoleJacobian&) -> Eigen::Matrix3d {
                return sp * sp * Eigen::Matrix3d::Identity();
              });
  const double so = DegToRad(robot.orientation_sigma_deg);
  per_capture(budget_input::kRobotOrientation,
              Format(DRILLCAL_TEXT("declared %.3g deg per axis"), robot.orientation_sigma_deg),
              [&](const BudgetCapture&, const HoleJacobian& j) -> Eigen::Matrix3d {
                return so * so * j.robot_orientation * j.robot_orientation.transpose();
              });

  // Absolute accuracy: common to all holes (the error field is smooth over a part).
  common(
      budget_input::kRobotAbsOrientation,
      Format(DRILLCAL_TEXT("declared absolute orientation error %.3g deg per axis (1 sigma)"),
             robot.abs_orientation_sigma_deg),
      [&](const HoleJacobian& j) -> Eigen::MatrixXd { return j.robot_orientation; }, 3,
      DegToRad(robot.abs_orientation_sigma_deg));
  // The absolute position error's gradient: a field over the part (CommonFieldContribution),
  // seen at the TCP of each capture (the measured hole moves with the TCP) and again where the
  // drill lands; the frame takes up its rigid part. A hole's row is the mean over its captures.
  if (robot.abs_gradient_mm_per_m > 0) {
    CommonFieldContribution f;
    f.input = budget_input::kRobotAbsGradient;
    f.source = Format(DRILLCAL_TEXT("declared absolute error gradient %.3g mm/m (1 sigma per "
                                    "component)"),
                      robot.abs_gradient_mm_per_m);
    f.sigma = robot.abs_gradient_mm_per_m / 1000.0;
    std::vector<std::vector<Eigen::Vector3d>> tcp(holes.size());
    f.origin = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < holes.size(); ++i) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& c : caps[i]) {
        tcp[i].push_back(RigidFromXyzAbc(c.observation.base_from_tool).translation());
        mean += tcp[i].back() / static_cast<double>(caps[i].size());
      }
      f.origin += mean / static_cast<double>(holes.size());
    }
    f.holes = Eigen::MatrixXd::Zero(3 * n, 9);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& ti = tcp[static_cast<size_t>(i)];
      for (const auto& q : ti)
        f.holes.block(3 * i, 0, 3, 9) -= f.AtDrillPoint(q) / static_cast<double>(ti.size());
    }
    out.fields.push_back(std::move(f));
  }

  const HeadUncertainty& u = cal.uncertainty;
  common(
      budget_input::kPixelScale, Format(DRILLCAL_TEXT("plate scale: %.3g px/mm"), u.px_per_mm),
      [&](const HoleJacobian& j) -> Eigen::MatrixXd { return j.px_per_mm; }, 1, u.px_per_mm);
  common(
      budget_input::kSpindle,
      Format(DRILLCAL_TEXT("position calibration: %.3g mm per axis"), u.spindle_mm),
      [&](const HoleJacobian& j) -> Eigen::MatrixXd { return j.spindle; }, 2, u.spindle_mm);
  common(
      budget_input::kCameraRotation,
      Format(DRILLCAL_TEXT("direction calibration: %.3g deg"), u.camera_rotation_deg),
      [&](const HoleJacobian& j) -> Eigen::MatrixXd { return j.camera_rotation; }, 1,
      u.camera_rotation_deg);
  common(
      budget_input::kBeamAngle,
      Format(DRILLCAL_TEXT("laser calibration: %.3g deg"), u.laser_beam_angle_deg),
      [&](const HoleJacobian& j) -> Eigen::MatrixXd { return j.beam_angle; }, 1,
      u.laser_beam_angle_deg);
  common(
      budget_input::kLaserZero, Format(DRILLCAL_TEXT("laser zero: %.3g mm"), u.laser_zero_mm),
      [&](const HoleJacobian& j) -> Eigen::MatrixXd { return j.laser_zero; }, 1, u.laser_zero_mm);
  const double tol_sigma = nominal.datum_hole_tolerance_mm / 2.0;
  // Per hole, the same for all its captures (not reduced by repeats).
  CovarianceContribution tol;
  tol.input = budget_input::kDatumTolerance;
  tol.source = Format(DRILLCAL_TEXT("datum_hole_tolerance_mm = +/-%.3g mm (2 sigma per axis)"),
                      nominal.datum_hole_tolerance_mm);
  tol.mm2 = Eigen::MatrixXd::Identity(3 * n, 3 * n) * tol_sigma * tol_sigma;
  if (tol.mm2.trace() > 0) out.parts.push_back(std::move(tol));
  if (out.parts.empty() && out.fields.empty())
    return bad(DRILLCAL_TEXT("every input has zero uncertainty"));
  return out;
}

}  // namespace drillcal
