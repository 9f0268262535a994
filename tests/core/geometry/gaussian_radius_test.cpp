#include "core/geometry/gaussian_radius.h"

#include "core/geometry/rotation.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace drillcal;

// Reference values from the chi-square quantiles (tables, not this code): chi2_3(0.95) = 7.814728,
// chi2_2(0.95) = -2 ln 0.05 = 5.991465, chi2_1(0.95) = 1.959964^2.
TEST_CASE("GaussianRadius: isotropic 3D, flat 2D and needle 1D match the chi-square quantiles") {
  const double s = 0.03;
  CHECK(GaussianRadius(s * s * Eigen::Matrix3d::Identity()) / s ==
        Approx(std::sqrt(7.814728)).epsilon(1e-6));
  Eigen::Matrix3d flat = Eigen::Matrix3d::Zero();
  flat(0, 0) = flat(1, 1) = s * s;
  CHECK(GaussianRadius(flat) / s == Approx(std::sqrt(5.991465)).epsilon(1e-4));
  Eigen::Matrix3d needle = Eigen::Matrix3d::Zero();
  needle(2, 2) = s * s;
  CHECK(GaussianRadius(needle) / s == Approx(1.959964).epsilon(1e-4));
  // 99 %: chi2_3(0.99) = 11.344867.
  CHECK(GaussianRadius(s * s * Eigen::Matrix3d::Identity(), 0.99) / s ==
        Approx(std::sqrt(11.344867)).epsilon(1e-6));
  // sqrt(trace) is not the 95 % radius: it holds chi2_3 CDF(3) = 60.8 % of an isotropic Gaussian.
  CHECK(GaussianSphereProbability(s * s * Eigen::Matrix3d::Identity(), std::sqrt(3.0) * s) ==
        Approx(0.6084).margin(1e-4));
}

TEST_CASE("GaussianRadius: an anisotropic, rotated covariance agrees with sampling") {
  // Eigenvalues 1 : 0.2 : 0.01 in a rotated frame; the reference is 10^6 samples of x = L z.
  Eigen::Matrix3d d = Eigen::Vector3d(0.05 * 0.05, 0.0224 * 0.0224, 0.005 * 0.005).asDiagonal();
  const Eigen::Matrix3d r = RotationFromRotationVector(Eigen::Vector3d(0.3, -0.7, 1.1));
  const Eigen::Matrix3d cov = r * d * r.transpose();
  const Eigen::Matrix3d l = cov.llt().matrixL();
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::vector<double> radii(1000000);
  for (double& v : radii) v = (l * Eigen::Vector3d(g(rng), g(rng), g(rng))).norm();
  std::nth_element(radii.begin(), radii.begin() + 950000, radii.end());
  const double sampled = radii[950000];
  // Sampling standard error of the 95 % quantile is ~0.1 %: allow 0.5 %.
  CHECK(GaussianRadius(cov) == Approx(sampled).epsilon(5e-3));
  CHECK(GaussianSphereProbability(cov, GaussianRadius(cov)) == Approx(0.95).margin(1e-6));
}

TEST_CASE("GaussianRadius: zero, non-finite and out-of-range input") {
  CHECK(GaussianRadius(Eigen::Matrix3d::Zero()) == 0.0);
  Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
  bad(1, 1) = std::nan("");
  CHECK(std::isnan(GaussianRadius(bad)));
  CHECK(std::isnan(GaussianRadius(Eigen::Matrix3d::Identity(), 1.0)));
  CHECK(std::isnan(GaussianRadius(Eigen::Matrix3d::Identity(), 0.0)));
  // A rounding-negative eigenvalue is treated as zero, not as a NaN.
  Eigen::Matrix3d neg = Eigen::Matrix3d::Identity();
  neg(2, 2) = -1e-18;
  CHECK(GaussianRadius(neg) == Approx(std::sqrt(5.991465)).epsilon(1e-4));
}
