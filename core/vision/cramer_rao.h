#pragma once

#include "core/common/result.h"
#include "core/vision/render.h"

#include <Eigen/Core>

namespace drillcal {

// Cramer-Rao lower bound of the centre of hole `index` under the image model of `spec`
// (docs/VISION.md, "Cramer-Rao bound"): inverse Fisher information of the expected pixel values
// with respect to (centre x, centre y, shape, hole grey, plate grey) for Gaussian noise of variance
// noise_sigma^2 + 1/12 (rounding). Shape is the radius for a circle, (a, b, angle) for an ellipse.
// Pixels clipped at 0 / 255 are modelled (censored Gaussian: a pixel deep in clipping carries no
// information, one near the limit part of it). Returns the 2x2 centre block, px^2. Other holes,
// highlights, text, gamma and JPEG are ignored (the bound's image is the linear one).
Result<Eigen::Matrix2d> HoleCentreCramerRaoBound(const RenderSpec& spec, int index);

}  // namespace drillcal
