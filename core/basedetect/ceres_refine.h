#pragma once

#include "core/basedetect/base_detection.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace drillcal {

// Refines q = R p + t with Ceres (angle-axis + translation), starting from `initial`, minimising
// sum_i rho(w_i * |R p_i + t - q_i|^2) with the chosen robust loss. Returns q_from_p; also the
// final per-point weights w_i * rho'(s_i) (IRLS-equivalent, used to propagate the covariance).
struct CeresRefineResult {
  Rigid3 q_from_p = Rigid3::Identity();
  std::vector<double> effective_weights;
  int iterations = 0;
  bool converged = false;
  std::string termination;  // Ceres' termination message when not converged
};
CeresRefineResult RefineRigidCeres(const std::vector<Eigen::Vector3d>& p,
                                   const std::vector<Eigen::Vector3d>& q,
                                   const std::vector<double>& w, const Rigid3& initial,
                                   RobustLoss loss, double loss_scale_mm);

}  // namespace drillcal
