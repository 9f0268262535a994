#include "core/basedetect/hole_frames.h"

#include "core/common/format.h"
#include "core/common/text.h"

#include <Eigen/SVD>

#include <cmath>
#include <cstdio>

namespace drillcal {

Result<Rigid3> ThreeHoleFrame(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                              const Eigen::Vector3d& p3) {
  const Eigen::Vector3d a = p2 - p1, b = p3 - p1;
  if (a.norm() < kMinHoleSpacingMm || b.norm() < kMinHoleSpacingMm ||
      (p3 - p2).norm() < kMinHoleSpacingMm) {
    return MakeError(
        ErrorCode::kDegenerateGeometry,
        DRILLCAL_TEXT("two of the three datum holes coincide; a frame needs three distinct holes"));
  }
  const Eigen::Vector3d n = a.cross(b);
  const double sine = n.norm() / (a.norm() * b.norm());
  if (sine < kMinFrameSine) {
    return MakeError(ErrorCode::kDegenerateGeometry,
                     Format(DRILLCAL_TEXT("the three datum holes are collinear (angle at P1 %.4f "
                                          "deg); pick holes that span a triangle"),
                            std::asin(std::min(1.0, sine)) * 180.0 / kPi));
  }
  Eigen::Matrix3d r;
  r.col(0) = a.normalized();
  r.col(2) = n.normalized();
  r.col(1) = r.col(2).cross(r.col(0));
  return MakeRigid(r, p1);
}

Result<Rigid3> TwoHoleFrame(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                            const Eigen::Vector3d& normal_at_p1) {
  const Eigen::Vector3d a = p2 - p1;
  if (a.norm() < kMinHoleSpacingMm) {
    return MakeError(
        ErrorCode::kDegenerateGeometry,
        DRILLCAL_TEXT("P1 and P2 coincide; the two-hole method needs two distinct holes"));
  }
  if (!(normal_at_p1.norm() > 0.5)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     DRILLCAL_TEXT("the surface normal at P1 is missing or not a unit vector"));
  }
  const Eigen::Vector3d x = normal_at_p1.normalized();
  const Eigen::Vector3d y_raw = a - x * x.dot(a);
  if (y_raw.norm() / a.norm() < kMinFrameSine) {
    return MakeError(ErrorCode::kDegenerateGeometry,
                     DRILLCAL_TEXT("P1->P2 is parallel to the surface normal at P1; the two-hole "
                                   "method needs P2 beside P1 on the surface"));
  }
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y_raw.normalized();
  r.col(2) = r.col(0).cross(r.col(1));
  return MakeRigid(r, p1);
}

Result<Rigid3> FitRigidWeighted(const std::vector<Eigen::Vector3d>& p,
                                const std::vector<Eigen::Vector3d>& q,
                                const std::vector<double>& w) {
  DRILLCAL_CHECK(p.size() == q.size() && p.size() == w.size());
  if (p.size() < 3) {
    return MakeError(ErrorCode::kDegenerateGeometry,
                     DRILLCAL_TEXT("a least-squares frame needs at least three holes"));
  }
  double wsum = 0;
  Eigen::Vector3d pc = Eigen::Vector3d::Zero(), qc = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    wsum += w[i];
    pc += w[i] * p[i];
    qc += w[i] * q[i];
  }
  pc /= wsum;
  qc /= wsum;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    h += w[i] * (p[i] - pc) * (q[i] - qc).transpose();
    spread += w[i] * (p[i] - pc) * (p[i] - pc).transpose();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> sv(spread);
  const Eigen::Vector3d s = sv.singularValues();
  if (s(0) <= 0 || std::sqrt(s(1) / s(0)) < kMinFrameSine) {
    return MakeError(ErrorCode::kDegenerateGeometry,
                     DRILLCAL_TEXT("the fit holes are collinear or coincide; the rotation about "
                                   "their line is undetermined"));
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  return MakeRigid(r, qc - r * pc);
}

}  // namespace drillcal
