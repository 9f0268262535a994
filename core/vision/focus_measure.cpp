#include "core/vision/focus_measure.h"

#include <opencv2/imgproc.hpp>

namespace drillcal {

double VarianceOfLaplacian(const cv::Mat& image, const cv::Rect& roi) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    return -1;
  cv::Rect r = roi.empty() ? cv::Rect(0, 0, image.cols, image.rows) : roi;
  if ((r & cv::Rect(0, 0, image.cols, image.rows)) != r || r.width < 3 || r.height < 3) return -1;
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image(r), grey, cv::COLOR_BGR2GRAY);
  else
    grey = image(r);
  cv::Mat lap;
  cv::Laplacian(grey, lap, CV_32F, 1);
  cv::Scalar mean, stddev;
  cv::meanStdDev(lap, mean, stddev);
  return stddev[0] * stddev[0];
}

}  // namespace drillcal
