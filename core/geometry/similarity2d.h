#pragma once
// Least-squares 2D similarity (rotation, scale, translation) between matched point sets: the
// plane's closed-form Procrustes / Umeyama fit. Its 3D rigid counterpart is FitRigidWeighted
// (core/basedetect/hole_frames.h).

#include "core/common/result.h"

#include <Eigen/Core>

#include <vector>

namespace drillcal {

// Below this spread sum |p_i - centre|^2 (in the squared unit of p) the points p are taken to
// coincide: no rotation can be fitted.
inline constexpr double kMinSimilaritySpread = 1e-12;

// Where the fit is centred: at the centroids of p and q (a translation is fitted), or at the
// origin (no translation: q and p are displacements, q ~ s R p).
enum class SimilarityCentre { kCentroids, kOrigin };

// The least-squares similarity q ~ s R(angle) p + t. With P = p - centre_p, Q = q - centre_q
// summed over the points, dot = sum P.Q, cross = sum (P x Q) (the z of the 2D cross product),
// spread = sum |P|^2:
//   angle = atan2(cross, dot), s = sqrt(dot^2 + cross^2) / spread, t = centre_q - s R centre_p.
// The angle is also the least-squares rotation when the scale is held at 1 (rigid fit), so a
// caller that wants only a rotation and translation uses Rotation() and the centres.
struct Similarity2 {
  double angle_rad = 0;
  double scale = 1;
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  // The centres the sums are taken about: the centroids, or zero for SimilarityCentre::kOrigin.
  Eigen::Vector2d centre_p = Eigen::Vector2d::Zero(), centre_q = Eigen::Vector2d::Zero();
  double dot = 0, cross = 0, spread = 0;

  // R(angle) = [cos -sin; sin cos].
  Eigen::Matrix2d Rotation() const;
  // s R(angle) = [dot -cross; cross dot] / spread.
  Eigen::Matrix2d ScaledRotation() const;
};

// Fits q_i ~ s R p_i + t over matched points (unweighted, closed form). Needs at least two points
// about the centroids, one about the origin; points p that coincide (spread below
// kMinSimilaritySpread, or not finite) are kDegenerateGeometry. p and q must have the same size.
Result<Similarity2> FitSimilarity2d(const std::vector<Eigen::Vector2d>& p,
                                    const std::vector<Eigen::Vector2d>& q,
                                    SimilarityCentre centre = SimilarityCentre::kCentroids);

}  // namespace drillcal
