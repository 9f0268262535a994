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
  double ring_radius_px = 0;  // > 0: the hole was fitted inside a chamfer / burr ring this wide
};

Outcome Reject(RejectReason why) {
  Outcome o;
  o.reason = why;
  return o;
}

// Whether the blob under a fitted (failed) model is a glyph: the image thresholded half-way
// between the fitted plate and hole levels, the component under the model's centre (or the one
// overlapping the model most) has holes in it or a concave outline (area < 85 % of its convex
// hull's), as printed letters and digits have. Convex shapes (squares, hexagons) are not glyphs.
bool GlyphAtFullResolution(const cv::Mat& local, const EdgeModel& m, HolePolarity pol) {
  const double mid = 0.5 * (m.background + m.hole);
  cv::Mat mask;
  cv::threshold(local, mask, mid, 255,
                pol == HolePolarity::kDark ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY);
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  const cv::Point2f centre(static_cast<float>(m.centre_px.x()),
                           static_cast<float>(m.centre_px.y()));
  int best = -1;
  double best_area = 0;
  for (size_t k = 0; k < contours.size(); ++k) {
    if (hierarchy[k][3] >= 0) continue;
    const double area = cv::contourArea(contours[k]);
    if (area > best_area && cv::pointPolygonTest(contours[k], centre, false) >= 0) {
      best = static_cast<int>(k);
      best_area = area;
    }
  }
  if (best < 0 || best_area < 10) return false;
  double holes = 0;
  for (int ch = hierarchy[best][2]; ch >= 0; ch = hierarchy[ch][0])
    holes += cv::contourArea(contours[ch]);
  if (holes > 0.03 * best_area) return true;
  std::vector<cv::Point> hull;
  cv::convexHull(contours[best], hull);
  return best_area < 0.85 * cv::contourArea(hull);
}

// Fits the edge model to one candidate in a local window and applies the acceptance tests.
Outcome Refine(const cv::Mat& img, const CandidateSet& cs, const HoleCandidate& c,
               const HoleDetectorOptions& options, double noise, const cv::Point& offset) {
  const int d = cs.scale;
  // Local window around the candidate; other blobs are masked out (dilated by one working px).
  const double reach = c.a_px + 9.0 + 3.0 * d;  // the final band's 2 px margin
  cv::Rect win(static_cast<int>(std::floor(c.centre_px.x() - reach)),
               static_cast<int>(std::floor(c.centre_px.y() - reach)),
               static_cast<int>(2 * reach + 2), static_cast<int>(2 * reach + 2));
  win &= cv::Rect(0, 0, img.cols, img.rows);
  // Working pixels under the window (the label image may stop up to d - 1 px short of the ROI).
  const int lx0 = std::min(win.x / d, cs.working_size.width - 1),
            ly0 = std::min(win.y / d, cs.working_size.height - 1);
  const int lx1 = std::min((win.x + win.width - 1) / d, cs.working_size.width - 1);
  const int ly1 = std::min((win.y + win.height - 1) / d, cs.working_size.height - 1);
  const cv::Rect wwin(lx0, ly0, lx1 - lx0 + 1, ly1 - ly0 + 1);
  const cv::Mat labels = cs.LabelsIn(wwin);
  // Other blobs are masked out, except one concentric with this candidate: its own ring (a bright
  // burr around a dark hole is a blob of the other polarity).
  cv::Mat others(wwin.size(), CV_8UC1);
  {
    const double near = std::max(2.0 * d, 0.2 * std::sqrt(c.a_px * c.b_px));
    std::vector<std::pair<int, uint8_t>> seen;  // label -> mask value
    for (int y = 0; y < wwin.height; ++y) {
      const int* lab = labels.ptr<int>(y);
      uint8_t* dst = others.ptr<uint8_t>(y);
      for (int x = 0; x < wwin.width; ++x) {
        const int l = lab[x];
        if (l == 0 || l == c.label) {
          dst[x] = 0;
          continue;
        }
        auto it =
            std::find_if(seen.begin(), seen.end(), [l](const auto& e) { return e.first == l; });
        if (it == seen.end()) {
          const HoleCandidate& o = cs.candidates[l - 1];
          const bool own_ring = o.polarity != c.polarity &&
                                (o.centre_px - c.centre_px).norm() < near &&
                                std::sqrt(o.a_px * o.b_px) > std::sqrt(c.a_px * c.b_px);
          seen.emplace_back(l, own_ring ? 0 : 255);
          it = seen.end() - 1;
        }
        dst[x] = it->second;
      }
    }
  }
  cv::dilate(others, others, cv::Mat(), cv::Point(-1, -1), 1);
  cv::Mat exclude(win.size(), CV_8UC1);
  std::vector<int> column(win.width);
  for (int x = 0; x < win.width; ++x) column[x] = std::min((win.x + x) / d, lx1) - lx0;
  for (int y = 0; y < win.height; ++y) {
    const uint8_t* src = others.ptr<uint8_t>(std::min((win.y + y) / d, ly1) - ly0);
    uint8_t* dst = exclude.ptr<uint8_t>(y);
    for (int x = 0; x < win.width; ++x) dst[x] = src[column[x]];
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
  fo.stop_if_band_clipped = true;  // a hole whose edge band leaves the ROI is partial anyway
  fo.give_up_edge_sigma_px = 0.5 * std::sqrt(c.a_px * c.b_px);  // a soft spot, not a hole edge
  // The acceptance's softness test below (s > min(0.5 r, max(3, r / 4))) on the first pass's
  // model with a margin of 1.5: a specular spot (edge blur 5-12 px) is not worth the final pass
  // and the plain model's refit (most of the `specular` set's time).
  fo.give_up_if = [](const EdgeModel& m) {
    double a, b, ang;
    if (!m.Axes(a, b, ang)) return false;
    const double s = m.edge_sigma_px, r = std::sqrt(a * b) + s * s / (2.0 * std::sqrt(a * b));
    return s > 1.5 * std::min(0.5 * r, std::max(3.0, 0.25 * r));
  };
  // Far beyond the acceptance limit after the first pass: no final pass (glyphs, shapes).
  fo.give_up_noise_grey = 3.0 * 1.2 * noise;
  fo.give_up_misfit_fraction = 3.0 * std::max(options.max_model_error, 0.02);
  // The border of the ROI counts as a border: the whole edge band must be inside it.
  const cv::Rect bounds(-win.x, -win.y, img.cols, img.rows);
  const cv::Mat local = img(win);
  // The acceptance tests of one fit (single edge or ring model).
  auto judge = [&](const EdgeFitSummary& fit) -> Outcome {
    const EdgeModel& m = fit.model;
    double a, b, ang;
    if (!m.Axes(a, b, ang)) return Reject(RejectReason::kFitFailed);
    const Eigen::Vector2d centre_roi = m.centre_px + Eigen::Vector2d(win.x, win.y);
    const double contrast =
        c.polarity == HolePolarity::kDark ? m.background - m.hole : m.hole - m.background;
    const double s = m.edge_sigma_px;
    // A blurred convex boundary's 50 % line lies s^2 / (2 r) inside the true edge.
    const double r_fit = std::sqrt(a * b), curvature = s * s / (2.0 * r_fit);
    const double r = r_fit + curvature;
    // An edge far softer than optics make (a specular spot, a shadow) is not a hole wall.
    if (s > 0.5 * r || fit.gave_up_soft) return Reject(RejectReason::kNotAHole);
    if (fit.gave_up_misfit) return Reject(RejectReason::kNotCircular);
    if ((centre_roi - c.centre_px).norm() > std::max(2.0 * d + 2.0, 0.5 * r)) {
      return Reject(RejectReason::kFitFailed);
    }
    if (fit.band_clipped) return Reject(RejectReason::kPartialAtBorder);
    if (!(contrast >= options.min_contrast_grey)) return Reject(RejectReason::kLowContrast);
    if (r < options.min_radius_px || r > options.max_radius_px)
      return Reject(RejectReason::kRadiusOutOfRange);
    if (s > std::max(3.0, 0.25 * r)) return Reject(RejectReason::kNotAHole);
    const double allowed2 = 1.44 * noise * noise + std::pow(options.max_model_error * contrast, 2);
    if (b / a < options.min_axis_ratio || fit.residual_rms * fit.residual_rms > allowed2) {
      return Reject(RejectReason::kNotCircular);
    }
    if (m.ring) {
      // A ring is a ring when its grey differs from both neighbours and it has a width.
      const double step = std::max(0.5 * options.min_contrast_grey, 3.0 * noise);
      if (!(m.ring_width_px >= 0.5 && m.ring_width_px <= r &&
            std::abs(m.ring_grey - m.background) >= step &&
            std::abs(m.ring_grey - m.hole) >= step)) {
        return Reject(RejectReason::kNotCircular);
      }
    }
    Outcome o;
    o.accepted = true;
    DetectedHole& h = o.hole;
    h.centre_px = centre_roi + Eigen::Vector2d(offset.x, offset.y);
    h.radius_px = r;
    h.semi_major_px = a + curvature;
    h.semi_minor_px = b + curvature;
    h.angle_deg = ang;
    h.score = fit.explained;
    h.sigma_px = fit.centre_sigma_px;
    h.centre_covariance_px2 = fit.centre_covariance_px2;
    h.contrast_grey = contrast;
    h.edge_sigma_px = s;
    h.residual_grey = fit.residual_rms;
    h.polarity = c.polarity;
    h.pixels = fit.pixels;
    if (m.ring) o.ring_radius_px = r + m.ring_width_px;
    return o;
  };
  // A misfit well above the noise that is mostly radial asks for the ring model (below).
  auto ring_like = [&](const EdgeModel& m, double rms) {
    return rms * rms >
               std::pow(1.2 * noise, 2) + std::pow(0.01 * std::abs(m.hole - m.background), 2) &&
           RadialMisfitShare(local, m, bounds, exclude, fo) > 0.3;
  };
  // When the single edge's first pass already looks like a ring, the ring model is tried from it
  // before the single edge's last pass (the widest band of a chamfer's soft-looking edge: most
  // of the `ring` set's time); kept on the same terms as below, else the single edge is finished.
  EdgeFitOptions first = fo;
  first.stop_before_last_if = ring_like;
  Result<EdgeFitSummary> fit = FitEdgeModel(local, init, bounds, exclude, first);
  if (fit && fit->stopped_before_last) {
    Result<EdgeFitSummary> ring = FitRingEdgeModel(local, fit->model, bounds, exclude, fo);
    if (ring && ring->residual_rms < 0.8 * fit->residual_rms) {
      Outcome o2 = judge(*ring);
      if (o2.accepted) return o2;
    }
    fit = FitEdgeModel(local, init, bounds, exclude, fo);
  }
  Outcome o = fit ? judge(*fit) : Reject(RejectReason::kFitFailed);
  if (!o.accepted && (!fit || fit->clip_model)) {
    // Nearly every band pixel clipped leaves the levels and the blur undetermined in the clamped
    // model: fall back to the plain model (the clipped edge is then fitted as a sharper one).
    EdgeFitOptions plain = fo;
    plain.model_clipping = false;
    Result<EdgeFitSummary> refit = FitEdgeModel(local, init, bounds, exclude, plain);
    if (refit) {
      Outcome o2 = judge(*refit);
      if (o2.accepted || o2.reason == RejectReason::kNotCircular) {
        fit = std::move(refit);
        o = o2;
      }
    }
  }
  if (!o.accepted && o.reason != RejectReason::kNotCircular &&
      o.reason != RejectReason::kFitFailed) {
    return o;
  }
  // A glyph (its outline at full resolution has holes or is concave) is not a hole, whatever the
  // fit says.
  if (!o.accepted && o.reason == RejectReason::kNotCircular &&
      GlyphAtFullResolution(local, fit->model, c.polarity)) {
    return Reject(RejectReason::kNotAHole);
  }
  // A chamfer or burr ring at the hole wall makes two edges: the single edge fails (a bright burr
  // pulls it away), or fits with a residual well above the noise (a chamfer passes as a soft
  // edge). Fit the ring model and keep it when it explains the edge clearly better.
  // (JPEG's block errors also raise the residual, and its smoothing hides the noise from the
  // noise estimate: only a misfit that is mostly radial asks for the ring model.)
  const bool excess = o.accepted && ring_like(fit->model, fit->residual_rms);
  // (Not for a candidate whose first pass already gave up, its misfit three times the limit: a
  // glyph or a shape; the burr rings of the benchmark and the tests fail the single edge
  // otherwise. This was most of the `text` set's time.)
  if ((!o.accepted && !(fit && fit->gave_up_misfit)) || excess) {
    const EdgeModel& start = o.reason == RejectReason::kFitFailed || !fit ? init : fit->model;
    Result<EdgeFitSummary> ring = FitRingEdgeModel(local, start, bounds, exclude, fo);
    if (ring && (!o.accepted || ring->residual_rms < 0.8 * fit->residual_rms)) {
      Outcome o2 = judge(*ring);
      if (o2.accepted) return o2;
    }
  }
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
    case RejectReason::kNotAHole:
      return "not_a_hole";
    case RejectReason::kRing:
      return "ring";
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
  const long area = static_cast<long>(roi.width) * roi.height;
  const int step = area > 200000 ? 2 : 1;
  const int ystep = area > 800000 ? 16 : 2 * step;  // at least about 50k samples
  for (int y = roi.y + 1; y < roi.y + roi.height - 1; y += ystep) {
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
      if (outcomes[q].ring_radius_px > 0) {
        RejectedCandidate ring;
        ring.reason = RejectReason::kRing;
        ring.centre_px = outcomes[q].hole.centre_px;
        ring.radius_px = outcomes[q].ring_radius_px;
        sum.rejected.push_back(ring);
      }
    } else {
      sum.rejected.push_back(Rejected(cs.candidates[to_fit[q]], offset, outcomes[q].reason));
    }
  }
  // One optics images every hole of a frame: an edge much softer than the other holes' (more than
  // 1.5 times their median blur + 0.5 px) is a soft spot, a clipped specular highlight, not a hole.
  if (found.size() >= 2) {
    std::vector<DetectedHole> kept;
    for (size_t q = 0; q < found.size(); ++q) {
      std::vector<double> others;
      for (size_t k = 0; k < found.size(); ++k)
        if (k != q) others.push_back(found[k].edge_sigma_px);
      std::nth_element(others.begin(), others.begin() + others.size() / 2, others.end());
      const double ref = others[others.size() / 2];
      if (found[q].edge_sigma_px > 1.5 * ref + 0.5) {
        RejectedCandidate rc;
        rc.reason = RejectReason::kNotAHole;
        rc.centre_px = found[q].centre_px;
        rc.radius_px = found[q].radius_px;
        sum.rejected.push_back(rc);
      } else {
        kept.push_back(found[q]);
      }
    }
    found.swap(kept);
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
  // A blob around a found hole, concentric with it (a bright burr ring, the other polarity's view
  // of a chamfer) is that hole's ring.
  for (RejectedCandidate& rc : sum.rejected) {
    if (rc.reason == RejectReason::kPartialAtBorder || rc.reason == RejectReason::kRing) continue;
    for (const DetectedHole& h : sum.holes) {
      if ((rc.centre_px - h.centre_px).norm() < std::max(2.0, 0.2 * h.radius_px) &&
          rc.radius_px > 0.8 * h.radius_px && rc.radius_px < 2.0 * h.radius_px + 10) {
        rc.reason = RejectReason::kRing;
        break;
      }
    }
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
