#include "core/geometry/similarity2d.h"

#include <cmath>

namespace drillcal {

Eigen::Matrix2d Similarity2::Rotation() const {
  Eigen::Matrix2d r;
  r << std::cos(angle_rad), -std::sin(angle_rad), std::sin(angle_rad), std::cos(angle_rad);
  return r;
}

Eigen::Matrix2d Similarity2::ScaledRotation() const {
  Eigen::Matrix2d sr;
  sr << dot, -cross, cross, dot;
  sr /= spread;
  return sr;
}

Result<Similarity2> FitSimilarity2d(const std::vector<Eigen::Vector2d>& p,
                                    const std::vector<Eigen::Vector2d>& q,
                                    SimilarityCentre centre) {
  DRILLCAL_CHECK(p.size() == q.size());
  const bool centroids = centre == SimilarityCentre::kCentroids;
  if (p.size() < (centroids ? 2u : 1u)) {
    return MakeError(ErrorCode::kDegenerateGeometry,
                     centroids ? "a 2D similarity fit needs at least two points"
                               : "a 2D similarity fit needs at least one point");
  }
  Similarity2 out;
  if (centroids) {
    for (size_t i = 0; i < p.size(); ++i) {
      out.centre_p += p[i];
      out.centre_q += q[i];
    }
    const double n = static_cast<double>(p.size());
    out.centre_p /= n;
    out.centre_q /= n;
  }
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d a = centroids ? Eigen::Vector2d(p[i] - out.centre_p) : p[i];
    const Eigen::Vector2d b = centroids ? Eigen::Vector2d(q[i] - out.centre_q) : q[i];
    out.dot += a.dot(b);
    out.cross += a.x() * b.y() - a.y() * b.x();
    out.spread += a.squaredNorm();
  }
  if (!std::isfinite(out.spread) || !(out.spread >= kMinSimilaritySpread) ||
      !std::isfinite(out.dot) || !std::isfinite(out.cross)) {
    return MakeError(ErrorCode::kDegenerateGeometry,
                     "the points of the 2D similarity fit coincide or are not finite; the "
                     "rotation is undetermined");
  }
  out.angle_rad = std::atan2(out.cross, out.dot);
  out.scale = std::hypot(out.dot, out.cross) / out.spread;
  if (centroids) out.translation = out.centre_q - out.ScaledRotation() * out.centre_p;
  return out;
}

}  // namespace drillcal
