#pragma once

#include <opencv2/core.hpp>

namespace drillcal {

// Focus/contrast indicator of the live view: variance of the 3x3 Laplacian of a grey image
// (CV_8UC1; CV_8UC3 is converted to grey) over `roi` (empty = whole image), grey levels^2.
// Larger is sharper; only comparable between images of the same scene. Returns -1 for an empty or
// unsupported image or an ROI outside the image.
double VarianceOfLaplacian(const cv::Mat& image, const cv::Rect& roi = cv::Rect());

}  // namespace drillcal
