#include "core/uncertainty/measurement_plan.h"

#include "core/common/text.h"
#include "core/geometry/gaussian_radius.h"
#include "core/geometry/rotation.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>

namespace drillcal {

bool ReducedByRepeats(const std::string& input) {
  return input == budget_input::kDetector || input == budget_input::kLaserReading ||
         input == budget_input::kRobotPosition || input == budget_input::kRobotOrientation;
}

Result<PlanPrediction> PredictPlan(const PlanInput& in, int repeats) {
  auto bad = [](const std::string& m) {
    return MakeError(ErrorCode::kInvalidArgument, DRILLCAL_TEXT("measurement plan: ") + m);
  };
  if (repeats < 1) return bad(DRILLCAL_TEXT("the repeats per hole must be at least 1"));
  if (in.captures.size() != in.datum.size())
    return bad(DRILLCAL_TEXT("one predicted capture per datum hole is needed"));
  if (in.program.empty())
    return bad(DRILLCAL_TEXT("there are no program holes to predict the error at"));
  if (!(std::isfinite(in.tolerance_mm) && in.tolerance_mm > 0))
    return bad(DRILLCAL_TEXT("the program hole tolerance must be a positive number"));
  PlanPrediction out;
  out.repeats = repeats;
  out.tolerance_mm = in.tolerance_mm;
  std::vector<BudgetHole> holes;
  HoleList measured;
  for (size_t i = 0; i < in.datum.size(); ++i) {
    if (in.captures[i].id != in.datum[i].id)
      return bad(DRILLCAL_TEXT("the predicted captures are not in the datum holes' order"));
    BudgetHole h = in.captures[i];
    h.repeats.assign(static_cast<size_t>(repeats - 1),
                     BudgetCapture{h.observation, h.pixel_sigma_px, h.laser_sigma_mm});
    holes.push_back(std::move(h));
    // The prediction is about the error, not the frame: the measured holes at their nominal place
    // (and a measured normal equal to the nominal one) give the identity frame and the Jacobians
    // of a real run to first order.
    Hole m = in.datum[i];
    m.role = HoleRole::kFit;
    measured.push_back(m);
    (in.datum[i].role == HoleRole::kFit ? out.fit_ids : out.check_ids).push_back(in.datum[i].id);
    out.captures += repeats;
  }
  auto cov = PropagateHoleBudget(holes, in.head, in.robot, in.nominal);
  if (!cov) return cov.error();
  BaseDetectionOptions o;
  o.method = in.method;
  o.hole_covariance = std::move(*cov);
  o.normal_sigma_deg = in.normal_sigma_deg;
  o.normal_dof = in.normal_dof;
  o.targets_nominal = in.program;
  o.target_form_sigma_mm = in.program_form_sigma_mm;
  auto s = DetectBase(in.datum, measured, o);
  if (!s) return bad(s.error().message);
  if (s->target_errors.size() != in.program.size() || s->budget_target < 0)
    return bad(DRILLCAL_TEXT("the frame's covariance could not be computed for this plan (") +
               (s->warnings.empty() ? std::string(DRILLCAL_TEXT("degenerate geometry"))
                                    : s->warnings.back()) +
               ")");
  out.program = s->target_errors;
  out.worst = s->budget_target;
  out.worst_sigma_norm_mm = out.program[static_cast<size_t>(out.worst)].sigma_norm_mm;
  double p_out_sum = 0, p_in_min = 1;
  for (const TargetError& t : out.program) {
    out.worst_radius95_mm = std::max(out.worst_radius95_mm, t.radius95_mm);
    out.worst_radius99_mm = std::max(out.worst_radius99_mm, t.radius99_mm);
    const double p_in = GaussianSphereProbability(t.cov_mm2, in.tolerance_mm);
    p_out_sum += 1 - p_in;
    p_in_min = std::min(p_in_min, p_in);
  }
  out.p_within_low = std::max(0.0, 1 - p_out_sum);
  out.p_within_high = p_in_min;
  if (o.hole_covariance->fields.empty() && s->covariance) {
    // The frame's error [dt mm, dr deg] ~ N(0, covariance); the frame is the identity here, so a
    // program hole t moves by dt + dr x t.
    Eigen::Matrix<double, 6, 6> c = *s->covariance;
    const double rad = kPi / 180.0;
    c.bottomRows(3) *= rad;
    c.rightCols(3) *= rad;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(c);
    const Eigen::Matrix<double, 6, 6> root =
        eig.eigenvectors() * eig.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal();
    std::mt19937_64 rng(20261224);
    std::normal_distribution<double> g(0, 1);
    int inside = 0;
    const double tol2 = in.tolerance_mm * in.tolerance_mm;
    for (int k = 0; k < kJointDraws; ++k) {
      Eigen::Matrix<double, 6, 1> z;
      for (int a = 0; a < 6; ++a) z(a) = g(rng);
      const Eigen::Matrix<double, 6, 1> d = root * z;
      bool all = true;
      for (const Eigen::Vector3d& t : in.program) {
        if ((d.head<3>() + d.tail<3>().cross(t)).squaredNorm() > tol2) {
          all = false;
          break;
        }
      }
      inside += all;
    }
    out.p_within = static_cast<double>(inside) / kJointDraws;
  }
  out.meets_tolerance = out.p_within.value_or(out.p_within_low) >= kPlanConfidence;
  out.budget = s->budget;
  for (const BudgetLine& l : out.budget)
    if (ReducedByRepeats(l.input)) out.random_share += l.share;
  return out;
}

}  // namespace drillcal
