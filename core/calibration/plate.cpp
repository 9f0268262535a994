#include "core/calibration/plate.h"

#include <cmath>
#include <set>

namespace drillcal {

Status PlateDefinition::Validate() const {
  if (holes.size() < 2)
    return MakeError(ErrorCode::kInvalidArgument, "plate '" + name + "' needs at least two holes");
  std::set<std::string> ids;
  for (const auto& h : holes) {
    if (h.id.empty())
      return MakeError(ErrorCode::kInvalidArgument, "plate '" + name + "' has a hole without id");
    if (!ids.insert(h.id).second)
      return MakeError(ErrorCode::kInvalidArgument,
                       "plate '" + name + "' has duplicate hole id '" + h.id + "'");
    if (!h.p_mm.allFinite() || !std::isfinite(h.diameter_mm) || h.diameter_mm < 0) {
      return MakeError(ErrorCode::kInvalidArgument, "plate '" + name + "' hole '" + h.id +
                                                        "' has a non-finite or negative value");
    }
  }
  for (size_t i = 0; i < holes.size(); ++i) {
    for (size_t j = i + 1; j < holes.size(); ++j) {
      if ((holes[i].p_mm - holes[j].p_mm).norm() < 1e-6) {
        return MakeError(ErrorCode::kInvalidArgument, "plate '" + name + "' holes '" + holes[i].id +
                                                          "' and '" + holes[j].id + "' coincide");
      }
    }
  }
  if (!spindle_hole_mm.allFinite())
    return MakeError(ErrorCode::kInvalidArgument,
                     "plate '" + name + "' spindle hole position is not finite");
  if (!(std::isfinite(hole_diameter_mm) && hole_diameter_mm > 0))
    return MakeError(ErrorCode::kInvalidArgument,
                     "plate '" + name + "' hole diameter must be positive");
  if (!(std::isfinite(spacing_tolerance_mm) && spacing_tolerance_mm >= 0))
    return MakeError(ErrorCode::kInvalidArgument,
                     "plate '" + name + "' spacing tolerance must be >= 0");
  return Ok{};
}

int PlateDefinition::IndexOf(const std::string& id) const {
  for (size_t i = 0; i < holes.size(); ++i) {
    if (holes[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

PlateDefinition PaperFiveHolePlate() {
  PlateDefinition p;
  p.name = "paper five-hole cross, 10 mm";
  p.holes = {{"P1", {0, 0}, 0},
             {"P2", {-10, 0}, 0},
             {"P3", {0, -10}, 0},
             {"P4", {0, 10}, 0},
             {"P5", {10, 0}, 0}};
  p.hole_diameter_mm = 3.0;
  // l1 = 185 mm along P1->P4 (+y), l2 = 109 mm along P1->P2 (-x).
  p.spindle_hole_mm = {-109.0, 185.0};
  p.spacing_tolerance_mm = 0.01;
  return p;
}

}  // namespace drillcal
