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

// How much a coverage radius drawn with GaussianRadius widens when the covariance's scale is not
// known but estimated with `dof` degrees of freedom (a fit's a-posteriori sigma; GUM G.3 and G.6):
// the error over the estimated sigma follows F(p, dof) instead of chi2(p) / p, so the factor is
// sqrt(p F_prob(p, dof) / chi2_prob(p)) for an error of `p` dimensions. 1.310 for the 6 degrees of
// freedom of a 9-point plane fit in 2-D at 95 %; 1 for dof <= 0 or infinite (a known sigma).
double EstimatedScaleRadiusFactor(double dof, int p = 2, double prob = 0.95);

// Welch-Satterthwaite: the effective degrees of freedom of a sum of variance contributions
// `variance[i]`, each known with `dof[i]` degrees of freedom (<= 0 or infinite: known exactly).
// Infinite when every contribution is known.
double EffectiveDegreesOfFreedom(const double* variance, const double* dof, int n);

}  // namespace drillcal
