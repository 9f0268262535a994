#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace drillcal {

// Rigid transform target_from_source: p_in_target = T * p_in_source (mm).
using Rigid3 = Eigen::Isometry3d;

// Degrees <-> radians (radians live only inside functions).
constexpr double kPi = 3.14159265358979323846;
constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle in degrees into (-180, 180].
double WrapDeg180(double deg);

// KUKA orientation A, B, C in degrees: R = Rz(A) * Ry(B) * Rx(C) (intrinsic Z, Y', X'').
struct Abc {
  double a_deg = 0, b_deg = 0, c_deg = 0;
};

// Rotation matrix of KUKA angles A, B, C (degrees).
Eigen::Matrix3d RotationFromKukaAbc(const Abc& abc);

// KUKA angles (degrees, each in (-180, 180], B in [-90, 90]) of a rotation matrix. Exact near the
// gimbal lock: A is taken from r21/r11 and B, C from Rz(A)^T * R so the round trip reproduces R to
// rounding; at |r31| = 1 it returns B = -/+90, C = 0, A = atan2(-/+r23, r22).
Abc KukaAbcFromRotation(const Eigen::Matrix3d& r);

// ABB RAPID orientation: unit quaternion, scalar first [q1, q2, q3, q4] = [w, x, y, z].
struct QuatWxyz {
  double w = 1, x = 0, y = 0, z = 0;
};

// Normalised scalar-first quaternion of a rotation, sign chosen so that w >= 0.
QuatWxyz AbbQuaternionFromRotation(const Eigen::Matrix3d& r);

// Rotation of a scalar-first quaternion (normalised first; the zero quaternion is a programmer
// error).
Eigen::Matrix3d RotationFromAbbQuaternion(const QuatWxyz& q);

// Fanuc orientation W, P, R in degrees: fixed-axis X, Y, Z, R = Rz(R) * Ry(P) * Rx(W); so
// W = KUKA C, P = KUKA B, R = KUKA A.
struct Wpr {
  double w_deg = 0, p_deg = 0, r_deg = 0;
};

// Fanuc W, P, R of a rotation matrix (degrees).
Wpr FanucWprFromRotation(const Eigen::Matrix3d& r);

// Rotation matrix of Fanuc W, P, R (degrees).
Eigen::Matrix3d RotationFromFanucWpr(const Wpr& wpr);

// Skew-symmetric matrix [v]x with [v]x * w = v x w.
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

// Rotation of a rotation vector (axis * angle, radians) and back.
Eigen::Matrix3d RotationFromRotationVector(const Eigen::Vector3d& rotvec_rad);
Eigen::Vector3d RotationVectorFromRotation(const Eigen::Matrix3d& r);

// Angle of a rotation in degrees, in [0, 180].
double RotationAngleDeg(const Eigen::Matrix3d& r);

}  // namespace drillcal
