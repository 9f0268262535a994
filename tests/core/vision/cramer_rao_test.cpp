#include "core/vision/cramer_rao.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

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

TEST_CASE("censored Gaussian information is the variance of the score", "[crb]") {
  // Independent of the closed form: E[(d log p / d mu)^2] with the score by central differences of
  // the log-likelihood, the unclipped part by Simpson's rule, the two clipped masses exactly.
  const double sd = std::sqrt(4 + 1.0 / 12), lo = 0.5, hi = 254.5;
  auto Phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  auto log_pdf = [&](double y, double mu) {
    const double z = (y - mu) / sd;
    return -0.5 * z * z - std::log(sd * std::sqrt(2 * M_PI));
  };
  for (double mu : {-6.0, -1.0, 0.5, 2.0, 5.0, 128.0, 250.0, 253.0, 254.5, 256.0, 259.0, 264.0}) {
    const double h = 1e-4;
    double info = 0;
    const double y0 = std::max(lo, mu - 12 * sd), y1 = std::min(hi, mu + 12 * sd);
    if (y1 > y0) {
      const int n = 4000;
      const double dy = (y1 - y0) / n;
      for (int i = 0; i <= n; ++i) {
        const double y = y0 + i * dy;
        const double score = (log_pdf(y, mu + h) - log_pdf(y, mu - h)) / (2 * h);
        const double wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        info += wgt * dy / 3 * score * score * std::exp(log_pdf(y, mu));
      }
    }
    auto mass = [&](auto&& P) {
      const double p = P(mu), score = (std::log(P(mu + h)) - std::log(P(mu - h))) / (2 * h);
      return p > 1e-300 ? p * score * score : 0.0;
    };
    info += mass([&](double m) { return Phi((lo - m) / sd); });
    info += mass([&](double m) { return Phi((m - hi) / sd); });
    INFO("mu " << mu);
    CHECK(CensoredGaussianInformation(mu, sd, lo, hi) == Approx(info * sd * sd).margin(1e-6));
  }
  CHECK(CensoredGaussianInformation(128, sd, lo, hi) == Approx(1.0).margin(1e-12));
  CHECK(CensoredGaussianInformation(300, sd, lo, hi) < 1e-12);
  CHECK(std::isnan(CensoredGaussianInformation(128, 0, lo, hi)));
  CHECK(std::isnan(CensoredGaussianInformation(128, sd, hi, lo)));
}

TEST_CASE("censored bound: a maximum-likelihood edge fit on clipped data reaches it", "[crb]") {
  // 1-D toy of the crisp case: 60 rows crossing a blurred step at t (sub-pixel offsets), plate 330
  // and hole -60 clipped at 0.5 / 254.5, noise 2; the Tobit maximum-likelihood estimate of (t,
  // plate, hole) over 300 seeded data sets scatters as the censored bound says (its standard
  // error at 300 samples: 4 %).
  const double B = 330, H = -60, s = 0.42, sd = 2, lo = 0.5, hi = 254.5, t0 = 0.3;
  auto Phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  auto pdf = [](double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI); };
  std::mt19937_64 rng(20261224);
  std::vector<double> xs;
  for (int k = 0; k < 60; ++k) {
    const double o = (rng() >> 11) * 0x1.0p-53;
    for (int i = -6; i <= 6; ++i) xs.push_back(i + o);
  }
  auto mu = [&](const Eigen::Vector3d& th, double x) {
    return th(1) + (th(2) - th(1)) * Phi(-(x - th(0)) / s);
  };
  auto jac = [&](const Eigen::Vector3d& th, double x) {
    const double z = (x - th(0)) / s;
    return Eigen::Vector3d((th(2) - th(1)) * pdf(z) / s, 1 - Phi(-z), Phi(-z));
  };
  auto fisher = [&](const Eigen::Vector3d& th) {
    Eigen::Matrix3d F = Eigen::Matrix3d::Zero();
    for (double x : xs) {
      const Eigen::Vector3d j = jac(th, x);
      F += j * j.transpose() * CensoredGaussianInformation(mu(th, x), sd, lo, hi) / (sd * sd);
    }
    return F;
  };
  const Eigen::Vector3d truth(t0, B, H);
  const double bound = std::sqrt(fisher(truth).inverse()(0, 0));
  std::normal_distribution<double> noise(0, sd);
  double sum2 = 0;
  const int trials = 300;
  for (int n = 0; n < trials; ++n) {
    std::vector<double> ys;
    for (double x : xs) ys.push_back(std::clamp(mu(truth, x) + noise(rng), lo, hi));
    Eigen::Vector3d th(t0 + 0.05, B + 5, H - 5);
    for (int it = 0; it < 12; ++it) {  // Fisher scoring on the censored log-likelihood
      Eigen::Vector3d score = Eigen::Vector3d::Zero();
      for (size_t i = 0; i < xs.size(); ++i) {
        const double m = mu(th, xs[i]);
        const double a = (lo - m) / sd, b = (hi - m) / sd;
        const double ds = ys[i] <= lo   ? -pdf(a) / (sd * std::max(Phi(a), 1e-300))
                          : ys[i] >= hi ? pdf(b) / (sd * std::max(Phi(-b), 1e-300))
                                        : (ys[i] - m) / (sd * sd);
        score += ds * jac(th, xs[i]);
      }
      th += fisher(th).ldlt().solve(score);
    }
    sum2 += (th(0) - t0) * (th(0) - t0);
  }
  const double rms = std::sqrt(sum2 / trials);
  INFO("rms " << rms << " bound " << bound);
  CHECK(rms / bound > 0.88);
  CHECK(rms / bound < 1.12);
}

TEST_CASE(
    "Cramer-Rao bound with the gain estimated: clipping leaves only the edge to tell the "
    "gain from the centre",
    "[crb]") {
  RenderSpec s;
  s.width = 100;
  s.height = 100;
  s.background = 180;
  s.blur_sigma_px = 1.0;
  s.noise_sigma = 2.0;
  s.holes.push_back({{50.3, 49.6}, 25.0, 25.0, 0, 40});
  const CramerRaoOptions gain{.estimate_gain_slopes = true};
  auto known = HoleCentreCramerRaoBound(s, 0), est = HoleCentreCramerRaoBound(s, 0, gain);
  REQUIRE(known.ok());
  REQUIRE(est.ok());
  // Unclipped: the flat plate and hole pixels pin the gain, it costs a few per cent.
  const double unclipped = std::sqrt(est->trace() / known->trace());
  CHECK(unclipped >= 1.0);
  CHECK(unclipped < 1.06);
  // The crisp case (plate 340 and hole -60 clipped, blur 0.3): about 1.8x.
  RenderSpec crisp = s;
  crisp.background = 340;
  crisp.holes[0].grey = -60;
  crisp.blur_sigma_px = 0.3;
  auto ck = HoleCentreCramerRaoBound(crisp, 0), ce = HoleCentreCramerRaoBound(crisp, 0, gain);
  REQUIRE(ck.ok());
  REQUIRE(ce.ok());
  const double clipped = std::sqrt(ce->trace() / ck->trace());
  INFO("unclipped " << unclipped << " clipped " << clipped);
  CHECK(clipped > 1.5);
  CHECK(clipped < 2.3);
  // An ellipse too.
  RenderSpec e = crisp;
  e.holes[0].a_px = 30;
  e.holes[0].b_px = 18;
  e.holes[0].angle_deg = 20;
  auto ee = HoleCentreCramerRaoBound(e, 0, gain), ek = HoleCentreCramerRaoBound(e, 0);
  REQUIRE(ee.ok());
  REQUIRE(ek.ok());
  CHECK(ee->trace() > ek->trace());
}

}  // namespace drillcal
