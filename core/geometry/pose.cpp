#include "core/geometry/pose.h"

#include <Eigen/SVD>

#include <cmath>
#include <cstdio>

namespace drillcal {

Rigid3 RigidFromXyzAbc(const XyzAbc& pose) {
  return MakeRigid(RotationFromKukaAbc(Abc{pose.a, pose.b, pose.c}),
                   Eigen::Vector3d(pose.x, pose.y, pose.z));
}

XyzAbc XyzAbcFromRigid(const Rigid3& parent_from_child) {
  const Abc abc = KukaAbcFromRotation(parent_from_child.linear());
  const Eigen::Vector3d t = parent_from_child.translation();
  return XyzAbc{t.x(), t.y(), t.z(), abc.a_deg, abc.b_deg, abc.c_deg};
}

Rigid3 MakeRigid(const Eigen::Matrix3d& r, const Eigen::Vector3d& t_mm) {
  Rigid3 out = Rigid3::Identity();
  out.linear() = r;
  out.translation() = t_mm;
  return out;
}

Rigid3 Orthonormalised(const Rigid3& t) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(t.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return MakeRigid(svd.matrixU() * d * svd.matrixV().transpose(), t.translation());
}

std::string FormatXyzAbc(const XyzAbc& p, int decimals) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "X %.*f Y %.*f Z %.*f A %.*f B %.*f C %.*f", decimals, p.x,
                decimals, p.y, decimals, p.z, decimals, p.a, decimals, p.b, decimals, p.c);
  return buf;
}

FrameDifference CompareFrames(const Rigid3& a, const Rigid3& b) {
  const Rigid3 d = a.inverse() * b;
  return FrameDifference{d.translation().norm(), RotationAngleDeg(d.linear())};
}

std::optional<PointShift> LargestShift(const Rigid3& t, const std::vector<NamedPoint>& points) {
  std::optional<PointShift> out;
  for (const NamedPoint& p : points) {
    const double d = (t * p.p_mm - p.p_mm).norm();
    // A NaN displacement wins, so it cannot hide behind a finite one.
    if (!out || (!std::isnan(out->mm) && !(d <= out->mm))) out = PointShift{d, p.name};
  }
  return out;
}

}  // namespace drillcal
