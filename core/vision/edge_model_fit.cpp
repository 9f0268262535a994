// Levenberg-Marquardt fit of the edge model to the grey levels of a band around the edge
// (docs/VISION.md, "Refinement").
#include "core/vision/edge_model_fit.h"

#include "core/vision/edge_model_internal.h"

#include <Eigen/Cholesky>
#include <climits>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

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
  double ssr_flat = 0;   // flat pixels beyond the band (EdgeFitOptions::flat_margin_px)
  int used = 0;          // pixels that contributed (censored ones at their clip do not)
  MatP JtJ = MatP::Zero();
  VecP Jtr = VecP::Zero();
  double total() const { return ssr + ssr_prior + ssr_flat; }
  // Per band pixel (when asked for): residual and distance to the edge; NaN distance for a
  // censored pixel.
  std::vector<float> residual, distance;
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
void AccumulateData(const EdgeModelParams& prm, const BandPixels& band, bool clip, bool pixels,
                    Normal& nrm) {
  const Evaluator ev(prm);
  if (pixels) {
    nrm.residual.resize(band.p.size());
    nrm.distance.resize(band.p.size());
  }
  // Single precision inside a block (4 lanes; the block sums of 64 terms are accurate to ~1e-6
  // relative, far below what the step or the covariance need), double across blocks.
  Eigen::Matrix<float, kBlock, P> Jb;
  Eigen::Matrix<float, kBlock, 1> rb;
  Eigen::Matrix<double, P, P> jtj = Eigen::Matrix<double, P, P>::Zero();
  Eigen::Matrix<double, P, 1> jtr = Eigen::Matrix<double, P, 1>::Zero();
  // The distance to the edge and its derivatives in single precision (4 lanes; the distance is
  // good to ~1e-6 px, its effect on the model below 1e-3 grey), everything else in double.
  alignas(16) float d[kBlock], ddx[kBlock], ddy[kBlock], dm0[kBlock], dm1[kBlock], dm2[kBlock];
  alignas(16) float nxs[kBlock], nys[kBlock], igs[kBlock];
  alignas(16) double E[kBlock], Ed[kBlock], Es[kBlock], Kt[kBlock];
  alignas(16) double Eo[kBlock], Eod[kBlock], Eos[kBlock], Kto[kBlock];
  alignas(16) float vxs[kBlock], vys[kBlock];
  double ssr = 0;
  int used = 0;
  const int k = ev.k;
  const int n = static_cast<int>(band.p.size());
  edge_internal::GeometryConsts<float> geo;
  geo.ellipse = ev.geo.ellipse;
  geo.exact = ev.geo.exact;
  geo.m11 = static_cast<float>(ev.m11);
  geo.m12 = static_cast<float>(ev.m12);
  geo.m22 = static_cast<float>(ev.m22);
  geo.inv_r0sq = static_cast<float>(ev.inv_r0sq);
  geo.radius = static_cast<float>(ev.radius);
  if (geo.exact) geo.frame = edge_internal::EllipseFrame<float>(ev.m11, ev.m12, ev.m22);
  const bool box = ev.box;
  for (int i0 = 0; i0 < n; i0 += kBlock) {
    const int m = std::min(kBlock, n - i0);
    const Eigen::Vector2d* pts = band.p.data() + i0;
    const double* grey = band.grey.data() + i0;
    for (int i = 0; i < m; ++i) {
      vxs[i] = static_cast<float>(pts[i].x() - ev.cx);
      vys[i] = static_cast<float>(pts[i].y() - ev.cy);
    }
    for (int i = 0; i < m; ++i) {
      edge_internal::PixelGeometry<float> pg;
      edge_internal::Geometry(geo, vxs[i], vys[i], pg);
      d[i] = pg.d;
      ddx[i] = pg.ddx;
      ddy[i] = pg.ddy;
      dm0[i] = pg.dm0;
      dm1[i] = pg.dm1;
      dm2[i] = pg.dm2;
      nxs[i] = pg.nx;
      nys[i] = pg.ny;
      igs[i] = pg.ign;
    }
    if (box) {
      for (int i = 0; i < m; ++i) ev.Profile(d[i], nxs[i], nys[i], E[i], Ed[i], Es[i], Kt[i]);
      if (ev.ring) {
        for (int i = 0; i < m; ++i)
          ev.Profile(d[i] - ev.w, nxs[i], nys[i], Eo[i], Eod[i], Eos[i], Kto[i]);
      }
    } else {
      for (int i = 0; i < m; ++i) edge_internal::GaussEdge(d[i], ev.inv_s, E[i], Ed[i], Es[i]);
      if (ev.ring) {
        for (int i = 0; i < m; ++i)
          edge_internal::GaussEdge(d[i] - ev.w, ev.inv_s, Eo[i], Eod[i], Eos[i]);
      }
    }
    for (int i = 0; i < m; ++i) {
      const double px = pts[i].x(), py = pts[i].y();
      const double ux = (px - ev.ox) * ev.inv_gs, uy = (py - ev.oy) * ev.inv_gs;
      const double G = 1.0 + ev.g1 * ux + ev.g2 * uy;
      double L, dLd, dLs, dLK = 0, dbg;
      if (ev.ring) {
        L = ev.bg + (ev.R - ev.bg) * Eo[i] + (ev.ho - ev.R) * E[i];
        dLd = (ev.R - ev.bg) * Eod[i] + (ev.ho - ev.R) * Ed[i];
        dLs = (ev.R - ev.bg) * Eos[i] + (ev.ho - ev.R) * Es[i];
        if (box) dLK = (ev.R - ev.bg) * Kto[i] + (ev.ho - ev.R) * Kt[i];
        dbg = G * (1.0 - Eo[i]);
      } else {
        L = ev.bg + (ev.ho - ev.bg) * E[i];
        dLd = (ev.ho - ev.bg) * Ed[i];
        dLs = (ev.ho - ev.bg) * Es[i];
        if (box) dLK = (ev.ho - ev.bg) * Kt[i];
        dbg = G * (1.0 - E[i]);
      }
      const double mu = G * L, g = grey[i];
      // Censored pixels: a pixel at 255 whose model is at or above 255 fits exactly (and
      // likewise at 0); the model is clamped there, so its gradient is zero.
      const double keep = clip && ((g >= 255 && mu >= 255) || (g <= 0 && mu <= 0)) ? 0.0 : 1.0;
      const double r = keep * (mu - g), dk = keep * G * dLd, Gk = keep * G;
      used += keep != 0.0;
      ssr += r * r;
      rb(i) = static_cast<float>(r);
      if (pixels) {
        nrm.residual[i0 + i] = static_cast<float>(r);
        nrm.distance[i0 + i] = keep != 0.0 ? d[i] : std::numeric_limits<float>::quiet_NaN();
      }
      double T[5] = {0, 0, 0, 0, 0};
      double cK = 0;
      if (box) {
        cK = Gk * dLK * igs[i];
        ev.NormalTurn(vxs[i], vys[i], nxs[i], nys[i], T);
      }
      Jb(i, 0) = static_cast<float>(dk * ddx[i] + cK * T[0]);
      Jb(i, 1) = static_cast<float>(dk * ddy[i] + cK * T[1]);
      if (ev.ellipse) {
        Jb(i, 2) = static_cast<float>(dk * dm0[i] + cK * T[2]);
        Jb(i, 3) = static_cast<float>(dk * dm1[i] + cK * T[3]);
        Jb(i, 4) = static_cast<float>(dk * dm2[i] + cK * T[4]);
      } else {
        Jb(i, 2) = static_cast<float>(-dk);
      }
      Jb(i, k) = static_cast<float>(Gk * dLs);
      Jb(i, k + 1) = static_cast<float>(keep * dbg);
      Jb(i, k + 2) = static_cast<float>(Gk * E[i]);
      Jb(i, k + 3) = static_cast<float>(keep * ux * L);
      Jb(i, k + 4) = static_cast<float>(keep * uy * L);
      if constexpr (P >= 10) {
        if (ev.ring) {
          Jb(i, k + 5) = static_cast<float>(Gk * (Eo[i] - E[i]));
          Jb(i, k + 6) = static_cast<float>(-Gk * (ev.R - ev.bg) * Eod[i]);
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

// Adds the flat pixels beyond the band (edge_internal::FlatTerms) at the indices of their level
// li and of the gain slopes k + 3, k + 4 (lower triangle of J^T J).
void AddFlat(const edge_internal::FlatMoments& f, int k, int li, const Eigen::VectorXd& theta,
             Normal& nrm) {
  double ssr;
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  edge_internal::FlatTerms(f, theta(li), theta(k + 3), theta(k + 4), ssr, A, b);
  nrm.ssr_flat += ssr;
  const int idx[3] = {li, k + 3, k + 4};
  for (int i = 0; i < 3; ++i) {
    nrm.Jtr(idx[i]) += b(i);
    for (int j = 0; j <= i; ++j) nrm.JtJ(idx[i], idx[j]) += A(i, j);
  }
}

Normal Accumulate(const EdgeModelParams& prm, const BandPixels& band, bool clip,
                  const LevelPrior& prior, bool pixels = false,
                  const edge_internal::FlatPixels* flat = nullptr) {
  Normal nrm;
  const int P = static_cast<int>(prm.theta.size());
  switch (P) {
    case 8:
      AccumulateData<8>(prm, band, clip, pixels, nrm);
      break;
    case 10:
      AccumulateData<10>(prm, band, clip, pixels, nrm);
      break;
    case 12:
      AccumulateData<12>(prm, band, clip, pixels, nrm);
      break;
    default:
      DRILLCAL_CHECK(false);
  }
  if (flat) {
    const int k = prm.ellipse ? 5 : 3;
    AddFlat(flat->outer, k, k + 1, prm.theta, nrm);
    AddFlat(flat->inner, k, k + 2, prm.theta, nrm);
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
  if (prm.box_profile && !(prm.theta(k) * prm.theta(k) >
                           edge_internal::kPixelVariance +
                               edge_internal::kMinOpticsSigma * edge_internal::kMinOpticsSigma)) {
    return false;
  }
  if (prm.ellipse) {
    const double A = prm.theta(2), B = prm.theta(3), C = prm.theta(4);
    if (!(A > 0 && C > 0 && A * C - B * B > 0)) return false;
  } else if (!(prm.theta(2) > 0.5)) {
    return false;
  }
  if (prm.ring && !(prm.theta(k + 6) > 0.2 && prm.theta(k + 6) < 1e3)) return false;
  return true;
}

// Centre covariance for spatially correlated residuals (JPEG's 8x8 blocks; docs/VISION.md,
// "Sigma model"). The Gauss-Newton covariance sigma^2 (J^T J)^-1 assumes independent pixels; with
// u_i = [(J^T J)^-1 J_i]_centre the influence of pixel i on the centre, the sandwich estimate is
//   C_cc = sum_ij u_i u_j^T c(p_i - p_j) = sigma^2 [(J^T J)^-1]_cc + sum_{lag != 0} c(lag) S(lag),
// S(lag) = sum over pixel pairs at that lag of u_i u_j^T, c(lag) the residuals' own
// autocovariance over the band (after removing their mean per 0.5 px of edge distance: a radial
// misfit is not noise and does not move the centre). Applied only when the autocorrelation at
// the lags |dx|, |dy| <= kLag is significant (a chi-square test at about 1e-4 for white noise),
// so white noise keeps the plain covariance. Returns false when not applied.
constexpr int kLag = 3;
bool CorrelatedCentreCovariance(const EdgeModelParams& prm, const BandPixels& band,
                                const Normal& nrm, const Eigen::MatrixXd& Ainv, double sigma2,
                                int P, Eigen::Matrix2d& cov) {
  const int n = static_cast<int>(band.p.size());
  if (n < 50 || static_cast<int>(nrm.residual.size()) != n) return false;
  std::vector<double> r(n), dist(n);
  std::vector<char> keep(n, 1);
  int x0 = INT_MAX, y0 = INT_MAX, x1 = INT_MIN, y1 = INT_MIN;
  double dmin = 1e300, dmax = -1e300;
  for (int i = 0; i < n; ++i) {
    keep[i] = !std::isnan(nrm.distance[i]);
    r[i] = nrm.residual[i];
    dist[i] = keep[i] ? nrm.distance[i] : 0.0;
    dmin = std::min(dmin, dist[i]);
    dmax = std::max(dmax, dist[i]);
    const int x = static_cast<int>(band.p[i].x()), y = static_cast<int>(band.p[i].y());
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  // Residuals minus their mean per 0.25 px bin of the edge distance.
  constexpr double kBin = 0.25;
  const int bins = static_cast<int>((dmax - dmin) / kBin) + 1;
  std::vector<double> bsum(bins, 0.0), bcnt(bins, 0.0);
  std::vector<int> bin(n);
  for (int i = 0; i < n; ++i) {
    bin[i] = std::clamp(static_cast<int>((dist[i] - dmin) / kBin), 0, bins - 1);
    if (!keep[i]) continue;
    bsum[bin[i]] += r[i];
    bcnt[bin[i]] += 1;
  }
  for (int i = 0; i < n; ++i)
    r[i] = keep[i] ? r[i] - bsum[bin[i]] / std::max(1.0, bcnt[bin[i]]) : 0.0;
  // Dense grids over the band's bounding box, padded by kLag columns on both sides and kLag rows
  // below so that every lag's partner is inside (zero where there is no kept pixel): residual,
  // kept mask and, below, the influences. A lag's sums are then row dot products (vectorised, no
  // look-up per pixel pair); float within a row, double across rows.
  const int W = x1 - x0 + 1, H = y1 - y0 + 1, Wp = W + 2 * kLag;
  const size_t cells = static_cast<size_t>(Wp) * (H + kLag);
  std::vector<float> R(cells, 0.0f), K(cells, 0.0f);
  auto cell = [&](int i) {
    return static_cast<size_t>(static_cast<int>(band.p[i].y()) - y0) * Wp +
           (static_cast<int>(band.p[i].x()) - x0 + kLag);
  };
  double c0 = 0;
  int n0 = 0;
  for (int i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    R[cell(i)] = static_cast<float>(r[i]);
    K[cell(i)] = 1.0f;
    c0 += r[i] * r[i];
    ++n0;
  }
  if (n0 < 50 || !(c0 > 0)) return false;
  c0 /= n0;
  // Sum over the grid of a(p) b(p + lag).
  auto lag_sum = [&](const std::vector<float>& a, const std::vector<float>& b, int dx, int dy) {
    double acc = 0;
    for (int y = 0; y < H; ++y) {
      const size_t o = static_cast<size_t>(y) * Wp + kLag;
      const size_t q = static_cast<size_t>(y + dy) * Wp + kLag + dx;
      acc += Eigen::Map<const Eigen::VectorXf>(a.data() + o, W)
                 .dot(Eigen::Map<const Eigen::VectorXf>(b.data() + q, W));
    }
    return acc;
  };
  // The lags of one half plane ((dx, dy) and (-dx, -dy) are the same pairs).
  struct Lag {
    int dx, dy;
    double rho;
  };
  auto lag_rho = [&](int dx, int dy, int& cnt) {
    cnt = static_cast<int>(std::lround(lag_sum(K, K, dx, dy)));
    return cnt > 0 ? lag_sum(R, R, dx, dy) / (cnt * c0) : 0.0;
  };
  // The test on the four nearest lags (cheap, where correlated noise shows first); white noise:
  // chi2 ~ chi-square(4), 30 is beyond its 1e-5 quantile.
  {
    double chi2 = 0;
    for (auto [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{1, 1}, std::pair{-1, 1}}) {
      int cnt;
      const double rho = lag_rho(dx, dy, cnt);
      chi2 += cnt * rho * rho;
    }
    if (!(chi2 > 30.0)) return false;
  }
  std::vector<Lag> lags;
  double chi2 = 0;
  for (int dy = 0; dy <= kLag; ++dy) {
    for (int dx = -kLag; dx <= kLag; ++dx) {
      if (dy == 0 && dx <= 0) continue;
      int cnt = 0;
      const double rho = lag_rho(dx, dy, cnt);
      if (cnt < 10) continue;
      chi2 += cnt * rho * rho;
      lags.push_back({dx, dy, rho});
    }
  }
  // White noise: chi2 ~ chi-square(lags); lags + 6 sqrt(2 lags) is about its 1e-4 quantile for
  // 24 lags. Only then the pixels' influences on the centre are computed.
  const int m = static_cast<int>(lags.size());
  if (m == 0 || !(chi2 > m + 6.0 * std::sqrt(2.0 * m))) return false;
  const Evaluator ev(prm);
  std::vector<float> U0(cells, 0.0f), U1(cells, 0.0f);
  const Eigen::Matrix<double, 2, Eigen::Dynamic> A2 = Ainv.topRows(2);
  double jac[kMaxP];
  for (int i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    ev(band.p[i].x(), band.p[i].y(), jac);
    const Eigen::Vector2d u = A2 * Eigen::Map<const Eigen::VectorXd>(jac, P);
    U0[cell(i)] = static_cast<float>(u.x());
    U1[cell(i)] = static_cast<float>(u.y());
  }
  Eigen::Matrix2d extra = Eigen::Matrix2d::Zero();
  for (const Lag& l : lags) {
    Eigen::Matrix2d S;
    S << lag_sum(U0, U0, l.dx, l.dy), lag_sum(U0, U1, l.dx, l.dy), lag_sum(U1, U0, l.dx, l.dy),
        lag_sum(U1, U1, l.dx, l.dy);
    extra += l.rho * sigma2 * (S + S.transpose());
  }
  const Eigen::Matrix2d c = sigma2 * Ainv.topLeftCorner<2, 2>() + extra;
  const Eigen::Matrix2d sym = 0.5 * (c + c.transpose());
  if (!sym.allFinite() || !(sym(0, 0) > 0) || !(sym(1, 1) > 0) ||
      !(sym(0, 0) * sym(1, 1) - sym(0, 1) * sym(1, 0) > 0)) {
    return false;
  }
  cov = sym;
  return true;
}

}  // namespace

Status EdgeFitOptions::Validate() const {
  if (max_iterations < 1 || max_iterations > 1000 || passes < 1 || passes > 10) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "edge fit: iterations must be 1..1000 and passes 1..10");
  }
  if (!(std::isfinite(band_sigmas) && band_sigmas > 0.5 && std::isfinite(band_margin_px) &&
        band_margin_px >= 0 && std::isfinite(final_band_margin_px) && final_band_margin_px >= 0 &&
        std::isfinite(initial_error_px) && initial_error_px >= 0 && std::isfinite(flat_margin_px) &&
        flat_margin_px >= 0)) {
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
    // The profile and the distance for this pass, from where the fit stands (fixed within a
    // pass so that the model stays smooth in its parameters).
    {
      const int k = prm.ellipse ? 5 : 3;
      // Not in the plain model of a clipped band (model_clipping off: the fallback that fits a
      // clipped edge as a sharper one, sharper than the pixel box itself can be).
      prm.box_profile = options.model_clipping && prm.theta(k) < edge_internal::kBoxProfileBelow;
      const double floor_s = std::sqrt(edge_internal::kPixelVariance + 0.01);
      if (prm.box_profile && prm.theta(k) < floor_s) prm.theta(k) = floor_s;
      double a, b, ang;
      prm.exact_distance = prm.ellipse && prm.ToModel().Axes(a, b, ang) &&
                           b < edge_internal::kExactDistanceBelow * a;
    }
    const EdgeModel m = prm.ToModel();
    if (pass > 0 &&
        ((options.give_up_edge_sigma_px > 0 && m.edge_sigma_px > options.give_up_edge_sigma_px) ||
         (options.give_up_if && options.give_up_if(m)))) {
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
    if (pass > 0 && pass + 1 == options.passes && options.stop_before_last_if && cur.used > 0 &&
        options.stop_before_last_if(m, std::sqrt(cur.ssr / cur.used))) {
      sum.model = m;
      sum.stopped_before_last = true;
      sum.residual_rms = std::sqrt(cur.ssr / cur.used);
      sum.pixels = cur.used;
      return sum;
    }
    // Early passes only bring the model close: every other pixel in x and y is enough when the
    // band is large; the last pass uses every pixel.
    const bool last = pass + 1 == options.passes;
    const double width = options.band_sigmas * m.edge_sigma_px +
                         (last ? options.final_band_margin_px : options.band_margin_px) +
                         (pass == 0 ? options.initial_error_px : 0.0);
    const double outside = m.ring ? std::max(0.0, m.ring_width_px) : 0.0;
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
    // The last pass's flat pixels beyond the band (not with the clamped model: which of them are
    // censored depends on the model).
    edge_internal::FlatPixels flat;
    const bool use_flat = last && !clip_model && options.flat_margin_px > 0;
    if (use_flat)
      flat =
          edge_internal::SelectFlat(grey, m, width, outside, options.flat_margin_px, clip, exclude);
    const edge_internal::FlatPixels* fp = use_flat ? &flat : nullptr;
    cur = Accumulate(prm, band, clip_model, prior, last, fp);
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
      Normal next = Accumulate(trial, band, clip_model, prior, last, fp);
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
  const Eigen::MatrixXd Ainv = ldlt.solve(Eigen::MatrixXd::Identity(P, P));
  const double sigma2 = ssr / std::max(1, N - P);
  sum.model = prm.ToModel();
  sum.centre_covariance_px2 = sigma2 * Ainv.topLeftCorner<2, 2>();
  sum.correlated_residuals =
      CorrelatedCentreCovariance(prm, band, cur, Ainv, sigma2, P, sum.centre_covariance_px2);
  if (!sum.centre_covariance_px2.allFinite() || sum.centre_covariance_px2(0, 0) < 0 ||
      sum.centre_covariance_px2(1, 1) < 0) {
    return MakeError(ErrorCode::kNotFound, "edge fit: the centre covariance is not defined");
  }
  sum.centre_sigma_px = std::sqrt(0.5 * sum.centre_covariance_px2.trace());
  sum.independent_sigma_px = std::sqrt(0.5 * sigma2 * Ainv.topLeftCorner<2, 2>().trace());
  sum.residual_rms = std::sqrt(ssr / N);
  sum.explained = sst > 0 ? std::clamp(1.0 - ssr / sst, 0.0, 1.0) : 0.0;
  sum.pixels = N;
  sum.band_clipped = band.clipped;
  sum.saturated_pixels = band.saturated;
  sum.clip_model = clip_model;
  return sum;
}

}  // namespace drillcal
