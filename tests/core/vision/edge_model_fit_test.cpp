#include "core/vision/edge_model_fit.h"

#include "core/vision/render.h"

#include <catch2/catch.hpp>

#include <cmath>

namespace drillcal {

TEST_CASE("edge model Jacobian matches central differences", "[edge_fit]") {
  for (auto [ellipse, ring] : {std::pair{true, false}, std::pair{false, false},
                               std::pair{true, true}, std::pair{false, true}}) {
    EdgeModel m = EdgeModel::Ellipse({40.3, 31.7}, 14.0, ellipse ? 10.5 : 14.0, 27.0);
    m.edge_sigma_px = 1.3;
    m.background = 170;
    m.hole = 35;
    m.gain_slope = {0.03, -0.02};
    m.gain_origin = {40, 32};
    m.gain_scale = 12;
    m.ring = ring;  // chamfer / burr ring model: two more parameters
    m.ring_grey = 120;
    m.ring_width_px = 2.5;
    const EdgeModelParams prm = EdgeModelParams::FromModel(m, ellipse, 12.0);
    CHECK(prm.theta.size() == (ellipse ? 10 : 8) + (ring ? 2 : 0));
    for (const Eigen::Vector2d& p :
         {Eigen::Vector2d(54, 31), Eigen::Vector2d(45, 22), Eigen::Vector2d(30, 40),
          Eigen::Vector2d(38, 43), Eigen::Vector2d(27, 24), Eigen::Vector2d(56, 33)}) {
      Eigen::VectorXd jac;
      prm.Evaluate(p, &jac);
      for (int k = 0; k < prm.theta.size(); ++k) {
        const double h = 1e-6 * std::max(1.0, std::abs(prm.theta(k)));
        EdgeModelParams lo = prm, hi = prm;
        lo.theta(k) -= h;
        hi.theta(k) += h;
        const double num = (hi.Evaluate(p, nullptr) - lo.Evaluate(p, nullptr)) / (2 * h);
        INFO("ellipse " << ellipse << " ring " << ring << " param " << k << " at "
                        << p.transpose());
        CHECK(jac(k) == Approx(num).margin(1e-5 * std::max(1.0, std::abs(num))));
      }
    }
  }
}

TEST_CASE("edge model parameters round-trip and the circle distance is exact", "[edge_fit]") {
  const EdgeModel e = EdgeModel::Ellipse({10, 20}, 9, 6, 120);
  double a, b, ang;
  REQUIRE(e.Axes(a, b, ang));
  CHECK(a == Approx(9));
  CHECK(b == Approx(6));
  CHECK(ang == Approx(120));
  const EdgeModel back = EdgeModelParams::FromModel(e, true, 7.0).ToModel();
  CHECK((back.shape - e.shape).norm() < 1e-12);
  const EdgeModel c = EdgeModel::Circle({10, 20}, 5);
  CHECK(c.Distance({17, 20}) == Approx(2.0));
  CHECK(c.Distance({10, 17}) == Approx(-2.0));
  // The first-order ellipse distance is exact on the axes.
  CHECK(e.Distance(Eigen::Vector2d(10, 20) +
                   11 * Eigen::Vector2d(std::cos(120 * M_PI / 180), std::sin(120 * M_PI / 180))) ==
        Approx(2.0).margin(1e-9));
}

TEST_CASE("fit of a rendered noise-free hole recovers centre, radius and blur", "[edge_fit]") {
  RenderSpec spec;
  spec.width = 90;
  spec.height = 80;
  spec.blur_sigma_px = 1.0;
  spec.holes.push_back({{44.371, 38.912}, 21.3, 21.3, 0, 40});
  auto img = RenderHoleImage(spec);
  REQUIRE(img.ok());
  EdgeModel init = EdgeModel::Ellipse({45.2, 38.1}, 22.5, 20.5, 10);
  init.background = 175;
  init.hole = 45;
  EdgeFitOptions fo;
  fo.initial_error_px = 3;
  auto fit = FitEdgeModel(*img, init, cv::Rect(0, 0, 90, 80), cv::Mat(), fo);
  REQUIRE(fit.ok());
  CHECK(std::abs(fit->model.centre_px.x() - 44.371) < 2e-3);
  CHECK(std::abs(fit->model.centre_px.y() - 38.912) < 2e-3);
  double a, b, ang;
  REQUIRE(fit->model.Axes(a, b, ang));
  const double s = fit->model.edge_sigma_px;
  CHECK(std::sqrt(a * b) + s * s / (2 * std::sqrt(a * b)) == Approx(21.3).margin(0.02));
  CHECK(s == Approx(std::sqrt(1.0 + 1.0 / 12)).margin(0.05));
  CHECK(fit->model.background == Approx(180).margin(1.0));
  CHECK(fit->model.hole == Approx(40).margin(1.0));
  CHECK(fit->explained > 0.999);
  CHECK_FALSE(fit->band_clipped);
}

TEST_CASE("edge fit rejects bad input", "[edge_fit]") {
  const EdgeModel init = EdgeModel::Circle({10, 10}, 5);
  CHECK_FALSE(FitEdgeModel(cv::Mat(), init, cv::Rect(0, 0, 20, 20), cv::Mat(), {}).ok());
  CHECK_FALSE(
      FitEdgeModel(cv::Mat(20, 20, CV_32F), init, cv::Rect(0, 0, 20, 20), cv::Mat(), {}).ok());
  EdgeFitOptions bad;
  bad.band_sigmas = std::nan("");
  CHECK_FALSE(FitEdgeModel(cv::Mat(20, 20, CV_8U, cv::Scalar(100)), init, cv::Rect(0, 0, 20, 20),
                           cv::Mat(), bad)
                  .ok());
  // A flat image has no edge: the fit fails as a value, it does not crash.
  auto flat = FitEdgeModel(cv::Mat(40, 40, CV_8U, cv::Scalar(100)), EdgeModel::Circle({20, 20}, 8),
                           cv::Rect(0, 0, 40, 40), cv::Mat(), {});
  if (flat.ok()) CHECK(flat->explained < 0.5);
}

TEST_CASE("ring model fit: inner edge, ring grey and width of a chamfered hole", "[edge_fit]") {
  RenderSpec spec;
  spec.width = 100;
  spec.height = 90;
  spec.blur_sigma_px = 0.8;
  spec.holes.push_back({{49.371, 44.912}, 22.0, 22.0, 0, 40});
  spec.holes[0].ring_width_px = 3.0;
  spec.holes[0].ring_grey = 115;
  auto img = RenderHoleImage(spec);
  REQUIRE(img.ok());
  EdgeModel single = EdgeModel::Circle({49.6, 44.5}, 23.5);
  single.background = 180;
  single.hole = 45;
  single.edge_sigma_px = 1.5;
  EdgeFitOptions fo;
  fo.ellipse = false;
  auto fit = FitRingEdgeModel(*img, single, cv::Rect(0, 0, 100, 90), cv::Mat(), fo);
  REQUIRE(fit.ok());
  const EdgeModel& m = fit->model;
  REQUIRE(m.ring);
  CHECK((m.centre_px - spec.holes[0].centre_px).norm() < 2e-3);
  double a, b, ang;
  REQUIRE(m.Axes(a, b, ang));
  CHECK(a + m.edge_sigma_px * m.edge_sigma_px / (2 * a) == Approx(22.0).margin(0.05));
  CHECK(m.ring_width_px == Approx(3.0).margin(0.1));
  CHECK(m.ring_grey == Approx(115).margin(2));
  CHECK(m.background == Approx(180).margin(1));
  CHECK(m.hole == Approx(40).margin(1));
  CHECK(fit->residual_rms < 0.5);
}

TEST_CASE("clipped band: the clamped model ignores saturated pixels", "[edge_fit]") {
  // Plate at 330 (clipped to 255 in the image): the plain model sees a 255 plate; the clamped
  // model lets the plate level exceed 255 and fits the unclipped edge pixels exactly.
  RenderSpec spec;
  spec.width = 90;
  spec.height = 80;
  spec.blur_sigma_px = 1.0;
  spec.background = 330;
  spec.holes.push_back({{44.371, 38.912}, 21.3, 21.3, 0, 40});
  auto img = RenderHoleImage(spec);
  REQUIRE(img.ok());
  EdgeModel init = EdgeModel::Circle({45.2, 38.1}, 22.0);
  init.background = 250;
  init.hole = 45;
  EdgeFitOptions fo;
  fo.initial_error_px = 3;
  auto fit = FitEdgeModel(*img, init, cv::Rect(0, 0, 90, 80), cv::Mat(), fo);
  REQUIRE(fit.ok());
  CHECK(fit->clip_model);
  CHECK(fit->saturated_pixels > 100);
  // Rounding alone: sigma about 1e-3 px.
  CHECK((fit->model.centre_px - spec.holes[0].centre_px).norm() < 5e-3);
  CHECK((fit->model.centre_px - spec.holes[0].centre_px).norm() < 4 * fit->centre_sigma_px);
  CHECK(fit->residual_rms < 0.5);
  fo.model_clipping = false;
  auto plain = FitEdgeModel(*img, init, cv::Rect(0, 0, 90, 80), cv::Mat(), fo);
  REQUIRE(plain.ok());
  CHECK_FALSE(plain->clip_model);
  CHECK(plain->residual_rms > fit->residual_rms);
}

TEST_CASE("flat pixels beyond the band: the same fit as evaluating them pixel by pixel",
          "[edge_fit]") {
  // EdgeFitOptions::flat_margin_px adds the pixels up to 4 px beyond the last band through their
  // moments (the model there is the gain times one level). Widening the band itself by 4 px
  // evaluates the same pixels one by one: the centre, the gain and the information about the
  // centre (covariance / sigma_hat^2) must agree. A tilted hole under an illumination gradient,
  // with noise.
  RenderSpec spec;
  spec.width = 110;
  spec.height = 100;
  spec.blur_sigma_px = 1.0;
  spec.noise_sigma = 2.0;
  spec.gradient_fraction = 0.3;
  spec.gradient_direction_deg = 35;
  spec.seed = 7;
  spec.holes.push_back({{54.37, 49.91}, 26.0, 17.0, 23, 40});
  auto img = RenderHoleImage(spec);
  REQUIRE(img.ok());
  EdgeModel init = EdgeModel::Ellipse({55.0, 49.3}, 26.5, 17.5, 20);
  init.background = 175;
  init.hole = 45;
  EdgeFitOptions flat;
  flat.initial_error_px = 2;
  flat.flat_margin_px = 4;
  EdgeFitOptions wide = flat;
  wide.flat_margin_px = 0;
  wide.final_band_margin_px = flat.final_band_margin_px + 4;
  auto a = FitEdgeModel(*img, init, cv::Rect(0, 0, 110, 100), cv::Mat(), flat);
  auto b = FitEdgeModel(*img, init, cv::Rect(0, 0, 110, 100), cv::Mat(), wide);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK((a->model.centre_px - b->model.centre_px).norm() < 2e-4);
  CHECK((a->model.gain_slope - b->model.gain_slope).norm() < 1e-4);
  CHECK(a->model.background == Approx(b->model.background).margin(0.01));
  CHECK(a->model.hole == Approx(b->model.hole).margin(0.01));
  // Centre information: covariance over sigma_hat^2 (sigma_hat from the band alone in `a`).
  auto info = [](const EdgeFitSummary& f) {
    const double s2 = f.residual_rms * f.residual_rms * f.pixels / (f.pixels - 10.0);
    return f.centre_covariance_px2.trace() / s2;
  };
  CHECK(info(*a) == Approx(info(*b)).epsilon(0.005));
  // The flat pixels are in the fit, not in its band statistics.
  CHECK(a->pixels < b->pixels);
  // Without them the gain costs centre information (docs/VISION.md, "Issue 14 item 3").
  EdgeFitOptions none = flat;
  none.flat_margin_px = 0;
  auto c = FitEdgeModel(*img, init, cv::Rect(0, 0, 110, 100), cv::Mat(), none);
  REQUIRE(c.ok());
  CHECK(info(*c) > 1.05 * info(*a));
}

}  // namespace drillcal
