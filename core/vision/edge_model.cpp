// The edge model (docs/VISION.md, "Refinement"): geometry, grey level, parametrisation and the
// band of pixels around an edge.
#include "core/vision/edge_model_fit.h"
#include "core/vision/edge_model_internal.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace drillcal {

using edge_internal::Phi;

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
  if (exact_distance) {
    const edge_internal::EllipseFrame<double> f(shape(0, 0), shape(0, 1), shape(1, 1));
    double d, nx, ny, ex, ey, ime;
    edge_internal::EllipseFoot(f, v.x(), v.y(), d, nx, ny, ex, ey, ime);
    return d;
  }
  const Eigen::Vector2d g = shape * v;
  const double q = v.dot(g), n = g.norm();
  if (!(q > 0) || !(n > 0)) return 0;
  return (q - std::sqrt(q)) / n;
}

double EdgeModel::Grey(const Eigen::Vector2d& p) const {
  const double G = 1.0 + gain_slope.dot(p - gain_origin) / gain_scale;
  const double d = Distance(p);
  auto edge = [&](double dist) {
    if (!box_profile) return Phi(-dist / edge_sigma_px);
    const Eigen::Vector2d g = shape * (p - centre_px);
    const double n = g.norm();
    const double nx = n > 0 ? g.x() / n : 1.0, ny = n > 0 ? g.y() / n : 0.0;
    const double s = edge_sigma_px;
    const double o =
        std::sqrt(std::max(s * s - edge_internal::kPixelVariance,
                           edge_internal::kMinOpticsSigma * edge_internal::kMinOpticsSigma));
    double E, Ed, Es, Enx, Eny;
    edge_internal::BoxEdge(dist, s, o, 1.0 / o, nx, ny, E, Ed, Es, Enx, Eny);
    return E;
  };
  if (ring) {
    return G * (background + (ring_grey - background) * edge(d - ring_width_px) +
                (hole - ring_grey) * edge(d));
  }
  return G * (background + (hole - background) * edge(d));
}

EdgeModelParams EdgeModelParams::FromModel(const EdgeModel& m, bool ellipse, double r0) {
  EdgeModelParams p;
  p.ellipse = ellipse;
  p.ring = m.ring;
  p.box_profile = m.box_profile;
  p.exact_distance = ellipse && m.exact_distance;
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
  m.box_profile = box_profile;
  m.exact_distance = ellipse && exact_distance;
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

double EdgeModelParams::EvaluateRaw(const Eigen::Vector2d& p, double* jac) const {
  return edge_internal::Evaluator(*this)(p.x(), p.y(), jac);
}

namespace edge_internal {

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

FlatPixels SelectFlat(const cv::Mat& grey, const EdgeModel& m, double band, double outside,
                      double extra, const cv::Rect& bounds, const cv::Mat& exclude) {
  FlatPixels out;
  double a, b, ang;
  if (!m.Axes(a, b, ang) || !(extra > 0)) return out;
  const double lo = band + extra, hi = band + outside + extra;
  const double reach = a + hi + 1;
  const double cx = m.centre_px.x(), cy = m.centre_px.y();
  const cv::Rect r = bounds & cv::Rect(0, 0, grey.cols, grey.rows);
  const int x0 = std::max(r.x, static_cast<int>(std::floor(cx - reach))),
            x1 = std::min(r.x + r.width - 1, static_cast<int>(std::ceil(cx + reach)));
  const int y0 = std::max(r.y, static_cast<int>(std::floor(cy - reach))),
            y1 = std::min(r.y + r.height - 1, static_cast<int>(std::ceil(cy + reach)));
  const double inner = b - lo, outer = a + hi;
  const double m11 = m.shape(0, 0), m12 = m.shape(0, 1), m21 = m.shape(1, 0), m22 = m.shape(1, 1);
  const double ox = m.gain_origin.x(), oy = m.gain_origin.y(), igs = 1.0 / m.gain_scale;
  // Sums in local variables (q = (1, ux, uy)), moved into the matrices at the end.
  double s[2][10] = {};  // n, ux, uy, ux^2, ux uy, uy^2, g, g ux, g uy, g^2
  for (int y = y0; y <= y1; ++y) {
    const double vy = y - cy, vy2 = vy * vy;
    if (vy2 > outer * outer) continue;
    const double hw = std::sqrt(outer * outer - vy2);
    const int xa = std::max(x0, static_cast<int>(std::floor(cx - hw))),
              xb = std::min(x1, static_cast<int>(std::ceil(cx + hw)));
    const bool skip_inner = inner > 0 && vy2 < inner * inner;
    const uint8_t* row = grey.ptr<uint8_t>(y);
    const uint8_t* ex = exclude.empty() ? nullptr : exclude.ptr<uint8_t>(y);
    const double uy = (y - oy) * igs;
    for (int x = xa; x <= xb; ++x) {
      const double vx = x - cx, r2 = vx * vx + vy2;
      if (skip_inner && r2 < inner * inner) continue;
      if (ex && ex[x]) continue;
      const double gx = m11 * vx + m12 * vy, gy = m21 * vx + m22 * vy;
      const double q = vx * gx + vy * gy, n = std::sqrt(gx * gx + gy * gy);
      const double d = q > 0 && n > 0 ? (q - std::sqrt(q)) / n : 0.0;
      int w;
      if (d >= -lo && d < -band) {
        w = 0;
      } else if (d > band + outside && d <= hi) {
        w = 1;
      } else {
        continue;
      }
      const double ux = (x - ox) * igs, g = row[x];
      double* t = s[w];
      t[0] += 1;
      t[1] += ux;
      t[2] += uy;
      t[3] += ux * ux;
      t[4] += ux * uy;
      t[5] += uy * uy;
      t[6] += g;
      t[7] += g * ux;
      t[8] += g * uy;
      t[9] += g * g;
    }
  }
  for (int w = 0; w < 2; ++w) {
    FlatMoments& f = w == 0 ? out.inner : out.outer;
    const double* t = s[w];
    f.n = static_cast<int>(t[0]);
    f.Q << t[0], t[1], t[2], t[1], t[3], t[4], t[2], t[4], t[5];
    f.Gm << t[6], t[7], t[8];
    f.gg = t[9];
  }
  return out;
}

}  // namespace edge_internal
}  // namespace drillcal
