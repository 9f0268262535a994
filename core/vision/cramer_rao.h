#pragma once

#include "core/common/result.h"
#include "core/vision/render.h"

#include <Eigen/Core>

namespace drillcal {

// Fisher information about the mean mu of one pixel y = clamp(mu + e, lo, hi), e ~ N(0, sd^2)
// (a censored, "Tobit" normal), in units of 1 / sd^2: 1 far from both limits, 0 deep in
// clipping, in between near a limit (the chance of being clipped depends on mu). NaN unless
// sd > 0, hi > lo and mu is finite.
double CensoredGaussianInformation(double mu, double sd, double lo, double hi);

struct CramerRaoOptions {
  // The two slopes of a local linear gain (illumination) across the hole are nuisance
  // parameters too, as in the detector's fit: the bound of a detector that does not know the
  // illumination, over the same window (the hole plus 6 blur + 2.5 px). Where the plate and the
  // hole are clipped only the edge pixels tell the gain from a centre shift, and this bound is
  // 1.8x the known-gain one (`crisp` set); elsewhere 1.01-1.03x.
  bool estimate_gain_slopes = false;
};

// Cramer-Rao lower bound of the centre of hole `index` under the image model of `spec`
// (docs/VISION.md, "Cramer-Rao bound"): inverse Fisher information of the expected pixel values
// with respect to (centre x, centre y, shape, hole grey, plate grey) for Gaussian noise of variance
// noise_sigma^2 + 1/12 (rounding). Shape is the radius for a circle, (a, b, angle) for an ellipse.
// Pixels clipped at 0 / 255 are modelled (CensoredGaussianInformation: a pixel deep in clipping
// carries no information, one near the limit part of it). Returns the 2x2 centre block, px^2.
// Other holes, highlights, text, gamma and JPEG are ignored (the bound's image is the linear one).
Result<Eigen::Matrix2d> HoleCentreCramerRaoBound(const RenderSpec& spec, int index,
                                                 const CramerRaoOptions& options = {});

}  // namespace drillcal
