#include "core/vision/edge_model_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace drillcal {
namespace {

double Phi(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

// Phi(-z) and phi(z) by cubic Hermite interpolation in a table (step 1/64, |error| < 1e-9, no exp
// or division per pixel); odd symmetry Phi(-z) = 1 - Phi(z) kept exactly by tabulating z >= 0.
struct EdgeTable {
  static constexpr int kPerUnit = 64;
  static constexpr double kMaxZ = 8.0;
  static constexpr int kN = static_cast<int>(kMaxZ * kPerUnit) + 2;
  double tail[kN], dtail[kN], pdf[kN], dpdf[kN];  // values and derivatives (per table step)
  EdgeTable() {
    const double h = 1.0 / kPerUnit;
    for (int i = 0; i < kN; ++i) {
      const double z = i * h;
      pdf[i] = std::exp(-0.5 * z * z) * 0.3989422804014327;
      tail[i] = 0.5 * std::erfc(z * 0.7071067811865476);
      dtail[i] = -pdf[i] * h;
      dpdf[i] = -z * pdf[i] * h;
    }
  }
};
const EdgeTable kEdgeTable;

inline void FastEdge(double z, double& upper_tail, double& pdf) {
  const double az = std::abs(z);
  if (!(az < EdgeTable::kMaxZ)) {
    pdf = 0;
    upper_tail = z >= 0 ? 0.0 : 1.0;
    return;
  }
  const double u = az * EdgeTable::kPerUnit;
  const int i = static_cast<int>(u);
  const double t = u - i, t2 = t * t, omt = 1.0 - t;
  const double h00 = (1.0 + 2.0 * t) * omt * omt, h10 = t * omt * omt, h01 = t2 * (3.0 - 2.0 * t),
               h11 = t2 * (t - 1.0);
  const EdgeTable& T = kEdgeTable;
  const double tail =
      h00 * T.tail[i] + h10 * T.dtail[i] + h01 * T.tail[i + 1] + h11 * T.dtail[i + 1];
  pdf = h00 * T.pdf[i] + h10 * T.dpdf[i] + h01 * T.pdf[i + 1] + h11 * T.dpdf[i + 1];
  upper_tail = z >= 0 ? tail : 1.0 - tail;  // Phi(-z)
}

}  // namespace

EdgeModel EdgeModel::Circle(const Eigen::Vector2d& c, double r_px) {
  EdgeModel m;
  m.centre_px = c;
  m.shape = Eigen::Matrix2d::Identity() / (r_px * r_px);
  m.gain_origin = c;
  m.gain_scale = r_px;
  return m;
}

EdgeModel EdgeModel::Ellipse(const Eigen::Vector2d& c, double a_px, double b_px, double angle_deg) {
  EdgeModel m;
  m.centre_px = c;
  const double th = angle_deg * std::numbers::pi / 180.0;
  Eigen::Matrix2d R;
  R << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
  m.shape =
      R * Eigen::Vector2d(1.0 / (a_px * a_px), 1.0 / (b_px * b_px)).asDiagonal() * R.transpose();
  m.gain_origin = c;
  m.gain_scale = std::sqrt(a_px * b_px);
  return m;
}

bool EdgeModel::Axes(double& a_px, double& b_px, double& angle_deg) const {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(shape);
  if (es.info() != Eigen::Success || !(es.eigenvalues()(0) > 0)) return false;
  a_px = 1.0 / std::sqrt(es.eigenvalues()(0));  // smallest eigenvalue: major axis
  b_px = 1.0 / std::sqrt(es.eigenvalues()(1));
  const Eigen::Vector2d e = es.eigenvectors().col(0);
  angle_deg = std::atan2(e.y(), e.x()) * 180.0 / std::numbers::pi;
  if (angle_deg < 0) angle_deg += 180.0;
  if (angle_deg >= 180.0) angle_deg -= 180.0;
  return true;
}

double EdgeModel::Distance(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d v = p - centre_px;
  const Eigen::Vector2d g = shape * v;
  const double q = v.dot(g), n = g.norm();
  if (!(q > 0) || !(n > 0)) return 0;
  return (q - std::sqrt(q)) / n;
}

double EdgeModel::Grey(const Eigen::Vector2d& p) const {
  const double G = 1.0 + gain_slope.dot(p - gain_origin) / gain_scale;
  const double d = Distance(p);
  if (ring) {
    return G * (background + (ring_grey - background) * Phi(-(d - ring_width_px) / edge_sigma_px) +
                (hole - ring_grey) * Phi(-d / edge_sigma_px));
  }
  return G * (background + (hole - background) * Phi(-d / edge_sigma_px));
}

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

EdgeModelParams EdgeModelParams::FromModel(const EdgeModel& m, bool ellipse, double r0) {
  EdgeModelParams p;
  p.ellipse = ellipse;
  p.ring = m.ring;
  p.r0 = r0;
  p.gain_origin = m.gain_origin;
  p.gain_scale = m.gain_scale;
  const int extra = m.ring ? 2 : 0;
  if (ellipse) {
    p.theta.resize(10 + extra);
    const Eigen::Matrix2d S = m.shape * r0 * r0;
    p.theta.head<10>() << m.centre_px.x(), m.centre_px.y(), S(0, 0), S(0, 1), S(1, 1),
        m.edge_sigma_px, m.background, m.hole, m.gain_slope.x(), m.gain_slope.y();
  } else {
    p.theta.resize(8 + extra);
    const double r = 1.0 / std::sqrt(0.5 * (m.shape(0, 0) + m.shape(1, 1)));
    p.theta.head<8>() << m.centre_px.x(), m.centre_px.y(), r, m.edge_sigma_px, m.background, m.hole,
        m.gain_slope.x(), m.gain_slope.y();
  }
  if (m.ring) p.theta.tail<2>() << m.ring_grey, m.ring_width_px;
  return p;
}

EdgeModel EdgeModelParams::ToModel() const {
  EdgeModel m;
  m.centre_px = theta.head<2>();
  m.gain_origin = gain_origin;
  m.gain_scale = gain_scale;
  const int k = ellipse ? 5 : 3;
  if (ellipse) {
    m.shape << theta(2), theta(3), theta(3), theta(4);
    m.shape /= r0 * r0;
  } else {
    m.shape = Eigen::Matrix2d::Identity() / (theta(2) * theta(2));
  }
  m.edge_sigma_px = theta(k);
  m.background = theta(k + 1);
  m.hole = theta(k + 2);
  m.gain_slope = theta.segment<2>(k + 3);
  m.ring = ring;
  if (ring) {
    m.ring_grey = theta(k + 5);
    m.ring_width_px = theta(k + 6);
  }
  return m;
}

double EdgeModelParams::Evaluate(const Eigen::Vector2d& p, Eigen::VectorXd* jacobian) const {
  double jac[12];
  const double mu = EvaluateRaw(p, jacobian ? jac : nullptr);
  if (jacobian) jacobian->resize(theta.size());
  if (jacobian) {
    for (int k = 0; k < theta.size(); ++k) (*jacobian)(k) = jac[k];
  }
  return mu;
}

namespace {

// EdgeModelParams::EvaluateRaw with every per-parameter constant computed once (hot loop).
struct Evaluator {
  bool ellipse, ring;
  int k;
  double cx, cy, m11, m12, m22, inv_r0sq, radius, s, inv_s, bg, ho, g1, g2, ox, oy, inv_gs, R, w;
  explicit Evaluator(const EdgeModelParams& prm) {
    const double* th = prm.theta.data();
    ellipse = prm.ellipse;
    ring = prm.ring;
    k = ellipse ? 5 : 3;
    cx = th[0];
    cy = th[1];
    inv_r0sq = 1.0 / (prm.r0 * prm.r0);
    m11 = m12 = m22 = radius = 0;
    if (ellipse) {
      m11 = th[2] * inv_r0sq;
      m12 = th[3] * inv_r0sq;
      m22 = th[4] * inv_r0sq;
    } else {
      radius = th[2];
    }
    s = th[k];
    inv_s = 1.0 / s;
    bg = th[k + 1];
    ho = th[k + 2];
    g1 = th[k + 3];
    g2 = th[k + 4];
    ox = prm.gain_origin.x();
    oy = prm.gain_origin.y();
    inv_gs = 1.0 / prm.gain_scale;
    R = ring ? th[k + 5] : 0.0;
    w = ring ? th[k + 6] : 0.0;
  }

  double operator()(double px, double py, double* jac) const {
    const double vx = px - cx, vy = py - cy;
    double d, ddx = 0, ddy = 0, dm0 = 0, dm1 = 0, dm2 = 0;
    if (ellipse) {
      const double gx = m11 * vx + m12 * vy, gy = m12 * vx + m22 * vy;
      const double q = vx * gx + vy * gy, n2 = gx * gx + gy * gy;
      if (!(q > 0) || !(n2 > 0)) {
        d = 0;
      } else {
        // One division for 1 / sqrt(q) and 1 / |g|.
        const double rho = std::sqrt(q), n = std::sqrt(n2), x = 1.0 / (rho * n);
        const double inv_rho = x * n, inv_n = x * rho;
        d = (q - rho) * inv_n;
        if (jac) {
          const double a = (1.0 - 0.5 * inv_rho) * inv_n, b = d * inv_n;  // b = (q - rho) / n^2
          const double mgx = m11 * gx + m12 * gy, mgy = m12 * gx + m22 * gy;
          ddx = -2.0 * a * gx + b * mgx * inv_n;
          ddy = -2.0 * a * gy + b * mgy * inv_n;
          const double bn = b * inv_n;
          dm0 = (a * vx * vx - bn * gx * vx) * inv_r0sq;
          dm1 = (a * 2 * vx * vy - bn * (gx * vy + gy * vx)) * inv_r0sq;
          dm2 = (a * vy * vy - bn * gy * vy) * inv_r0sq;
        }
      }
    } else {
      const double n = std::sqrt(vx * vx + vy * vy);
      d = n - radius;
      if (n > 0 && jac) {
        const double inv = 1.0 / n;
        ddx = -vx * inv;
        ddy = -vy * inv;
      }
    }
    const double ux = (px - ox) * inv_gs, uy = (py - oy) * inv_gs;
    const double G = 1.0 + g1 * ux + g2 * uy;
    const double z = d * inv_s;
    double E, pdf;
    FastEdge(z, E, pdf);
    double L, dmu_dd, ds;
    double Eo = 0;
    if (ring) {
      const double zo = (d - w) * inv_s;
      double pdfo;
      FastEdge(zo, Eo, pdfo);
      L = bg + (R - bg) * Eo + (ho - R) * E;
      if (jac) {
        dmu_dd = -G * ((R - bg) * pdfo + (ho - R) * pdf) * inv_s;
        ds = G * ((R - bg) * pdfo * zo + (ho - R) * pdf * z) * inv_s;
        jac[k + 5] = G * (Eo - E);
        jac[k + 6] = G * (R - bg) * pdfo * inv_s;
      }
    } else {
      L = bg + (ho - bg) * E;
      if (jac) {
        dmu_dd = -G * (ho - bg) * pdf * inv_s;
        ds = -dmu_dd * z;
      }
    }
    if (jac) {
      jac[0] = dmu_dd * ddx;
      jac[1] = dmu_dd * ddy;
      if (ellipse) {
        // M12 appears twice in the symmetric matrix; dm1 already counts both.
        jac[2] = dmu_dd * dm0;
        jac[3] = dmu_dd * dm1;
        jac[4] = dmu_dd * dm2;
      } else {
        jac[2] = -dmu_dd;
      }
      jac[k] = ds;
      jac[k + 1] = G * (ring ? 1.0 - Eo : 1.0 - E);
      jac[k + 2] = G * E;
      jac[k + 3] = ux * L;
      jac[k + 4] = uy * L;
    }
    return G * L;
  }
};

}  // namespace

double EdgeModelParams::EvaluateRaw(const Eigen::Vector2d& p, double* jac) const {
  return Evaluator(*this)(p.x(), p.y(), jac);
}

namespace {

struct BandPixels {
  std::vector<Eigen::Vector2d> p;
  std::vector<double> grey;
  bool clipped = false;
  int saturated = 0;  // pixels at 0 or 255
};

// Pixels whose signed distance to the model's (hole) edge is in [-band, band + outside].
BandPixels SelectBand(const cv::Mat& grey, const EdgeModel& m, double band, double outside,
                      const cv::Rect& bounds, const cv::Mat& exclude, int stride) {
  BandPixels out;
  double a, b, ang;
  if (!m.Axes(a, b, ang)) return out;
  const double reach = a + band + outside + 1;
  const int x0 = static_cast<int>(std::floor(m.centre_px.x() - reach)),
            x1 = static_cast<int>(std::ceil(m.centre_px.x() + reach));
  const int y0 = static_cast<int>(std::floor(m.centre_px.y() - reach)),
            y1 = static_cast<int>(std::ceil(m.centre_px.y() + reach));
  // Inner limit: pixels deeper than the band inside the hole are skipped cheaply.
  const double inner = b - band, outer = a + band + outside;
  const double cx = m.centre_px.x(), cy = m.centre_px.y();
  const double m11 = m.shape(0, 0), m12 = m.shape(0, 1), m21 = m.shape(1, 0), m22 = m.shape(1, 1);
  const int est = static_cast<int>(2 * std::numbers::pi * (a + outside) * (2 * band + outside) /
                                   (stride * stride));
  out.p.reserve(std::max(16, est + est / 4));
  out.grey.reserve(out.p.capacity());
  for (int y = y0; y <= y1; ++y) {
    if (stride > 1 && y % stride) continue;
    const double vy = y - cy, vy2 = vy * vy;
    // Rows of the annulus only: x range of the outer circle, minus the inner circle's.
    if (vy2 > outer * outer) continue;
    const double hw = std::sqrt(outer * outer - vy2);
    const int xa = std::max(x0, static_cast<int>(std::floor(cx - hw))),
              xb = std::min(x1, static_cast<int>(std::ceil(cx + hw)));
    const bool skip_inner = inner > 0 && vy2 < inner * inner;
    const uint8_t* row = y >= 0 && y < grey.rows ? grey.ptr<uint8_t>(y) : nullptr;
    const uint8_t* ex = !exclude.empty() && row ? exclude.ptr<uint8_t>(y) : nullptr;
    for (int x = xa; x <= xb; ++x) {
      if (stride > 1 && x % stride) continue;
      const double vx = x - cx, r2 = vx * vx + vy2;
      if ((skip_inner && r2 < inner * inner) || r2 > outer * outer) continue;
      // Distance(p), inlined.
      const double gx = m11 * vx + m12 * vy, gy = m21 * vx + m22 * vy;
      const double q = vx * gx + vy * gy, n = std::sqrt(gx * gx + gy * gy);
      const double d = q > 0 && n > 0 ? (q - std::sqrt(q)) / n : 0.0;
      if (!(d >= -band && d <= band + outside)) continue;
      if (!bounds.contains(cv::Point(x, y))) {
        out.clipped = true;
        continue;
      }
      if (ex && ex[x]) continue;
      const uint8_t g = row[x];
      out.p.emplace_back(x, y);
      out.grey.push_back(g);
      out.saturated += g == 0 || g == 255;
    }
  }
  return out;
}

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
      Normal next = Accumulate(trial, band, clip_model, prior);
      if (next.total() < cur.total()) {
        const double rel = (cur.total() - next.total()) / std::max(cur.total(), 1e-300);
        prm = trial;
        cur = next;
        lambda = std::max(lambda * 0.3, 1e-9);
        // Near the solution Gauss-Newton converges quadratically: after an accepted centre step
        // under 5e-3 px the remaining error is ~1e-5 px, far below any centre uncertainty.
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
        const double Ei = Phi(-(d - off) / s0), Eo = Phi(-(d - off - w) / s0);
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
