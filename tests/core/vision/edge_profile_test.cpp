// The exact pixel-box edge profile and the exact ellipse distance of the edge model
// (docs/VISION.md, "Refinement"), against independent numeric integration and a brute-force
// foot point.
#include "core/vision/edge_model_fit.h"
#include "core/vision/edge_model_internal.h"
#include "core/vision/render.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

namespace drillcal {
namespace {

using edge_internal::BoxEdge;
using edge_internal::EllipseFoot;
using edge_internal::EllipseFrame;

// Mean over the unit pixel square of Phi(-(d + n . u) / g): composite Gauss-Legendre (8 points)
// on a 64 x 64 grid of sub-squares, independent of the closed form.
double NumericBox(double d, double g, double nx, double ny) {
  static const double xg[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                               -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                               0.7966664774136267,  0.9602898564975363};
  static const double wg[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                               0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                               0.2223810344533745, 0.1012285362903763};
  constexpr int kSub = 64;
  const double h = 1.0 / kSub;
  double sum = 0;
  for (int i = 0; i < kSub; ++i) {
    for (int j = 0; j < kSub; ++j) {
      for (int a = 0; a < 8; ++a) {
        for (int b = 0; b < 8; ++b) {
          const double ux = -0.5 + (i + 0.5 + 0.5 * xg[a]) * h;
          const double uy = -0.5 + (j + 0.5 + 0.5 * xg[b]) * h;
          const double x = d + nx * ux + ny * uy;
          sum += 0.25 * wg[a] * wg[b] * 0.5 * std::erfc(x / (g * std::numbers::sqrt2));
        }
      }
    }
  }
  return sum * h * h;
}

}  // namespace

TEST_CASE("pixel-box edge profile matches numeric integration of box x Gaussian",
          "[edge_fit][issue14]") {
  for (double g : {0.05, 0.2, 0.45}) {
    const double s = std::sqrt(g * g + 1.0 / 12);
    for (double ang : {0.0, 0.1, 11.0, 27.0, 45.0, 63.0, 90.0, 137.0, 200.0, 271.0}) {
      const double nx = std::cos(ang * std::numbers::pi / 180),
                   ny = std::sin(ang * std::numbers::pi / 180);
      for (double d : {-1.3, -0.6, -0.21, 0.0, 0.17, 0.5, 0.9, 1.6}) {
        double E, Ed, Es, Enx, Eny;
        BoxEdge(d, s, g, 1.0 / g, nx, ny, E, Ed, Es, Enx, Eny);
        INFO("g " << g << " angle " << ang << " d " << d);
        CHECK(E == Approx(NumericBox(d, g, nx, ny)).margin(2e-6));
      }
    }
  }
  // The Gaussian approximation it replaces is off by up to several per cent of the contrast at a
  // 0.2 px blur (why the blur0.2 set missed its target): the exact profile is not that.
  const double g = 0.2, s = std::sqrt(g * g + 1.0 / 12);
  double worst = 0;
  for (double d = -1.0; d <= 1.0; d += 0.05) {
    const double gauss = 0.5 * std::erfc(d / (s * std::numbers::sqrt2));
    worst = std::max(worst, std::abs(gauss - NumericBox(d, g, 1.0, 0.0)));
  }
  CHECK(worst > 0.01);
}

TEST_CASE("pixel-box edge profile derivatives match finite differences", "[edge_fit][issue14]") {
  for (double g : {0.08, 0.3}) {
    for (double ang : {0.2, 19.0, 45.0, 74.0, 160.0, 250.0, 330.0}) {
      for (double d : {-0.8, -0.3, 0.05, 0.4, 1.1}) {
        const double th = ang * std::numbers::pi / 180;
        const double s = std::sqrt(g * g + 1.0 / 12);
        auto E_at = [&](double dd, double ss, double nx, double ny) {
          const double gg = std::sqrt(ss * ss - 1.0 / 12);
          double E, Ed, Es, Enx, Eny;
          BoxEdge(dd, ss, gg, 1.0 / gg, nx, ny, E, Ed, Es, Enx, Eny);
          return E;
        };
        double E, Ed, Es, Enx, Eny;
        BoxEdge(d, s, g, 1.0 / g, std::cos(th), std::sin(th), E, Ed, Es, Enx, Eny);
        const double h = 1e-5;
        INFO("g " << g << " angle " << ang << " d " << d);
        CHECK(Ed == Approx((E_at(d + h, s, std::cos(th), std::sin(th)) -
                            E_at(d - h, s, std::cos(th), std::sin(th))) /
                           (2 * h))
                        .margin(1e-5));
        CHECK(Es == Approx((E_at(d, s + h, std::cos(th), std::sin(th)) -
                            E_at(d, s - h, std::cos(th), std::sin(th))) /
                           (2 * h))
                        .margin(1e-5));
        // Turning the normal: dE/dangle = Enx (-sin) + Eny cos.
        const double num = (E_at(d, s, std::cos(th + h), std::sin(th + h)) -
                            E_at(d, s, std::cos(th - h), std::sin(th - h))) /
                           (2 * h);
        CHECK(-Enx * std::sin(th) + Eny * std::cos(th) == Approx(num).margin(1e-5));
      }
    }
  }
}

TEST_CASE("exact ellipse distance matches a brute-force foot point", "[edge_fit][issue14]") {
  struct Case {
    double a, b, angle_deg;
  };
  for (const Case& c :
       {Case{40, 20, 0}, Case{36, 18, 33}, Case{20, 10, 100}, Case{30, 27, 71}, Case{25, 25, 0}}) {
    const EdgeModel e = EdgeModel::Ellipse({50.3, 41.7}, c.a, c.b, c.angle_deg);
    const EllipseFrame<double> f(e.shape(0, 0), e.shape(0, 1), e.shape(1, 1));
    CHECK(f.a == Approx(c.a));
    CHECK(f.b == Approx(c.b));
    const double th = c.angle_deg * std::numbers::pi / 180;
    auto brute = [&](const Eigen::Vector2d& v) {
      // Densest sampling of the ellipse, then golden-section refinement near the best sample.
      auto dist2 = [&](double t) {
        const Eigen::Vector2d q(c.a * std::cos(t), c.b * std::sin(t));
        const Eigen::Vector2d r(std::cos(th) * q.x() - std::sin(th) * q.y(),
                                std::sin(th) * q.x() + std::cos(th) * q.y());
        return (v - r).squaredNorm();
      };
      constexpr int kN = 20000;
      double best = 1e300, tb = 0;
      for (int i = 0; i < kN; ++i) {
        const double t = 2 * std::numbers::pi * i / kN;
        if (dist2(t) < best) {
          best = dist2(t);
          tb = t;
        }
      }
      double lo = tb - 2 * std::numbers::pi / kN, hi = tb + 2 * std::numbers::pi / kN;
      for (int it = 0; it < 100; ++it) {
        const double m1 = lo + 0.382 * (hi - lo), m2 = lo + 0.618 * (hi - lo);
        (dist2(m1) < dist2(m2) ? hi : lo) = dist2(m1) < dist2(m2) ? m2 : m1;
      }
      const double q = v.transpose() * e.shape * v;
      return (q > 1 ? 1.0 : -1.0) * std::sqrt(dist2(0.5 * (lo + hi)));
    };
    EdgeModel ex = e;
    ex.exact_distance = true;
    double worst_first_order = 0;
    // Points of the edge band (-4.5..4.5 px) all around, as the fit sees them.
    for (int i = 0; i < 72; ++i) {
      const double t = 2 * std::numbers::pi * (i + 0.37) / 72;
      for (double off0 : {-4.5, -2.0, -0.7, 0.0, 0.6, 2.5, 4.5}) {
        // Inside, within 0.8 of the smallest radius of curvature (b^2 / a): beyond it the
        // nearest foot point is on the other side of the medial axis.
        const double off = std::max(off0, -0.8 * c.b * c.b / c.a);
        const Eigen::Vector2d q(c.a * std::cos(t), c.b * std::sin(t));
        const Eigen::Vector2d nq =
            Eigen::Vector2d(q.x() / (c.a * c.a), q.y() / (c.b * c.b)).normalized();
        const Eigen::Vector2d pl = q + off * nq;
        const Eigen::Vector2d v(std::cos(th) * pl.x() - std::sin(th) * pl.y(),
                                std::sin(th) * pl.x() + std::cos(th) * pl.y());
        const Eigen::Vector2d p = e.centre_px + v;
        const double truth = brute(v);
        INFO("ellipse " << c.a << " x " << c.b << " at " << c.angle_deg << " deg, t " << t
                        << ", offset " << off);
        CHECK(truth == Approx(off).margin(1e-6));  // the test's own construction
        CHECK(ex.Distance(p) == Approx(truth).margin(1e-6));
        // The single-precision path of the fit.
        const EllipseFrame<float> ff(e.shape(0, 0), e.shape(0, 1), e.shape(1, 1));
        float d, nx, ny, fx, fy, ime;
        EllipseFoot(ff, static_cast<float>(v.x()), static_cast<float>(v.y()), d, nx, ny, fx, fy,
                    ime);
        CHECK(d == Approx(truth).margin(2e-5));
        worst_first_order = std::max(worst_first_order, std::abs(e.Distance(p) - truth));
      }
    }
    INFO("ellipse " << c.a << " x " << c.b);
    if (c.b / c.a < 0.6) {
      CHECK(worst_first_order > 0.05);  // what the exact distance corrects
    } else if (c.a == c.b) {
      CHECK(worst_first_order < 1e-9);  // a circle: both exact
    }
  }
}

TEST_CASE("Jacobian of the pixel-box profile and the exact distance", "[edge_fit][issue14]") {
  for (auto [ellipse, ring, exact] : {std::tuple{true, false, false}, std::tuple{true, false, true},
                                      std::tuple{false, false, false}, std::tuple{true, true, true},
                                      std::tuple{false, true, false}}) {
    EdgeModel m = EdgeModel::Ellipse({40.3, 31.7}, 14.0, ellipse ? 7.5 : 14.0, 27.0);
    m.edge_sigma_px = 0.36;
    m.background = 170;
    m.hole = 35;
    m.gain_slope = {0.03, -0.02};
    m.gain_origin = {40, 32};
    m.gain_scale = 12;
    m.ring = ring;
    m.ring_grey = 120;
    m.ring_width_px = 1.5;
    m.box_profile = true;
    m.exact_distance = exact;
    const EdgeModelParams prm = EdgeModelParams::FromModel(m, ellipse, 12.0);
    REQUIRE(prm.box_profile);
    REQUIRE(prm.exact_distance == (ellipse && exact));
    // Pixels near the edge (where the profile varies), at several normal directions.
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < 12; ++i) {
      const double t = 2 * std::numbers::pi * (i + 0.21) / 12;
      for (double off : {-0.4, 0.1, 0.7, 1.9}) {
        Eigen::Vector2d dir(std::cos(t), std::sin(t));
        const double q = dir.transpose() * m.shape * dir;
        pts.push_back(m.centre_px + dir * (1.0 / std::sqrt(q) + off));
      }
    }
    for (const Eigen::Vector2d& p : pts) {
      Eigen::VectorXd jac;
      const double mu = prm.Evaluate(p, &jac);
      CHECK(mu == Approx(m.Grey(p)).margin(1e-6));
      for (int k = 0; k < prm.theta.size(); ++k) {
        const double h = 1e-6 * std::max(1.0, std::abs(prm.theta(k)));
        EdgeModelParams lo = prm, hi = prm;
        lo.theta(k) -= h;
        hi.theta(k) += h;
        const double num = (hi.Evaluate(p, nullptr) - lo.Evaluate(p, nullptr)) / (2 * h);
        INFO("ellipse " << ellipse << " ring " << ring << " exact " << exact << " param " << k
                        << " at " << p.transpose());
        CHECK(jac(k) == Approx(num).margin(2e-4 * std::max(1.0, std::abs(num))));
      }
    }
  }
}

}  // namespace drillcal

namespace drillcal {

// Monte Carlo over seeds (deterministic): RMS centre error per coordinate over RMS reported sigma.
struct SigmaCheck {
  double ratio = 0, independent_ratio = 0;
  int correlated = 0, fits = 0;
};

SigmaCheck CheckSigma(int jpeg_quality) {
  SigmaCheck out;
  double e2 = 0, s2 = 0, si2 = 0;
  for (int seed = 1; seed <= 40; ++seed) {
    RenderSpec spec;
    spec.width = 96;
    spec.height = 96;
    spec.blur_sigma_px = 1.0;
    spec.noise_sigma = 2.0;
    spec.background = 180;
    spec.jpeg_quality = jpeg_quality;
    spec.seed = static_cast<uint64_t>(seed);
    const double fx = 0.37 * seed - std::floor(0.37 * seed),
                 fy = 0.61 * seed - std::floor(0.61 * seed);
    spec.holes.push_back({{47.0 + fx, 48.0 + fy}, 30.0, 30.0, 0, 40});
    auto img = RenderHoleImage(spec);
    REQUIRE(img.ok());
    EdgeModel init = EdgeModel::Circle({47.5, 48.5}, 30.5);
    init.background = 175;
    init.hole = 45;
    EdgeFitOptions fo;
    fo.initial_error_px = 2;
    auto fit = FitEdgeModel(*img, init, cv::Rect(0, 0, 96, 96), cv::Mat(), fo);
    REQUIRE(fit.ok());
    e2 += (fit->model.centre_px - spec.holes[0].centre_px).squaredNorm() / 2;
    s2 += fit->centre_sigma_px * fit->centre_sigma_px;
    si2 += fit->independent_sigma_px * fit->independent_sigma_px;
    out.correlated += fit->correlated_residuals;
    ++out.fits;
  }
  out.ratio = std::sqrt(e2 / s2);
  out.independent_ratio = std::sqrt(e2 / si2);
  return out;
}

TEST_CASE("centre sigma is honest for JPEG-correlated residuals and unchanged for white noise",
          "[edge_fit][issue14]") {
  const SigmaCheck white = CheckSigma(0);
  INFO("white: ratio " << white.ratio << ", correlated " << white.correlated << " of "
                       << white.fits);
  CHECK(white.correlated <= 1);  // the test's false-alarm rate is about 1e-4 per fit
  CHECK(white.ratio == Approx(white.independent_ratio).epsilon(0.02));
  CHECK(white.ratio > 0.75);
  CHECK(white.ratio < 1.3);
  const SigmaCheck jpeg = CheckSigma(50);
  INFO("JPEG 50: ratio " << jpeg.ratio << " (independent pixels " << jpeg.independent_ratio
                         << "), correlated " << jpeg.correlated << " of " << jpeg.fits);
  CHECK(jpeg.correlated >= 30);
  CHECK(jpeg.independent_ratio > 1.25);  // the plain covariance is too small
  CHECK(jpeg.ratio > 0.8);
  CHECK(jpeg.ratio < 1.2);
}

TEST_CASE("flat pixels: the moments give the SSR, J^T J and J^T r of the pixels themselves",
          "[edge_fit]") {
  // edge_internal::SelectFlat / FlatTerms against the per-pixel sums of the model's own residual
  // and analytic Jacobian (EdgeModelParams::Evaluate) over the same pixels.
  RenderSpec spec;
  spec.width = 100;
  spec.height = 90;
  spec.noise_sigma = 3.0;
  spec.gradient_fraction = 0.4;
  spec.holes.push_back({{50.3, 44.8}, 24.0, 16.0, 30, 40});
  auto img = RenderHoleImage(spec);
  REQUIRE(img.ok());
  EdgeModel m = EdgeModel::Ellipse({50.1, 45.0}, 24.2, 15.8, 31);
  m.edge_sigma_px = 1.0;
  m.background = 178;
  m.hole = 42;
  m.gain_slope = {0.04, -0.03};
  const EdgeModelParams prm = EdgeModelParams::FromModel(m, true, std::sqrt(24.2 * 15.8));
  const double band = 5.0, extra = 4.0;
  cv::Mat exclude(img->size(), CV_8UC1, cv::Scalar(0));
  exclude(cv::Rect(70, 10, 20, 20)).setTo(255);  // left out
  const cv::Rect bounds(0, 0, 95, 90);           // the last columns are outside
  const edge_internal::FlatPixels flat =
      edge_internal::SelectFlat(*img, m, band, 0.0, extra, bounds, exclude);
  for (int side = 0; side < 2; ++side) {
    const edge_internal::FlatMoments& f = side == 0 ? flat.inner : flat.outer;
    const int li = side == 0 ? 7 : 6;  // hole, background
    double ssr = 0;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    int n = 0;
    for (int y = 0; y < 90; ++y) {
      for (int x = 0; x < 95; ++x) {
        if (exclude.at<uint8_t>(y, x)) continue;
        const double d = m.Distance(Eigen::Vector2d(x, y));
        const bool in = side == 0 ? d >= -band - extra && d < -band : d > band && d <= band + extra;
        if (!in) continue;
        Eigen::VectorXd jac;
        const double r = prm.Evaluate(Eigen::Vector2d(x, y), &jac) - img->at<uint8_t>(y, x);
        const Eigen::Vector3d j(jac(li), jac(8), jac(9));
        ssr += r * r;
        A += j * j.transpose();
        b += j * r;
        ++n;
      }
    }
    REQUIRE(n > 200);
    CHECK(f.n == n);
    double ssr_m;
    Eigen::Matrix3d A_m;
    Eigen::Vector3d b_m;
    edge_internal::FlatTerms(f, prm.theta(li), prm.theta(8), prm.theta(9), ssr_m, A_m, b_m);
    INFO("side " << side);
    CHECK(ssr_m == Approx(ssr).epsilon(1e-6));
    CHECK((A_m - A).norm() < 1e-6 * A.norm());
    CHECK((b_m - b).norm() < 1e-6 * b.norm() + 1e-6);
  }
}

}  // namespace drillcal
