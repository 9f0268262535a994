#pragma once

// Internal to the edge-model fit (edge_model.cpp, edge_model_fit.cpp, edge_ring_fit.cpp): the
// edge profile table, the per-step constants of the model and the selection of band pixels.

#include "core/vision/edge_model_fit.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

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

}  // namespace drillcal::edge_internal
