// The surface normal's sigma comes from a 9-probe plane fit (6 residual degrees of freedom): a
// Monte Carlo of that fit, written here with its own least squares, shows that the Gaussian 95 %
// radius drawn with the fit's sigma holds 87 % and with the widened sigma 95 %.
#include "core/workflow/procedure_util.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using drillcal::workflow::detail::SmallSampleWidening;

TEST_CASE("SmallSampleWidening is sqrt(2 F_0.95(2, dof) / chi2_0.95(2))") {
  // F_0.95(2, 6) = 5.1433, chi2_0.95(2) = 5.9915 (tables); F(2, dof) -> chi2(2) / 2 for many dof.
  CHECK(SmallSampleWidening(6) == Approx(std::sqrt(2 * 5.1433 / 5.9915)).epsilon(1e-4));
  CHECK(SmallSampleWidening(6) == Approx(1.310).margin(5e-4));
  CHECK(SmallSampleWidening(100000) == Approx(1.0).margin(1e-3));
  CHECK(SmallSampleWidening(3) > SmallSampleWidening(6));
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
    if (err < k95 * sigma * SmallSampleWidening(6)) ++widened;
  }
  const double p_plain = 100.0 * plain / trials, p_widened = 100.0 * widened / trials;
  INFO("plain " << p_plain << " %, widened " << p_widened << " %");
  CHECK(p_plain == Approx(87.4).margin(0.8));  // the shortfall docs/UNCERTAINTY.md computed
  CHECK(p_widened == Approx(95.0).margin(0.6));
}
