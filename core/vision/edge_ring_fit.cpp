// Chamfer / burr rings at the hole wall: the radial share of a fit's misfit and the ring model's
// fit (docs/VISION.md, "Chamfer and burr rings").
#include "core/vision/edge_model_fit.h"
#include "core/vision/edge_model_internal.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <vector>

namespace drillcal {

using edge_internal::BandPixels;
using edge_internal::Phi;
using edge_internal::SelectBand;

double RadialMisfitShare(const cv::Mat& grey, const EdgeModel& model, const cv::Rect& bounds,
                         const cv::Mat& exclude, const EdgeFitOptions& options) {
  const double width = options.band_sigmas * model.edge_sigma_px + options.band_margin_px;
  const double outside = model.ring ? std::max(0.0, model.ring_width_px) : 0.0;
  const BandPixels band = SelectBand(grey, model, width, outside,
                                     bounds & cv::Rect(0, 0, grey.cols, grey.rows), exclude, 1);
  constexpr double kBin = 0.5;
  const int bins = static_cast<int>(std::ceil((2 * width + outside) / kBin)) + 1;
  std::vector<double> sum(bins, 0.0), cnt(bins, 0.0);
  double ssr = 0;
  for (size_t i = 0; i < band.p.size(); ++i) {
    const double r = model.Grey(band.p[i]) - band.grey[i];
    const int k =
        std::clamp(static_cast<int>((model.Distance(band.p[i]) + width) / kBin), 0, bins - 1);
    sum[k] += r;
    cnt[k] += 1;
    ssr += r * r;
  }
  double radial = 0;
  for (int k = 0; k < bins; ++k)
    if (cnt[k] > 0) radial += sum[k] * sum[k] / cnt[k];
  return ssr > 0 ? radial / ssr : 0.0;
}

Result<EdgeFitSummary> FitRingEdgeModel(const cv::Mat& grey, const EdgeModel& single,
                                        const cv::Rect& bounds, const cv::Mat& exclude,
                                        const EdgeFitOptions& options) {
  double a, b, ang;
  if (!single.Axes(a, b, ang) || single.ring)
    return MakeError(ErrorCode::kInvalidArgument, "ring fit: needs a single-edge ellipse");
  // Radial grey profile around the single-edge fit: 0.25 px bins of the distance to its edge,
  // grey divided by the fitted gain.
  constexpr double kBin = 0.25, kLo = -12.0, kHi = 14.0;
  constexpr int kBins = static_cast<int>((kHi - kLo) / kBin);
  const double lo = std::max(kLo, -0.8 * b);
  std::vector<double> sum_g(kBins, 0.0), cnt(kBins, 0.0);
  const cv::Rect clip = bounds & cv::Rect(0, 0, grey.cols, grey.rows);
  const BandPixels px = SelectBand(grey, single, -lo, kHi + lo, clip, exclude, 1);
  for (size_t i = 0; i < px.p.size(); ++i) {
    const double d = single.Distance(px.p[i]);
    const int k = static_cast<int>(std::floor((d - kLo) / kBin));
    if (k < 0 || k >= kBins) continue;
    const double G = 1.0 + single.gain_slope.dot(px.p[i] - single.gain_origin) / single.gain_scale;
    sum_g[k] += px.grey[i] / std::max(G, 0.1);
    cnt[k] += 1;
  }
  // Grid search: inner edge at offset `off` from the single edge, ring width w, fixed blur; the
  // three levels by linear least squares on the profile.
  const double s0 = std::clamp(single.edge_sigma_px, 0.4, 1.0);
  // Every distance d - off and d - off - w of the search is a multiple of 1/8 px (bin centres,
  // offsets and widths on 1/8 and 1/2 grids, exact in binary): Phi(-t / s0) from a table of
  // those (the same values, a few hundred erfc calls instead of ~80 000 per ring fit).
  constexpr double kStep = 0.125;
  constexpr int kMLo = static_cast<int>((kLo + 0.5 * kBin - 3.0 - 9.0) / kStep) - 1;
  constexpr int kMHi = static_cast<int>((kHi - 0.5 * kBin + 8.0) / kStep) + 1;
  std::vector<double> phi_tab(kMHi - kMLo + 1);
  for (int m = kMLo; m <= kMHi; ++m) phi_tab[m - kMLo] = Phi(-(m * kStep) / s0);
  auto phi_of = [&](double t) { return phi_tab[static_cast<int>(std::lround(t / kStep)) - kMLo]; };
  double best = 1e300, best_off = 0, best_w = 0, best_lv[3] = {0, 0, 0};
  for (double off = -8.0; off <= 3.0; off += 0.5) {
    if (off <= -0.8 * b) continue;
    for (double w = 1.0; w <= 9.0; w += 0.5) {
      Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
      Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
      double gg = 0;
      for (int k = 0; k < kBins; ++k) {
        if (cnt[k] == 0) continue;
        const double d = kLo + (k + 0.5) * kBin;
        const double Ei = phi_of(d - off), Eo = phi_of(d - off - w);
        const Eigen::Vector3d f(1.0 - Eo, Eo - Ei, Ei);  // background, ring, hole
        const double g = sum_g[k] / cnt[k];
        N += cnt[k] * f * f.transpose();
        rhs += cnt[k] * g * f;
        gg += cnt[k] * g * g;
      }
      Eigen::LDLT<Eigen::Matrix3d> ld(N);
      if (ld.info() != Eigen::Success) continue;
      const Eigen::Vector3d lv = ld.solve(rhs);
      if (!lv.allFinite()) continue;
      const double ssr = gg - 2 * lv.dot(rhs) + lv.dot(N * lv);
      if (ssr < best) {
        best = ssr;
        best_off = off;
        best_w = w;
        for (int q = 0; q < 3; ++q) best_lv[q] = lv(q);
      }
    }
  }
  if (!(best < 1e300))
    return MakeError(ErrorCode::kNotFound, "ring fit: no ring profile around the edge");
  // The inner edge: the single ellipse grown by `off` along its axes (first order).
  EdgeModel init = EdgeModel::Ellipse(single.centre_px, a + best_off, b + best_off, ang);
  init.gain_origin = single.gain_origin;
  init.gain_scale = single.gain_scale;
  init.gain_slope = single.gain_slope;
  init.edge_sigma_px = s0;
  init.background = best_lv[0];
  init.ring_grey = best_lv[1];
  init.hole = best_lv[2];
  init.ring = true;
  init.ring_width_px = best_w;
  EdgeFitOptions fo = options;
  fo.initial_error_px = 1.0;
  return FitEdgeModel(grey, init, bounds, exclude, fo);
}

}  // namespace drillcal
