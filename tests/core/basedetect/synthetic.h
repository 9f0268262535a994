#pragma once

// Synthetic datum-hole layouts with known ground truth for base-detection tests.
#include "core/basedetect/base_detection.h"
#include "core/geometry/pose.h"

#include <random>

namespace drillcal::testing {

// A random compensation frame: translation up to `t_mm` per axis, angles up to `r_deg`.
inline Rigid3 RandomFrame(std::mt19937_64& rng, double t_mm, double r_deg) {
  std::uniform_real_distribution<double> t(-t_mm, t_mm), r(-r_deg, r_deg);
  return RigidFromXyzAbc({t(rng), t(rng), t(rng), r(rng), r(rng), r(rng)});
}

// n holes on a gently curved panel patch of size `extent_mm`, centred at `centre`, with surface
// normals.
inline HoleList RandomPanel(std::mt19937_64& rng, int n, const Eigen::Vector3d& centre,
                            double extent_mm) {
  std::uniform_real_distribution<double> u(-0.5 * extent_mm, 0.5 * extent_mm);
  HoleList holes;
  for (int i = 0; i < n; ++i) {
    const double x = u(rng), z = u(rng);
    const double y = 1e-4 * (x * x + z * z);  // panel bulge
    Hole h;
    h.id = "H" + std::to_string(i + 1);
    h.p_mm = centre + Eigen::Vector3d(x, y, z);
    h.normal = Eigen::Vector3d(-2e-4 * x, 1.0, -2e-4 * z).normalized();
    holes.push_back(h);
  }
  return holes;
}

// Applies C to positions and normals, adds isotropic noise of `sigma_mm` to positions.
inline HoleList Measure(const HoleList& nominal, const Rigid3& c, std::mt19937_64& rng,
                        double sigma_mm) {
  std::normal_distribution<double> noise(0.0, 1.0);
  HoleList out = nominal;
  for (auto& h : out) {
    h.p_mm = c * h.p_mm + sigma_mm * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    if (h.normal) h.normal = (c.linear() * *h.normal).normalized();
    h.role = HoleRole::kFit;
    h.weight = 1.0;
  }
  return out;
}

}  // namespace drillcal::testing
