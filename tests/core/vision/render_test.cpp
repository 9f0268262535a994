#include "core/vision/render.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>

namespace drillcal {
namespace {

RenderSpec OneHole(double cx, double cy, double a, double b, double angle, double blur) {
  RenderSpec spec;
  spec.width = 120;
  spec.height = 100;
  spec.blur_sigma_px = blur;
  spec.holes.push_back({{cx, cy}, a, b, angle, 40});
  return spec;
}

// Zeroth and first moments of the coverage of hole 0 over the whole image.
void Moments(const RenderSpec& spec, double& area, Eigen::Vector2d& centroid) {
  const cv::Mat cov = RenderHoleCoverage(spec, 0, cv::Rect(0, 0, spec.width, spec.height));
  area = 0;
  centroid.setZero();
  for (int y = 0; y < cov.rows; ++y) {
    for (int x = 0; x < cov.cols; ++x) {
      const double c = cov.at<double>(y, x);
      area += c;
      centroid += c * Eigen::Vector2d(x, y);
    }
  }
  centroid /= area;
}

}  // namespace

TEST_CASE("coverage integrates to the ellipse area and its centroid is the true centre",
          "[render]") {
  for (double blur : {0.0, 0.4, 1.0, 1.6}) {
    for (auto [a, b, ang] :
         {std::tuple{12.3, 12.3, 0.0}, std::tuple{20.7, 13.1, 33.0}, std::tuple{9.5, 6.2, -71.0}}) {
      const RenderSpec spec = OneHole(57.3172, 48.8391, a, b, ang, blur);
      double area;
      Eigen::Vector2d centroid;
      Moments(spec, area, centroid);
      INFO("blur " << blur << " a " << a << " b " << b);
      CHECK(area == Approx(std::numbers::pi * a * b).epsilon(1e-8));
      // The pixel-sampled centroid equals the continuous one only for a band-limited image
      // (aliasing error ~exp(-2 pi^2 sigma^2)): checked for blur >= 1 px.
      if (blur >= 1.0) {
        CHECK(std::abs(centroid.x() - 57.3172) < 1e-6);
        CHECK(std::abs(centroid.y() - 48.8391) < 1e-6);
      }
    }
  }
}

TEST_CASE("coverage of an unblurred circle matches the exact pixel area", "[render]") {
  const double cx = 30.25, cy = 40.6, R = 8.3;
  const RenderSpec spec = OneHole(cx, cy, R, R, 0.0, 0.0);
  for (auto [x, y] : {std::pair{22, 40}, std::pair{30, 32}, std::pair{36, 35}, std::pair{30, 40},
                      std::pair{38, 41}}) {
    // Area of circle and pixel square by midpoint integration of the chord overlap along x.
    const int n = 200000;
    double area = 0;
    for (int i = 0; i < n; ++i) {
      const double sx = x - 0.5 + (i + 0.5) / n, dx = sx - cx;
      if (std::abs(dx) >= R) continue;
      const double h = std::sqrt(R * R - dx * dx);
      area += std::max(0.0, std::min(cy + h, y + 0.5) - std::max(cy - h, y - 0.5));
    }
    area /= n;
    INFO("pixel " << x << "," << y);
    CHECK(HoleCoverage(spec, 0, x, y) == Approx(area).margin(1e-7));
  }
}

TEST_CASE("blurred half-plane limit: a huge circle's edge follows the pixel-integrated Gaussian",
          "[render]") {
  // Radius 50000 px: the edge is locally straight; coverage at distance u from it is
  // integral over the pixel of Phi(-(d)/sigma).
  const double R = 50000, sigma = 1.3;
  RenderSpec spec = OneHole(-R + 10.3, 20, R, R, 0.0, sigma);  // right edge at x = 10.3
  spec.width = 30;
  spec.height = 40;
  for (int x = 5; x <= 16; ++x) {
    // Box-integrated Phi((10.3 - x')/sigma) over x' in [x - 0.5, x + 0.5].
    double ref = 0;
    const int m = 20000;
    for (int i = 0; i < m; ++i) {
      const double xs = x - 0.5 + (i + 0.5) / m;
      ref += 0.5 * std::erfc(-(10.3 - xs) / (sigma * std::numbers::sqrt2));
    }
    ref /= m;
    // Residual curvature of the R = 50000 px edge: sagitta sigma^2 / 2R ~ 2e-5 px.
    CHECK(HoleCoverage(spec, 0, x, 20) == Approx(ref).margin(1e-5));
  }
}

TEST_CASE("rendered image: levels, illumination gain, seeded noise, clipping", "[render]") {
  RenderSpec spec = OneHole(60, 50, 15, 15, 0, 1.0);
  spec.noise_sigma = 2.0;
  spec.seed = 7;
  auto a = RenderHoleImage(spec);
  auto b = RenderHoleImage(spec);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a->type() == CV_8UC1);
  CHECK(cv::norm(*a, *b, cv::NORM_INF) == 0);  // same seed, same image
  spec.seed = 8;
  auto c = RenderHoleImage(spec);
  REQUIRE(c.ok());
  CHECK(cv::norm(*a, *c, cv::NORM_INF) > 0);
  // Noise spread on the flat plate.
  cv::Mat flat = (*a)(cv::Rect(0, 0, 30, 100));
  cv::Scalar mean, sd;
  cv::meanStdDev(flat, mean, sd);
  CHECK(mean[0] == Approx(180).margin(0.5));
  CHECK(sd[0] == Approx(2.0).margin(0.2));
  CHECK(a->at<uint8_t>(50, 60) == Approx(40).margin(10));

  RenderSpec g = OneHole(60, 50, 15, 15, 0, 1.0);
  g.gradient_fraction = 0.4;
  g.gradient_direction_deg = 0;
  CHECK(IlluminationGain(g, 59.5, 49.5) == Approx(1.0));
  CHECK(IlluminationGain(g, 0, 49.5) == Approx(0.8));
  CHECK(IlluminationGain(g, 119, 49.5) == Approx(1.2));
  g.vignetting = 0.2;
  CHECK(IlluminationGain(g, 59.5, 49.5) == Approx(1.0));
  CHECK(IlluminationGain(g, 119, 99) == Approx(1.2 * 0.8));
  auto e = RenderExpectedImage(g);
  REQUIRE(e.ok());
  CHECK(e->at<double>(49, 0) == Approx(180 * IlluminationGain(g, 0, 49)));

  RenderSpec hot = OneHole(60, 50, 15, 15, 0, 1.0);
  hot.background = 300;
  hot.holes[0].grey = -20;
  auto h = RenderHoleImage(hot);
  REQUIRE(h.ok());
  CHECK(h->at<uint8_t>(0, 0) == 255);
  CHECK(h->at<uint8_t>(50, 60) == 0);
}

TEST_CASE("render spec validation rejects bad values with a message", "[render]") {
  RenderSpec ok = OneHole(60, 50, 15, 15, 0, 1.0);
  REQUIRE(ok.Validate().ok());
  auto expect_bad = [](RenderSpec s) {
    Status st = s.Validate();
    REQUIRE_FALSE(st.ok());
    CHECK(st.error().code == ErrorCode::kInvalidArgument);
    CHECK_FALSE(st.error().message.empty());
    CHECK_FALSE(RenderHoleImage(s).ok());
  };
  RenderSpec s = ok;
  s.width = 0;
  expect_bad(s);
  s = ok;
  s.blur_sigma_px = std::nan("");
  expect_bad(s);
  s = ok;
  s.noise_sigma = -1;
  expect_bad(s);
  s = ok;
  s.holes[0].a_px = 0;
  expect_bad(s);
  s = ok;
  s.holes[0].centre_px.x() = std::numeric_limits<double>::infinity();
  expect_bad(s);
  s = ok;
  s.vignetting = 1.0;
  expect_bad(s);
  s = ok;
  s.holes.push_back({{70, 50}, 10, 10, 0, 40});  // overlaps hole 0
  expect_bad(s);
}

TEST_CASE("new render effects default off: today's images stay bit-identical", "[render]") {
  // FNV-1a of a render made with the renderer before gamma, JPEG, highlights, rings and text
  // existed (same spec, same seed).
  RenderSpec s;
  s.width = 160;
  s.height = 120;
  s.background = 175;
  s.blur_sigma_px = 1.3;
  s.noise_sigma = 3;
  s.gradient_fraction = 0.2;
  s.gradient_direction_deg = 40;
  s.vignetting = 0.1;
  s.seed = 77;
  s.holes.push_back({{50.3, 60.7}, 20.0, 14.0, 25.0, 40});
  s.holes.push_back({{120.1, 55.2}, 15.0, 15.0, 0.0, 220});
  auto img = RenderHoleImage(s);
  REQUIRE(img.ok());
  uint64_t h = 1469598103934665603ULL;
  for (int y = 0; y < img->rows; ++y) {
    for (int x = 0; x < img->cols; ++x) {
      h ^= img->at<uint8_t>(y, x);
      h *= 1099511628211ULL;
    }
  }
  CHECK(h == 16466031258225860619ULL);
}

TEST_CASE("coverage stays exact for edges sharper than a pixel (blur 0.2 px)", "[render]") {
  // Independent integration: fine midpoint rule along x of the pixel kernel k(px - x) times the
  // analytic y integral of the kernel over the chord, for pixels on the edge.
  const double cx = 30.37, cy = 40.61, R = 8.3, sigma = 0.2;
  const RenderSpec spec = OneHole(cx, cy, R, R, 0.0, sigma);
  auto Phi = [](double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); };
  auto k = [&](double u) { return Phi((u + 0.5) / sigma) - Phi((u - 0.5) / sigma); };
  auto Hint = [&](double u) {  // integral of k from -inf to u
    auto psi = [&](double z) { return z * Phi(z) + std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI); };
    return sigma * (psi((u + 0.5) / sigma) - psi((u - 0.5) / sigma));
  };
  for (auto [x, y] : {std::pair{22, 40}, std::pair{30, 32}, std::pair{36, 35}, std::pair{38, 41},
                      std::pair{25, 46}, std::pair{34, 47}}) {
    const int n = 400000;
    const double x0 = x - 0.5 - 6 * sigma, x1 = x + 0.5 + 6 * sigma;
    double ref = 0;
    for (int i = 0; i < n; ++i) {
      const double sx = x0 + (x1 - x0) * (i + 0.5) / n, dx = sx - cx;
      if (std::abs(dx) >= R) continue;
      const double hh = std::sqrt(R * R - dx * dx);
      ref += k(x - sx) * (Hint(y - (cy - hh)) - Hint(y - (cy + hh)));
    }
    ref *= (x1 - x0) / n;
    INFO("pixel " << x << "," << y);
    CHECK(HoleCoverage(spec, 0, x, y) == Approx(ref).margin(2e-6));
  }
  double area;
  Eigen::Vector2d centroid;
  Moments(spec, area, centroid);
  CHECK(area == Approx(std::numbers::pi * R * R).epsilon(1e-8));
}

TEST_CASE("gamma encodes the expected image before noise and rounding", "[render]") {
  RenderSpec s = OneHole(60, 50, 15, 15, 0, 1.0);
  s.gamma = 2.2;
  auto lin = RenderExpectedImage(s);
  auto img = RenderHoleImage(s);
  REQUIRE(lin.ok());
  REQUIRE(img.ok());
  for (auto [x, y] : {std::pair{0, 0}, std::pair{60, 50}, std::pair{75, 50}, std::pair{60, 36}}) {
    const double v = 255.0 * std::pow(lin->at<double>(y, x) / 255.0, 1 / 2.2);
    CHECK(img->at<uint8_t>(y, x) == static_cast<int>(std::lround(v)));
  }
  CHECK(cv::norm(*img, *RenderHoleImage(s), cv::NORM_INF) == 0);
  s.gamma = 0.05;
  CHECK_FALSE(s.Validate().ok());
}

TEST_CASE("JPEG compression: deterministic, close to the uncompressed image", "[render]") {
  RenderSpec s = OneHole(60, 50, 15, 15, 0, 1.0);
  s.noise_sigma = 2;
  auto raw = RenderHoleImage(s);
  REQUIRE(raw.ok());
  for (int q : {90, 75, 50}) {
    s.jpeg_quality = q;
    auto a = RenderHoleImage(s), b = RenderHoleImage(s);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(a->type() == CV_8UC1);
    CHECK(a->size() == raw->size());
    CHECK(cv::norm(*a, *b, cv::NORM_INF) == 0);
    const double mad = cv::norm(*a, *raw, cv::NORM_L1) / a->total();
    INFO("quality " << q << " mean |jpeg - raw| " << mad);
    CHECK(mad > 0.1);
    CHECK(mad < 3.0);
  }
  s.jpeg_quality = 101;
  CHECK_FALSE(s.Validate().ok());
}

TEST_CASE("specular highlight: a Gaussian spot added after the gain, clipped at 255", "[render]") {
  RenderSpec s = OneHole(30, 50, 12, 12, 0, 1.0);
  s.highlights.push_back({{90.0, 40.0}, 6.0, 50.0});
  auto e = RenderExpectedImage(s);
  REQUIRE(e.ok());
  CHECK(e->at<double>(40, 90) == Approx(230).margin(1e-9));
  CHECK(e->at<double>(40, 96) == Approx(180 + 50 * std::exp(-0.5)).margin(1e-9));
  s.highlights[0].amplitude = 150;
  auto img = RenderHoleImage(s);
  REQUIRE(img.ok());
  CHECK(img->at<uint8_t>(40, 90) == 255);
  CHECK(img->at<uint8_t>(40, 112) == 180);
  CHECK(cv::norm(*img, *RenderHoleImage(s), cv::NORM_INF) == 0);
  s.highlights[0].sigma_px = 0;
  CHECK_FALSE(s.Validate().ok());
}

TEST_CASE("chamfer ring: outer ellipse minus the hole, with exact coverage", "[render]") {
  RenderSpec s = OneHole(57.3, 48.8, 14.0, 11.0, 20.0, 1.0);
  s.holes[0].ring_width_px = 3.0;
  s.holes[0].ring_grey = 110;
  auto e = RenderExpectedImage(s);
  REQUIRE(e.ok());
  // Total grey deficit: (ring - B) pi (a + w)(b + w) + (hole - ring) pi a b.
  double sum = 0;
  for (int y = 0; y < e->rows; ++y)
    for (int x = 0; x < e->cols; ++x) sum += e->at<double>(y, x) - 180.0;
  const double expect = (110.0 - 180.0) * std::numbers::pi * 17.0 * 14.0 +
                        (40.0 - 110.0) * std::numbers::pi * 14.0 * 11.0;
  CHECK(sum == Approx(expect).epsilon(1e-8));
  // In the middle of the ring (along the a axis, 1.5 px outside the hole) the grey is the ring's.
  const double th = 20.0 * std::numbers::pi / 180.0;
  const int rx = static_cast<int>(std::lround(57.3 + 15.5 * std::cos(th)));
  const int ry = static_cast<int>(std::lround(48.8 + 15.5 * std::sin(th)));
  CHECK(e->at<double>(ry, rx) == Approx(110).margin(12));
  CHECK(e->at<double>(49, 57) == Approx(40).margin(1e-6));
  auto a = RenderHoleImage(s), b = RenderHoleImage(s);
  REQUIRE(a.ok());
  CHECK(cv::norm(*a, *b, cv::NORM_INF) == 0);
  // The ring counts for the disjointness check.
  RenderSpec t = OneHole(30, 50, 10, 10, 0, 1.0);
  t.holes.push_back({{52, 50}, 10, 10, 0, 40});
  REQUIRE(t.Validate().ok());
  t.holes[0].ring_width_px = 3;
  CHECK_FALSE(t.Validate().ok());
}

TEST_CASE("printed text: antialiased glyphs at their place, scale and grey", "[render]") {
  RenderSpec s = OneHole(20, 50, 10, 10, 0, 0.5);
  s.texts.push_back({"P8", {45.0, 70.0}, 1.0, 3, 30.0});
  auto e = RenderExpectedImage(s);
  REQUIRE(e.ok());
  double lo = 255;
  int dark = 0;
  for (int y = 40; y < 80; ++y)
    for (int x = 40; x < 100; ++x) {
      lo = std::min(lo, e->at<double>(y, x));
      dark += e->at<double>(y, x) < 105;
    }
  CHECK(lo == Approx(30).margin(3));
  CHECK(dark > 80);
  CHECK(e->at<double>(10, 110) == Approx(180));
  auto a = RenderHoleImage(s), b = RenderHoleImage(s);
  REQUIRE(a.ok());
  CHECK(cv::norm(*a, *b, cv::NORM_INF) == 0);
  s.texts[0].scale = 0;
  CHECK_FALSE(s.Validate().ok());
}

}  // namespace drillcal
