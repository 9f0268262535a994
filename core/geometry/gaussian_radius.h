#pragma once

#include <Eigen/Core>

namespace drillcal {

// Radius r of the sphere about the mean that holds probability `p` of a zero-mean 3D Gaussian with
// covariance `cov` (units^2 -> units): P(|x| <= r) = p. For an isotropic covariance sigma^2 I it is
// sigma * sqrt(chi2_3(p)) (2.7955 sigma at 95 %); for a flat or needle-like covariance it tends to
// the 2D (2.4477 sigma) or 1D (1.9600 sigma) value. Not sqrt(trace), which holds only ~61 % of an
// isotropic 3D Gaussian. `cov` must be symmetric positive semi-definite (negative eigenvalues from
// rounding are treated as 0); p in (0, 1). Returns 0 for a zero covariance.
double GaussianRadius(const Eigen::Matrix3d& cov, double p = 0.95);

// P(|x| <= r) for x ~ N(0, cov): the inverse of GaussianRadius.
double GaussianSphereProbability(const Eigen::Matrix3d& cov, double r);

}  // namespace drillcal
