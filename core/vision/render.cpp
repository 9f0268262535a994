#include "core/vision/render.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace drillcal {
namespace {

// 8-point Gauss-Legendre rule on [-1, 1].
constexpr double kGlNodes[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                0.7966664774136267,  0.9602898564975363};
constexpr double kGlWeights[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                  0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                  0.2223810344533745, 0.1012285362903763};
// Kernel support is truncated at this many PSF sigmas (Gaussian tail 1e-9).
constexpr double kTailSigmas = 6.0;

double Phi(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }
double SmallPhi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2 * std::numbers::pi); }
// Antiderivative of Phi: psi(z) = z Phi(z) + phi(z).
double Psi(double z) { return z * Phi(z) + SmallPhi(z); }

// 1D pixel kernel: Gaussian PSF convolved with the unit box of a pixel, evaluated at offset u (px).
struct PixelKernel {
  double sigma;
  double k(double u) const {
    if (sigma <= 0) return std::abs(u) < 0.5 ? 1.0 : 0.0;
    return Phi((u + 0.5) / sigma) - Phi((u - 0.5) / sigma);
  }
  // Integral of k from -infinity to u.
  double H(double u) const {
    if (sigma <= 0) return std::clamp(u + 0.5, 0.0, 1.0);
    if (u > 0.5 + kTailSigmas * sigma) return 1.0;
    if (u < -0.5 - kTailSigmas * sigma) return 0.0;
    return sigma * (Psi((u + 0.5) / sigma) - Psi((u - 0.5) / sigma));
  }
  // Half-width beyond which k is zero (to 1e-9).
  double reach() const { return 0.5 + kTailSigmas * std::max(sigma, 0.0); }
};

bool Finite(double v) { return std::isfinite(v); }

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

Status RenderSpec::Validate() const {
  if (width < 1 || height < 1 || width > 20000 || height > 20000) {
    return MakeError(ErrorCode::kInvalidArgument, "render: image size " + std::to_string(width) +
                                                      "x" + std::to_string(height) +
                                                      " is outside 1..20000 px");
  }
  if (!Finite(background))
    return MakeError(ErrorCode::kInvalidArgument, "render: background grey level is not finite");
  if (!(Finite(blur_sigma_px) && blur_sigma_px >= 0 && blur_sigma_px <= 50)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "render: blur sigma must be in 0..50 px, got " + Num(blur_sigma_px));
  }
  if (!(Finite(noise_sigma) && noise_sigma >= 0)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "render: noise sigma must be >= 0, got " + Num(noise_sigma));
  }
  if (!(Finite(gradient_fraction) && gradient_fraction >= 0 && gradient_fraction < 2)) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        "render: illumination gradient fraction must be in [0, 2), got " + Num(gradient_fraction));
  }
  if (!Finite(gradient_direction_deg)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "render: illumination gradient direction is not finite");
  }
  if (!(Finite(vignetting) && vignetting >= 0 && vignetting < 1)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "render: vignetting must be in [0, 1), got " + Num(vignetting));
  }
  for (size_t i = 0; i < holes.size(); ++i) {
    const RenderHole& h = holes[i];
    const std::string name = "render: hole " + std::to_string(i);
    if (!h.centre_px.allFinite() || !Finite(h.angle_deg) || !Finite(h.grey)) {
      return MakeError(ErrorCode::kInvalidArgument,
                       name + " has a non-finite centre, angle or grey level");
    }
    if (!(Finite(h.a_px) && Finite(h.b_px) && h.a_px > 0 && h.b_px > 0 && h.a_px < 1e5 &&
          h.b_px < 1e5)) {
      return MakeError(
          ErrorCode::kInvalidArgument,
          name + " semi-axes must be in (0, 1e5) px, got " + Num(h.a_px) + ", " + Num(h.b_px));
    }
    if (!(Finite(h.ring_width_px) && h.ring_width_px >= 0 && h.ring_width_px < 1e4 &&
          Finite(h.ring_grey))) {
      return MakeError(ErrorCode::kInvalidArgument,
                       name + " ring width must be in [0, 1e4) px and its grey level finite, got " +
                           Num(h.ring_width_px));
    }
  }
  for (size_t i = 0; i < highlights.size(); ++i) {
    const RenderHighlight& g = highlights[i];
    if (!g.centre_px.allFinite() || !Finite(g.amplitude) ||
        !(Finite(g.sigma_px) && g.sigma_px > 0 && g.sigma_px < 1e4)) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "render: highlight " + std::to_string(i) +
                           " needs a finite centre and amplitude and a sigma in (0, 1e4) px");
    }
  }
  for (size_t i = 0; i < texts.size(); ++i) {
    const RenderText& t = texts[i];
    if (!t.origin_px.allFinite() || !Finite(t.grey) ||
        !(Finite(t.scale) && t.scale > 0 && t.scale <= 50) || t.thickness < 1 ||
        t.thickness > 100) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "render: text " + std::to_string(i) +
                           " needs a finite origin and grey, a scale in (0, 50] and a thickness "
                           "in 1..100 px");
    }
  }
  if (!(Finite(gamma) && gamma >= 0.1 && gamma <= 10)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "render: gamma must be in 0.1..10, got " + Num(gamma));
  }
  if (jpeg_quality < 0 || jpeg_quality > 100) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "render: JPEG quality must be 1..100 (0 = no compression), got " +
                         std::to_string(jpeg_quality));
  }
  for (size_t i = 0; i < holes.size(); ++i) {
    for (size_t j = i + 1; j < holes.size(); ++j) {
      const double ri = std::max(holes[i].a_px, holes[i].b_px) + holes[i].ring_width_px,
                   rj = std::max(holes[j].a_px, holes[j].b_px) + holes[j].ring_width_px;
      if ((holes[i].centre_px - holes[j].centre_px).norm() < ri + rj) {
        return MakeError(ErrorCode::kInvalidArgument,
                         "render: holes " + std::to_string(i) + " and " + std::to_string(j) +
                             " may overlap (their circumscribed circles do)");
      }
    }
  }
  return Ok{};
}

double IlluminationGain(const RenderSpec& spec, double x_px, double y_px) {
  const double xc = 0.5 * (spec.width - 1), yc = 0.5 * (spec.height - 1);
  const double th = spec.gradient_direction_deg * std::numbers::pi / 180.0;
  const double dx = std::cos(th), dy = std::sin(th);
  const double extent = std::abs(dx) * (spec.width - 1) + std::abs(dy) * (spec.height - 1);
  const double proj =
      extent > 0 ? ((x_px - xc) * dx + (y_px - yc) * dy) / extent : 0.0;  // -0.5..0.5
  const double half_diag2 = xc * xc + yc * yc;
  const double rho2 =
      half_diag2 > 0 ? ((x_px - xc) * (x_px - xc) + (y_px - yc) * (y_px - yc)) / half_diag2 : 0.0;
  return (1.0 + spec.gradient_fraction * proj) * (1.0 - spec.vignetting * rho2);
}

namespace {

// Coverage of the ellipse of `h` (its ring ignored) through a PSF of `blur` px over `window`.
cv::Mat EllipseCoverage(const RenderHole& h, double blur, const cv::Rect& window) {
  cv::Mat cov(window.height, window.width, CV_64FC1, cv::Scalar(0));
  const PixelKernel ker{blur};
  const double reach = ker.reach();

  // Quadratic form of the ellipse: q(v) = A vx^2 + 2 B vx vy + C vy^2 = 1 on the boundary.
  const double th = h.angle_deg * std::numbers::pi / 180.0;
  const double c = std::cos(th), s = std::sin(th);
  const double ia2 = 1.0 / (h.a_px * h.a_px), ib2 = 1.0 / (h.b_px * h.b_px);
  const double A = c * c * ia2 + s * s * ib2, B = c * s * (ia2 - ib2),
               C = s * s * ia2 + c * c * ib2;
  const double W = std::sqrt(C / (A * C - B * B));   // half extent in x
  const double Hy = std::sqrt(A / (A * C - B * B));  // half extent in y
  const double sqrtC = std::sqrt(C);
  const double cx = h.centre_px.x(), cy = h.centre_px.y();

  // Panels in t (x = cx + W sin t): break at every pixel border x = k + 0.5 and keep each panel
  // shorter than max(sigma, 0.2) px in x and in the chord end points.
  std::vector<double> breaks;
  breaks.push_back(-std::numbers::pi / 2);
  for (double xb = std::ceil(cx - W - 0.5) + 0.5; xb < cx + W; xb += 1.0) {
    if (xb > cx - W) breaks.push_back(std::asin(std::clamp((xb - cx) / W, -1.0, 1.0)));
  }
  // And where a chord end crosses a pixel border y = k + 0.5: ylo = cy - Hy sin(t + phi0),
  // yhi = cy + Hy sin(phi0 - t).
  const double phi0 = std::atan2(sqrtC, B * W);
  auto add_break = [&](double t) {
    for (double tt : {t - 2 * std::numbers::pi, t, t + 2 * std::numbers::pi}) {
      if (tt > -std::numbers::pi / 2 && tt < std::numbers::pi / 2) breaks.push_back(tt);
    }
  };
  for (double yb = std::ceil(cy - Hy - 0.5) + 0.5; yb < cy + Hy; yb += 1.0) {
    if (yb <= cy - Hy) continue;
    const double z = std::clamp((yb - cy) / Hy, -1.0, 1.0), as = std::asin(z);
    add_break(-as - phi0);                    // ylo = yb
    add_break(std::numbers::pi + as - phi0);  // ylo = yb
    add_break(phi0 - as);                     // yhi = yb
    add_break(phi0 - std::numbers::pi + as);  // yhi = yb
  }
  breaks.push_back(std::numbers::pi / 2);
  std::sort(breaks.begin(), breaks.end());
  const double dt_max = std::max(ker.sigma, 0.2) / std::max(W, Hy);

  std::vector<double> kx, cy_col;
  for (size_t p = 0; p + 1 < breaks.size(); ++p) {
    const double t0 = breaks[p], t1 = breaks[p + 1];
    if (t1 <= t0) continue;
    const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / dt_max)));
    const double dt = (t1 - t0) / n;
    for (int k = 0; k < n; ++k) {
      const double ta = t0 + k * dt;
      for (int g = 0; g < 8; ++g) {
        const double t = ta + 0.5 * dt * (kGlNodes[g] + 1.0);
        const double st = std::sin(t), ct = std::cos(t);
        const double w = 0.5 * dt * kGlWeights[g] * W * ct;  // dx = W cos t dt
        if (w <= 0) continue;
        const double x = cx + W * st;
        const double ylo = cy + (-B * W * st - sqrtC * ct) / C;
        const double yhi = cy + (-B * W * st + sqrtC * ct) / C;
        // Columns reached by the kernel.
        const int px0 = std::max(window.x, static_cast<int>(std::ceil(x - reach)));
        const int px1 =
            std::min(window.x + window.width - 1, static_cast<int>(std::floor(x + reach)));
        if (px0 > px1) continue;
        const int py0 = std::max(window.y, static_cast<int>(std::ceil(ylo - reach)));
        const int py1 =
            std::min(window.y + window.height - 1, static_cast<int>(std::floor(yhi + reach)));
        if (py0 > py1) continue;
        kx.resize(px1 - px0 + 1);
        for (int px = px0; px <= px1; ++px) kx[px - px0] = w * ker.k(px - x);
        for (int py = py0; py <= py1; ++py) {
          double col;
          if (py - reach > ylo && py + reach < yhi) {
            col = 1.0;
          } else {
            col = ker.H(py - ylo) - ker.H(py - yhi);
          }
          if (col == 0.0) continue;
          double* row = cov.ptr<double>(py - window.y) - window.x;
          for (int px = px0; px <= px1; ++px) row[px] += col * kx[px - px0];
        }
      }
    }
  }
  return cov;
}

}  // namespace

cv::Mat RenderHoleCoverage(const RenderSpec& spec, int index, const cv::Rect& window) {
  DRILLCAL_CHECK(index >= 0 && index < static_cast<int>(spec.holes.size()));
  return EllipseCoverage(spec.holes[index], spec.blur_sigma_px, window);
}

double HoleCoverage(const RenderSpec& spec, int index, int x, int y) {
  return RenderHoleCoverage(spec, index, cv::Rect(x, y, 1, 1)).at<double>(0, 0);
}

Result<cv::Mat> RenderExpectedImage(const RenderSpec& spec) {
  if (Status st = spec.Validate(); !st) return st.error();
  cv::Mat img(spec.height, spec.width, CV_64FC1, cv::Scalar(spec.background));
  const cv::Rect image_rect(0, 0, spec.width, spec.height);
  const double reach = PixelKernel{spec.blur_sigma_px}.reach();
  for (int i = 0; i < static_cast<int>(spec.holes.size()); ++i) {
    const RenderHole& h = spec.holes[i];
    const double r = std::max(h.a_px, h.b_px) + h.ring_width_px + reach + 1;
    const cv::Rect box(static_cast<int>(std::floor(h.centre_px.x() - r)),
                       static_cast<int>(std::floor(h.centre_px.y() - r)),
                       static_cast<int>(2 * r + 3), static_cast<int>(2 * r + 3));
    const cv::Rect win = box & image_rect;
    if (win.empty()) continue;
    cv::Mat roi = img(win);
    if (h.ring_width_px > 0) {
      // Scene: ring grey inside the outer ellipse, hole grey inside the hole.
      RenderHole outer = h;
      outer.a_px += h.ring_width_px;
      outer.b_px += h.ring_width_px;
      roi += (h.ring_grey - spec.background) * EllipseCoverage(outer, spec.blur_sigma_px, win);
      roi += (h.grey - h.ring_grey) * EllipseCoverage(h, spec.blur_sigma_px, win);
    } else {
      const cv::Mat cov = RenderHoleCoverage(spec, i, win);
      roi += (h.grey - spec.background) * cov;
    }
  }
  // Printed text: antialiased glyph coverage (cv::putText), blurred by the same PSF.
  for (const RenderText& t : spec.texts) {
    int base = 0;
    const cv::Size ts =
        cv::getTextSize(t.text, cv::FONT_HERSHEY_SIMPLEX, t.scale, t.thickness, &base);
    const int m = t.thickness + 2 + static_cast<int>(std::ceil(kTailSigmas * spec.blur_sigma_px));
    const cv::Point org(static_cast<int>(std::lround(t.origin_px.x())),
                        static_cast<int>(std::lround(t.origin_px.y())));
    const cv::Rect box =
        cv::Rect(org.x - m, org.y - ts.height - m, ts.width + 2 * m, ts.height + base + 2 * m) &
        image_rect;
    if (box.empty()) continue;
    cv::Mat mask(box.size(), CV_8UC1, cv::Scalar(0));
    cv::putText(mask, t.text, org - box.tl(), cv::FONT_HERSHEY_SIMPLEX, t.scale, cv::Scalar(255),
                t.thickness, cv::LINE_AA);
    cv::Mat c;
    mask.convertTo(c, CV_64FC1, 1.0 / 255.0);
    if (spec.blur_sigma_px > 0)
      cv::GaussianBlur(c, c, cv::Size(0, 0), spec.blur_sigma_px, spec.blur_sigma_px,
                       cv::BORDER_CONSTANT);
    cv::Mat roi = img(box);
    roi += c.mul(t.grey - roi);
  }
  if (spec.gradient_fraction != 0 || spec.vignetting != 0) {
    for (int y = 0; y < spec.height; ++y) {
      double* row = img.ptr<double>(y);
      for (int x = 0; x < spec.width; ++x) row[x] *= IlluminationGain(spec, x, y);
    }
  }
  for (const RenderHighlight& g : spec.highlights) {
    const double r = kTailSigmas * g.sigma_px + 1;
    const cv::Rect box = cv::Rect(static_cast<int>(std::floor(g.centre_px.x() - r)),
                                  static_cast<int>(std::floor(g.centre_px.y() - r)),
                                  static_cast<int>(2 * r + 2), static_cast<int>(2 * r + 2)) &
                         image_rect;
    const double k = -0.5 / (g.sigma_px * g.sigma_px);
    for (int y = box.y; y < box.y + box.height; ++y) {
      double* row = img.ptr<double>(y);
      const double dy = y - g.centre_px.y();
      for (int x = box.x; x < box.x + box.width; ++x) {
        const double dx = x - g.centre_px.x();
        row[x] += g.amplitude * std::exp(k * (dx * dx + dy * dy));
      }
    }
  }
  return img;
}

Result<cv::Mat> RenderHoleImage(const RenderSpec& spec) {
  Result<cv::Mat> expected = RenderExpectedImage(spec);
  if (!expected) return expected.error();
  cv::Mat out(spec.height, spec.width, CV_8UC1);
  // Portable noise: mt19937_64 with Box-Muller (std::normal_distribution differs between
  // libraries).
  std::mt19937_64 rng(spec.seed);
  const double to_unit = 1.0 / 18446744073709551616.0;  // 2^-64
  bool have_spare = false;
  double spare = 0;
  auto normal = [&]() {
    if (have_spare) {
      have_spare = false;
      return spare;
    }
    double u1 = (static_cast<double>(rng()) + 0.5) * to_unit;
    double u2 = (static_cast<double>(rng()) + 0.5) * to_unit;
    const double r = std::sqrt(-2.0 * std::log(u1)), a = 2.0 * std::numbers::pi * u2;
    spare = r * std::sin(a);
    have_spare = true;
    return r * std::cos(a);
  };
  const bool gamma = spec.gamma != 1.0;
  const double inv_gamma = 1.0 / spec.gamma;
  for (int y = 0; y < spec.height; ++y) {
    const double* src = expected->ptr<double>(y);
    uint8_t* dst = out.ptr<uint8_t>(y);
    for (int x = 0; x < spec.width; ++x) {
      double v = src[x];
      if (gamma) v = 255.0 * std::pow(std::max(v, 0.0) / 255.0, inv_gamma);
      if (spec.noise_sigma > 0) v += spec.noise_sigma * normal();
      dst[x] = static_cast<uint8_t>(std::clamp(std::nearbyint(v), 0.0, 255.0));
    }
  }
  if (spec.jpeg_quality > 0) {
    std::vector<uint8_t> buf;
    if (!cv::imencode(".jpg", out, buf, {cv::IMWRITE_JPEG_QUALITY, spec.jpeg_quality})) {
      return MakeError(ErrorCode::kInternal, "render: JPEG encoding failed");
    }
    cv::Mat dec = cv::imdecode(buf, cv::IMREAD_GRAYSCALE);
    if (dec.empty() || dec.size() != out.size()) {
      return MakeError(ErrorCode::kInternal, "render: JPEG decoding failed");
    }
    out = dec;
  }
  return out;
}

}  // namespace drillcal
