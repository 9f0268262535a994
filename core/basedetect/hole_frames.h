#pragma once

#include "core/common/result.h"
#include "core/geometry/pose.h"

#include <Eigen/Core>

namespace drillcal {

// Minimum sine of the angle P2-P1-P3 (or between P1->P2 and the normal) below which three holes
// are treated as collinear and no frame is built (about 0.06 deg).
inline constexpr double kMinFrameSine = 1e-3;
// Minimum distance between two holes that span a frame axis, mm.
inline constexpr double kMinHoleSpacingMm = 1e-3;

// Frame of three holes (equations 5-7): origin P1, x along P1->P2, z the normal of the plane
// P1 P2 P3, y = z x x. Returns base_from_holeframe.
Result<Rigid3> ThreeHoleFrame(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                              const Eigen::Vector3d& p3);

// Frame of two holes and the surface normal at P1 (equation 9, orthogonalised): origin P1,
// x = normal, y = P1->P2 made orthogonal to x, z = x x y. Returns base_from_holeframe.
Result<Rigid3> TwoHoleFrame(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                            const Eigen::Vector3d& normal_at_p1);

// Weighted least-squares rigid transform q = R p + t (det R = +1, closed form via SVD).
// Needs >= 3 non-collinear points; returns q_from_p.
Result<Rigid3> FitRigidWeighted(const std::vector<Eigen::Vector3d>& p,
                                const std::vector<Eigen::Vector3d>& q,
                                const std::vector<double>& w);

}  // namespace drillcal
