#include "core/geometry/rotation.h"

#include "core/common/result.h"

#include <algorithm>
#include <cmath>

namespace drillcal {

double WrapDeg180(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w <= -180.0) w += 360.0;
  if (w > 180.0) w -= 360.0;
  return w;
}

Eigen::Matrix3d RotationFromKukaAbc(const Abc& abc) {
  const Eigen::Matrix3d rz =
      Eigen::AngleAxisd(DegToRad(abc.a_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d ry =
      Eigen::AngleAxisd(DegToRad(abc.b_deg), Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d rx =
      Eigen::AngleAxisd(DegToRad(abc.c_deg), Eigen::Vector3d::UnitX()).toRotationMatrix();
  return rz * ry * rx;
}

Abc KukaAbcFromRotation(const Eigen::Matrix3d& r) {
  // Elements in the 1-based names of DEVICES.md: r11 = r(0,0), r21 = r(1,0), r31 = r(2,0) ...
  const double cos_b = std::hypot(r(0, 0), r(1, 0));
  double a = 0.0;
  if (cos_b < 1e-12) {
    // Gimbal lock: only A - C (B = +90) or A + C (B = -90) is defined; put it all in A.
    a = (r(2, 0) < 0.0) ? std::atan2(r(1, 2), r(1, 1)) : std::atan2(-r(1, 2), r(1, 1));
  } else {
    a = std::atan2(r(1, 0), r(0, 0));
  }
  // Rz(A)^T * R = Ry(B) * Rx(C) = [[cB, sB sC, sB cC], [0, cC, -sC], [-sB, cB sC, cB cC]].
  const Eigen::Matrix3d rest =
      Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitZ()).toRotationMatrix() * r;
  // cos(B) >= 0 by convention; a rounding-negative rest(0,0) would push |B| past 90.
  const double b = std::atan2(-rest(2, 0), std::max(rest(0, 0), 0.0));
  const double c = std::atan2(-rest(1, 2), rest(1, 1));
  Abc out{WrapDeg180(RadToDeg(a)), RadToDeg(b), WrapDeg180(RadToDeg(c))};
  if (out.a_deg == -180.0) out.a_deg = 180.0;
  if (out.c_deg == -180.0) out.c_deg = 180.0;
  out.a_deg += 0.0;  // no negative zero in printed output
  out.c_deg += 0.0;
  return out;
}

QuatWxyz AbbQuaternionFromRotation(const Eigen::Matrix3d& r) {
  Eigen::Quaterniond q(r);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return QuatWxyz{q.w(), q.x(), q.y(), q.z()};
}

Eigen::Matrix3d RotationFromAbbQuaternion(const QuatWxyz& q) {
  Eigen::Quaterniond e(q.w, q.x, q.y, q.z);
  DRILLCAL_CHECK(e.norm() > 1e-12);
  e.normalize();
  return e.toRotationMatrix();
}

Wpr FanucWprFromRotation(const Eigen::Matrix3d& r) {
  const Abc abc = KukaAbcFromRotation(r);
  return Wpr{abc.c_deg, abc.b_deg, abc.a_deg};
}

Eigen::Matrix3d RotationFromFanucWpr(const Wpr& wpr) {
  return RotationFromKukaAbc(Abc{wpr.r_deg, wpr.p_deg, wpr.w_deg});
}

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

Eigen::Matrix3d RotationFromRotationVector(const Eigen::Vector3d& rotvec_rad) {
  const double angle = rotvec_rad.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotvec_rad / angle).toRotationMatrix();
}

Eigen::Vector3d RotationVectorFromRotation(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

double RotationAngleDeg(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return RadToDeg(std::abs(aa.angle()));
}

}  // namespace drillcal
