#include "core/vision/hole_candidates.h"

#include <climits>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace drillcal {
namespace {

// Background of the plate at working resolution: a median filter on a coarse copy (a hole of the
// largest radius is 1 px there), 4 hole radii wide, which removes dark and bright holes alike
// while keeping large structures. 8-bit in, 8-bit out.
cv::Mat EstimateBackground(const cv::Mat& work, double max_radius_work) {
  // A coarse pixel per largest hole radius: the 5 x 5 median (OpenCV's fast sorting network;
  // larger kernels take most of the coarse stage's time) spans 4 radii.
  // (At least 16 coarse pixels across the smaller side, so that small images keep a background.)
  const int f = std::max(1, std::min(static_cast<int>(std::ceil(max_radius_work)),
                                     std::min(work.cols, work.rows) / 16));
  // Block means over whole f x f blocks (OpenCV's integer-factor area resize; a non-integer
  // factor takes its general path, 10x slower); the last partial blocks are covered by
  // replicating the border when the background is resized back.
  const int cw = std::max(1, work.cols / f), ch = std::max(1, work.rows / f);
  cv::Mat coarse;
  if (f > 1) {
    cv::resize(work(cv::Rect(0, 0, cw * f, ch * f)), coarse, cv::Size(cw, ch), 0, 0,
               cv::INTER_AREA);
  } else {
    coarse = work;
  }
  const cv::Mat& coarse8 = coarse;
  int ks = 2 * static_cast<int>(std::ceil(2.0 * max_radius_work / f)) + 1;
  ks = std::min(ks, 2 * (std::min(coarse8.cols, coarse8.rows) / 2) - 1);
  cv::Mat bg;
  if (ks >= 3) {
    cv::medianBlur(coarse8, bg, ks);
  } else {
    bg = coarse8.clone();
  }
  cv::blur(bg, bg, cv::Size(3, 3), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  if (f > 1) {
    cv::Mat full;
    cv::resize(bg, full, cv::Size(cw * f, ch * f), 0, 0, cv::INTER_LINEAR);
    if (full.size() != work.size()) {
      cv::copyMakeBorder(full, full, 0, work.rows - full.rows, 0, work.cols - full.cols,
                         cv::BORDER_REPLICATE);
    }
    bg = full;
  }
  return bg;
}

// Inverse of the standard normal CDF by bisection (called once per blob).
double InverseNormal(double p) {
  double lo = -8, hi = 8;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::numbers::sqrt2) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A blob that is clearly not a hole: holes in it (more than 3 % of its area) or a concave outline
// (area under 85 % of its convex hull's), as printed glyphs have.
bool Glyph(const std::vector<cv::Point>& contour, double area, double holes_area) {
  if (holes_area > 0.03 * area) return true;
  std::vector<cv::Point> hull;
  cv::convexHull(contour, hull);
  const double hull_area = cv::contourArea(hull);
  return hull_area > 0 && area < 0.85 * hull_area;
}

// A blob whose outline's second moments are those of a far too elongated or far too long shape:
// axis ratio under 0.35 of the smallest allowed (two or three merged holes have 0.45 and 0.29;
// they are split below), or a major semi-axis over 4.5 of the largest radius (four merged
// holes in a row). O(outline) instead of cv::fitEllipse's SVD and the split's blob masks.
bool FarFromEllipse(const std::vector<cv::Point>& contour, double min_axis_ratio,
                    double max_r_work) {
  const cv::Moments mo = cv::moments(contour);
  if (!(mo.m00 > 0)) return false;
  const double sxx = mo.mu20 / mo.m00, syy = mo.mu02 / mo.m00, sxy = mo.mu11 / mo.m00;
  const double mean = 0.5 * (sxx + syy), dev = std::hypot(0.5 * (sxx - syy), sxy);
  const double l1 = mean + dev, l2 = std::max(mean - dev, 0.0);
  if (!(l1 > 0)) return false;
  return std::sqrt(l2 / l1) < 0.35 * min_axis_ratio ||
         2.0 * std::sqrt(l1) > 4.5 * (1.3 * max_r_work + 2.0);
}

}  // namespace

int WorkingScale(double min_radius_px) {
  // At least 3 working px of radius for the smallest hole, at least 2.5 with the 2x reduction
  // (the default 5 px minimum: a full-resolution coarse stage would cost more than the fits).
  const int d = std::clamp(static_cast<int>(std::floor(min_radius_px / 3.0)), 1, 4);
  return min_radius_px >= 5.0 ? std::max(d, 2) : d;
}

cv::Mat CandidateSet::LabelsIn(const cv::Rect& window) const {
  cv::Mat local(window.size(), CV_32SC1, cv::Scalar(0));
  for (const HoleCandidate& c : candidates) {
    if (!c.masks || (c.box & window).empty()) continue;
    cv::drawContours(local, std::vector<std::vector<cv::Point>>{c.outline}, 0, cv::Scalar(c.label),
                     cv::FILLED, cv::LINE_8, cv::noArray(), INT_MAX, -window.tl());
  }
  return local;
}

CandidateSet FindHoleCandidates(const cv::Mat& roi_image, const HoleDetectorOptions& options,
                                double noise_sigma) {
  CandidateSet out;
  out.scale = WorkingScale(options.min_radius_px);
  const int d = out.scale;
  const int ww = roi_image.cols / d, wh = roi_image.rows / d;
  out.working_size = cv::Size(std::max(ww, 0), std::max(wh, 0));
  if (ww < 3 || wh < 3) return out;
  cv::Mat work;
  if (d > 1) {
    cv::resize(roi_image(cv::Rect(0, 0, ww * d, wh * d)), work, cv::Size(ww, wh), 0, 0,
               cv::INTER_AREA);
  } else {
    work = roi_image;  // read only; the filters below see the ROI alone (BORDER_ISOLATED)
  }
  // 8-bit throughout the coarse stage (fast fixed-point filters); the refinement uses the full
  // image.
  cv::Mat smooth;
  cv::GaussianBlur(work, smooth, cv::Size(7, 7), 1.0, 1.0,
                   cv::BORDER_REPLICATE | cv::BORDER_ISOLATED);
  // Noise of the smoothed working image: block mean over d x d, a Gaussian of sigma 1 px, rounding.
  const double noise_work = std::hypot(noise_sigma / d * 0.2821, 0.29);
  const double threshold = std::max(0.5 * options.min_contrast_grey, 5.0 * noise_work);
  const double max_r_work = options.max_radius_px / d;
  const double min_area_work =
      std::max(4.0, std::numbers::pi * std::pow(0.5 * options.min_radius_px / d, 2));

  std::vector<HolePolarity> passes;
  if (options.polarity != HolePolarity::kBright) passes.push_back(HolePolarity::kDark);
  if (options.polarity != HolePolarity::kDark) passes.push_back(HolePolarity::kBright);
  const cv::Mat bg = EstimateBackground(smooth, max_r_work);
  // Examines one blob outline; a blob that is not elliptical is split once at half its depth
  // (neighbouring holes whose blurred edges merge at the low threshold).
  std::function<void(const std::vector<cv::Point>&, HolePolarity, const cv::Mat&, bool, double)>
      consider;
  consider = [&](const std::vector<cv::Point>& contour, HolePolarity pol, const cv::Mat& diff,
                 bool may_split, double holes_area) {
    const double area = cv::contourArea(contour);
    if (area < min_area_work || contour.size() < 6) return;  // noise speck
    HoleCandidate c;
    c.polarity = pol;
    const cv::Rect box = cv::boundingRect(contour);
    const double r_eq = std::sqrt(area / std::numbers::pi) * d;
    c.centre_px = Eigen::Vector2d(box.x + 0.5 * box.width, box.y + 0.5 * box.height) * d;
    c.a_px = c.b_px = r_eq;
    if (r_eq > 1.5 * options.max_radius_px + 2 * d) {
      c.rejected = true;
      c.reason = RejectReason::kRadiusOutOfRange;
    }
    // A blob touching the border may be a complete hole whose low-threshold halo reaches it: fit
    // the outline away from the border and decide once the outline is corrected (below).
    const bool touching =
        box.x <= 0 || box.y <= 0 || box.x + box.width >= ww || box.y + box.height >= wh;
    std::vector<cv::Point> free_points;
    if (touching) {
      for (const cv::Point& p : contour) {
        if (p.x > 0 && p.y > 0 && p.x < ww - 1 && p.y < wh - 1) free_points.push_back(p);
      }
      if (!c.rejected && free_points.size() < 0.6 * contour.size()) {
        c.rejected = true;
        c.reason = RejectReason::kPartialAtBorder;
      }
    }
    const std::vector<cv::Point>& outline = touching ? free_points : contour;
    if (!c.rejected && FarFromEllipse(contour, options.min_axis_ratio, max_r_work)) {
      // A stripe, a plate edge, a wire or a row of many holes: neither fitted nor split.
      c.rejected = true;
      c.reason =
          Glyph(contour, area, holes_area) ? RejectReason::kNotAHole : RejectReason::kNotCircular;
    }
    if (!c.rejected) {
      const cv::RotatedRect e = cv::fitEllipse(outline);
      const double aw = 0.5 * std::max(e.size.width, e.size.height),
                   bw = 0.5 * std::min(e.size.width, e.size.height);
      c.centre_px = Eigen::Vector2d(e.center.x * d + 0.5 * (d - 1), e.center.y * d + 0.5 * (d - 1));
      c.a_px = aw * d;
      c.b_px = bw * d;
      c.angle_deg = e.size.width >= e.size.height ? e.angle : e.angle + 90.0;
      const double fill = touching ? 1.0 : bw > 0 ? area / (std::numbers::pi * aw * bw) : 0;
      // Outline deviation from the fitted ellipse, working px.
      double max_dev = 0;
      const double th = c.angle_deg * std::numbers::pi / 180.0, ct = std::cos(th),
                   st = std::sin(th);
      for (const cv::Point& p : outline) {
        const double dx = p.x - e.center.x, dy = p.y - e.center.y;
        const double u = (dx * ct + dy * st) / std::max(aw, 1e-9),
                     v = (-dx * st + dy * ct) / std::max(bw, 1e-9);
        max_dev = std::max(max_dev, std::abs(std::sqrt(u * u + v * v) - 1.0) * bw);
      }
      const double r_init = std::sqrt(c.a_px * c.b_px);
      if (!(bw > 0) || bw / aw < 0.8 * options.min_axis_ratio || fill < 0.8 || fill > 1.2 ||
          max_dev > 1.5 + 0.15 * bw) {
        if (may_split) {
          // Threshold the blob again at half its depth, inside its own outline.
          cv::Mat blob(box.size(), CV_8UC1, cv::Scalar(0));
          cv::drawContours(blob, std::vector<std::vector<cv::Point>>{contour}, 0, cv::Scalar(255),
                           cv::FILLED, cv::LINE_8, cv::noArray(), 0, -box.tl());
          double depth = 0;
          cv::minMaxLoc(diff(box), nullptr, &depth, nullptr, nullptr, blob);
          cv::Mat inner = (diff(box) > 0.5 * depth) & blob;
          std::vector<std::vector<cv::Point>> parts;
          cv::findContours(inner, parts, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, box.tl());
          if (parts.size() > 1) {
            for (const auto& part : parts) consider(part, pol, diff, false, 0.0);
            return;
          }
        }
        c.rejected = true;
        c.reason =
            Glyph(contour, area, holes_area) ? RejectReason::kNotAHole : RejectReason::kNotCircular;
      } else if (holes_area > 0.03 * area) {
        // Round outline with a hole in it ('O', '0', a washer): not a hole.
        c.rejected = true;
        c.reason = RejectReason::kNotAHole;
      } else if (r_init < 0.7 * options.min_radius_px - d ||
                 r_init > 1.3 * options.max_radius_px + 2 * d) {
        c.rejected = true;
        c.reason = RejectReason::kRadiusOutOfRange;
      }
      // Grey levels: plate from the background estimate, hole from the smoothed interior.
      const int cx = std::clamp(static_cast<int>(std::lround(e.center.x)), 0, ww - 1);
      const int cy = std::clamp(static_cast<int>(std::lround(e.center.y)), 0, wh - 1);
      c.background = bg.at<uint8_t>(cy, cx);
      c.hole = smooth.at<uint8_t>(cy, cx);
      // The outline lies where the blurred edge crosses the threshold, outside the edge when the
      // threshold is below half the depth: move it back by blur * Phi^-1(1 - threshold / depth).
      const double depth = std::abs(c.background - c.hole);
      if (depth > threshold) {
        const double blur = std::sqrt(1.2 * 1.2 + d * d * (1.0 + 1.0 / 12.0));
        // Contour points are the centres of the blob's outermost pixels: half a pixel inside.
        const double shift =
            blur * InverseNormal(1.0 - std::clamp(threshold / depth, 0.02, 0.98)) - 0.5 * d;
        c.a_px = std::max(0.5 * c.a_px, c.a_px - shift);
        c.b_px = std::max(0.5 * c.b_px, c.b_px - shift);
      }
      // The corrected outline must lie inside the image with a pixel to spare.
      const double ext = c.a_px + 1.0;
      if (!c.rejected && touching &&
          (c.centre_px.x() - ext < 0 || c.centre_px.y() - ext < 0 ||
           c.centre_px.x() + ext > roi_image.cols - 1 ||
           c.centre_px.y() + ext > roi_image.rows - 1)) {
        c.rejected = true;
        c.reason = RejectReason::kPartialAtBorder;
      }
    }
    c.label = static_cast<int>(out.candidates.size()) + 1;
    // Large structures (plate edges, shadows) are not masked out of the neighbours' fits.
    c.masks = r_eq <= 1.5 * options.max_radius_px + 2 * d;
    c.box = box;
    c.outline = contour;
    out.candidates.push_back(std::move(c));
  };
  for (HolePolarity pol : passes) {
    cv::Mat diff;  // saturating: only the polarity's side is kept
    cv::subtract(pol == HolePolarity::kDark ? bg : smooth, pol == HolePolarity::kDark ? smooth : bg,
                 diff);
    cv::Mat mask = diff > threshold;
    // Outer outlines and the holes inside them (a glyph like 'o' or 'B' has holes, a hole has
    // none).
    std::vector<std::vector<cv::Point>> contours;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
    for (size_t k = 0; k < contours.size(); ++k) {
      if (hierarchy[k][3] >= 0) continue;  // a hole of another blob
      double holes_area = 0;
      for (int ch = hierarchy[k][2]; ch >= 0; ch = hierarchy[ch][0])
        holes_area += cv::contourArea(contours[ch]);
      consider(contours[k], pol, diff, true, holes_area);
    }
  }
  return out;
}

}  // namespace drillcal
