#pragma once

#include <Eigen/Core>

#include <optional>

namespace drillcal::physcell {

// A pinhole camera with Brown-Conrady radial (k1, k2, k3) and tangential (p1, p2) distortion and a
// tilted sensor (tau_x, tau_y: rotations of the sensor plane about the camera's x and y axes), the
// model OpenCV's calib3d documents (distortion coefficients k1 k2 p1 p2 k3 ... tau_x tau_y).
// Camera frame: origin at the optical centre, +Z along the optical axis towards the scene, +X along
// the image columns, +Y along the rows. Pixels: OpenCV convention (integer = pixel centre).
struct PinholeCamera {
  int width = 1600, height = 1200;
  double fx = 12500, fy = 12500;        // focal length, px
  double cx = 799.5, cy = 599.5;        // principal point, px
  double k1 = 0, k2 = 0, k3 = 0;        // radial distortion
  double p1 = 0, p2 = 0;                // tangential distortion
  double tau_x_deg = 0, tau_y_deg = 0;  // sensor tilt

  // The pixel a point (camera frame, mm) images to; nullopt when it is not in front of the lens.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_camera) const;
  // The unit direction (camera frame) of the ray that images to `px`: the inverse of Project
  // (distortion inverted iteratively to 1e-12 in normalised coordinates).
  Eigen::Vector3d Ray(const Eigen::Vector2d& px) const;
  // Normalised undistorted (x, y) -> normalised distorted (x', y').
  Eigen::Vector2d Distort(const Eigen::Vector2d& xy) const;
};

}  // namespace drillcal::physcell
