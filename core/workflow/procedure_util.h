#pragma once

// Helpers shared by the procedure steps (not part of the public API).
#include <string>

#include "core/workflow/procedure.h"

namespace drillcal::workflow::detail {

// Grabs one frame at the current pose and runs the hole detector on it.
Result<Capture> CaptureHere(CellIo& io, const HoleDetectorOptions& detector);

// Mean of n laser readings (each must succeed).
Result<double> ReadLaserAveraged(CellIo& io, int n);

// Moves and prefixes a failure with what the move was for.
Status Move(CellIo& io, const XyzAbc& target, const std::string& why);

}  // namespace drillcal::workflow::detail
