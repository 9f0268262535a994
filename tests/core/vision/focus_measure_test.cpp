#include "core/vision/focus_measure.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

using namespace drillcal;

TEST_CASE("variance of Laplacian ranks a sharp image above a blurred one") {
  cv::Mat sharp(120, 160, CV_8UC1, cv::Scalar(60));
  cv::rectangle(sharp, cv::Rect(40, 30, 60, 50), cv::Scalar(200), cv::FILLED);
  cv::Mat blurred;
  cv::GaussianBlur(sharp, blurred, cv::Size(0, 0), 3.0);
  const double s = VarianceOfLaplacian(sharp);
  const double b = VarianceOfLaplacian(blurred);
  CHECK(s > 4 * b);
  CHECK(b > 0);
  CHECK(VarianceOfLaplacian(cv::Mat(120, 160, CV_8UC1, cv::Scalar(90))) == 0);
  CHECK(VarianceOfLaplacian(cv::Mat()) == -1);
  CHECK(VarianceOfLaplacian(cv::Mat(10, 10, CV_32FC1)) == -1);
  CHECK(VarianceOfLaplacian(sharp, cv::Rect(150, 100, 50, 50)) == -1);  // outside the image
  CHECK(VarianceOfLaplacian(sharp, cv::Rect(0, 0, 20, 20)) == 0);       // flat corner
}
