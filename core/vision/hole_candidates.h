#pragma once

#include "core/vision/hole_detector.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vector>

namespace drillcal {

// Internal to the hole detector: the coarse stage (docs/VISION.md, "Coarse stage").

// One blob of the coarse stage, in the coordinates of the ROI image at full resolution.
struct HoleCandidate {
  HolePolarity polarity = HolePolarity::kDark;  // kDark or kBright
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();
  double a_px = 0, b_px = 0, angle_deg = 0;  // ellipse fitted to the blob outline
  double background = 0, hole = 0;           // grey levels of the plate and the hole interior
  int label = 0;                             // index + 1 in the label image
  bool rejected = false;
  RejectReason reason = RejectReason::kFitFailed;
};

// Candidates of both polarities plus a label image (CV_32SC1, size of the working image) and
// the working scale (full-resolution px per working px).
struct CandidateSet {
  std::vector<HoleCandidate> candidates;
  cv::Mat labels;
  int scale = 1;
};

// Finds dark and/or bright blobs of plausible size in `roi_image` (CV_8UC1); candidates that are
// cut by the image border, far too large or clearly not elliptical are returned already rejected.
CandidateSet FindHoleCandidates(const cv::Mat& roi_image, const HoleDetectorOptions& options,
                                double noise_sigma);

}  // namespace drillcal
