#include "core/geometry/gaussian_radius.h"

#include <Eigen/Eigenvalues>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace drillcal {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kNodes = 32;  // Gauss-Legendre nodes per direction angle

// Gauss-Legendre nodes and weights on [0, 1] (Newton on the Legendre polynomial).
struct GaussLegendre {
  std::array<double, kNodes> x{}, w{};
  std::array<double, kNodes> cos2{}, sin2{};  // of the azimuth nodes phi = pi/2 x
  GaussLegendre() {
    for (int i = 0; i < kNodes; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (kNodes + 0.5));
      double dp = 1;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = z;
        for (int k = 2; k <= kNodes; ++k) {
          const double p2 = ((2.0 * k - 1) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = kNodes * (z * p1 - p0) / (z * z - 1);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-15) break;
      }
      x[i] = 0.5 * (1 - z);
      w[i] = 1.0 / ((1 - z * z) * dp * dp);  // 2 / ((1 - z^2) P'^2), halved for [0, 1]
    }
    for (int j = 0; j < kNodes; ++j) {
      const double phi = 0.5 * kPi * x[j];
      cos2[j] = std::cos(phi) * std::cos(phi);
      sin2[j] = std::sin(phi) * std::sin(phi);
    }
  }
};

const GaussLegendre& Nodes() {
  static const GaussLegendre g;
  return g;
}

// CDF of the chi-square distribution with 3 degrees of freedom.
double ChiSquare3Cdf(double t) {
  if (!(t > 0)) return 0;
  if (!std::isfinite(t)) return 1;
  return std::erf(std::sqrt(t / 2)) - std::sqrt(2 * t / kPi) * std::exp(-t / 2);
}

// x = s * u with s^2 ~ chi2_3 and u uniform on the unit sphere, independent; so
// |x|^2 = s^2 * q(u), q(u) = sum lambda_i u_i^2 in the eigenbasis, and
// P(|x|^2 <= r^2) = E_u[ F_chi2_3(r^2 / q(u)) ]. q depends only on u_i^2: one octant suffices,
// parametrised by u_1 = c in [0, 1] (uniform on the sphere) and the azimuth phi in [0, pi/2].
double SphereProbability(const Eigen::Vector3d& lambda, double r) {
  const GaussLegendre& g = Nodes();
  double sum = 0;
  for (int i = 0; i < kNodes; ++i) {
    const double c = g.x[i], s2 = 1 - c * c;
    for (int j = 0; j < kNodes; ++j) {
      const double q = lambda(0) * c * c + s2 * (lambda(1) * g.cos2[j] + lambda(2) * g.sin2[j]);
      sum += g.w[i] * g.w[j] * (q > 0 ? ChiSquare3Cdf(r * r / q) : 1.0);
    }
  }
  return std::clamp(sum, 0.0, 1.0);
}

Eigen::Vector3d Eigenvalues(const Eigen::Matrix3d& cov) {
  const Eigen::Matrix3d sym = 0.5 * (cov + cov.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(sym, Eigen::EigenvaluesOnly);
  Eigen::Vector3d l = es.eigenvalues().cwiseMax(0.0);
  std::sort(l.data(), l.data() + 3, std::greater<double>());
  return l;
}

}  // namespace

double GaussianSphereProbability(const Eigen::Matrix3d& cov, double r) {
  if (!cov.allFinite() || !std::isfinite(r)) return std::nan("");
  if (r <= 0) return 0;
  const Eigen::Vector3d l = Eigenvalues(cov);
  if (!(l(0) > 0)) return 1;
  return SphereProbability(l / l(0), r / std::sqrt(l(0)));
}

double GaussianRadius(const Eigen::Matrix3d& cov, double p) {
  if (!cov.allFinite() || !(p > 0 && p < 1)) return std::nan("");
  const Eigen::Vector3d l = Eigenvalues(cov);
  if (!(l(0) > 0)) return 0;
  const Eigen::Vector3d ln = l / l(0);
  // The radius lies between the 1D value of the largest axis and the isotropic 3D value.
  double lo = 0, hi = std::sqrt(3.0) * 4.0;  // sigma units of the largest axis
  for (int it = 0; it < 60 && hi - lo > 1e-10; ++it) {
    const double mid = 0.5 * (lo + hi);
    (SphereProbability(ln, mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) * std::sqrt(l(0));
}

double EstimatedScaleRadiusFactor(double dof, int p, double prob) {
  if (!(dof > 0) || !std::isfinite(dof) || p < 1 || !(prob > 0 && prob < 1)) return 1.0;
  namespace bm = boost::math;
  const double f = bm::quantile(bm::fisher_f_distribution<double>(p, dof), prob);
  const double c = bm::quantile(bm::chi_squared_distribution<double>(p), prob);
  return std::sqrt(p * f / c);
}

double EffectiveDegreesOfFreedom(const double* variance, const double* dof, int n) {
  double total = 0, denominator = 0;
  for (int i = 0; i < n; ++i) {
    const double v = std::max(0.0, variance[i]);
    total += v;
    if (dof[i] > 0 && std::isfinite(dof[i])) denominator += v * v / dof[i];
  }
  if (!(denominator > 0)) return std::numeric_limits<double>::infinity();
  return total * total / denominator;
}

}  // namespace drillcal
