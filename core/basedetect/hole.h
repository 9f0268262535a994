#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace drillcal {

// Whether a hole takes part in a fit or is only checked against it.
enum class HoleRole { kFit, kCheck };

// One datum hole in robot base coordinates (mm), nominal or measured.
struct Hole {
  std::string id;                                  // matches nominal and measured rows ("P1")
  Eigen::Vector3d p_mm = Eigen::Vector3d::Zero();  // position in robot base coordinates, mm
  std::optional<Eigen::Vector3d> normal;           // unit surface normal in robot base coordinates
  double weight = 1.0;                             // relative weight in least squares (> 0)
  HoleRole role = HoleRole::kFit;                  // kCheck: measured, kept out of the fit
};

using HoleList = std::vector<Hole>;

// "fit" / "check".
const char* HoleRoleName(HoleRole role);

}  // namespace drillcal
