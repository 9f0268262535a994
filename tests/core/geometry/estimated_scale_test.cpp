// A coverage radius drawn with an estimated sigma: the surface normal's sigma comes from a 9-probe
// plane fit (6 residual degrees of freedom). A Monte Carlo of that fit, written here with its own
// least squares, shows that the Gaussian 95 % radius drawn with the fit's sigma holds 87 % and the
// radius widened by EstimatedScaleRadiusFactor 95 %; Welch-Satterthwaite against hand values.
#include "core/geometry/gaussian_radius.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

using drillcal::EffectiveDegreesOfFreedom;
using drillcal::EstimatedScaleRadiusFactor;

TEST_CASE("EstimatedScaleRadiusFactor is sqrt(p F_0.95(p, dof) / chi2_0.95(p))") {
  // F_0.95(2, 6) = 5.1433, chi2_0.95(2) = 5.9915 (tables); F(2, dof) -> chi2(2) / 2 for many dof.
  CHECK(EstimatedScaleRadiusFactor(6) == Approx(std::sqrt(2 * 5.1433 / 5.9915)).epsilon(1e-4));
  CHECK(EstimatedScaleRadiusFactor(6) == Approx(1.310).margin(5e-4));
  // 1-D: the t factor t_0.975(6) / 1.96 = 2.4469 / 1.96 (F(1, dof) = t^2).
  CHECK(EstimatedScaleRadiusFactor(6, 1) == Approx(2.4469 / 1.95996).epsilon(1e-4));
  // 3-D: F_0.95(3, 6) = 4.7571, chi2_0.95(3) = 7.8147.
  CHECK(EstimatedScaleRadiusFactor(6, 3) == Approx(std::sqrt(3 * 4.7571 / 7.8147)).epsilon(1e-4));
  CHECK(EstimatedScaleRadiusFactor(100000) == Approx(1.0).margin(1e-3));
  CHECK(EstimatedScaleRadiusFactor(3) > EstimatedScaleRadiusFactor(6));
  // A known sigma: no widening.
  CHECK(EstimatedScaleRadiusFactor(0) == 1.0);
  CHECK(EstimatedScaleRadiusFactor(std::numeric_limits<double>::infinity()) == 1.0);
}

TEST_CASE("Welch-Satterthwaite gives the effective degrees of freedom of a variance sum") {
  // GUM G.4.1: nu_eff = u^4 / sum(u_i^4 / nu_i). Two equal variances of 6 and 12 dof: 4 / (1/6 +
  // 1/12) = 16; one known and one of 6 dof, equal: 4 / (1/6) = 24.
  const double v2[] = {1.0, 1.0}, d_6_12[] = {6, 12}, d_known_6[] = {0, 6};
  CHECK(EffectiveDegreesOfFreedom(v2, d_6_12, 2) == Approx(16.0));
  CHECK(EffectiveDegreesOfFreedom(v2, d_known_6, 2) == Approx(24.0));
  const double v1[] = {3.0}, d1[] = {6};
  CHECK(EffectiveDegreesOfFreedom(v1, d1, 1) == Approx(6.0));  // alone: its own
  const double d_known[] = {0, 0};
  CHECK(std::isinf(EffectiveDegreesOfFreedom(v2, d_known, 2)));
}

TEST_CASE("A 9-probe plane fit's gradient error is covered 95 % by the widened 2-D radius") {
  const double l = 5.0, noise = 0.01;
  Eigen::MatrixXd a(9, 3);
  a.row(0) << 1, 0, 0;
  for (int i = 0; i < 8; ++i) {
    const double ang = 2.0 * M_PI * i / 8;
    a.row(i + 1) << 1, l * std::cos(ang), l * std::sin(ang);
  }
  const Eigen::Vector3d truth(12.0, 0.02, -0.01);  // depth, gradients
  const Eigen::Matrix3d ata_inv = (a.transpose() * a).inverse();
  std::mt19937_64 rng(4242);
  std::normal_distribution<double> g(0.0, noise);
  const int trials = 40000;
  const double k95 = std::sqrt(-2.0 * std::log(0.05));  // 2.448, the 2-D Gaussian 95 % radius
  int plain = 0, widened = 0;
  for (int t = 0; t < trials; ++t) {
    Eigen::VectorXd z = a * truth;
    for (int i = 0; i < 9; ++i) z(i) += g(rng);
    const Eigen::Vector3d c = ata_inv * a.transpose() * z;
    const double s2 = (a * c - z).squaredNorm() / 6.0;
    const double sigma = std::sqrt(0.5 * s2 * (ata_inv(1, 1) + ata_inv(2, 2)));
    const double err = std::hypot(c(1) - truth(1), c(2) - truth(2));
    if (err < k95 * sigma) ++plain;
    if (err < k95 * sigma * EstimatedScaleRadiusFactor(6)) ++widened;
  }
  const double p_plain = 100.0 * plain / trials, p_widened = 100.0 * widened / trials;
  INFO("plain " << p_plain << " %, widened " << p_widened << " %");
  CHECK(p_plain == Approx(87.4).margin(0.8));  // the shortfall docs/UNCERTAINTY.md computed
  CHECK(p_widened == Approx(95.0).margin(0.6));
}
