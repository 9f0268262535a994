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

TEST_CASE("Cramer-Rao bound with clipped pixels: a clipped plate carries no information", "[crb]") {
  // Unclipped, the bound scales as 1 / contrast^2. A plate at 330 clipped to 255 leaves only the
  // edge pixels below 255 (coverage above (330 - 254.5) / 290 = 0.26) and what the chance of
  // being clipped says near the limit: 1.23x what 1 / contrast^2 says (1.0x if clipping were
  // ignored), less than the unclipped plate at 180 with half the contrast.
  RenderSpec s;
  s.width = 100;
  s.height = 100;
  s.background = 180;
  s.blur_sigma_px = 1.0;
  s.noise_sigma = 2.0;
  s.holes.push_back({{50.3, 49.6}, 25.0, 25.0, 0, 40});
  auto b180 = HoleCentreCramerRaoBound(s, 0);
  REQUIRE(b180.ok());
  RenderSpec hot = s;
  hot.background = 330;
  auto b330 = HoleCentreCramerRaoBound(hot, 0);
  REQUIRE(b330.ok());
  const double scaled = (*b180)(0, 0) * std::pow(140.0 / 290.0, 2);
  CHECK((*b330)(0, 0) > 1.15 * scaled);
  CHECK((*b330)(0, 0) < 1.35 * scaled);
  CHECK((*b330)(0, 0) < (*b180)(0, 0));
  // Far from both limits nothing changes: a plate at 200 and a hole at 60 against 180 / 40 (the
  // same contrast) give the same bound.
  RenderSpec mid = s;
  mid.background = 200;
  mid.holes[0].grey = 60;
  auto b200 = HoleCentreCramerRaoBound(mid, 0);
  REQUIRE(b200.ok());
  CHECK((*b200)(0, 0) == Approx((*b180)(0, 0)).epsilon(1e-9));
  // Clipped on both sides (plate above 255, hole below 0) with a sharp edge: the bound exists
  // and is finite (the levels are pinned by the few edge pixels only).
  RenderSpec both = s;
  both.background = 340;
  both.holes[0].grey = -60;
  both.blur_sigma_px = 0.3;
  auto bb = HoleCentreCramerRaoBound(both, 0);
  REQUIRE(bb.ok());
  CHECK(std::isfinite((*bb)(0, 0)));
  CHECK((*bb)(0, 0) > 0);
}

}  // namespace drillcal
