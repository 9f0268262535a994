#pragma once

#include "core/common/result.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <functional>
#include <vector>

namespace drillcal {

// Image model of one hole near its edge (docs/VISION.md, "Refinement"), full-resolution pixels in
// the coordinates of the image given to the fit (OpenCV convention):
//   grey(p) = G(p) * (background + (hole - background) * Phi(-d(p) / edge_sigma)),
//   G(p) = 1 + gain_slope . (p - gain_origin) / gain_scale,
// d(p) the signed distance of p to the ellipse (p - c)^T shape (p - c) = 1 (positive outside),
// to first order: d = (q - sqrt(q)) / |shape (p - c)|, q = (p - c)^T shape (p - c), or exact
// (exact_distance); Phi(-d / s) is replaced by the exact pixel-box profile when box_profile is set.
struct EdgeModel {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();    // c, px
  Eigen::Matrix2d shape = Eigen::Matrix2d::Identity();    // symmetric positive definite, px^-2
  double edge_sigma_px = 1.0;                             // blur of the edge incl. pixel size, px
  double background = 0, hole = 0;                        // grey levels at gain_origin
  Eigen::Vector2d gain_slope = Eigen::Vector2d::Zero();   // relative gain change per gain_scale
  Eigen::Vector2d gain_origin = Eigen::Vector2d::Zero();  // fixed reference point, px
  double gain_scale = 1.0;                                // fixed length, px (> 0)
  // Chamfer / burr ring: grey `ring_grey` between the hole edge and a parallel edge
  // `ring_width_px` outside it (d = ring_width_px), same blur:
  //   grey = G (background + (ring - background) Phi(-(d - w) / s) + (hole - ring) Phi(-d / s)).
  bool ring = false;
  double ring_grey = 0;
  double ring_width_px = 0;
  // Edge profile (docs/VISION.md, "Refinement"). false: Phi(-d / s), the pixel box approximated by
  // a Gaussian (s^2 = optics^2 + 1/12). true: the exact pixel-box profile, the unit pixel square
  // projected on the edge normal (a trapezoid of bases |nx| + |ny| and ||nx| - |ny||) convolved
  // with the optics Gaussian of sigma sqrt(s^2 - 1/12), so s > sqrt(1/12) (sharp edges).
  bool box_profile = false;
  // Distance d(p). false: the first-order distance below. true: the exact orthogonal distance to
  // the ellipse (its foot point by Newton steps; for strongly elongated ellipses).
  bool exact_distance = false;

  // A circle of radius r px centred at c.
  static EdgeModel Circle(const Eigen::Vector2d& c, double r_px);
  // An ellipse with semi-axes a along angle_deg (image +x towards +y) and b, px.
  static EdgeModel Ellipse(const Eigen::Vector2d& c, double a_px, double b_px, double angle_deg);
  // Semi-axes (a >= b) and direction of a (degrees in [0, 180)); false if shape is not positive
  // definite.
  bool Axes(double& a_px, double& b_px, double& angle_deg) const;
  // Signed distance to the boundary, px (positive outside): first order, or exact when
  // exact_distance is set.
  double Distance(const Eigen::Vector2d& p) const;
  // Model grey level at p.
  double Grey(const Eigen::Vector2d& p) const;
};

// How the model is fitted.
struct EdgeFitOptions {
  bool ellipse = true;       // fit a general ellipse (5 shape parameters) instead of a circle (3)
  int max_iterations = 40;   // Levenberg-Marquardt iterations per pass
  double band_sigmas = 3.0;  // band half-width in edge sigmas, plus band_margin_px
  double band_margin_px = 1.0;  // extra band half-width, px
  // Extra band half-width of the last pass, px: the flat plate and hole pixels beyond the edge
  // pin the local gain; with 1 px the gain's estimate costs 20 % of the centre's precision (at
  // blur 1, against the bound with a known gain), with 2 px 13-14 % (docs/VISION.md, "Issue 14
  // item 3").
  double final_band_margin_px = 2.0;
  // Flat pixels of the last pass, px: those up to this far beyond the band on both sides, where
  // the model is the gain times one level, also pin the gain (through their moments alone, no
  // per-pixel evaluation per iteration; not with the clamped model). They enter the fit and its
  // covariance, not residual_rms, explained, pixels or sigma_hat (docs/VISION.md, "Issue 14 item
  // 3"). 0 = none.
  double flat_margin_px = 4.0;
  double initial_error_px = 0;  // expected error of the initial boundary, widens the first band, px
  int passes = 2;               // band re-selections around the current fit
  // Pixels at 0 or 255 are censored: the model is clamped to 0..255 there (a clipped pixel only
  // says the light was at least 255 or at most 0), so saturation does not bias the fit. Used when
  // the band has clipped pixels; the plate and hole levels then get a weak prior at their initial
  // values (they are not determined when nearly every band pixel is clipped).
  bool model_clipping = true;
  // Return as soon as the last pass's band is found cut by `bounds` (band_clipped set, no final
  // Levenberg-Marquardt pass and no covariance): the caller rejects such a hole anyway.
  bool stop_if_band_clipped = false;
  // Return after an early pass whose edge blur exceeds this (gave_up set; 0 = never): a spot far
  // softer than a hole edge (a specular highlight) is not worth the final pass.
  double give_up_edge_sigma_px = 0;
  // Return after an early pass when this says so for the pass's model (gave_up_soft set; empty =
  // never): the caller's own test of an edge too soft for a hole, on the fit's current radius.
  std::function<bool(const EdgeModel&)> give_up_if;
  // Return before the last pass when this says so for the model and the RMS misfit (grey) of the
  // pass before (stopped_before_last set; empty = never): the caller tries another model first
  // (the ring model for a misfit that looks like a ring) and saves the last pass.
  std::function<bool(const EdgeModel&, double rms)> stop_before_last_if;
  // Return after an early pass whose RMS misfit r satisfies
  // r^2 > give_up_noise_grey^2 + (give_up_misfit_fraction * |hole - background|)^2
  // (gave_up_misfit set; 0 = never): a shape that is far from an ellipse (a glyph).
  double give_up_noise_grey = 0;
  double give_up_misfit_fraction = 0;
  // Checks finite, positive values.
  Status Validate() const;
};

// A fitted model, its covariance and fit statistics.
struct EdgeFitSummary {
  EdgeModel model;
  Eigen::Matrix2d centre_covariance_px2 =
      Eigen::Matrix2d::Zero();  // sigma_hat^2 (J^T J)^-1, centre block (or the sandwich)
  double centre_sigma_px =
      0;  // sqrt(trace(centre_covariance) / 2): per-coordinate standard uncertainty
  double residual_rms = 0;    // RMS of grey - model over the band, grey levels
  double explained = 0;       // 1 - SSR / SST over the band (fit quality in [0, 1])
  int pixels = 0;             // pixels in the final band
  int iterations = 0;         // total Levenberg-Marquardt iterations
  bool band_clipped = false;  // part of the band fell outside `bounds`
  int saturated_pixels = 0;   // band pixels at 0 or 255
  bool clip_model = false;    // the clamped (censored) model was used
  // The residuals were significantly correlated between neighbouring pixels (JPEG blocks): the
  // centre covariance is the sandwich estimate with their own autocorrelation, not the plain
  // sigma_hat^2 (J^T J)^-1 (docs/VISION.md, "Sigma model").
  bool correlated_residuals = false;
  double independent_sigma_px = 0;   // centre_sigma_px of the plain covariance (independent pixels)
  bool gave_up_soft = false;         // stopped early: edge softer than give_up_edge_sigma_px
  bool gave_up_misfit = false;       // stopped early: misfit beyond the give-up limit
  bool stopped_before_last = false;  // stopped before the last pass: stop_before_last_if said so
};

// Least-squares fit of EdgeModel to the grey levels of `grey` (CV_8UC1) in a band around the edge,
// starting from `initial`. Pixels outside `bounds` or with exclude != 0 (CV_8UC1, same size, may be
// empty) are not used. Fails (kNotFound) when the fit diverges or degenerates.
Result<EdgeFitSummary> FitEdgeModel(const cv::Mat& grey, const EdgeModel& initial,
                                    const cv::Rect& bounds, const cv::Mat& exclude,
                                    const EdgeFitOptions& options);

// Fit of the ring model (EdgeModel::ring) starting from a converged single-edge fit `single` of the
// same blob: the inner (hole) edge, the ring's grey and width are found by a grid search on the
// radial grey profile around `single`, then refined by FitEdgeModel.
Result<EdgeFitSummary> FitRingEdgeModel(const cv::Mat& grey, const EdgeModel& single,
                                        const cv::Rect& bounds, const cv::Mat& exclude,
                                        const EdgeFitOptions& options);

// Share of the sum of squared residuals of `model` over its final band that is radial: the
// residuals' means in 0.5 px bins of the distance to the edge, squared and weighted by the bin
// counts, over their total (about bins / pixels for noise alone; near 1 when a ring or a second
// edge is missing from the model).
double RadialMisfitShare(const cv::Mat& grey, const EdgeModel& model, const cv::Rect& bounds,
                         const cv::Mat& exclude, const EdgeFitOptions& options);

// Residual and Jacobian of the model at one pixel for the parameter vector used by the fit
// (exposed for the numeric-vs-analytic Jacobian test). `ellipse` selects the parametrisation:
// ellipse [cx, cy, A, B, C, s, background, hole, gx, gy] with shape = [[A, B], [B, C]] / r0^2,
// circle [cx, cy, r, s, background, hole, gx, gy]; with a ring, [..., ring grey, ring width] after.
struct EdgeModelParams {
  bool ellipse = true;
  bool ring = false;
  bool box_profile = false;     // EdgeModel::box_profile
  bool exact_distance = false;  // EdgeModel::exact_distance (ellipse only)
  double r0 = 1.0;              // shape scale, px
  Eigen::Vector2d gain_origin = Eigen::Vector2d::Zero();
  double gain_scale = 1.0;
  Eigen::VectorXd theta;
  static EdgeModelParams FromModel(const EdgeModel& m, bool ellipse, double r0);
  EdgeModel ToModel() const;
  // Model grey at p and its gradient with respect to theta.
  double Evaluate(const Eigen::Vector2d& p, Eigen::VectorXd* jacobian) const;
  // Same, gradient into jac[0..theta.size()) when jac is not null (no allocation).
  double EvaluateRaw(const Eigen::Vector2d& p, double* jac) const;
};

}  // namespace drillcal
