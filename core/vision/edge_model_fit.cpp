#include "core/vision/edge_model_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace drillcal {
namespace {

double Phi(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }
double SmallPhi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * std::numbers::pi); }

// Signed first-order distance and its derivatives with respect to c and the shape entries.
struct DistanceTerms {
  double d = 0;
  Eigen::Vector2d dd_dc = Eigen::Vector2d::Zero();
  Eigen::Vector3d dd_dm = Eigen::Vector3d::Zero();  // d/d(M11, M12, M22)
  bool ok = false;
};

DistanceTerms EllipseDistance(const Eigen::Vector2d& v, const Eigen::Matrix2d& M) {
  DistanceTerms t;
  const Eigen::Vector2d g = M * v;
  const double q = v.dot(g), n = g.norm();
  if (!(q > 0) || !(n > 0)) return t;
  const double rho = std::sqrt(q);
  t.d = (q - rho) / n;
  const double a = (1.0 - 0.5 / rho) / n;  // coefficient of dq
  const double b = (q - rho) / (n * n);    // coefficient of dn
  // dq/dc = -2g, dn/dc = -M g / n
  t.dd_dc = a * (-2.0 * g) - b * (-(M * g) / n);
  // dq/dM11 = vx^2, dq/dM12 = 2 vx vy, dq/dM22 = vy^2; dn = g . dg / n
  const double vx = v.x(), vy = v.y();
  t.dd_dm(0) = a * vx * vx - b * (g.x() * vx) / n;
  t.dd_dm(1) = a * 2 * vx * vy - b * (g.x() * vy + g.y() * vx) / n;
  t.dd_dm(2) = a * vy * vy - b * (g.y() * vy) / n;
  t.ok = true;
  return t;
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
  m.shape = R * Eigen::Vector2d(1.0 / (a_px * a_px), 1.0 / (b_px * b_px)).asDiagonal() * R.transpose();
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

double EdgeModel::Distance(const Eigen::Vector2d& p) const { return EllipseDistance(p - centre_px, shape).d; }

double EdgeModel::Grey(const Eigen::Vector2d& p) const {
  const double G = 1.0 + gain_slope.dot(p - gain_origin) / gain_scale;
  return G * (background + (hole - background) * Phi(-Distance(p) / edge_sigma_px));
}

Status EdgeFitOptions::Validate() const {
  if (max_iterations < 1 || max_iterations > 1000 || passes < 1 || passes > 10) {
    return MakeError(ErrorCode::kInvalidArgument, "edge fit: iterations must be 1..1000 and passes 1..10");
  }
  if (!(std::isfinite(band_sigmas) && band_sigmas > 0.5 && std::isfinite(band_margin_px) && band_margin_px >= 0 &&
        std::isfinite(initial_error_px) && initial_error_px >= 0)) {
    return MakeError(ErrorCode::kInvalidArgument, "edge fit: band sizes must be finite and positive");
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
    p.theta << m.centre_px.x(), m.centre_px.y(), S(0, 0), S(0, 1), S(1, 1), m.edge_sigma_px, m.background, m.hole,
        m.gain_slope.x(), m.gain_slope.y();
  } else {
    p.theta.resize(8);
    const double r = 1.0 / std::sqrt(0.5 * (m.shape(0, 0) + m.shape(1, 1)));
    p.theta << m.centre_px.x(), m.centre_px.y(), r, m.edge_sigma_px, m.background, m.hole, m.gain_slope.x(),
        m.gain_slope.y();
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

double EdgeModelParams::Evaluate(const Eigen::Vector2d& p, Eigen::VectorXd* jac) const {
  const Eigen::Vector2d c = theta.head<2>();
  const Eigen::Vector2d v = p - c;
  const int k = ellipse ? 5 : 3;
  double d;
  Eigen::Vector2d dd_dc;
  Eigen::Vector3d dd_dm = Eigen::Vector3d::Zero();
  double dd_dr = 0;
  if (ellipse) {
    Eigen::Matrix2d M;
    M << theta(2), theta(3), theta(3), theta(4);
    M /= r0 * r0;
    const DistanceTerms t = EllipseDistance(v, M);
    d = t.d;
    dd_dc = t.dd_dc;
    dd_dm = t.dd_dm / (r0 * r0);
  } else {
    const double n = v.norm();
    d = n - theta(2);
    dd_dc = n > 0 ? Eigen::Vector2d(-v / n) : Eigen::Vector2d::Zero();
    dd_dr = -1.0;
  }
  const double s = theta(k), bg = theta(k + 1), ho = theta(k + 2);
  const Eigen::Vector2d u = (p - gain_origin) / gain_scale;
  const double G = 1.0 + theta(k + 3) * u.x() + theta(k + 4) * u.y();
  const double z = d / s, E = Phi(-z);
  const double L = bg + (ho - bg) * E;
  if (jac) {
    jac->resize(theta.size());
    const double dmu_dd = G * (ho - bg) * (-SmallPhi(z) / s);
    jac->segment<2>(0) = dmu_dd * dd_dc;
    if (ellipse) {
      // M12 appears twice in the symmetric matrix; dd_dm(1) already counts both.
      (*jac)(2) = dmu_dd * dd_dm(0);
      (*jac)(3) = dmu_dd * dd_dm(1);
      (*jac)(4) = dmu_dd * dd_dm(2);
    } else {
      (*jac)(2) = dmu_dd * dd_dr;
    }
    (*jac)(k) = G * (ho - bg) * SmallPhi(z) * z / s;
    (*jac)(k + 1) = G * (1.0 - E);
    (*jac)(k + 2) = G * E;
    (*jac)(k + 3) = u.x() * L;
    (*jac)(k + 4) = u.y() * L;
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
                      const cv::Mat& exclude) {
  BandPixels out;
  double a, b, ang;
  if (!m.Axes(a, b, ang)) return out;
  const double reach = a + band + 1;
  const int x0 = static_cast<int>(std::floor(m.centre_px.x() - reach)), x1 = static_cast<int>(std::ceil(m.centre_px.x() + reach));
  const int y0 = static_cast<int>(std::floor(m.centre_px.y() - reach)), y1 = static_cast<int>(std::ceil(m.centre_px.y() + reach));
  // Inner limit: pixels deeper than the band inside the hole are skipped cheaply.
  const double inner = b - band;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector2d p(x, y);
      if (inner > 0 && (p - m.centre_px).squaredNorm() < inner * inner) continue;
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

double Cost(const EdgeModelParams& prm, const BandPixels& band) {
  double ssr = 0;
  for (size_t i = 0; i < band.p.size(); ++i) {
    const double r = prm.Evaluate(band.p[i], nullptr) - band.grey[i];
    ssr += r * r;
  }
  return ssr;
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

Result<EdgeFitSummary> FitEdgeModel(const cv::Mat& grey, const EdgeModel& initial, const cv::Rect& bounds,
                                    const cv::Mat& exclude, const EdgeFitOptions& options) {
  if (Status st = options.Validate(); !st) return st.error();
  if (grey.empty() || grey.type() != CV_8UC1) {
    return MakeError(ErrorCode::kInvalidArgument, "edge fit: the image must be a non-empty 8-bit grey image");
  }
  if (!exclude.empty() && (exclude.size() != grey.size() || exclude.type() != CV_8UC1)) {
    return MakeError(ErrorCode::kInvalidArgument, "edge fit: the exclusion mask must match the image");
  }
  double a0, b0, ang0;
  if (!initial.Axes(a0, b0, ang0)) return MakeError(ErrorCode::kInvalidArgument, "edge fit: initial shape is not an ellipse");
  const cv::Rect clip = bounds & cv::Rect(0, 0, grey.cols, grey.rows);
  EdgeModelParams prm = EdgeModelParams::FromModel(initial, options.ellipse, std::sqrt(a0 * b0));
  const int P = static_cast<int>(prm.theta.size());
  EdgeFitSummary sum;
  BandPixels band;
  Eigen::MatrixXd JtJ(P, P);
  Eigen::VectorXd Jtr(P), jac(P);
  for (int pass = 0; pass < options.passes; ++pass) {
    const EdgeModel cur = prm.ToModel();
    const double width = options.band_sigmas * cur.edge_sigma_px + options.band_margin_px +
                         (pass == 0 ? options.initial_error_px : 0.0);
    band = SelectBand(grey, cur, width, clip, exclude);
    if (static_cast<int>(band.p.size()) < 4 * P) {
      return MakeError(ErrorCode::kNotFound, "edge fit: too few pixels along the edge");
    }
    double cost = Cost(prm, band), lambda = 1e-3;
    for (int it = 0; it < options.max_iterations; ++it) {
      ++sum.iterations;
      JtJ.setZero();
      Jtr.setZero();
      for (size_t i = 0; i < band.p.size(); ++i) {
        const double r = prm.Evaluate(band.p[i], &jac) - band.grey[i];
        JtJ.selfadjointView<Eigen::Lower>().rankUpdate(jac);
        Jtr += r * jac;
      }
      JtJ = JtJ.selfadjointView<Eigen::Lower>();
      bool improved = false;
      double rel_change = 0;
      for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
        Eigen::MatrixXd A = JtJ;
        for (int j = 0; j < P; ++j) A(j, j) += lambda * std::max(JtJ(j, j), 1e-12);
        const Eigen::VectorXd step = A.ldlt().solve(-Jtr);
        EdgeModelParams trial = prm;
        trial.theta += step;
        const double c = Plausible(trial) ? Cost(trial, band) : std::numeric_limits<double>::infinity();
        if (c < cost) {
          rel_change = (cost - c) / std::max(cost, 1e-300);
          prm = trial;
          cost = c;
          lambda = std::max(lambda * 0.3, 1e-9);
          improved = true;
          if (step.head<2>().norm() < 1e-7 && rel_change < 1e-12) break;
        } else {
          lambda *= 10;
        }
      }
      if (!improved || rel_change < 1e-12) break;
    }
  }
  // Final statistics on the final band.
  JtJ.setZero();
  double ssr = 0, mean = 0, sst = 0;
  for (size_t i = 0; i < band.p.size(); ++i) {
    const double r = prm.Evaluate(band.p[i], &jac) - band.grey[i];
    JtJ.selfadjointView<Eigen::Lower>().rankUpdate(jac);
    ssr += r * r;
    mean += band.grey[i];
  }
  JtJ = JtJ.selfadjointView<Eigen::Lower>();
  mean /= band.p.size();
  for (double g : band.grey) sst += (g - mean) * (g - mean);
  const int N = static_cast<int>(band.p.size());
  Eigen::LDLT<Eigen::MatrixXd> ldlt(JtJ);
  if (ldlt.info() != Eigen::Success || !Plausible(prm)) {
    return MakeError(ErrorCode::kNotFound, "edge fit: the fit is degenerate");
  }
  const Eigen::MatrixXd cov = ldlt.solve(Eigen::MatrixXd::Identity(P, P)) * (ssr / std::max(1, N - P));
  sum.model = prm.ToModel();
  sum.centre_covariance_px2 = cov.topLeftCorner<2, 2>();
  if (!sum.centre_covariance_px2.allFinite() || sum.centre_covariance_px2(0, 0) < 0 || sum.centre_covariance_px2(1, 1) < 0) {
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
