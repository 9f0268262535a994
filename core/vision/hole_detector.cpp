#include "core/vision/hole_detector.h"

#include "core/vision/edge_model_fit.h"
#include "core/vision/hole_candidates.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace drillcal {
namespace {

constexpr int kMaxFittedCandidates = 2000;

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool Finite(double v) { return std::isfinite(v); }

RejectedCandidate Rejected(const HoleCandidate& c, const cv::Point& offset, RejectReason reason) {
  RejectedCandidate r;
  r.reason = reason;
  r.centre_px = c.centre_px + Eigen::Vector2d(offset.x, offset.y);
  r.radius_px = std::sqrt(c.a_px * c.b_px);
  return r;
}

// Result of refining one candidate.
struct Outcome {
  bool accepted = false;
  DetectedHole hole;
  RejectReason reason = RejectReason::kFitFailed;
};

Outcome Reject(RejectReason why) {
  Outcome o;
  o.reason = why;
  return o;
}

// Fits the edge model to one candidate in a local window and applies the acceptance tests.
Outcome Refine(const cv::Mat& img, const CandidateSet& cs, const HoleCandidate& c,
               const HoleDetectorOptions& options, double noise, const cv::Point& offset) {
  const int d = cs.scale;
  // Local window around the candidate; other blobs are masked out (dilated by one working px).
  const double reach = c.a_px + 8.0 + 3.0 * d;
  cv::Rect win(static_cast<int>(std::floor(c.centre_px.x() - reach)),
               static_cast<int>(std::floor(c.centre_px.y() - reach)),
               static_cast<int>(2 * reach + 2), static_cast<int>(2 * reach + 2));
  win &= cv::Rect(0, 0, img.cols, img.rows);
  // Working pixels under the window (the label image may stop up to d - 1 px short of the ROI).
  const int lx0 = std::min(win.x / d, cs.labels.cols - 1),
            ly0 = std::min(win.y / d, cs.labels.rows - 1);
  const int lx1 = std::min((win.x + win.width - 1) / d, cs.labels.cols - 1);
  const int ly1 = std::min((win.y + win.height - 1) / d, cs.labels.rows - 1);
  const cv::Rect wwin(lx0, ly0, lx1 - lx0 + 1, ly1 - ly0 + 1);
  cv::Mat others = (cs.labels(wwin) != 0) & (cs.labels(wwin) != c.label);
  cv::dilate(others, others, cv::Mat(), cv::Point(-1, -1), 1);
  cv::Mat exclude(win.size(), CV_8UC1);
  for (int y = 0; y < win.height; ++y) {
    const uint8_t* src = others.ptr<uint8_t>(std::min((win.y + y) / d, ly1) - ly0);
    uint8_t* dst = exclude.ptr<uint8_t>(y);
    for (int x = 0; x < win.width; ++x) dst[x] = src[std::min((win.x + x) / d, lx1) - lx0];
  }

  const Eigen::Vector2d c_local = c.centre_px - Eigen::Vector2d(win.x, win.y);
  EdgeModel init = options.fit_ellipse ? EdgeModel::Ellipse(c_local, c.a_px, c.b_px, c.angle_deg)
                                       : EdgeModel::Circle(c_local, std::sqrt(c.a_px * c.b_px));
  init.edge_sigma_px = 1.2;
  init.background = c.background;
  init.hole = c.hole;
  EdgeFitOptions fo;
  fo.ellipse = options.fit_ellipse;
  fo.initial_error_px = 0.5 * d + 1.5;
  // The border of the ROI counts as a border: the whole edge band must be inside it.
  const cv::Rect bounds(-win.x, -win.y, img.cols, img.rows);
  Result<EdgeFitSummary> fit = FitEdgeModel(img(win), init, bounds, exclude, fo);
  if (!fit) return Reject(RejectReason::kFitFailed);
  const EdgeModel& m = fit->model;
  double a, b, ang;
  if (!m.Axes(a, b, ang)) return Reject(RejectReason::kFitFailed);
  const Eigen::Vector2d centre_roi = m.centre_px + Eigen::Vector2d(win.x, win.y);
  const double contrast =
      c.polarity == HolePolarity::kDark ? m.background - m.hole : m.hole - m.background;
  const double s = m.edge_sigma_px;
  // A blurred convex boundary's 50 % line lies s^2 / (2 r) inside the true edge.
  const double r_fit = std::sqrt(a * b), curvature = s * s / (2.0 * r_fit);
  const double r = r_fit + curvature;
  if ((centre_roi - c.centre_px).norm() > std::max(2.0 * d + 2.0, 0.5 * r) || s > 0.5 * r) {
    return Reject(RejectReason::kFitFailed);
  }
  if (fit->band_clipped) return Reject(RejectReason::kPartialAtBorder);
  if (!(contrast >= options.min_contrast_grey)) return Reject(RejectReason::kLowContrast);
  if (r < options.min_radius_px || r > options.max_radius_px)
    return Reject(RejectReason::kRadiusOutOfRange);
  const double allowed2 = 1.44 * noise * noise + std::pow(options.max_model_error * contrast, 2);
  if (b / a < options.min_axis_ratio || fit->residual_rms * fit->residual_rms > allowed2) {
    return Reject(RejectReason::kNotCircular);
  }
  Outcome o;
  o.accepted = true;
  DetectedHole& h = o.hole;
  h.centre_px = centre_roi + Eigen::Vector2d(offset.x, offset.y);
  h.radius_px = r;
  h.semi_major_px = a + curvature;
  h.semi_minor_px = b + curvature;
  h.angle_deg = ang;
  h.score = fit->explained;
  h.sigma_px = fit->centre_sigma_px;
  h.centre_covariance_px2 = fit->centre_covariance_px2;
  h.contrast_grey = contrast;
  h.edge_sigma_px = s;
  h.residual_grey = fit->residual_rms;
  h.polarity = c.polarity;
  h.pixels = fit->pixels;
  return o;
}

}  // namespace

const char* HolePolarityName(HolePolarity p) {
  switch (p) {
    case HolePolarity::kDark:
      return "dark";
    case HolePolarity::kBright:
      return "bright";
    case HolePolarity::kAuto:
      return "auto";
  }
  return "?";
}

Result<HolePolarity> ParseHolePolarity(const std::string& text) {
  if (text == "dark") return HolePolarity::kDark;
  if (text == "bright") return HolePolarity::kBright;
  if (text == "auto") return HolePolarity::kAuto;
  return MakeError(ErrorCode::kInvalidArgument,
                   "polarity must be dark, bright or auto, got '" + text + "'");
}

const char* RejectReasonName(RejectReason r) {
  switch (r) {
    case RejectReason::kPartialAtBorder:
      return "partial_at_border";
    case RejectReason::kNotCircular:
      return "not_circular";
    case RejectReason::kRadiusOutOfRange:
      return "radius_out_of_range";
    case RejectReason::kLowContrast:
      return "low_contrast";
    case RejectReason::kFitFailed:
      return "fit_failed";
  }
  return "?";
}

int HoleDetectionSummary::RejectedCount(RejectReason reason) const {
  return static_cast<int>(
      std::count_if(rejected.begin(), rejected.end(),
                    [reason](const RejectedCandidate& r) { return r.reason == reason; }));
}

Status HoleDetectorOptions::Validate() const {
  if (!(Finite(min_radius_px) && Finite(max_radius_px) && min_radius_px >= 2 &&
        max_radius_px <= 5000 && min_radius_px <= max_radius_px)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "hole detector: radius range must satisfy 2 <= min <= max <= 5000 px, got " +
                         Num(min_radius_px) + ".." + Num(max_radius_px));
  }
  if (polarity != HolePolarity::kDark && polarity != HolePolarity::kBright &&
      polarity != HolePolarity::kAuto) {
    return MakeError(ErrorCode::kInvalidArgument, "hole detector: unknown polarity");
  }
  if (roi.width < 0 || roi.height < 0 ||
      (roi != cv::Rect() && (roi.width == 0 || roi.height == 0))) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "hole detector: the region of interest has no area");
  }
  if (!(Finite(min_contrast_grey) && min_contrast_grey > 0 && min_contrast_grey <= 255)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "hole detector: minimum contrast must be in (0, 255] grey levels, got " +
                         Num(min_contrast_grey));
  }
  if (!(Finite(min_axis_ratio) && min_axis_ratio > 0 && min_axis_ratio <= 1)) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        "hole detector: minimum axis ratio must be in (0, 1], got " + Num(min_axis_ratio));
  }
  if (!(Finite(max_model_error) && max_model_error >= 0 && max_model_error <= 1)) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        "hole detector: maximum model error must be in [0, 1], got " + Num(max_model_error));
  }
  return Ok{};
}

double EstimateNoiseSigma(const cv::Mat& grey, const cv::Rect& roi_in) {
  if (grey.empty() || grey.type() != CV_8UC1) return 0;
  const cv::Rect roi = roi_in == cv::Rect() ? cv::Rect(0, 0, grey.cols, grey.rows)
                                            : roi_in & cv::Rect(0, 0, grey.cols, grey.rows);
  if (roi.width < 3 || roi.height < 3) return 0;
  // |[1 -2 1; -2 4 -2; 1 -2 1] * I| has standard deviation 6 sigma on flat noise; its median is
  // robust against the few edge pixels. A sparse grid of pixels is enough on large images.
  std::vector<int> hist(16 * 255 + 1, 0);
  long n = 0;
  const int step = roi.width * roi.height > 200000 ? 2 : 1;
  for (int y = roi.y + 1; y < roi.y + roi.height - 1; y += 2 * step) {
    const uint8_t* a = grey.ptr<uint8_t>(y - 1);
    const uint8_t* b = grey.ptr<uint8_t>(y);
    const uint8_t* c = grey.ptr<uint8_t>(y + 1);
    for (int x = roi.x + 1; x < roi.x + roi.width - 1; x += step) {
      const int v = a[x - 1] - 2 * a[x] + a[x + 1] - 2 * (b[x - 1] - 2 * b[x] + b[x + 1]) +
                    c[x - 1] - 2 * c[x] + c[x + 1];
      ++hist[std::abs(v)];
      ++n;
    }
  }
  // Median of |v| with linear interpolation inside the integer bin [k - 0.5, k + 0.5].
  const double half = 0.5 * n;
  long cum = 0;
  double median = 0;
  for (size_t k = 0; k < hist.size(); ++k) {
    if (cum + hist[k] >= half) {
      const double lo = k == 0 ? 0.0 : k - 0.5, width = k == 0 ? 0.5 : 1.0;
      median = lo + width * (half - cum) / std::max(1, hist[k]);
      break;
    }
    cum += hist[k];
  }
  return median / (0.6745 * 6.0);
}

Result<HoleDetectionSummary> DetectHoles(const cv::Mat& grey, const HoleDetectorOptions& options) {
  if (grey.empty())
    return MakeError(ErrorCode::kInvalidArgument, "hole detector: the image is empty");
  if (grey.type() != CV_8UC1) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "hole detector: expects an 8-bit single-channel grey image, got " +
                         std::to_string(grey.channels()) + " channel(s) of depth " +
                         std::to_string(grey.depth()));
  }
  if (Status st = options.Validate(); !st) return st.error();
  const cv::Rect image_rect(0, 0, grey.cols, grey.rows);
  const cv::Rect roi = options.roi == cv::Rect() ? image_rect : options.roi;
  if ((roi & image_rect) != roi) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "hole detector: the region of interest " + std::to_string(roi.x) + "," +
                         std::to_string(roi.y) + "," + std::to_string(roi.width) + "," +
                         std::to_string(roi.height) + " is not inside the " +
                         std::to_string(grey.cols) + "x" + std::to_string(grey.rows) + " image");
  }
  HoleDetectionSummary sum;
  const cv::Mat img = grey(roi);
  const cv::Point offset = roi.tl();
  // Quantisation alone gives 1/sqrt(12) grey.
  sum.noise_sigma_grey = std::max(EstimateNoiseSigma(img), 0.29);

  const CandidateSet cs = FindHoleCandidates(img, options, sum.noise_sigma_grey);
  std::vector<int> to_fit;
  for (int k = 0; k < static_cast<int>(cs.candidates.size()); ++k) {
    const HoleCandidate& c = cs.candidates[k];
    if (c.rejected) {
      sum.rejected.push_back(Rejected(c, offset, c.reason));
    } else if (static_cast<int>(to_fit.size()) < kMaxFittedCandidates) {
      to_fit.push_back(k);
    }
  }
  const bool truncated = to_fit.size() < static_cast<size_t>(std::count_if(
                                             cs.candidates.begin(), cs.candidates.end(),
                                             [](const HoleCandidate& c) { return !c.rejected; }));
  // The candidates are independent: refine them in parallel.
  std::vector<Outcome> outcomes(to_fit.size());
  cv::parallel_for_(cv::Range(0, static_cast<int>(to_fit.size())), [&](const cv::Range& range) {
    for (int q = range.start; q < range.end; ++q) {
      outcomes[q] =
          Refine(img, cs, cs.candidates[to_fit[q]], options, sum.noise_sigma_grey, offset);
    }
  });
  std::vector<DetectedHole> found;
  for (size_t q = 0; q < outcomes.size(); ++q) {
    if (outcomes[q].accepted) {
      found.push_back(outcomes[q].hole);
    } else {
      sum.rejected.push_back(Rejected(cs.candidates[to_fit[q]], offset, outcomes[q].reason));
    }
  }
  // Both polarities may report the same hole (auto): keep the better fit.
  std::sort(found.begin(), found.end(),
            [](const DetectedHole& x, const DetectedHole& y) { return x.score > y.score; });
  for (const DetectedHole& h : found) {
    const bool dup = std::any_of(sum.holes.begin(), sum.holes.end(), [&](const DetectedHole& k) {
      return (k.centre_px - h.centre_px).norm() < 0.5 * std::min(k.radius_px, h.radius_px);
    });
    if (!dup) sum.holes.push_back(h);
  }
  std::sort(sum.holes.begin(), sum.holes.end(), [](const DetectedHole& x, const DetectedHole& y) {
    return std::pair(x.centre_px.y(), x.centre_px.x()) <
           std::pair(y.centre_px.y(), y.centre_px.x());
  });
  sum.message = std::to_string(sum.holes.size()) + " hole(s) found, " +
                std::to_string(sum.rejected.size()) + " candidate(s) rejected";
  if (truncated) {
    sum.message += "; only the first " + std::to_string(kMaxFittedCandidates) +
                   " candidates were fitted (too many blobs)";
  }
  return sum;
}

}  // namespace drillcal
