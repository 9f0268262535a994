#pragma once

#include "core/geometry/rotation.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace drillcal {

// A KUKA pose or frame X, Y, Z (mm) and A, B, C (degrees), p_parent = R(A,B,C) * p_child + t.
struct XyzAbc {
  double x = 0, y = 0, z = 0;  // mm
  double a = 0, b = 0, c = 0;  // degrees
  std::array<double, 6> ToArray() const { return {x, y, z, a, b, c}; }
  static XyzAbc FromArray(const std::array<double, 6>& v) {
    return {v[0], v[1], v[2], v[3], v[4], v[5]};
  }
};

// parent_from_child transform of a KUKA XYZABC pose.
Rigid3 RigidFromXyzAbc(const XyzAbc& pose);

// KUKA XYZABC of a parent_from_child transform (angles wrapped, exact near B = +/-90).
XyzAbc XyzAbcFromRigid(const Rigid3& parent_from_child);

// Rigid transform from rotation and translation (mm).
Rigid3 MakeRigid(const Eigen::Matrix3d& r, const Eigen::Vector3d& t_mm);

// Re-orthonormalises the rotation part (SVD projection, det +1); for matrices read from files.
Rigid3 Orthonormalised(const Rigid3& t);

// "X 12.000 Y -5.000 Z -12.000 A -0.300 B -0.050 C -0.010" with the given number of decimals.
std::string FormatXyzAbc(const XyzAbc& pose, int decimals = 3);

// Difference of two frames: translation distance (mm) and rotation angle (deg) of a^-1 * b.
struct FrameDifference {
  double translation_mm = 0;
  double rotation_deg = 0;
};
FrameDifference CompareFrames(const Rigid3& a, const Rigid3& b);

// A named point (a datum or program hole), mm in the frame the transform acts in.
struct NamedPoint {
  std::string name;
  Eigen::Vector3d p_mm = Eigen::Vector3d::Zero();
};
// How far a transform moves a point: the largest |T p - p| over `points` and where.
struct PointShift {
  double mm = 0;
  std::string at;  // the name of that point
};
// Empty when `points` is.
std::optional<PointShift> LargestShift(const Rigid3& t, const std::vector<NamedPoint>& points);

}  // namespace drillcal
