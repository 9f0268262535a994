#pragma once

#include "core/basedetect/acceptance.h"
#include "core/basedetect/base_detection.h"
#include "core/geometry/pose.h"

#include <nlohmann/json.hpp>

namespace drillcal::cli {

// {x, y, z, a, b, c} of a frame (mm, deg).
nlohmann::json XyzAbcJson(const XyzAbc& f);

// The solve --json object: actual_from_nominal, matrix, residuals, rms_mm, max_mm, warnings,
// check residuals, distances, covariance and target_errors (when computed), verdict.
nlohmann::json BaseDetectionToJson(const BaseDetectionSummary& s, const Acceptance& acc);

}  // namespace drillcal::cli
