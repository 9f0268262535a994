#pragma once

#include "core/common/result.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace drillcal {

// One hole of a calibration plate, in the plate's own 2D frame (mm). The plate frame is seen by the
// camera the same way as the visual frame: x to the image right, y to the image bottom when the
// plate is not rotated.
struct PlateHole {
  std::string id;  // "P1" ...
  Eigen::Vector2d p_mm = Eigen::Vector2d::Zero();
  double diameter_mm = 0;  // 0 = unknown / same as the plate default
};

// A calibration plate: the holes the camera sees and the spindle centre hole (equation 1).
struct PlateDefinition {
  std::string name;
  std::vector<PlateHole> holes;   // camera holes, P1 first
  double hole_diameter_mm = 3.0;  // default diameter of the camera holes
  Eigen::Vector2d spindle_hole_mm = Eigen::Vector2d::Zero();  // spindle centre hole, plate frame
  double spacing_tolerance_mm = 0.01;  // manufacturing tolerance of the hole positions
  // Checks ids are unique, at least two holes, no coincident holes, finite values.
  Status Validate() const;
  // Index of a hole by id, or -1.
  int IndexOf(const std::string& id) const;
};

// The paper's plate (section 2.1, Table 1): P1 at the centre, P2..P5 at 10 mm around it, P5 along
// +x, P4 along +y, P2 along -x, P3 along -y; spindle hole at l1 = 185 mm along P1->P4 and
// l2 = 109 mm along P1->P2, i.e. (-109, 185) mm.
PlateDefinition PaperFiveHolePlate();

}  // namespace drillcal
