#pragma once

#include "core/common/result.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace drillcal {

// Whether holes are darker or brighter than the plate around them.
enum class HolePolarity { kDark, kBright, kAuto };

// "dark" / "bright" / "auto".
const char* HolePolarityName(HolePolarity p);
// Parses "dark" / "bright" / "auto".
Result<HolePolarity> ParseHolePolarity(const std::string& text);

// What the hole detector looks for (defaults suit a 1600x1200 plate image).
struct HoleDetectorOptions {
  double min_radius_px = 5;    // smallest hole radius (equivalent circle sqrt(a b)), px
  double max_radius_px = 150;  // largest hole radius, px
  HolePolarity polarity =
      HolePolarity::kAuto;        // dark holes on a bright plate, bright holes, or both
  cv::Rect roi;                   // region of interest in image px; empty = whole image
  double min_contrast_grey = 15;  // smallest |hole - plate| grey difference of a hole
  double min_axis_ratio = 0.5;    // smallest minor/major axis ratio (tilted views show ellipses)
  double max_model_error = 0.04;  // largest RMS misfit beyond noise, as a fraction of the contrast
  bool fit_ellipse = true;        // refine a general ellipse; false: a circle
  // Checks ranges, finite values, min <= max.
  Status Validate() const;
};

// One detected hole, image pixels (OpenCV convention: centre of the top-left pixel is (0, 0)).
struct DetectedHole {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // sub-pixel centre, image px
  double radius_px = 0;                                 // equivalent circle radius sqrt(a b), px
  double semi_major_px = 0;                             // ellipse semi-axes a >= b, px
  double semi_minor_px = 0;
  double angle_deg = 0;  // direction of the major axis from image +x towards +y, [0, 180)
  double score =
      0;  // fit quality in [0, 1]: share of the edge-band grey variance the model explains
  double sigma_px = 0;  // standard uncertainty of each centre coordinate, px (from the fit)
  Eigen::Matrix2d centre_covariance_px2 =
      Eigen::Matrix2d::Zero();                  // covariance of the centre, px^2
  double contrast_grey = 0;                     // |hole - plate| grey difference at the centre
  double edge_sigma_px = 0;                     // fitted edge blur (optics and pixel size), px
  double residual_grey = 0;                     // RMS misfit over the edge band, grey levels
  HolePolarity polarity = HolePolarity::kDark;  // kDark or kBright
  int pixels = 0;                               // pixels used in the refinement
};

// Why a candidate blob was not reported as a hole.
enum class RejectReason {
  kPartialAtBorder,
  kNotCircular,
  kRadiusOutOfRange,
  kLowContrast,
  kFitFailed,
  kNotAHole,  // a glyph or other shape that is not a hole: a blob with holes in it, a concave
              // outline, or a soft spot (a specular highlight) whose edge is not an optics edge
  kRing       // a chamfer or burr ring around a detected hole (the hole inside is reported)
};

// Every reason, in enum order (for counts and JSON).
inline constexpr RejectReason kAllRejectReasons[] = {RejectReason::kPartialAtBorder,
                                                     RejectReason::kNotCircular,
                                                     RejectReason::kRadiusOutOfRange,
                                                     RejectReason::kLowContrast,
                                                     RejectReason::kFitFailed,
                                                     RejectReason::kNotAHole,
                                                     RejectReason::kRing};

// "partial_at_border", "not_circular", "radius_out_of_range", "low_contrast", "fit_failed",
// "not_a_hole", "ring".
const char* RejectReasonName(RejectReason r);

// One rejected candidate, for diagnostics and overlays.
struct RejectedCandidate {
  RejectReason reason = RejectReason::kFitFailed;
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  // approximate, image px
  double radius_px = 0;                                 // approximate, px
};

// Everything the detector found in one image.
struct HoleDetectionSummary {
  std::vector<DetectedHole> holes;          // sorted by y, then x
  std::vector<RejectedCandidate> rejected;  // blobs that looked like holes but failed a test
  double noise_sigma_grey = 0;              // estimated image noise, grey levels
  std::string message;                      // one-line summary
  // Number of rejected candidates for one reason.
  int RejectedCount(RejectReason reason) const;
};

// Finds every complete hole in `grey` (CV_8UC1) inside options.roi: coarse blobs, then a
// least-squares fit of a blurred-ellipse model to the edge grey levels (docs/VISION.md).
// Bad input (empty image, wrong type, ROI outside the image, invalid options) is an Error; an image
// without holes is an empty list.
Result<HoleDetectionSummary> DetectHoles(const cv::Mat& grey, const HoleDetectorOptions& options);

// Robust estimate of the additive noise of a grey image, grey levels (median of a Laplacian-type
// operator, Immerkaer 1996), over `roi` (empty = whole image).
double EstimateNoiseSigma(const cv::Mat& grey, const cv::Rect& roi = cv::Rect());

}  // namespace drillcal
