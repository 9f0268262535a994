#include "core/vision/cramer_rao.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace drillcal {

// With a = (lo - mu) / sd and b = (hi - mu) / sd: the unclipped part gives Phi(b) - Phi(a) -
// (b phi(b) - a phi(a)), the clipped ends phi(a)^2 / Phi(a) and phi(b)^2 / (1 - Phi(b)) (what the
// probability of being clipped says about mu).
double CensoredGaussianInformation(double mu, double sd, double lo, double hi) {
  if (!(sd > 0) || !(hi > lo) || !std::isfinite(mu))
    return std::numeric_limits<double>::quiet_NaN();
  const double a = (lo - mu) / sd, b = (hi - mu) / sd;
  auto pdf = [](double z) { return std::exp(-0.5 * z * z) * 0.3989422804014327; };
  auto lower = [](double z) { return 0.5 * std::erfc(-z * 0.7071067811865476); };  // Phi(z)
  const double pa = pdf(a), pb = pdf(b), Pa = lower(a), Qb = lower(-b);
  double f = (1.0 - Qb) - Pa - (b * pb - a * pa);
  if (Pa > 1e-300) f += pa * pa / Pa;
  if (Qb > 1e-300) f += pb * pb / Qb;
  return std::clamp(f, 0.0, 1.0);
}

Result<Eigen::Matrix2d> HoleCentreCramerRaoBound(const RenderSpec& spec, int index,
                                                 const CramerRaoOptions& options) {
  if (Status st = spec.Validate(); !st) return st.error();
  if (index < 0 || index >= static_cast<int>(spec.holes.size())) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "Cramer-Rao bound: hole index " + std::to_string(index) + " is out of range");
  }
  const double var = spec.noise_sigma * spec.noise_sigma + 1.0 / 12.0, sd = std::sqrt(var);
  const RenderHole& h = spec.holes[index];
  const bool circle = h.a_px == h.b_px;
  const double reach = std::max(h.a_px, h.b_px) + 0.5 + 6.0 * spec.blur_sigma_px + 2.0;
  const cv::Rect win(static_cast<int>(std::floor(h.centre_px.x() - reach)),
                     static_cast<int>(std::floor(h.centre_px.y() - reach)),
                     static_cast<int>(2 * reach + 2), static_cast<int>(2 * reach + 2));
  const cv::Rect image_rect(0, 0, spec.width, spec.height);
  const cv::Rect w = win & image_rect;
  if (w.empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     "Cramer-Rao bound: the hole is outside the image");

  // Coverage derivatives by central differences (the coverage is exact to ~1e-10).
  RenderSpec one = spec;
  one.holes = {h};
  auto coverage = [&](const RenderHole& hh) {
    RenderSpec s = one;
    s.holes[0] = hh;
    return RenderHoleCoverage(s, 0, w);
  };
  std::vector<cv::Mat> d;  // d coverage / d geometry parameter
  auto diff = [&](auto&& perturb, double step) {
    RenderHole lo = h, hi = h;
    perturb(lo, -step);
    perturb(hi, step);
    d.push_back((coverage(hi) - coverage(lo)) / (2 * step));
  };
  diff([](RenderHole& x, double e) { x.centre_px.x() += e; }, 1e-4);
  diff([](RenderHole& x, double e) { x.centre_px.y() += e; }, 1e-4);
  if (circle) {
    diff(
        [](RenderHole& x, double e) {
          x.a_px += e;
          x.b_px += e;
        },
        1e-4);
  } else {
    diff([](RenderHole& x, double e) { x.a_px += e; }, 1e-4);
    diff([](RenderHole& x, double e) { x.b_px += e; }, 1e-4);
    diff([](RenderHole& x, double e) { x.angle_deg += e; }, 1e-3);
  }
  const cv::Mat cov = coverage(h);
  // Parameters: geometry, hole grey, plate grey and, when asked, the gain slopes gx, gy of
  // mu = G(p) (1 + gx ux + gy uy) (B + (g - B) c), u = (p - centre) / sqrt(a b) (their common
  // level is the levels' scale).
  const int G = static_cast<int>(d.size()), P = G + 2 + (options.estimate_gain_slopes ? 2 : 0);
  const double inv_r = 1.0 / std::sqrt(h.a_px * h.b_px);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(P, P);
  Eigen::VectorXd j(P);
  const double contrast = h.grey - spec.background;
  for (int y = 0; y < w.height; ++y) {
    for (int x = 0; x < w.width; ++x) {
      const double gain = IlluminationGain(spec, w.x + x, w.y + y);
      const double c = cov.at<double>(y, x);
      for (int k = 0; k < G; ++k) j(k) = gain * contrast * d[k].at<double>(y, x);
      j(G) = gain * c;              // d/d hole grey
      j(G + 1) = gain * (1.0 - c);  // d/d plate grey
      const double mu = gain * (spec.background + contrast * c);
      if (options.estimate_gain_slopes) {
        j(G + 2) = mu * (w.x + x - h.centre_px.x()) * inv_r;
        j(G + 3) = mu * (w.y + y - h.centre_px.y()) * inv_r;
      }
      // Pixels rounded to 0 or 255 are clipped: below 0.5 and from 254.5 on.
      const double info = CensoredGaussianInformation(mu, sd, 0.5, 254.5);
      if (info > 0) F.selfadjointView<Eigen::Lower>().rankUpdate(j, info / var);
    }
  }
  F = F.selfadjointView<Eigen::Lower>();
  Eigen::LDLT<Eigen::MatrixXd> ldlt(F);
  if (ldlt.info() != Eigen::Success)
    return MakeError(ErrorCode::kDegenerateGeometry,
                     "Cramer-Rao bound: singular Fisher information");
  const Eigen::MatrixXd inv = ldlt.solve(Eigen::MatrixXd::Identity(P, P));
  return Eigen::Matrix2d(inv.topLeftCorner<2, 2>());
}

}  // namespace drillcal
