#pragma once

#include "core/common/result.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace drillcal {

// One hole of a synthetic image: a filled ellipse in pixels (OpenCV convention: the centre of the
// top-left pixel is (0, 0)); a circle when a_px == b_px.
struct RenderHole {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // exact ground-truth centre, px
  double a_px = 10;      // semi-axis along the direction angle_deg, px (> 0)
  double b_px = 10;      // the other semi-axis, px (> 0)
  double angle_deg = 0;  // direction of the a axis from image +x towards image +y, degrees
  double grey = 40;      // scene grey level inside the hole (before illumination gain)
  // Chamfer or burr: a ring of grey `ring_grey` between this ellipse and the ellipse of semi-axes
  // a + ring_width_px, b + ring_width_px (same centre and angle), rendered with the same exact
  // coverage (outer ellipse minus the hole). No ring when ring_width_px == 0.
  double ring_width_px = 0;  // px (>= 0)
  double ring_grey = 110;    // scene grey level of the ring (before illumination gain)
};

// A specular highlight: a bright Gaussian spot added to the light reaching the sensor (after the
// illumination gain, before gamma; it may exceed 255 and clip).
struct RenderHighlight {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  double sigma_px = 6;     // standard deviation of the spot, px (> 0)
  double amplitude = 120;  // grey levels added at the spot centre
};

// Printed text on the plate (cv::putText, Hershey simplex, antialiased glyphs), painted over the
// plate in the scene (before the optics blur and the illumination gain).
struct RenderText {
  std::string text;
  Eigen::Vector2d origin_px = Eigen::Vector2d::Zero();  // bottom-left corner of the text, px
  double scale = 1.0;                                   // cv::putText font scale (> 0)
  int thickness = 2;                                    // stroke thickness, px (>= 1)
  double grey = 40;                                     // scene grey level of the ink
};

// Everything that defines a synthetic grey image (see docs/VISION.md, "Image model").
struct RenderSpec {
  int width = 640, height = 480;  // image size, px
  double background = 180;        // scene grey level of the plate (before illumination gain)
  std::vector<RenderHole> holes;  // disjoint holes painted over the plate
  double blur_sigma_px = 1.0;     // optics blur: standard deviation of a Gaussian PSF, px (>= 0)
  double noise_sigma = 0;         // additive Gaussian noise, grey levels (>= 0), before rounding
  double gradient_fraction =
      0;  // illumination gain varies linearly by this fraction across the image
  double gradient_direction_deg =
      0;                  // direction of increasing light, from image +x towards +y, degrees
  double vignetting = 0;  // gain loss at the image corners, fraction in [0, 1)
  uint64_t seed = 1;      // seed of the noise generator (same seed, same image)
  std::vector<RenderHighlight> highlights;  // specular spots (none by default)
  std::vector<RenderText> texts;            // printed text (none by default)
  // Camera gamma: the expected image v is encoded as 255 (max(v, 0) / 255)^(1 / gamma) before
  // noise and quantisation (1 = linear, the default; 2.2 an sRGB-like encoding).
  double gamma = 1.0;
  // JPEG compression of the quantised image at this quality (1..100; 0 = none, the default).
  int jpeg_quality = 0;
  // Checks sizes, finite values, positive semi-axes, disjoint holes (by circumscribed circles).
  Status Validate() const;
};

// Illumination gain of the model at a point, px (1 at the image centre without vignetting).
double IlluminationGain(const RenderSpec& spec, double x_px, double y_px);

// Fraction of hole `index` seen by pixel (x, y) through the optics: the ellipse indicator convolved
// with the Gaussian PSF and integrated over the unit pixel square, in [0, 1]. Exact to ~1e-9.
double HoleCoverage(const RenderSpec& spec, int index, int x, int y);

// Noise-free expected image of the model (CV_64FC1 grey levels, not rounded, not clipped): holes,
// rings and text in the scene, blurred and pixel-integrated, times the illumination gain, plus the
// highlights; linear (gamma is applied by RenderHoleImage).
Result<cv::Mat> RenderExpectedImage(const RenderSpec& spec);

// Coverage of one hole over a pixel window (CV_64FC1, window.size()), pixels outside the image 0.
cv::Mat RenderHoleCoverage(const RenderSpec& spec, int index, const cv::Rect& window);

// The synthetic camera image: expected image, gamma-encoded, + seeded Gaussian noise, rounded and
// clipped to 0..255 (CV_8UC1), then JPEG-compressed when jpeg_quality > 0.
Result<cv::Mat> RenderHoleImage(const RenderSpec& spec);

}  // namespace drillcal
