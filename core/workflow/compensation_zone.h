#pragma once

// A local compensation zone of a large part (issue 15, item 6; docs/CELL_CONFIG.md, "Zones"): a
// wing skin metres long is not one rigid body to the accuracy it is drilled to, so it is split into
// zones, each with its own datum holes, its own compensation frame (its own BASE_DATA[n]) and the
// program holes drilled in that frame. A plain struct: CellConfig holds a list of them (empty: the
// whole part is one frame, as before); core/workflow/zones.h checks and solves them.
#include "core/basedetect/base_detection.h"
#include "core/geometry/pose.h"

#include <optional>
#include <string>
#include <vector>

namespace drillcal::workflow {

struct CompensationZone {
  std::string name;                         // "inboard", "mid", ...: unique, not empty
  int base_index = 0;                       // BASE_DATA[n] / wobjdata / UFRAME[n] of the zone
  std::vector<std::string> datum_hole_ids;  // ids of the cell's datum_holes, in measuring order
  std::vector<int> program_holes;           // indices (from 0) into the cell's program_holes
  BaseMethod method = BaseMethod::kLeastSquares;  // the frame exported for the zone
  // The zone's programmed base (robot base, mm/deg); empty: the workpiece's nominal_base.
  std::optional<XyzAbc> nominal_base;
  // The part's form inside the zone (+/-, 2 sigma per axis), mm: how far its holes may lie from one
  // rigid body (a bend the zone's frame cannot follow); 0: the cell's program_hole_form_mm.
  double form_mm = 0.0;
};

}  // namespace drillcal::workflow
