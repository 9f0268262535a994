#include "core/vision/edge_model_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace drillcal {
namespace {

double Phi(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

// Phi(-z) and phi(z) from one exp: erfc by Abramowitz & Stegun 7.1.26 (|error| < 1.5e-7, odd
// symmetry Phi(-z) = 1 - Phi(z) kept exactly).
inline void FastEdge(double z, double& upper_tail, double& pdf) {
  const double e = std::exp(-0.5 * z * z);
  pdf = e * 0.3989422804014327;
  const double x = std::abs(z) * 0.7071067811865476;
  const double t = 1.0 / (1.0 + 0.3275911 * x);
  const double half_erfc =
      0.5 * t *
      (0.254829592 +
       t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429)))) *
      e;
  upper_tail = z >= 0 ? half_erfc : 1.0 - half_erfc;  // Phi(-z)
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
  return G * (background + (hole - background) * Phi(-Distance(p) / edge_sigma_px));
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
  p.r0 = r0;
  p.gain_origin = m.gain_origin;
  p.gain_scale = m.gain_scale;
  if (ellipse) {
    p.theta.resize(10);
    const Eigen::Matrix2d S = m.shape * r0 * r0;
    p.theta << m.centre_px.x(), m.centre_px.y(), S(0, 0), S(0, 1), S(1, 1), m.edge_sigma_px,
        m.background, m.hole, m.gain_slope.x(), m.gain_slope.y();
  } else {
    p.theta.resize(8);
    const double r = 1.0 / std::sqrt(0.5 * (m.shape(0, 0) + m.shape(1, 1)));
    p.theta << m.centre_px.x(), m.centre_px.y(), r, m.edge_sigma_px, m.background, m.hole,
        m.gain_slope.x(), m.gain_slope.y();
  }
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
  return m;
}

double EdgeModelParams::Evaluate(const Eigen::Vector2d& p, Eigen::VectorXd* jacobian) const {
  double jac[10];
  const double mu = EvaluateRaw(p, jacobian ? jac : nullptr);
  if (jacobian) jacobian->resize(theta.size());
  if (jacobian) {
    for (int k = 0; k < theta.size(); ++k) (*jacobian)(k) = jac[k];
  }
  return mu;
}

double EdgeModelParams::EvaluateRaw(const Eigen::Vector2d& p, double* jac) const {
  const double* th = theta.data();
  const double vx = p.x() - th[0], vy = p.y() - th[1];
  const int k = ellipse ? 5 : 3;
  double d, ddx = 0, ddy = 0, dm0 = 0, dm1 = 0, dm2 = 0;
  if (ellipse) {
    // Scalar form of EllipseDistance (hot loop).
    const double inv = 1.0 / (r0 * r0);
    const double m11 = th[2] * inv, m12 = th[3] * inv, m22 = th[4] * inv;
    const double gx = m11 * vx + m12 * vy, gy = m12 * vx + m22 * vy;
    const double q = vx * gx + vy * gy, n = std::sqrt(gx * gx + gy * gy);
    if (!(q > 0) || !(n > 0)) {
      d = 0;
    } else {
      const double rho = std::sqrt(q), inv_n = 1.0 / n;
      d = (q - rho) * inv_n;
      if (jac) {
        const double a = (1.0 - 0.5 / rho) * inv_n, b = d * inv_n;  // b = (q - rho) / n^2
        const double mgx = m11 * gx + m12 * gy, mgy = m12 * gx + m22 * gy;
        ddx = -2.0 * a * gx + b * mgx * inv_n;
        ddy = -2.0 * a * gy + b * mgy * inv_n;
        const double bn = b * inv_n;
        dm0 = (a * vx * vx - bn * gx * vx) * inv;
        dm1 = (a * 2 * vx * vy - bn * (gx * vy + gy * vx)) * inv;
        dm2 = (a * vy * vy - bn * gy * vy) * inv;
      }
    }
  } else {
    const double n = std::sqrt(vx * vx + vy * vy);
    d = n - th[2];
    if (n > 0) {
      ddx = -vx / n;
      ddy = -vy / n;
    }
  }
  const double s = th[k], bg = th[k + 1], ho = th[k + 2];
  const double ux = (p.x() - gain_origin.x()) / gain_scale,
               uy = (p.y() - gain_origin.y()) / gain_scale;
  const double G = 1.0 + th[k + 3] * ux + th[k + 4] * uy;
  const double inv_s = 1.0 / s, z = d * inv_s;
  double E, pdf;
  FastEdge(z, E, pdf);
  const double L = bg + (ho - bg) * E;
  if (jac) {
    const double dmu_dd = -G * (ho - bg) * pdf * inv_s;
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
    jac[k] = -dmu_dd * z;
    jac[k + 1] = G * (1.0 - E);
    jac[k + 2] = G * E;
    jac[k + 3] = ux * L;
    jac[k + 4] = uy * L;
  }
  return G * L;
}

namespace {

struct BandPixels {
  std::vector<Eigen::Vector2d> p;
  std::vector<double> grey;
  bool clipped = false;
};

BandPixels SelectBand(const cv::Mat& grey, const EdgeModel& m, double band, const cv::Rect& bounds,
                      const cv::Mat& exclude, int stride) {
  BandPixels out;
  double a, b, ang;
  if (!m.Axes(a, b, ang)) return out;
  const double reach = a + band + 1;
  const int x0 = static_cast<int>(std::floor(m.centre_px.x() - reach)),
            x1 = static_cast<int>(std::ceil(m.centre_px.x() + reach));
  const int y0 = static_cast<int>(std::floor(m.centre_px.y() - reach)),
            y1 = static_cast<int>(std::ceil(m.centre_px.y() + reach));
  // Inner limit: pixels deeper than the band inside the hole are skipped cheaply.
  const double inner = b - band, outer = a + band;
  for (int y = y0; y <= y1; ++y) {
    if (stride > 1 && y % stride) continue;
    for (int x = x0; x <= x1; ++x) {
      if (stride > 1 && x % stride) continue;
      const Eigen::Vector2d p(x, y);
      const double r2 = (p - m.centre_px).squaredNorm();
      if ((inner > 0 && r2 < inner * inner) || r2 > outer * outer) continue;
      const double d = m.Distance(p);
      if (!(std::abs(d) <= band)) continue;
      if (!bounds.contains(cv::Point(x, y))) {
        out.clipped = true;
        continue;
      }
      if (!exclude.empty() && exclude.at<uint8_t>(y, x)) continue;
      out.p.push_back(p);
      out.grey.push_back(grey.at<uint8_t>(y, x));
    }
  }
  return out;
}

using Mat10 = Eigen::Matrix<double, 10, 10>;
using Vec10 = Eigen::Matrix<double, 10, 1>;

// Sum of squared residuals, J^T J and J^T r over the band (first P entries used).
struct Normal {
  double ssr = 0;
  Mat10 JtJ = Mat10::Zero();
  Vec10 Jtr = Vec10::Zero();
};

Normal Accumulate(const EdgeModelParams& prm, const BandPixels& band) {
  Normal nrm;
  const int P = static_cast<int>(prm.theta.size());
  double j[10] = {0};
  double* A = nrm.JtJ.data();  // column-major: A[c * 10 + r]; lower triangle filled, mirrored below
  for (size_t i = 0; i < band.p.size(); ++i) {
    const double r = prm.EvaluateRaw(band.p[i], j) - band.grey[i];
    nrm.ssr += r * r;
    for (int c = 0; c < P; ++c) {
      const double jc = j[c];
      nrm.Jtr(c) += r * jc;
      for (int rr = c; rr < P; ++rr) A[c * 10 + rr] += j[rr] * jc;
    }
  }
  for (int c = 0; c < P; ++c) {
    for (int rr = c + 1; rr < P; ++rr) A[rr * 10 + c] = A[c * 10 + rr];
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
  for (int pass = 0; pass < options.passes; ++pass) {
    const EdgeModel m = prm.ToModel();
    const double width = options.band_sigmas * m.edge_sigma_px + options.band_margin_px +
                         (pass == 0 ? options.initial_error_px : 0.0);
    // Early passes only bring the model close: every other pixel in x and y is enough when the
    // band is large; the last pass uses every pixel.
    const bool last = pass + 1 == options.passes;
    band = SelectBand(grey, m, width, clip, exclude, last ? 1 : 2);
    if (!last && static_cast<int>(band.p.size()) < 40 * P)
      band = SelectBand(grey, m, width, clip, exclude, 1);
    if (static_cast<int>(band.p.size()) < 4 * P) {
      return MakeError(ErrorCode::kNotFound, "edge fit: too few pixels along the edge");
    }
    // Levenberg-Marquardt; each iteration evaluates residuals and Jacobian once, at the trial
    // point.
    cur = Accumulate(prm, band);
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
      Normal next = Accumulate(trial, band);
      if (next.ssr < cur.ssr) {
        const double rel = (cur.ssr - next.ssr) / std::max(cur.ssr, 1e-300);
        prm = trial;
        cur = next;
        lambda = std::max(lambda * 0.3, 1e-9);
        if (step.head<2>().norm() < (last ? 1e-4 : 1e-2) && rel < (last ? 1e-6 : 1e-4)) break;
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
  const int N = static_cast<int>(band.p.size());
  const Eigen::MatrixXd JtJ = cur.JtJ.topLeftCorner(P, P);
  Eigen::LDLT<Eigen::MatrixXd> ldlt(JtJ);
  if (ldlt.info() != Eigen::Success || !Plausible(prm)) {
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
  return sum;
}

}  // namespace drillcal
