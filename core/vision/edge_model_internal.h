#pragma once

// Internal to the edge-model fit (edge_model.cpp, edge_model_fit.cpp, edge_ring_fit.cpp): the
// edge profile table, the per-step constants of the model and the selection of band pixels.

#include "core/vision/edge_model_fit.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace drillcal::edge_internal {

inline double Phi(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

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
inline const EdgeTable kEdgeTable;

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

// Below this total edge sigma s (optics blur about 0.75 px) the fit uses the exact pixel-box
// profile (EdgeModel::box_profile); above it the Gaussian approximation is within 1e-3 of it.
inline constexpr double kBoxProfileBelow = 0.8;
inline constexpr double kPixelVariance = 1.0 / 12.0;
// Smallest optics sigma of the box profile, px (s^2 >= 1/12 + this^2).
inline constexpr double kMinOpticsSigma = 0.02;
// Below this axis ratio b / a the fit uses the exact distance to the ellipse. Above it the
// first-order distance is as good where the profile varies (at 0.95, i.e. for every ellipse of
// the benchmark, the exact one changed RMS/CRB by < 1e-4 on the anamorphic (b/a 0.5) and tilted
// sets and made them much slower: docs/VISION.md, "Issue 14 item 3").
inline constexpr double kExactDistanceBelow = 0.45;

// The pixel-box edge profile: E = mean over the unit pixel square of Phi(-(d + n . u) / g), the
// hole fraction of a pixel whose centre is at signed distance d from a straight edge of unit
// normal n, blurred by a Gaussian of sigma g. The projection n . u of the square is a trapezoid
// (the convolution of boxes of widths |nx| and |ny|), so E is a second divided difference of
// F2(x) = g^2 H(-x / g), H(t) = ((t^2 + 1) / 2) Phi(t) + (t / 2) phi(t) (F2'' = Phi(-x / g)).
// Outputs dE/dd, dE/ds (s the total sigma, g^2 = s^2 - 1/12) and dE/dnx, dE/dny.
inline void BoxEdge(double d, double s, double g, double inv_g, double nx, double ny, double& E,
                    double& Ed, double& Es, double& Enx, double& Eny) {
  const double w1 = std::abs(nx), w2 = std::abs(ny);
  if (std::min(w1, w2) < 5e-3) {
    // One box (the other width's effect is O(w^2 / 24) of the second derivative, < 1e-5).
    const bool xbig = w1 >= w2;
    const double W = xbig ? w1 : w2, iw = 1.0 / W;
    double Pp, php, Pm, phm;
    FastEdge((d + 0.5 * W) * inv_g, Pp, php);
    FastEdge((d - 0.5 * W) * inv_g, Pm, phm);
    const double F1p = (d + 0.5 * W) * Pp - g * php, F1m = (d - 0.5 * W) * Pm - g * phm;
    E = (F1p - F1m) * iw;
    Ed = (Pp - Pm) * iw;
    Es = -s * inv_g * (php - phm) * iw;
    const double EW = 0.5 * (Pp + Pm) * iw - E * iw;
    Enx = xbig ? (nx >= 0 ? EW : -EW) : 0.0;
    Eny = xbig ? 0.0 : (ny >= 0 ? EW : -EW);
    return;
  }
  const double hp = 0.5 * (w1 + w2), hm = 0.5 * (w1 - w2);
  const double x[4] = {d + hp, d + hm, d - hm, d - hp};
  double F2[4], F2d[4], P[4];
  for (int j = 0; j < 4; ++j) {
    double ph;
    FastEdge(x[j] * inv_g, P[j], ph);
    const double z = x[j] * inv_g;
    F2[j] = g * g * (0.5 * (z * z + 1.0) * P[j] - 0.5 * z * ph);
    F2d[j] = x[j] * P[j] - g * ph;
  }
  const double iw = 1.0 / (w1 * w2);
  E = (F2[0] - F2[1] - F2[2] + F2[3]) * iw;
  Ed = (F2d[0] - F2d[1] - F2d[2] + F2d[3]) * iw;
  Es = s * (P[0] - P[1] - P[2] + P[3]) * iw;
  const double E1 = 0.5 * (F2d[0] - F2d[1] + F2d[2] - F2d[3]) * iw - E / w1;
  const double E2 = 0.5 * (F2d[0] + F2d[1] - F2d[2] - F2d[3]) * iw - E / w2;
  Enx = nx >= 0 ? E1 : -E1;
  Eny = ny >= 0 ? E2 : -E2;
}

// The Gaussian profile in the same form: E = Phi(-d / s).
inline void GaussEdge(double d, double inv_s, double& E, double& Ed, double& Es) {
  const double z = d * inv_s;
  double pdf;
  FastEdge(z, E, pdf);
  Ed = -pdf * inv_s;
  Es = pdf * z * inv_s;
}

// Principal frame of the ellipse v^T M v = 1 (semi-axis a along (ca, sa)).
template <class T>
struct EllipseFrame {
  T ca = 1, sa = 0, a = 1, b = 1;
  EllipseFrame() = default;
  EllipseFrame(double m11, double m12, double m22) {
    const double tr = 0.5 * (m11 + m22), df = 0.5 * (m11 - m22);
    const double rt = std::sqrt(df * df + m12 * m12);
    const double lmin = tr - rt, lmax = tr + rt;
    // The eigenvector of the largest eigenvalue is at 0.5 atan2(2 m12, m11 - m22); a is normal
    // to it.
    const double th = 0.5 * std::atan2(2.0 * m12, m11 - m22) + 0.5 * std::numbers::pi;
    ca = static_cast<T>(std::cos(th));
    sa = static_cast<T>(std::sin(th));
    a = static_cast<T>(lmin > 0 ? 1.0 / std::sqrt(lmin) : 1.0);
    b = static_cast<T>(lmax > 0 ? 1.0 / std::sqrt(lmax) : 1.0);
  }
};

// Exact signed distance of v (relative to the centre) to the ellipse: foot point e by Newton
// steps on the ellipse's parametric angle from the first-order foot (3 steps: < 1e-7 px up to a
// depth of 0.8 of the smallest radius of curvature b^2 / a, test "exact ellipse distance"). Outputs
// d, the unit outward normal n at the foot, the foot e (relative to the centre, image axes) and 1 /
// |M e|.
template <class T, int kSteps = 3>
inline void EllipseFoot(const EllipseFrame<T>& f, T vx, T vy, T& d, T& nx, T& ny, T& ex, T& ey,
                        T& inv_me) {
  const T x = f.ca * vx + f.sa * vy, y = -f.sa * vx + f.ca * vy;
  // Start: the first-order foot p - d1 n (n = grad q / |grad q|), moved radially onto the
  // ellipse (near the ends of a long axis the radial point alone is far from the foot).
  const T ia2 = T(1) / (f.a * f.a), ib2 = T(1) / (f.b * f.b);
  const T qx = x * ia2, qy = y * ib2, q = x * qx + y * qy, qn2 = qx * qx + qy * qy;
  const T iqn = qn2 > T(0) ? T(1) / std::sqrt(qn2) : T(0);
  const T d1 = (q - std::sqrt(q)) * iqn;
  const T x0 = x - d1 * qx * iqn, y0 = y - d1 * qy * iqn;
  T u = x0 / f.a, w = y0 / f.b;
  const T nr = std::sqrt(u * u + w * w);
  const bool ok = nr > T(0);
  const T inr = ok ? T(1) / nr : T(0);
  T c = ok ? u * inr : T(1), s = ok ? w * inr : T(0);
  for (int it = 0; it < kSteps; ++it) {
    const T px = f.a * c, py = f.b * s, tx = -f.a * s, ty = f.b * c;
    const T rx = x - px, ry = y - py;
    const T t2 = tx * tx + ty * ty;
    const T fv = rx * tx + ry * ty, fp = std::max(t2 + rx * px + ry * py, T(0.1) * t2);
    const T del = fv / fp;
    const T c2 = c - del * s, s2 = s + del * c;
    const T in = T(1) / std::sqrt(c2 * c2 + s2 * s2);
    c = c2 * in;
    s = s2 * in;
  }
  const T px = f.a * c, py = f.b * s;
  const T gx = f.b * c, gy = f.a * s;
  const T ig = T(1) / std::sqrt(gx * gx + gy * gy);
  const T npx = gx * ig, npy = gy * ig;
  d = (x - px) * npx + (y - py) * npy;
  nx = f.ca * npx - f.sa * npy;
  ny = f.sa * npx + f.ca * npy;
  ex = f.ca * px - f.sa * py;
  ey = f.sa * px + f.ca * py;
  inv_me = f.a * f.b * ig;
}

// Geometry of one pixel: signed distance d and its derivatives with respect to the centre (ddx,
// ddy) and the shape parameters A, B, C (dm0..dm2, ellipse; the radius's is -1), and the unit
// normal (nx, ny) = M v / |M v| with ign = 1 / |M v| for the pixel box's orientation.
template <class T>
struct PixelGeometry {
  T d, ddx, ddy, dm0, dm1, dm2, nx, ny, ign;
};

template <class T>
struct GeometryConsts {
  bool ellipse = true, exact = false;
  T m11 = 0, m12 = 0, m22 = 0, inv_r0sq = 1, radius = 0;
  EllipseFrame<T> frame;
};

template <class T>
[[gnu::always_inline]] inline void Geometry(const GeometryConsts<T>& k, T vx, T vy,
                                            PixelGeometry<T>& o) {
  if (!k.ellipse) {
    const T r2 = vx * vx + vy * vy;
    const T nn = std::sqrt(r2 > 0 ? r2 : T(1)), inv = r2 > 0 ? T(1) / nn : T(0);
    o.d = (r2 > 0 ? nn : T(0)) - k.radius;
    o.ddx = -vx * inv;
    o.ddy = -vy * inv;
    o.dm0 = o.dm1 = o.dm2 = 0;
    o.nx = r2 > 0 ? vx * inv : T(1);
    o.ny = vy * inv;
    o.ign = inv;
    return;
  }
  const T gx = k.m11 * vx + k.m12 * vy, gy = k.m12 * vx + k.m22 * vy;
  const T q = vx * gx + vy * gy, n2 = gx * gx + gy * gy;
  const bool ok = q > 0 && n2 > 0;
  const T qs = ok ? q : T(1), ns = ok ? n2 : T(1);
  const T rho = std::sqrt(qs), nn = std::sqrt(ns), x = T(1) / (rho * nn);
  const T inv_rho = x * nn, inv_n = x * rho;
  o.nx = ok ? gx * inv_n : T(1);
  o.ny = ok ? gy * inv_n : T(0);
  o.ign = ok ? inv_n : T(0);
  if (k.exact) {
    T d, nx, ny, ex, ey, ime;
    EllipseFoot(k.frame, vx, vy, d, nx, ny, ex, ey, ime);
    o.d = d;
    o.ddx = -nx;
    o.ddy = -ny;
    // d(d)/d(theta) = (dF / d theta) / |grad F| at the foot, F = e^T M e - 1, |grad F| = 2 |M e|.
    const T h = T(0.5) * ime * k.inv_r0sq;
    o.dm0 = h * ex * ex;
    o.dm1 = T(2) * h * ex * ey;
    o.dm2 = h * ey * ey;
    return;
  }
  const T dd = ok ? (qs - rho) * inv_n : T(0);
  const T a = ok ? (T(1) - T(0.5) * inv_rho) * inv_n : T(0), b = dd * inv_n;
  const T mgx = k.m11 * gx + k.m12 * gy, mgy = k.m12 * gx + k.m22 * gy;
  o.ddx = T(-2) * a * gx + b * mgx * inv_n;
  o.ddy = T(-2) * a * gy + b * mgy * inv_n;
  const T bn = b * inv_n;
  o.dm0 = (a * vx * vx - bn * gx * vx) * k.inv_r0sq;
  o.dm1 = (a * 2 * vx * vy - bn * (gx * vy + gy * vx)) * k.inv_r0sq;
  o.dm2 = (a * vy * vy - bn * gy * vy) * k.inv_r0sq;
  o.d = dd;
}

// EdgeModelParams::EvaluateRaw with every per-parameter constant computed once.
struct Evaluator {
  bool ellipse, ring, box;
  int k;
  double cx, cy, m11, m12, m22, inv_r0sq, radius, s, inv_s, g, inv_g, bg, ho, g1, g2, ox, oy,
      inv_gs, R, w;
  GeometryConsts<double> geo;
  explicit Evaluator(const EdgeModelParams& prm) {
    const double* th = prm.theta.data();
    ellipse = prm.ellipse;
    ring = prm.ring;
    box = prm.box_profile;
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
    g = std::sqrt(std::max(s * s - kPixelVariance, kMinOpticsSigma * kMinOpticsSigma));
    inv_g = 1.0 / g;
    bg = th[k + 1];
    ho = th[k + 2];
    g1 = th[k + 3];
    g2 = th[k + 4];
    ox = prm.gain_origin.x();
    oy = prm.gain_origin.y();
    inv_gs = 1.0 / prm.gain_scale;
    R = ring ? th[k + 5] : 0.0;
    w = ring ? th[k + 6] : 0.0;
    geo.ellipse = ellipse;
    geo.exact = ellipse && prm.exact_distance;
    geo.m11 = m11;
    geo.m12 = m12;
    geo.m22 = m22;
    geo.inv_r0sq = inv_r0sq;
    geo.radius = radius;
    if (geo.exact) geo.frame = EllipseFrame<double>(m11, m12, m22);
  }

  // The profile at distance d: E, dE/dd, dE/ds and the normal term Kt = dE/dn . t
  // (t = (-ny, nx), the direction n turns to).
  void Profile(double d, double nx, double ny, double& E, double& Ed, double& Es,
               double& Kt) const {
    if (box) {
      double Enx, Eny;
      BoxEdge(d, s, g, inv_g, nx, ny, E, Ed, Es, Enx, Eny);
      Kt = -Enx * ny + Eny * nx;
    } else {
      GaussEdge(d, inv_s, E, Ed, Es);
      Kt = 0;
    }
  }

  // t . d(M v)/d(theta_j) for the centre and shape parameters (the normal's turn per unit
  // parameter is this times ign).
  void NormalTurn(double vx, double vy, double nx, double ny, double* T) const {
    if (ellipse) {
      T[0] = ny * m11 - nx * m12;
      T[1] = ny * m12 - nx * m22;
      T[2] = -ny * vx * inv_r0sq;
      T[3] = (nx * vx - ny * vy) * inv_r0sq;
      T[4] = nx * vy * inv_r0sq;
    } else {
      T[0] = ny;
      T[1] = -nx;
      T[2] = 0;
    }
  }

  double operator()(double px, double py, double* jac) const {
    const double vx = px - cx, vy = py - cy;
    PixelGeometry<double> pg;
    Geometry(geo, vx, vy, pg);
    const double ux = (px - ox) * inv_gs, uy = (py - oy) * inv_gs;
    const double G = 1.0 + g1 * ux + g2 * uy;
    double E, Ed, Es, Kt;
    Profile(pg.d, pg.nx, pg.ny, E, Ed, Es, Kt);
    double L, dLd, dLs, dLK, Eo = 0;
    if (ring) {
      double Eod, Eos, Kto;
      Profile(pg.d - w, pg.nx, pg.ny, Eo, Eod, Eos, Kto);
      L = bg + (R - bg) * Eo + (ho - R) * E;
      dLd = (R - bg) * Eod + (ho - R) * Ed;
      dLs = (R - bg) * Eos + (ho - R) * Es;
      dLK = (R - bg) * Kto + (ho - R) * Kt;
      if (jac) {
        jac[k + 5] = G * (Eo - E);
        jac[k + 6] = -G * (R - bg) * Eod;
      }
    } else {
      L = bg + (ho - bg) * E;
      dLd = (ho - bg) * Ed;
      dLs = (ho - bg) * Es;
      dLK = (ho - bg) * Kt;
    }
    if (jac) {
      const double dmu_dd = G * dLd, cK = G * dLK * pg.ign;
      double T[5];
      NormalTurn(vx, vy, pg.nx, pg.ny, T);
      jac[0] = dmu_dd * pg.ddx + cK * T[0];
      jac[1] = dmu_dd * pg.ddy + cK * T[1];
      if (ellipse) {
        // M12 appears twice in the symmetric matrix; dm1 already counts both.
        jac[2] = dmu_dd * pg.dm0 + cK * T[2];
        jac[3] = dmu_dd * pg.dm1 + cK * T[3];
        jac[4] = dmu_dd * pg.dm2 + cK * T[4];
      } else {
        jac[2] = -dmu_dd;
      }
      jac[k] = G * dLs;
      jac[k + 1] = G * (ring ? 1.0 - Eo : 1.0 - E);
      jac[k + 2] = G * E;
      jac[k + 3] = ux * L;
      jac[k + 4] = uy * L;
    }
    return G * L;
  }
};

struct BandPixels {
  std::vector<Eigen::Vector2d> p;
  std::vector<double> grey;
  bool clipped = false;
  int saturated = 0;  // pixels at 0 or 255
};

// Pixels whose signed distance to the model's (hole) edge is in [-band, band + outside], every
// `stride`-th pixel in x and y; those outside `bounds` set `clipped`, those with exclude != 0 are
// left out.
BandPixels SelectBand(const cv::Mat& grey, const EdgeModel& m, double band, double outside,
                      const cv::Rect& bounds, const cv::Mat& exclude, int stride);

// Sums over flat pixels (beyond an edge band, where the profile is 0 or 1 and the model is
// G(p) times one level): q = (1, ux, uy) with u = (p - gain_origin) / gain_scale, Q = sum q q^T,
// Gm = sum grey q, gg = sum grey^2.
struct FlatMoments {
  int n = 0;
  Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Gm = Eigen::Vector3d::Zero();
  double gg = 0;
};
struct FlatPixels {
  FlatMoments inner, outer;  // inside the hole (level `hole`), outside the edge(s) (`background`)
};

// The flat pixels' share of the fit for their level l and the gain slopes (gx, gy): there the
// model is G l with G = c . q, c = (1, gx, gy), so the SSR, J^T J and J^T r (parameters l, gx,
// gy; residual model - grey) follow from the moments alone.
inline void FlatTerms(const FlatMoments& f, double l, double gx, double gy, double& ssr,
                      Eigen::Matrix3d& JtJ, Eigen::Vector3d& Jtr) {
  const Eigen::Vector3d c(1.0, gx, gy);
  const Eigen::Vector3d Qc = f.Q * c;
  const double cQc = c.dot(Qc), cG = c.dot(f.Gm);
  ssr = l * l * cQc - 2.0 * l * cG + f.gg;
  JtJ(0, 0) = cQc;
  JtJ(1, 0) = JtJ(0, 1) = l * Qc(1);
  JtJ(2, 0) = JtJ(0, 2) = l * Qc(2);
  JtJ(1, 1) = l * l * f.Q(1, 1);
  JtJ(2, 1) = JtJ(1, 2) = l * l * f.Q(2, 1);
  JtJ(2, 2) = l * l * f.Q(2, 2);
  Jtr << l * cQc - cG, l * l * Qc(1) - l * f.Gm(1), l * l * Qc(2) - l * f.Gm(2);
}

// Pixels whose signed distance d to the model's (hole) edge is in [-band - extra, -band) (inner)
// or (band + outside, band + outside + extra] (outer); those outside `bounds` or with exclude != 0
// are left out (not flagged: they are not needed).
FlatPixels SelectFlat(const cv::Mat& grey, const EdgeModel& m, double band, double outside,
                      double extra, const cv::Rect& bounds, const cv::Mat& exclude);

}  // namespace drillcal::edge_internal
