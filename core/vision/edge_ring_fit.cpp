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
  // The model by the fit's evaluator (tabulated profile, the same model as EdgeModel::Grey).
  double a, b, ang;
  if (!model.Axes(a, b, ang)) return 0.0;
  const edge_internal::Evaluator ev(EdgeModelParams::FromModel(model, true, std::sqrt(a * b)));
  for (size_t i = 0; i < band.p.size(); ++i) {
    const double r = ev(band.p[i].x(), band.p[i].y(), nullptr) - band.grey[i];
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
  // The profile's bins that hold pixels: distance, count, count x grey.
  std::vector<double> bd, bc, bg;
  double gg = 0, c1 = 0, g1 = 0;
  for (int k = 0; k < kBins; ++k) {
    if (cnt[k] == 0) continue;
    const double g = sum_g[k] / cnt[k];
    bd.push_back(kLo + (k + 0.5) * kBin);
    bc.push_back(cnt[k]);
    bg.push_back(cnt[k] * g);
    gg += cnt[k] * g * g;
    c1 += cnt[k];
    g1 += cnt[k] * g;
  }
  const int nb = static_cast<int>(bd.size());
  // The model grey is b . (1, Eo, Ei) with Eo = Phi(-(d - off - w) / s0), Ei = Phi(-(d - off) /
  // s0); the levels are (background, ring, hole) = (b0, b0 + b1, b0 + b1 + b2) (the basis
  // (1 - Eo, Eo - Ei, Ei) of the three levels, changed to (1, Eo, Ei)). The sums of Eo depend on
  // off + w only and those of Ei on off only: only the cross term is summed per (off, w).
  struct Edge {
    std::vector<double> E;        // per bin
    double c = 0, cc = 0, g = 0;  // sum count E, count E^2, count grey E
  };
  auto edge_at = [&](double shift) {
    Edge e;
    e.E.resize(nb);
    for (int k = 0; k < nb; ++k) {
      const double E = phi_of(bd[k] - shift);
      e.E[k] = E;
      e.c += bc[k] * E;
      e.cc += bc[k] * E * E;
      e.g += bg[k] * E;
    }
    return e;
  };
  constexpr double kOffLo = -8.0, kOffHi = 3.0, kWLo = 1.0, kWHi = 9.0, kGrid = 0.5;
  std::vector<Edge> outer;  // shift off + w = kOffLo + kWLo + j kGrid
  for (double t = kOffLo + kWLo; t <= kOffHi + kWHi; t += kGrid) outer.push_back(edge_at(t));
  double best = 1e300, best_off = 0, best_w = 0, best_lv[3] = {0, 0, 0};
  for (double off = kOffLo; off <= kOffHi; off += kGrid) {
    if (off <= -0.8 * b) continue;
    const Edge in = edge_at(off);
    std::vector<double> cin(nb);
    for (int k = 0; k < nb; ++k) cin[k] = bc[k] * in.E[k];
    for (double w = kWLo; w <= kWHi; w += kGrid) {
      const Edge& o = outer[static_cast<size_t>(std::lround((off + w - kOffLo - kWLo) / kGrid))];
      double cross = 0;
      for (int k = 0; k < nb; ++k) cross += cin[k] * o.E[k];
      Eigen::Matrix3d N;
      N << c1, o.c, in.c, o.c, o.cc, cross, in.c, cross, in.cc;
      const Eigen::Vector3d rhs(g1, o.g, in.g);
      Eigen::LDLT<Eigen::Matrix3d> ld(N);
      if (ld.info() != Eigen::Success) continue;
      const Eigen::Vector3d beta = ld.solve(rhs);
      if (!beta.allFinite()) continue;
      const double ssr = gg - 2 * beta.dot(rhs) + beta.dot(N * beta);
      if (ssr < best) {
        best = ssr;
        best_off = off;
        best_w = w;
        best_lv[0] = beta(0);
        best_lv[1] = beta(0) + beta(1);
        best_lv[2] = beta(0) + beta(1) + beta(2);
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
