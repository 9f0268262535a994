// Levenberg-Marquardt fit of the edge model to the grey levels of a band around the edge
// (docs/VISION.md, "Refinement").
#include "core/vision/edge_model_fit.h"

#include "core/vision/edge_model_internal.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace drillcal {
namespace {

using edge_internal::BandPixels;
using edge_internal::Evaluator;
using edge_internal::FastEdge;
using edge_internal::SelectBand;

constexpr int kMaxP = 12;
using MatP = Eigen::Matrix<double, kMaxP, kMaxP>;
using VecP = Eigen::Matrix<double, kMaxP, 1>;

// Sum of squared residuals, J^T J and J^T r over the band (first P entries used).
struct Normal {
  double ssr = 0;        // data only
  double ssr_prior = 0;  // prior terms
  int used = 0;          // pixels that contributed (censored ones at their clip do not)
  MatP JtJ = MatP::Zero();
  VecP Jtr = VecP::Zero();
  double total() const { return ssr + ssr_prior; }
};

// Weak prior on the plate and hole grey levels (clipped bands only).
struct LevelPrior {
  bool on = false;
  double background = 0, hole = 0, sigma = 1;
};

// The model and its Jacobian over a block of pixels, structure-of-arrays so that the arithmetic
// vectorises and independent pixels overlap (the same formulas as Evaluator).
constexpr int kBlock = 64;
template <int P>
void AccumulateData(const EdgeModelParams& prm, const BandPixels& band, bool clip, Normal& nrm) {
  const Evaluator ev(prm);
  // Single precision inside a block (4 lanes; the block sums of 64 terms are accurate to ~1e-6
  // relative, far below what the step or the covariance need), double across blocks.
  Eigen::Matrix<float, kBlock, P> Jb;
  Eigen::Matrix<float, kBlock, 1> rb;
  Eigen::Matrix<double, P, P> jtj = Eigen::Matrix<double, P, P>::Zero();
  Eigen::Matrix<double, P, 1> jtr = Eigen::Matrix<double, P, 1>::Zero();
  // The distance to the edge and its derivatives in single precision (4 lanes; the distance is
  // good to ~1e-6 px, its effect on the model below 1e-3 grey), everything else in double.
  alignas(16) float d[kBlock], ddx[kBlock], ddy[kBlock], dm0[kBlock], dm1[kBlock], dm2[kBlock];
  alignas(16) float z[kBlock];
  alignas(16) double E[kBlock], pdf[kBlock], zo[kBlock], Eo[kBlock], pdfo[kBlock];
  alignas(16) float vxs[kBlock], vys[kBlock];
  double ssr = 0;
  int used = 0;
  const int k = ev.k;
  const int n = static_cast<int>(band.p.size());
  const float m11 = static_cast<float>(ev.m11), m12 = static_cast<float>(ev.m12),
              m22 = static_cast<float>(ev.m22), inv_r0sq = static_cast<float>(ev.inv_r0sq),
              inv_s = static_cast<float>(ev.inv_s), radius = static_cast<float>(ev.radius);
  for (int i0 = 0; i0 < n; i0 += kBlock) {
    const int m = std::min(kBlock, n - i0);
    const Eigen::Vector2d* pts = band.p.data() + i0;
    const double* grey = band.grey.data() + i0;
    for (int i = 0; i < m; ++i) {
      vxs[i] = static_cast<float>(pts[i].x() - ev.cx);
      vys[i] = static_cast<float>(pts[i].y() - ev.cy);
    }
    if (ev.ellipse) {
      for (int i = 0; i < m; ++i) {
        const float vx = vxs[i], vy = vys[i];
        const float gx = m11 * vx + m12 * vy, gy = m12 * vx + m22 * vy;
        const float q = vx * gx + vy * gy, n2 = gx * gx + gy * gy;
        const bool ok = q > 0 && n2 > 0;
        const float qs = ok ? q : 1.0f, ns = ok ? n2 : 1.0f;
        const float rho = std::sqrt(qs), nn = std::sqrt(ns), x = 1.0f / (rho * nn);
        const float inv_rho = x * nn, inv_n = x * rho;
        const float dd = ok ? (qs - rho) * inv_n : 0.0f;
        const float a = ok ? (1.0f - 0.5f * inv_rho) * inv_n : 0.0f, b = dd * inv_n;
        const float mgx = m11 * gx + m12 * gy, mgy = m12 * gx + m22 * gy;
        ddx[i] = -2.0f * a * gx + b * mgx * inv_n;
        ddy[i] = -2.0f * a * gy + b * mgy * inv_n;
        const float bn = b * inv_n;
        dm0[i] = (a * vx * vx - bn * gx * vx) * inv_r0sq;
        dm1[i] = (a * 2 * vx * vy - bn * (gx * vy + gy * vx)) * inv_r0sq;
        dm2[i] = (a * vy * vy - bn * gy * vy) * inv_r0sq;
        d[i] = dd;
        z[i] = dd * inv_s;
      }
    } else {
      for (int i = 0; i < m; ++i) {
        const float vx = vxs[i], vy = vys[i];
        const float r2 = vx * vx + vy * vy;
        const float nn = std::sqrt(r2 > 0 ? r2 : 1.0f), inv = r2 > 0 ? 1.0f / nn : 0.0f;
        const float dd = (r2 > 0 ? nn : 0.0f) - radius;
        ddx[i] = -vx * inv;
        ddy[i] = -vy * inv;
        d[i] = dd;
        z[i] = dd * inv_s;
      }
    }
    for (int i = 0; i < m; ++i) FastEdge(z[i], E[i], pdf[i]);
    if (ev.ring) {
      for (int i = 0; i < m; ++i) {
        zo[i] = (d[i] - ev.w) * ev.inv_s;
        FastEdge(zo[i], Eo[i], pdfo[i]);
      }
    }
    for (int i = 0; i < m; ++i) {
      const double px = pts[i].x(), py = pts[i].y();
      const double ux = (px - ev.ox) * ev.inv_gs, uy = (py - ev.oy) * ev.inv_gs;
      const double G = 1.0 + ev.g1 * ux + ev.g2 * uy;
      double L, dmu_dd, ds, dbg;
      if (ev.ring) {
        L = ev.bg + (ev.R - ev.bg) * Eo[i] + (ev.ho - ev.R) * E[i];
        dmu_dd = -G * ((ev.R - ev.bg) * pdfo[i] + (ev.ho - ev.R) * pdf[i]) * ev.inv_s;
        ds = G * ((ev.R - ev.bg) * pdfo[i] * zo[i] + (ev.ho - ev.R) * pdf[i] * z[i]) * ev.inv_s;
        dbg = G * (1.0 - Eo[i]);
      } else {
        L = ev.bg + (ev.ho - ev.bg) * E[i];
        dmu_dd = -G * (ev.ho - ev.bg) * pdf[i] * ev.inv_s;
        ds = -dmu_dd * z[i];
        dbg = G * (1.0 - E[i]);
      }
      const double mu = G * L, g = grey[i];
      // Censored pixels: a pixel at 255 whose model is at or above 255 fits exactly (and
      // likewise at 0); the model is clamped there, so its gradient is zero.
      const double keep = clip && ((g >= 255 && mu >= 255) || (g <= 0 && mu <= 0)) ? 0.0 : 1.0;
      const double r = keep * (mu - g), dk = keep * dmu_dd, Gk = keep * G;
      used += keep != 0.0;
      ssr += r * r;
      rb(i) = static_cast<float>(r);
      Jb(i, 0) = static_cast<float>(dk * ddx[i]);
      Jb(i, 1) = static_cast<float>(dk * ddy[i]);
      if (ev.ellipse) {
        Jb(i, 2) = static_cast<float>(dk * dm0[i]);
        Jb(i, 3) = static_cast<float>(dk * dm1[i]);
        Jb(i, 4) = static_cast<float>(dk * dm2[i]);
      } else {
        Jb(i, 2) = static_cast<float>(-dk);
      }
      Jb(i, k) = static_cast<float>(keep * ds);
      Jb(i, k + 1) = static_cast<float>(keep * dbg);
      Jb(i, k + 2) = static_cast<float>(Gk * E[i]);
      Jb(i, k + 3) = static_cast<float>(keep * ux * L);
      Jb(i, k + 4) = static_cast<float>(keep * uy * L);
      if constexpr (P >= 10) {
        if (ev.ring) {
          Jb(i, k + 5) = static_cast<float>(Gk * (Eo[i] - E[i]));
          Jb(i, k + 6) = static_cast<float>(Gk * (ev.R - ev.bg) * pdfo[i] * ev.inv_s);
        }
      }
    }
    if (m < kBlock) {
      Jb.bottomRows(kBlock - m).setZero();
      rb.tail(kBlock - m).setZero();
    }
    // Column dot products over the block (contiguous, vectorised; no GEMM packing).
    for (int c = 0; c < P; ++c) {
      jtr(c) += Jb.col(c).dot(rb);
      for (int rr = c; rr < P; ++rr) jtj(rr, c) += Jb.col(rr).dot(Jb.col(c));
    }
  }
  nrm.ssr = ssr;
  nrm.used = used;
  for (int c = 0; c < P; ++c) {
    nrm.Jtr(c) = jtr(c);
    for (int rr = c; rr < P; ++rr) nrm.JtJ(rr, c) = jtj(rr, c);
  }
}

Normal Accumulate(const EdgeModelParams& prm, const BandPixels& band, bool clip,
                  const LevelPrior& prior) {
  Normal nrm;
  const int P = static_cast<int>(prm.theta.size());
  switch (P) {
    case 8:
      AccumulateData<8>(prm, band, clip, nrm);
      break;
    case 10:
      AccumulateData<10>(prm, band, clip, nrm);
      break;
    case 12:
      AccumulateData<12>(prm, band, clip, nrm);
      break;
    default:
      DRILLCAL_CHECK(false);
  }
  if (prior.on) {
    const int k = prm.ellipse ? 5 : 3;
    const double w = 1.0 / (prior.sigma * prior.sigma);
    const double rb = prm.theta(k + 1) - prior.background, rh = prm.theta(k + 2) - prior.hole;
    nrm.ssr_prior = w * (rb * rb + rh * rh);
    nrm.Jtr(k + 1) += w * rb;
    nrm.Jtr(k + 2) += w * rh;
    nrm.JtJ(k + 1, k + 1) += w;
    nrm.JtJ(k + 2, k + 2) += w;
  }
  for (int c = 0; c < P; ++c) {
    for (int rr = c + 1; rr < P; ++rr) nrm.JtJ(c, rr) = nrm.JtJ(rr, c);
  }
  return nrm;
}

// A parameter vector the model can be evaluated at.
bool Plausible(const EdgeModelParams& prm) {
  if (!prm.theta.allFinite()) return false;
  const int k = prm.ellipse ? 5 : 3;
  if (!(prm.theta(k) > 0.05)) return false;
  if (prm.ellipse) {
    const double A = prm.theta(2), B = prm.theta(3), C = prm.theta(4);
    if (!(A > 0 && C > 0 && A * C - B * B > 0)) return false;
  } else if (!(prm.theta(2) > 0.5)) {
    return false;
  }
  if (prm.ring && !(prm.theta(k + 6) > 0.2 && prm.theta(k + 6) < 1e3)) return false;
  return true;
}

}  // namespace

Status EdgeFitOptions::Validate() const {
  if (max_iterations < 1 || max_iterations > 1000 || passes < 1 || passes > 10) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "edge fit: iterations must be 1..1000 and passes 1..10");
  }
  if (!(std::isfinite(band_sigmas) && band_sigmas > 0.5 && std::isfinite(band_margin_px) &&
        band_margin_px >= 0 && std::isfinite(initial_error_px) && initial_error_px >= 0)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "edge fit: band sizes must be finite and positive");
  }
  return Ok{};
}

Result<EdgeFitSummary> FitEdgeModel(const cv::Mat& grey, const EdgeModel& initial,
                                    const cv::Rect& bounds, const cv::Mat& exclude,
                                    const EdgeFitOptions& options) {
  if (Status st = options.Validate(); !st) return st.error();
  if (grey.empty() || grey.type() != CV_8UC1) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "edge fit: the image must be a non-empty 8-bit grey image");
  }
  if (!exclude.empty() && (exclude.size() != grey.size() || exclude.type() != CV_8UC1)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "edge fit: the exclusion mask must match the image");
  }
  double a0, b0, ang0;
  if (!initial.Axes(a0, b0, ang0))
    return MakeError(ErrorCode::kInvalidArgument, "edge fit: initial shape is not an ellipse");
  const cv::Rect clip = bounds & cv::Rect(0, 0, grey.cols, grey.rows);
  EdgeModelParams prm = EdgeModelParams::FromModel(initial, options.ellipse, std::sqrt(a0 * b0));
  const int P = static_cast<int>(prm.theta.size());
  EdgeFitSummary sum;
  BandPixels band;
  Normal cur;
  bool clip_model = false;
  LevelPrior prior;
  for (int pass = 0; pass < options.passes; ++pass) {
    const EdgeModel m = prm.ToModel();
    if (pass > 0 && options.give_up_edge_sigma_px > 0 &&
        m.edge_sigma_px > options.give_up_edge_sigma_px) {
      sum.model = m;
      sum.gave_up_soft = true;
      sum.pixels = static_cast<int>(band.p.size());
      return sum;
    }
    if (pass > 0 && options.give_up_noise_grey > 0 && cur.used > 0) {
      const double r2 = cur.ssr / cur.used;
      const double f = options.give_up_misfit_fraction * std::abs(m.hole - m.background);
      if (r2 > options.give_up_noise_grey * options.give_up_noise_grey + f * f) {
        sum.model = m;
        sum.gave_up_misfit = true;
        sum.residual_rms = std::sqrt(r2);
        sum.pixels = cur.used;
        return sum;
      }
    }
    const double width = options.band_sigmas * m.edge_sigma_px + options.band_margin_px +
                         (pass == 0 ? options.initial_error_px : 0.0);
    const double outside = m.ring ? std::max(0.0, m.ring_width_px) : 0.0;
    // Early passes only bring the model close: every other pixel in x and y is enough when the
    // band is large; the last pass uses every pixel.
    const bool last = pass + 1 == options.passes;
    band = SelectBand(grey, m, width, outside, clip, exclude, last ? 1 : 3);
    if (!last && static_cast<int>(band.p.size()) < 40 * P)
      band = SelectBand(grey, m, width, outside, clip, exclude, 2);
    if (!last && static_cast<int>(band.p.size()) < 40 * P)
      band = SelectBand(grey, m, width, outside, clip, exclude, 1);
    if (static_cast<int>(band.p.size()) < 4 * P) {
      return MakeError(ErrorCode::kNotFound, "edge fit: too few pixels along the edge");
    }
    if (last && band.clipped && options.stop_if_band_clipped) {
      sum.model = m;
      sum.band_clipped = true;
      sum.pixels = static_cast<int>(band.p.size());
      return sum;
    }
    // The clamped model once the band holds saturated pixels (and from then on).
    if (options.model_clipping && !clip_model && band.saturated > 0) {
      clip_model = true;
      const int k = prm.ellipse ? 5 : 3;
      prior.on = true;
      prior.background = std::clamp(prm.theta(k + 1), 0.0, 255.0);
      prior.hole = std::clamp(prm.theta(k + 2), 0.0, 255.0);
      prior.sigma = std::max(10.0, 0.5 * std::abs(prior.background - prior.hole));
    }
    // Levenberg-Marquardt; each iteration evaluates residuals and Jacobian once, at the trial
    // point.
    cur = Accumulate(prm, band, clip_model, prior);
    double lambda = 1e-3;
    for (int it = 0; it < options.max_iterations; ++it) {
      ++sum.iterations;
      Eigen::MatrixXd A = cur.JtJ.topLeftCorner(P, P);
      for (int j = 0; j < P; ++j) A(j, j) += lambda * std::max(A(j, j), 1e-12);
      const Eigen::VectorXd step = A.ldlt().solve(-cur.Jtr.head(P));
      EdgeModelParams trial = prm;
      trial.theta += step;
      if (!step.allFinite() || !Plausible(trial)) {
        lambda *= 10;
        if (lambda > 1e8) break;
        continue;
      }
      // Near the solution Gauss-Newton converges quadratically: a centre step under 5e-3 px
      // (1e-2 in early passes) that lowers the SSR by under 1e-4 (relative, predicted) leaves
      // ~1e-5 px. Such a step is taken without evaluating the model again (J^T J stays that of
      // the previous point, as good for the covariance; the SSR is the linearised prediction):
      // the same end point as evaluating it and stopping, one evaluation of the band less.
      // (Not with the clamped model: which pixels are censored changes with the step.)
      if (!clip_model && lambda <= 1e-3 && step.head<2>().norm() < (last ? 5e-3 : 1e-2)) {
        const double change =
            2.0 * cur.Jtr.head(P).dot(step) + step.dot(cur.JtJ.topLeftCorner(P, P) * step);
        if (change <= 0 && -change < 1e-4 * std::max(cur.total(), 1e-300)) {
          prm = trial;
          cur.ssr = std::max(0.0, cur.ssr + change);
          break;
        }
      }
      Normal next = Accumulate(trial, band, clip_model, prior);
      if (next.total() < cur.total()) {
        const double rel = (cur.total() - next.total()) / std::max(cur.total(), 1e-300);
        prm = trial;
        cur = next;
        lambda = std::max(lambda * 0.3, 1e-9);
        if (step.head<2>().norm() < (last ? 5e-3 : 1e-2) && rel < (last ? 1e-4 : 1e-4)) break;
      } else {
        lambda *= 10;
        if (lambda > 1e8) break;
      }
    }
  }
  // Final statistics on the final band.
  double mean = 0, sst = 0;
  for (double g : band.grey) mean += g;
  mean /= band.p.size();
  for (double g : band.grey) sst += (g - mean) * (g - mean);
  const double ssr = cur.ssr;
  const int N = std::max(1, cur.used);
  const Eigen::MatrixXd JtJ = cur.JtJ.topLeftCorner(P, P);
  Eigen::LDLT<Eigen::MatrixXd> ldlt(JtJ);
  if (ldlt.info() != Eigen::Success || !Plausible(prm) || cur.used < 2 * P) {
    return MakeError(ErrorCode::kNotFound, "edge fit: the fit is degenerate");
  }
  const Eigen::MatrixXd cov =
      ldlt.solve(Eigen::MatrixXd::Identity(P, P)) * (ssr / std::max(1, N - P));
  sum.model = prm.ToModel();
  sum.centre_covariance_px2 = cov.topLeftCorner<2, 2>();
  if (!sum.centre_covariance_px2.allFinite() || sum.centre_covariance_px2(0, 0) < 0 ||
      sum.centre_covariance_px2(1, 1) < 0) {
    return MakeError(ErrorCode::kNotFound, "edge fit: the centre covariance is not defined");
  }
  sum.centre_sigma_px = std::sqrt(0.5 * sum.centre_covariance_px2.trace());
  sum.residual_rms = std::sqrt(ssr / N);
  sum.explained = sst > 0 ? std::clamp(1.0 - ssr / sst, 0.0, 1.0) : 0.0;
  sum.pixels = N;
  sum.band_clipped = band.clipped;
  sum.saturated_pixels = band.saturated;
  sum.clip_model = clip_model;
  return sum;
}

}  // namespace drillcal
