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
  int label = 0;                             // index + 1 (LabelsIn)
  bool rejected = false;
  RejectReason reason = RejectReason::kFitFailed;
  // The blob's outline and its bounding box, working px; `masks` false for large structures
  // (plate edges, shadows), which are not masked out of the neighbours' fits.
  std::vector<cv::Point> outline;
  cv::Rect box;
  bool masks = true;
};

// Candidates of both polarities and the working scale (full-resolution px per working px).
struct CandidateSet {
  std::vector<HoleCandidate> candidates;
  cv::Size working_size;  // the working image (ROI / scale, rounded down)
  int scale = 1;
  // The label image restricted to `window` (working px, inside the working image): CV_32SC1,
  // each pixel the label of the last candidate whose filled outline covers it (in candidate
  // order), 0 for none. Only the candidates near the window are drawn: no full-size label image
  // is made per frame.
  cv::Mat LabelsIn(const cv::Rect& window) const;
};

// Full-resolution px per working px of the coarse stage for a smallest hole radius.
int WorkingScale(double min_radius_px);

// Finds dark and/or bright blobs of plausible size in `roi_image` (CV_8UC1); candidates that are
// cut by the image border, far too large or clearly not elliptical are returned already rejected.
CandidateSet FindHoleCandidates(const cv::Mat& roi_image, const HoleDetectorOptions& options,
                                double noise_sigma);

}  // namespace drillcal
