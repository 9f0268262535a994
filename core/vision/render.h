#pragma once

#include "core/common/result.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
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
  // Checks sizes, finite values, positive semi-axes, disjoint holes (by circumscribed circles).
  Status Validate() const;
};

// Illumination gain of the model at a point, px (1 at the image centre without vignetting).
double IlluminationGain(const RenderSpec& spec, double x_px, double y_px);

// Fraction of hole `index` seen by pixel (x, y) through the optics: the ellipse indicator convolved
// with the Gaussian PSF and integrated over the unit pixel square, in [0, 1]. Exact to ~1e-9.
double HoleCoverage(const RenderSpec& spec, int index, int x, int y);

// Noise-free expected image of the model (CV_64FC1 grey levels, not rounded, not clipped).
Result<cv::Mat> RenderExpectedImage(const RenderSpec& spec);

// Coverage of one hole over a pixel window (CV_64FC1, window.size()), pixels outside the image 0.
cv::Mat RenderHoleCoverage(const RenderSpec& spec, int index, const cv::Rect& window);

// The synthetic camera image: expected image + seeded Gaussian noise, rounded and clipped to
// 0..255 (CV_8UC1).
Result<cv::Mat> RenderHoleImage(const RenderSpec& spec);

}  // namespace drillcal
