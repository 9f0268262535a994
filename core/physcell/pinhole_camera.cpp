#include "core/physcell/pinhole_camera.h"

#include "core/geometry/rotation.h"

#include <cmath>

namespace drillcal::physcell {

namespace {

// The tilted sensor as OpenCV's calib3d documents it: R(tau_x, tau_y) = Ry Rx with
// Ry = [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]] (tau_y), Rx = [[1, 0, 0], [0, cos, sin],
// [0, -sin, cos]] (tau_x), and the image point M R (x', y', 1) with
// M = [[R33, 0, -R13], [0, R33, -R23], [0, 0, 1]]. Written from the formula; the test compares it
// with cv::projectPoints.
Eigen::Matrix3d TiltMatrix(double tau_x_deg, double tau_y_deg) {
  const double ca = std::cos(DegToRad(tau_x_deg)), sa = std::sin(DegToRad(tau_x_deg));
  const double cb = std::cos(DegToRad(tau_y_deg)), sb = std::sin(DegToRad(tau_y_deg));
  Eigen::Matrix3d ry, rx;
  ry << cb, 0, -sb, 0, 1, 0, sb, 0, cb;
  rx << 1, 0, 0, 0, ca, sa, 0, -sa, ca;
  const Eigen::Matrix3d r = ry * rx;
  Eigen::Matrix3d m;
  m << r(2, 2), 0, -r(0, 2), 0, r(2, 2), -r(1, 2), 0, 0, 1;
  return m * r;
}

}  // namespace

Eigen::Vector2d PinholeCamera::Distort(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y(), r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
          y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
}

std::optional<Eigen::Vector2d> PinholeCamera::Project(const Eigen::Vector3d& p) const {
  if (!(p.z() > 1e-9)) return std::nullopt;
  const Eigen::Vector2d d = Distort({p.x() / p.z(), p.y() / p.z()});
  const Eigen::Vector3d s = TiltMatrix(tau_x_deg, tau_y_deg) * Eigen::Vector3d(d.x(), d.y(), 1);
  return Eigen::Vector2d(cx + fx * s.x() / s.z(), cy + fy * s.y() / s.z());
}

Eigen::Vector3d PinholeCamera::Ray(const Eigen::Vector2d& px) const {
  const Eigen::Vector3d s((px.x() - cx) / fx, (px.y() - cy) / fy, 1);
  const Eigen::Vector3d dh = TiltMatrix(tau_x_deg, tau_y_deg).inverse() * s;
  const Eigen::Vector2d d(dh.x() / dh.z(), dh.y() / dh.z());
  // Newton on Distort(xy) = d, starting at d (the distortion is a small perturbation).
  Eigen::Vector2d xy = d;
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d f = Distort(xy) - d;
    if (f.norm() < 1e-14) break;
    constexpr double h = 1e-7;
    Eigen::Matrix2d j;
    j.col(0) =
        (Distort(xy + Eigen::Vector2d(h, 0)) - Distort(xy - Eigen::Vector2d(h, 0))) / (2 * h);
    j.col(1) =
        (Distort(xy + Eigen::Vector2d(0, h)) - Distort(xy - Eigen::Vector2d(0, h))) / (2 * h);
    xy -= j.inverse() * f;
  }
  return Eigen::Vector3d(xy.x(), xy.y(), 1).normalized();
}

}  // namespace drillcal::physcell
