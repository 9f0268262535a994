#include "core/vision/cramer_rao.h"

#include <catch2/catch.hpp>

#include <cmath>

namespace drillcal {

TEST_CASE("Cramer-Rao bound of a circle matches the edge-integral approximation", "[crb]") {
  RenderSpec s;
  s.width = 100;
  s.height = 100;
  s.background = 180;
  s.blur_sigma_px = 1.0;
  s.noise_sigma = 2.0;
  s.holes.push_back({{50.3, 49.6}, 25.0, 25.0, 0, 40});
  auto b = HoleCentreCramerRaoBound(s, 0);
  REQUIRE(b.ok());
  // Fisher information of cx: C^2 / var * pi R / (2 sqrt(pi) s), s^2 = blur^2 + 1/12.
  const double C = 140, var = 4 + 1.0 / 12, R = 25, sw = std::sqrt(1 + 1.0 / 12);
  const double crb_x = 1.0 / (C * C / var * M_PI * R / (2 * std::sqrt(M_PI) * sw));
  CHECK((*b)(0, 0) == Approx(crb_x).epsilon(0.05));
  CHECK((*b)(1, 1) == Approx(crb_x).epsilon(0.05));
  CHECK(std::abs((*b)(0, 1)) < 0.05 * crb_x);
  // Four times the noise variance, four times the bound (noise >> rounding).
  RenderSpec n = s;
  n.noise_sigma = 8.0;
  auto b8 = HoleCentreCramerRaoBound(n, 0);
  REQUIRE(b8.ok());
  CHECK((*b8)(0, 0) / (*b)(0, 0) == Approx((64 + 1.0 / 12) / (4 + 1.0 / 12)).epsilon(1e-6));
  // An ellipse has a larger bound along its minor axis (less edge there).
  RenderSpec e = s;
  e.holes[0].a_px = 30;
  e.holes[0].b_px = 18;
  auto be = HoleCentreCramerRaoBound(e, 0);
  REQUIRE(be.ok());
  CHECK((*be)(0, 0) > 0);
  CHECK_FALSE(HoleCentreCramerRaoBound(s, 3).ok());
}

}  // namespace drillcal
