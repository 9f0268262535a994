#include "core/vision/hole_detector.h"

#include "core/vision/cramer_rao.h"
#include "core/vision/render.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace drillcal {
namespace {

RenderSpec Plate(int w, int h) {
  RenderSpec s;
  s.width = w;
  s.height = h;
  s.background = 180;
  s.blur_sigma_px = 1.0;
  s.noise_sigma = 2.0;
  return s;
}

cv::Mat Render(const RenderSpec& s) {
  auto r = RenderHoleImage(s);
  REQUIRE(r.ok());
  return *r;
}

HoleDetectorOptions Range(double lo, double hi) {
  HoleDetectorOptions o;
  o.min_radius_px = lo;
  o.max_radius_px = hi;
  return o;
}

// The detected hole nearest to p, or nullptr.
const DetectedHole* Near(const HoleDetectionSummary& s, const Eigen::Vector2d& p,
                         double tol = 2.0) {
  for (const DetectedHole& h : s.holes) {
    if ((h.centre_px - p).norm() < tol) return &h;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("clean circular holes: sub-pixel centre, radius and a calibrated sigma", "[detector]") {
  RenderSpec s = Plate(200, 160);
  s.holes.push_back({{60.3127, 70.8841}, 24.6, 24.6, 0, 40});
  s.holes.push_back({{145.77, 95.05}, 17.2, 17.2, 0, 60});
  const cv::Mat img = Render(s);
  auto r = DetectHoles(img, Range(8, 40));
  REQUIRE(r.ok());
  REQUIRE(r->holes.size() == 2);
  CHECK(r->noise_sigma_grey == Approx(2.0).margin(0.3));
  for (const RenderHole& t : s.holes) {
    const DetectedHole* h = Near(*r, t.centre_px);
    REQUIRE(h);
    CHECK((h->centre_px - t.centre_px).norm() < 0.02);
    CHECK(h->radius_px == Approx(t.a_px).margin(0.05));
    CHECK(h->sigma_px > 0.001);
    CHECK(h->sigma_px < 0.01);
    CHECK(h->score > 0.99);
    CHECK(h->polarity == HolePolarity::kDark);
    CHECK(h->contrast_grey == Approx(180 - t.grey).margin(3));
  }
}

TEST_CASE("tilted view: elliptical holes give centre, axes and angle", "[detector]") {
  RenderSpec s = Plate(200, 160);
  s.holes.push_back({{98.61, 80.27}, 30.0, 21.0, 32.0, 40});
  const cv::Mat img = Render(s);
  auto r = DetectHoles(img, Range(8, 40));
  REQUIRE(r.ok());
  REQUIRE(r->holes.size() == 1);
  const DetectedHole& h = r->holes[0];
  CHECK((h.centre_px - s.holes[0].centre_px).norm() < 0.02);
  CHECK(h.semi_major_px == Approx(30.0).margin(0.1));
  CHECK(h.semi_minor_px == Approx(21.0).margin(0.1));
  CHECK(h.angle_deg == Approx(32.0).margin(0.3));
  CHECK(h.radius_px == Approx(std::sqrt(30.0 * 21.0)).margin(0.1));
  // Too elongated for the axis-ratio limit.
  HoleDetectorOptions strict = Range(8, 40);
  strict.min_axis_ratio = 0.8;
  auto r2 = DetectHoles(img, strict);
  REQUIRE(r2.ok());
  CHECK(r2->holes.empty());
  CHECK(r2->RejectedCount(RejectReason::kNotCircular) == 1);
}

TEST_CASE("holes cut by the image border are rejected as partial", "[detector]") {
  RenderSpec s = Plate(200, 160);
  s.holes.push_back({{12.0, 80.0}, 20.0, 20.0, 0, 40});    // cut by the left border
  s.holes.push_back({{120.0, 150.0}, 18.0, 18.0, 0, 40});  // cut by the bottom border
  s.holes.push_back({{150.0, 50.0}, 18.0, 18.0, 0, 40});   // complete
  const cv::Mat img = Render(s);
  auto r = DetectHoles(img, Range(8, 40));
  REQUIRE(r.ok());
  REQUIRE(r->holes.size() == 1);
  CHECK(Near(*r, {150, 50}));
  CHECK(r->RejectedCount(RejectReason::kPartialAtBorder) == 2);
  // A hole whose blurred edge just touches the border is partial too (edge band incomplete).
  RenderSpec t = Plate(120, 100);
  t.holes.push_back({{22.5, 50.0}, 21.0, 21.0, 0, 40});
  auto r3 = DetectHoles(Render(t), Range(8, 40));
  REQUIRE(r3.ok());
  CHECK(r3->holes.empty());
  CHECK(r3->RejectedCount(RejectReason::kPartialAtBorder) == 1);
}

TEST_CASE("non-circular blobs are rejected, the round hole beside them is kept", "[detector]") {
  RenderSpec s = Plate(320, 200);
  s.noise_sigma = 0;
  s.holes.push_back({{260.0, 60.0}, 20.0, 20.0, 0, 40});
  cv::Mat img = Render(s);
  // Draw a square, a hexagon, a slot and a triangle, blur like the optics, add noise.
  cv::Mat shapes(img.size(), CV_8UC1, cv::Scalar(0));
  cv::rectangle(shapes, cv::Rect(20, 20, 40, 40), cv::Scalar(255), cv::FILLED);
  std::vector<cv::Point> hex, tri{{200, 170}, {240, 170}, {220, 130}};
  for (int k = 0; k < 6; ++k)
    hex.emplace_back(130 + 22 * std::cos(k * M_PI / 3), 50 + 22 * std::sin(k * M_PI / 3));
  cv::fillConvexPoly(shapes, hex, cv::Scalar(255));
  cv::fillConvexPoly(shapes, tri, cv::Scalar(255));
  cv::ellipse(shapes, cv::Point(60, 150), cv::Size(30, 14), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  cv::rectangle(shapes, cv::Rect(40, 136, 40, 29), cv::Scalar(255),
                cv::FILLED);  // slot with flat sides
  cv::Mat blurred;
  cv::GaussianBlur(shapes, blurred, cv::Size(0, 0), 1.0);
  cv::Mat f;
  img.convertTo(f, CV_32F);
  cv::Mat m;
  blurred.convertTo(m, CV_32F, 1.0 / 255);
  f = f - m.mul(f - 40.0f);
  cv::Mat noise(img.size(), CV_32F);
  cv::randn(noise, 0, 2.0);
  f += noise;
  f.convertTo(img, CV_8U);
  auto r = DetectHoles(img, Range(8, 40));
  REQUIRE(r.ok());
  REQUIRE(r->holes.size() == 1);
  CHECK((r->holes[0].centre_px - Eigen::Vector2d(260, 60)).norm() < 0.05);
  CHECK(r->RejectedCount(RejectReason::kNotCircular) == 4);
}

TEST_CASE("noise: error spread matches the reported sigma", "[detector]") {
  double sum_e2 = 0, sum_s2 = 0;
  int n = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    RenderSpec s = Plate(120, 120);
    s.noise_sigma = 8.0;
    s.blur_sigma_px = 1.6;
    s.seed = seed;
    s.holes.push_back({{59.0 + 0.137 * seed, 61.0 - 0.071 * seed}, 22.0, 22.0, 0, 40});
    auto r = DetectHoles(Render(s), Range(8, 40));
    REQUIRE(r.ok());
    REQUIRE(r->holes.size() == 1);
    const Eigen::Vector2d e = r->holes[0].centre_px - s.holes[0].centre_px;
    sum_e2 += e.squaredNorm() / 2;
    sum_s2 += r->holes[0].sigma_px * r->holes[0].sigma_px;
    ++n;
  }
  const double spread = std::sqrt(sum_e2 / n), sigma = std::sqrt(sum_s2 / n);
  INFO("spread " << spread << " sigma " << sigma);
  CHECK(spread < 0.03);
  // 24 coordinate samples: the spread itself is known to about +-15 %.
  CHECK(spread / sigma > 0.6);
  CHECK(spread / sigma < 1.6);
}

TEST_CASE("uneven light and vignetting do not bias the centre", "[detector]") {
  RenderSpec s = Plate(240, 180);
  s.gradient_fraction = 0.35;
  s.gradient_direction_deg = 30;
  s.vignetting = 0.3;
  s.holes.push_back({{40.4, 40.6}, 18.0, 18.0, 0, 40});
  s.holes.push_back({{190.2, 130.9}, 18.0, 18.0, 0, 40});
  s.holes.push_back({{120.7, 90.1}, 18.0, 18.0, 0, 40});
  auto r = DetectHoles(Render(s), Range(8, 40));
  REQUIRE(r.ok());
  REQUIRE(r->holes.size() == 3);
  for (const RenderHole& t : s.holes) {
    const DetectedHole* h = Near(*r, t.centre_px);
    REQUIRE(h);
    CHECK((h->centre_px - t.centre_px).norm() < 0.02);
  }
}

TEST_CASE("bright holes: polarity bright and auto find them, dark does not", "[detector]") {
  RenderSpec s = Plate(160, 120);
  s.background = 50;
  s.holes.push_back({{80.25, 60.75}, 20.0, 20.0, 0, 210});
  const cv::Mat img = Render(s);
  for (HolePolarity p : {HolePolarity::kBright, HolePolarity::kAuto}) {
    HoleDetectorOptions o = Range(8, 40);
    o.polarity = p;
    auto r = DetectHoles(img, o);
    REQUIRE(r.ok());
    REQUIRE(r->holes.size() == 1);
    CHECK(r->holes[0].polarity == HolePolarity::kBright);
    CHECK((r->holes[0].centre_px - s.holes[0].centre_px).norm() < 0.02);
  }
  HoleDetectorOptions dark = Range(8, 40);
  dark.polarity = HolePolarity::kDark;
  auto r = DetectHoles(img, dark);
  REQUIRE(r.ok());
  CHECK(r->holes.empty());
  CHECK(ParseHolePolarity("bright").value() == HolePolarity::kBright);
  CHECK_FALSE(ParseHolePolarity("grey").ok());
}

TEST_CASE("ROI: only holes inside it, in full-image pixels, and holes cut by the ROI are partial",
          "[detector]") {
  RenderSpec s = Plate(240, 160);
  s.holes.push_back({{60.4, 80.3}, 18.0, 18.0, 0, 40});
  s.holes.push_back({{170.6, 70.2}, 18.0, 18.0, 0, 40});
  const cv::Mat img = Render(s);
  HoleDetectorOptions o = Range(8, 40);
  o.roi = cv::Rect(120, 20, 110, 110);
  auto r = DetectHoles(img, o);
  REQUIRE(r.ok());
  REQUIRE(r->holes.size() == 1);
  CHECK((r->holes[0].centre_px - s.holes[1].centre_px).norm() < 0.02);
  o.roi = cv::Rect(70, 20, 160, 120);  // cuts the first hole
  r = DetectHoles(img, o);
  REQUIRE(r.ok());
  REQUIRE(r->holes.size() == 1);
  CHECK(r->RejectedCount(RejectReason::kPartialAtBorder) == 1);
}

TEST_CASE("radius range and contrast limits", "[detector]") {
  RenderSpec s = Plate(200, 120);
  s.holes.push_back({{50.0, 60.0}, 8.0, 8.0, 0, 40});      // too small for min 10
  s.holes.push_back({{140.0, 60.0}, 25.0, 25.0, 0, 172});  // contrast 8 < 15
  const cv::Mat img = Render(s);
  auto r = DetectHoles(img, Range(10, 40));
  REQUIRE(r.ok());
  CHECK(r->holes.empty());
  CHECK(r->RejectedCount(RejectReason::kRadiusOutOfRange) == 1);
  auto r2 = DetectHoles(img, Range(5, 40));
  REQUIRE(r2.ok());
  CHECK(r2->holes.size() == 1);
}

TEST_CASE("a plate without holes gives an empty list", "[detector]") {
  RenderSpec s = Plate(400, 300);
  s.noise_sigma = 8;
  s.gradient_fraction = 0.35;
  s.vignetting = 0.3;
  auto r = DetectHoles(Render(s), Range(8, 60));
  REQUIRE(r.ok());
  CHECK(r->holes.empty());
  // Uniform black image and uniform white image.
  auto black = DetectHoles(cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)), Range(8, 40));
  REQUIRE(black.ok());
  CHECK(black->holes.empty());
  auto white = DetectHoles(cv::Mat(100, 100, CV_8UC1, cv::Scalar(255)), Range(8, 40));
  REQUIRE(white.ok());
  CHECK(white->holes.empty());
  // Smaller than the smallest hole.
  auto tiny = DetectHoles(cv::Mat(3, 2, CV_8UC1, cv::Scalar(100)), Range(8, 40));
  REQUIRE(tiny.ok());
  CHECK(tiny->holes.empty());
}

TEST_CASE("bad input is an error with a message, never a crash", "[detector]") {
  const cv::Mat ok(50, 50, CV_8UC1, cv::Scalar(128));
  auto expect_error = [](const Result<HoleDetectionSummary>& r) {
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == ErrorCode::kInvalidArgument);
    CHECK_FALSE(r.error().message.empty());
  };
  expect_error(DetectHoles(cv::Mat(), {}));
  expect_error(DetectHoles(cv::Mat(50, 50, CV_8UC3, cv::Scalar(1, 2, 3)), {}));
  expect_error(DetectHoles(cv::Mat(50, 50, CV_32FC1, cv::Scalar(0.5)), {}));
  expect_error(DetectHoles(cv::Mat(50, 50, CV_16UC1, cv::Scalar(500)), {}));
  HoleDetectorOptions o;
  o.roi = cv::Rect(40, 40, 20, 20);
  expect_error(DetectHoles(ok, o));
  o.roi = cv::Rect(-1, 0, 10, 10);
  expect_error(DetectHoles(ok, o));
  o.roi = cv::Rect(10, 10, 0, 5);
  expect_error(DetectHoles(ok, o));
  o = {};
  o.min_radius_px = std::nan("");
  expect_error(DetectHoles(ok, o));
  o = Range(20, 10);
  expect_error(DetectHoles(ok, o));
  o = {};
  o.max_radius_px = std::numeric_limits<double>::infinity();
  expect_error(DetectHoles(ok, o));
  o = {};
  o.min_contrast_grey = -1;
  expect_error(DetectHoles(ok, o));
  o = {};
  o.min_axis_ratio = 0;
  expect_error(DetectHoles(ok, o));
  o = {};
  o.polarity = static_cast<HolePolarity>(7);
  expect_error(DetectHoles(ok, o));
}

TEST_CASE("image sizes that are not a multiple of the working scale", "[detector]") {
  // 4 px working scale (min radius 12): the last 1..3 columns and rows are not in the coarse image.
  for (auto [w, h] : {std::pair{203, 157}, std::pair{201, 158}, std::pair{199, 155}}) {
    RenderSpec s = Plate(w, h);
    s.holes.push_back({{w - 24.3, h - 23.8}, 13.0, 13.0, 0, 40});  // complete, near the corner
    s.holes.push_back({{40.2, 40.7}, 13.0, 13.0, 0, 40});
    auto r = DetectHoles(Render(s), Range(12, 30));
    REQUIRE(r.ok());
    CHECK(r->holes.size() == 2);
    HoleDetectorOptions o = Range(12, 30);
    o.roi = cv::Rect(1, 2, w - 2, h - 3);
    auto r2 = DetectHoles(Render(s), o);
    REQUIRE(r2.ok());
    CHECK(r2->holes.size() == 2);
  }
}

TEST_CASE("holes close to each other do not disturb each other", "[detector]") {
  RenderSpec s = Plate(200, 120);
  s.holes.push_back({{70.3, 60.2}, 20.0, 20.0, 0, 40});
  s.holes.push_back({{115.9, 60.7}, 20.0, 20.0, 0, 40});  // 5.6 px gap
  auto r = DetectHoles(Render(s), Range(8, 40));
  REQUIRE(r.ok());
  REQUIRE(r->holes.size() == 2);
  for (const RenderHole& t : s.holes) {
    const DetectedHole* h = Near(*r, t.centre_px);
    REQUIRE(h);
    CHECK((h->centre_px - t.centre_px).norm() < 0.05);
  }
}

TEST_CASE("crisp dots on a saturated background: clipped pixels do not make a hole 'not circular'",
          "[detector]") {
  // Black dots on a white background exposed beyond 255 (clipped at 0 and 255) with edges sharper
  // than a pixel, as a crisp anti-aliased render or an over-exposed back-lit plate gives: a 7 x 5
  // grid of radius 9 px, also gamma-encoded (2.2) as image tools write anti-aliased edges. Issue
  // 14 reports 0 of 44 found on a third-party render of this kind; these renders do not reproduce
  // it (all found, centres within 0.01 px): the test pins that.
  for (const auto& [blur, bg, hole, gamma] :
       {std::tuple{0.2, 330.0, -60.0, 1.0}, std::tuple{0.3, 255.0, 0.0, 1.0},
        std::tuple{0.5, 400.0, -100.0, 1.0}, std::tuple{0.7, 900.0, -400.0, 1.0},
        std::tuple{0.2, 255.0, 0.0, 2.2}, std::tuple{0.5, 255.0, 0.0, 2.2},
        std::tuple{1.0, 255.0, 0.0, 2.2}}) {
    RenderSpec s = Plate(420, 320);
    s.blur_sigma_px = blur;
    s.background = bg;
    s.noise_sigma = 0;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 5; ++j)
        s.holes.push_back({{40.37 + 55.1 * i, 42.81 + 58.3 * j}, 9.0, 9.0, 0, hole});
    double worst_residual = 0, worst_error = 0;
    cv::Mat img = Render(s);
    if (gamma != 1.0) {
      // An sRGB-like encoding of the linear render (as image tools write anti-aliased edges).
      auto lin = RenderExpectedImage(s);
      REQUIRE(lin.ok());
      img.create(lin->size(), CV_8UC1);
      for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) {
          const double v = std::clamp(lin->at<double>(y, x) / 255.0, 0.0, 1.0);
          img.at<uint8_t>(y, x) =
              static_cast<uint8_t>(std::lround(255.0 * std::pow(v, 1.0 / gamma)));
        }
    }
    auto r = DetectHoles(img, Range(5, 15));
    REQUIRE(r.ok());
    INFO("gamma " << gamma << " blur " << blur << " background " << bg << " hole " << hole
                  << ": found " << r->holes.size() << ", rejected " << r->rejected.size());
    CHECK(r->holes.size() == s.holes.size());
    for (const RenderHole& t : s.holes) {
      const DetectedHole* h = Near(*r, t.centre_px);
      REQUIRE(h);
      CHECK((h->centre_px - t.centre_px).norm() < 0.05);
      // Gamma and an asymmetric clip move the 50 % grey level of an edge: the radius is as the
      // image shows it (8.79 px at 900 / -400, 8.56 px with gamma 2.2 and blur 0.5).
      CHECK(h->radius_px == Approx(t.a_px).margin(gamma == 1.0 ? 0.3 : 1.0));
      CHECK(std::isfinite(h->sigma_px));
      worst_residual = std::max(worst_residual, h->residual_grey);
      worst_error = std::max(worst_error, (h->centre_px - t.centre_px).norm());
    }
    // The edge model is not clipped; a clipped edge is fitted as a sharper one (residual up to
    // ~4 grey at 400 / -100). Censoring the clipped pixels in the fit was tried (2026-12-22): it
    // lowered that residual to 0.4 grey but lost 6 of 35 holes at 900 / -400, where almost every
    // band pixel is clipped and the levels and the blur are no longer determined.
    // Measured (2026-12-22): worst residual 3.7 / 0.5 / 4.0 / 3.6 grey and worst centre error
    // 0.009 / 0.002 / 0.008 / 0.034 px for the linear cases, 1.8 / 0.7 / 0.8 grey and <= 0.002 px
    // with gamma.
    CHECK(worst_residual < 6.0);
    CHECK(worst_error < 0.05);
  }
}

namespace {

// Issue 14 conditions on a small plate (see bench/vision_sets.cpp for the benchmark versions).
enum class Effect {
  kBlur02,
  kGamma,
  kJpeg75,
  kJpeg50,
  kHighlight,
  kText,
  kRing,
  kBurr,
  kCrisp,
  kAnamorphic
};

const char* EffectName(Effect e) {
  switch (e) {
    case Effect::kBlur02:
      return "blur 0.2";
    case Effect::kGamma:
      return "gamma 2.2";
    case Effect::kJpeg75:
      return "jpeg 75";
    case Effect::kJpeg50:
      return "jpeg 50";
    case Effect::kHighlight:
      return "highlight";
    case Effect::kText:
      return "text";
    case Effect::kRing:
      return "chamfer ring";
    case Effect::kBurr:
      return "burr ring";
    case Effect::kCrisp:
      return "crisp saturated";
    case Effect::kAnamorphic:
      return "anamorphic";
  }
  return "?";
}

RenderSpec EffectPlate(Effect e, uint64_t seed) {
  RenderSpec s = Plate(340, 240);
  s.seed = seed;
  const double jx = 0.113 * seed, jy = -0.071 * seed;
  s.holes.push_back({{90.3 + jx, 120.6 + jy}, 24.0, 24.0, 0, 40});
  s.holes.push_back({{250.8 - jy, 110.2 + jx}, 21.0, 21.0, 0, 50});
  switch (e) {
    case Effect::kBlur02:
      s.blur_sigma_px = 0.2;
      break;
    case Effect::kGamma:
      s.gamma = 2.2;
      break;
    case Effect::kJpeg75:
      s.jpeg_quality = 75;
      break;
    case Effect::kJpeg50:
      s.jpeg_quality = 50;
      break;
    case Effect::kHighlight:
      s.highlights.push_back({{170.0, 60.0 + seed}, 9.0, 110.0});  // clips at 255
      s.highlights.push_back({{150.0, 190.0}, 6.0, 60.0});
      break;
    case Effect::kText:
      s.texts.push_back({"P1 O8", {125.0, 205.0}, 1.3, 3, 35.0});
      s.texts.push_back({"B0", {130.0, 60.0}, 1.6, 4, 40.0});
      break;
    case Effect::kRing:
    case Effect::kBurr:
      for (RenderHole& h : s.holes) {
        h.ring_width_px = 3.0 + 0.3 * seed;
        h.ring_grey = e == Effect::kRing ? 110 : 225;
      }
      break;
    case Effect::kCrisp:
      s.blur_sigma_px = 0.3;
      s.background = 330;
      for (RenderHole& h : s.holes) h.grey = -60;
      break;
    case Effect::kAnamorphic:
      for (RenderHole& h : s.holes) h.b_px *= 0.5;
      break;
  }
  return s;
}

}  // namespace

TEST_CASE("issue 14 effects: every complete hole is found within 4 sigma of its true centre",
          "[detector][issue14]") {
  for (Effect e :
       {Effect::kBlur02, Effect::kGamma, Effect::kJpeg75, Effect::kJpeg50, Effect::kHighlight,
        Effect::kText, Effect::kRing, Effect::kBurr, Effect::kCrisp, Effect::kAnamorphic}) {
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      const RenderSpec s = EffectPlate(e, seed);
      HoleDetectorOptions o = Range(8, 40);
      if (e == Effect::kAnamorphic) o.min_axis_ratio = 0.4;
      auto r = DetectHoles(Render(s), o);
      REQUIRE(r.ok());
      INFO(EffectName(e) << " seed " << seed << ": " << r->message);
      CHECK(r->holes.size() == s.holes.size());
      for (const RenderHole& t : s.holes) {
        const DetectedHole* h = Near(*r, t.centre_px);
        REQUIRE(h);
        const Eigen::Vector2d err = h->centre_px - t.centre_px;
        INFO("error " << err.transpose() << " sigma " << h->sigma_px);
        CHECK(h->sigma_px > 0);
        CHECK(h->sigma_px < 0.05);
        // 4 sigma plus a small bias bound (model errors the sigma cannot see: JPEG blocks,
        // gamma, clipping).
        CHECK(std::abs(err.x()) < 4 * h->sigma_px + 0.01);
        CHECK(std::abs(err.y()) < 4 * h->sigma_px + 0.01);
        if (e == Effect::kRing || e == Effect::kBurr) {
          // The hole inside the ring, not the ring.
          CHECK(h->radius_px == Approx(t.a_px).margin(0.3));
        }
      }
    }
  }
}

TEST_CASE("printed glyphs beside holes are rejected as not a hole", "[detector][issue14]") {
  RenderSpec s = Plate(420, 200);
  s.holes.push_back({{60.4, 100.3}, 22.0, 22.0, 0, 40});
  // Round glyphs of hole size, with holes in them (O, 0, 8, B, D, P) or concave (C, S, 2).
  s.texts.push_back({"O0 8B", {110.0, 80.0}, 1.6, 4, 40.0});
  s.texts.push_back({"DP C2", {110.0, 170.0}, 1.6, 4, 40.0});
  auto r = DetectHoles(Render(s), Range(8, 40));
  REQUIRE(r.ok());
  INFO(r->message);
  REQUIRE(r->holes.size() == 1);
  CHECK((r->holes[0].centre_px - s.holes[0].centre_px).norm() < 0.05);
  int not_a_hole = r->RejectedCount(RejectReason::kNotAHole);
  CHECK(not_a_hole >= 6);
  CHECK(std::string(RejectReasonName(RejectReason::kNotAHole)) == "not_a_hole");
}

TEST_CASE("chamfer and burr rings: the hole inside is found, the ring rejected as a ring",
          "[detector][issue14]") {
  for (double ring_grey : {110.0, 140.0, 230.0}) {
    RenderSpec s = Plate(300, 160);
    s.holes.push_back({{80.37, 80.61}, 25.0, 25.0, 0, 40});
    s.holes.push_back({{210.2, 79.4}, 22.0, 18.0, 30, 40});
    for (RenderHole& h : s.holes) {
      h.ring_width_px = 3.5;
      h.ring_grey = ring_grey;
    }
    auto r = DetectHoles(Render(s), Range(8, 40));
    REQUIRE(r.ok());
    INFO("ring grey " << ring_grey << ": " << r->message);
    REQUIRE(r->holes.size() == 2);
    CHECK(r->RejectedCount(RejectReason::kRing) >= 2);
    CHECK(std::string(RejectReasonName(RejectReason::kRing)) == "ring");
    for (const RenderHole& t : s.holes) {
      const DetectedHole* h = Near(*r, t.centre_px);
      REQUIRE(h);
      CHECK((h->centre_px - t.centre_px).norm() < 0.03);
      CHECK(h->semi_major_px == Approx(t.a_px).margin(0.3));
      CHECK(h->semi_minor_px == Approx(t.b_px).margin(0.3));
    }
  }
}

TEST_CASE("clipped pixels: a saturated background biases neither the centre nor the sigma",
          "[detector][issue14]") {
  // Noisy holes on a plate exposed at 1.3x full scale: nearly the whole plate side of every edge
  // is clipped at 255. Over 12 seeds the errors scatter as the stated sigma says, around zero.
  double sum_e2 = 0, sum_s2 = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  int n = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    RenderSpec s = Plate(140, 140);
    s.background = 330;
    s.noise_sigma = 6;
    s.blur_sigma_px = 1.2;
    s.seed = seed;
    s.holes.push_back({{69.0 + 0.137 * seed, 71.0 - 0.071 * seed}, 24.0, 24.0, 0, 30});
    auto r = DetectHoles(Render(s), Range(8, 40));
    REQUIRE(r.ok());
    REQUIRE(r->holes.size() == 1);
    const Eigen::Vector2d e = r->holes[0].centre_px - s.holes[0].centre_px;
    mean += e;
    sum_e2 += e.squaredNorm() / 2;
    sum_s2 += r->holes[0].sigma_px * r->holes[0].sigma_px;
    ++n;
  }
  mean /= n;
  const double spread = std::sqrt(sum_e2 / n), sigma = std::sqrt(sum_s2 / n);
  INFO("mean error " << mean.transpose() << " spread " << spread << " sigma " << sigma);
  CHECK(mean.norm() < 3 * sigma / std::sqrt(n) + 0.005);
  CHECK(spread / sigma > 0.6);
  CHECK(spread / sigma < 1.6);
}

TEST_CASE(
    "crisp saturated dots: the centre reaches the bound of a detector that estimates the gain",
    "[detector][issue14]") {
  // The benchmark's crisp set in small: plate 300-360 and hole -80..-40 before clipping, blur
  // 0.3, noise 2, 16 seeds. Only edge pixels are unclipped, so the local gain the fit estimates
  // is told from a centre shift by them alone: the bound with the gain slopes estimated (CRB_g)
  // is about 1.9x the known-gain one, and the fit reaches CRB_g (docs/VISION.md, "Cramer-Rao
  // bound"). The RMS of 32 coordinates has a standard error of about 13 %.
  double sum_e2 = 0, sum_s2 = 0, sum_crb = 0, sum_crb_g = 0;
  int n = 0;
  for (uint64_t seed = 1; seed <= 16; ++seed) {
    RenderSpec s = Plate(140, 140);
    s.background = 300 + 3.7 * seed;
    s.blur_sigma_px = 0.3;
    s.seed = seed;
    s.holes.push_back({{69.0 + 0.137 * seed, 71.0 - 0.071 * seed},
                       28.0 + 0.5 * seed,
                       28.0 + 0.5 * seed,
                       0,
                       -80.0 + 2.5 * seed});
    auto r = DetectHoles(Render(s), Range(15, 50));
    REQUIRE(r.ok());
    REQUIRE(r->holes.size() == 1);
    auto crb = HoleCentreCramerRaoBound(s, 0);
    auto crb_g = HoleCentreCramerRaoBound(s, 0, {.estimate_gain_slopes = true});
    REQUIRE(crb.ok());
    REQUIRE(crb_g.ok());
    sum_e2 += (r->holes[0].centre_px - s.holes[0].centre_px).squaredNorm();
    sum_s2 += 2 * r->holes[0].sigma_px * r->holes[0].sigma_px;
    sum_crb += crb->trace();
    sum_crb_g += crb_g->trace();
    ++n;
  }
  const double rms = std::sqrt(sum_e2 / n), sigma = std::sqrt(sum_s2 / n);
  const double bound = std::sqrt(sum_crb / n), bound_g = std::sqrt(sum_crb_g / n);
  INFO("radial RMS " << rms << " sigma " << sigma << " CRB " << bound << " CRB_g " << bound_g);
  CHECK(bound_g / bound > 1.5);
  CHECK(rms / bound_g < 1.45);
  CHECK(rms / bound_g > 0.6);
  // What the fit says it can reach is the bound it reaches (within 15 %).
  CHECK(sigma / bound_g > 0.9);
  CHECK(sigma / bound_g < 1.15);
}

TEST_CASE("JPEG and gamma: the stated sigma matches the scatter over seeds",
          "[detector][issue14]") {
  for (Effect e : {Effect::kJpeg75, Effect::kJpeg50, Effect::kGamma}) {
    double sum_e2 = 0, sum_s2 = 0;
    int n = 0;
    for (uint64_t seed = 1; seed <= 12; ++seed) {
      RenderSpec s = Plate(120, 120);
      s.noise_sigma = 4;
      s.seed = seed;
      s.gamma = e == Effect::kGamma ? 2.2 : 1.0;
      s.jpeg_quality = e == Effect::kJpeg75 ? 75 : e == Effect::kJpeg50 ? 50 : 0;
      s.holes.push_back({{59.0 + 0.137 * seed, 61.0 - 0.071 * seed}, 22.0, 22.0, 0, 40});
      auto r = DetectHoles(Render(s), Range(8, 40));
      REQUIRE(r.ok());
      REQUIRE(r->holes.size() == 1);
      const Eigen::Vector2d err = r->holes[0].centre_px - s.holes[0].centre_px;
      sum_e2 += err.squaredNorm() / 2;
      sum_s2 += r->holes[0].sigma_px * r->holes[0].sigma_px;
      ++n;
    }
    const double spread = std::sqrt(sum_e2 / n), sigma = std::sqrt(sum_s2 / n);
    INFO(EffectName(e) << ": spread " << spread << " sigma " << sigma);
    CHECK(spread < 0.03);
    CHECK(spread / sigma > 0.5);
    CHECK(spread / sigma < 1.7);
  }
}

TEST_CASE("specular highlights are not reported as bright holes", "[detector][issue14]") {
  RenderSpec s = Plate(300, 200);
  s.holes.push_back({{80.3, 100.6}, 22.0, 22.0, 0, 40});
  for (auto [x, y, sg, amp] :
       {std::tuple{200.0, 60.0, 8.0, 120.0}, std::tuple{220.0, 150.0, 12.0, 70.0},
        std::tuple{150.0, 100.0, 6.0, 200.0}}) {
    s.highlights.push_back({{x, y}, sg, amp});
  }
  HoleDetectorOptions o = Range(5, 40);
  o.polarity = HolePolarity::kAuto;
  auto r = DetectHoles(Render(s), o);
  REQUIRE(r.ok());
  INFO(r->message);
  REQUIRE(r->holes.size() == 1);
  CHECK(r->holes[0].polarity == HolePolarity::kDark);
  CHECK((r->holes[0].centre_px - s.holes[0].centre_px).norm() < 0.03);
}

TEST_CASE("default options: small holes found with the coarse stage at half resolution",
          "[detector][issue14]") {
  // The default minimum radius of 5 px: the coarse stage works on 2x2 block means (2.5 working
  // px for the smallest hole); the fit is at full resolution.
  RenderSpec s = Plate(320, 240);
  s.holes.push_back({{60.37, 70.81}, 5.4, 5.4, 0, 40});
  s.holes.push_back({{160.12, 120.55}, 7.0, 6.3, 25, 50});
  s.holes.push_back({{250.71, 170.26}, 40.0, 40.0, 0, 40});
  auto r = DetectHoles(Render(s), HoleDetectorOptions{});
  REQUIRE(r.ok());
  INFO(r->message);
  REQUIRE(r->holes.size() == 3);
  for (const RenderHole& t : s.holes) {
    const DetectedHole* h = Near(*r, t.centre_px);
    REQUIRE(h);
    CHECK((h->centre_px - t.centre_px).norm() < 0.05);
    CHECK(h->radius_px == Approx(std::sqrt(t.a_px * t.b_px)).margin(0.1));
  }
}

TEST_CASE("stripes and a ramp (the fake GigE camera's frame) give no hole", "[detector][issue14]") {
  // The diagonal ramp arv-fake-gv-camera sends: (x + y + frame) % 255. Its dark and bright
  // stripes are blobs far from any ellipse: rejected from their outline moments.
  cv::Mat ramp(600, 800, CV_8UC1);
  for (int y = 0; y < ramp.rows; ++y)
    for (int x = 0; x < ramp.cols; ++x)
      ramp.at<uint8_t>(y, x) = static_cast<uint8_t>((x + y) % 255);
  auto r = DetectHoles(ramp, HoleDetectorOptions{});
  REQUIRE(r.ok());
  CHECK(r->holes.empty());
  // A hole beside a long dark stripe (a plate edge) is found; the stripe is not circular.
  RenderSpec s = Plate(400, 300);
  s.holes.push_back({{300.4, 150.7}, 30.0, 30.0, 0, 40});
  cv::Mat img = Render(s);
  cv::rectangle(img, cv::Rect(20, 20, 12, 260), cv::Scalar(40), cv::FILLED);
  auto r2 = DetectHoles(img, Range(8, 40));
  REQUIRE(r2.ok());
  REQUIRE(r2->holes.size() == 1);
  CHECK((r2->holes[0].centre_px - s.holes[0].centre_px).norm() < 0.05);
  CHECK(r2->RejectedCount(RejectReason::kNotCircular) >= 1);
}

}  // namespace drillcal
