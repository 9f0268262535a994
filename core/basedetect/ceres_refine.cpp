#include "core/basedetect/ceres_refine.h"

#include "core/geometry/rotation.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

namespace drillcal {
namespace {

// Residual sqrt(w) * (R(aa) p + t - q), 3 components, mm.
struct PointResidual {
  PointResidual(const Eigen::Vector3d& p, const Eigen::Vector3d& q, double sqrt_w)
      : p_(p), q_(q), sqrt_w_(sqrt_w) {}
  template <typename T>
  bool operator()(const T* aa, const T* t, T* r) const {
    const T p[3] = {T(p_.x()), T(p_.y()), T(p_.z())};
    T rp[3];
    ceres::AngleAxisRotatePoint(aa, p, rp);
    for (int k = 0; k < 3; ++k) r[k] = T(sqrt_w_) * (rp[k] + t[k] - T(q_(k)));
    return true;
  }
  Eigen::Vector3d p_, q_;
  double sqrt_w_;
};

}  // namespace

CeresRefineResult RefineRigidCeres(const std::vector<Eigen::Vector3d>& p,
                                   const std::vector<Eigen::Vector3d>& q,
                                   const std::vector<double>& w, const Rigid3& initial,
                                   RobustLoss loss, double loss_scale_mm) {
  // Rotate about the nominal centroid so the angle-axis and translation are well conditioned even
  // when the holes are far from the base origin.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& pi : p) centroid += pi;
  centroid /= static_cast<double>(p.size());
  const Eigen::Vector3d rotvec = RotationVectorFromRotation(initial.linear());
  double aa[3] = {rotvec.x(), rotvec.y(), rotvec.z()};
  const Eigen::Vector3d t0 = initial * centroid;  // q = R (p - c) + t'
  double t[3] = {t0.x(), t0.y(), t0.z()};

  ceres::Problem problem;
  for (size_t i = 0; i < p.size(); ++i) {
    ceres::LossFunction* lf = nullptr;
    if (loss == RobustLoss::kHuber) lf = new ceres::HuberLoss(loss_scale_mm);
    if (loss == RobustLoss::kCauchy) lf = new ceres::CauchyLoss(loss_scale_mm);
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointResidual, 3, 3, 3>(
                                 new PointResidual(p[i] - centroid, q[i], std::sqrt(w[i]))),
                             lf, aa, t);
  }
  ceres::Solver::Options opts;
  opts.linear_solver_type = ceres::DENSE_QR;
  opts.max_num_iterations = 200;
  opts.function_tolerance = 1e-16;
  opts.gradient_tolerance = 1e-16;
  opts.parameter_tolerance = 1e-14;
  opts.logging_type = ceres::SILENT;
  opts.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(opts, &problem, &summary);

  CeresRefineResult out;
  const Eigen::Matrix3d r = RotationFromRotationVector(Eigen::Vector3d(aa[0], aa[1], aa[2]));
  out.q_from_p = MakeRigid(r, Eigen::Vector3d(t[0], t[1], t[2]) - r * centroid);
  out.iterations = static_cast<int>(summary.iterations.size());
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  if (!out.converged) out.termination = summary.message;
  out.effective_weights.resize(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    const double s = w[i] * (out.q_from_p * p[i] - q[i]).squaredNorm();
    double rho[3] = {s, 1.0, 0.0};
    if (loss == RobustLoss::kHuber) ceres::HuberLoss(loss_scale_mm).Evaluate(s, rho);
    if (loss == RobustLoss::kCauchy) ceres::CauchyLoss(loss_scale_mm).Evaluate(s, rho);
    out.effective_weights[i] = w[i] * rho[1];
  }
  return out;
}

}  // namespace drillcal
