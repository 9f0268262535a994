#pragma once

#include "core/basedetect/acceptance.h"
#include "core/basedetect/base_detection.h"
#include "core/common/result.h"
#include "core/model/measurement_model.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::session {

// Base-detection inputs rebuilt from a session's raw measurements alone.
struct BaseDetectionInputs {
  HeadCalibration calibration;          // newest head_calibration snapshot
  HoleList nominal;                     // newest nominal_holes
  HoleList measured;                    // HoleInBase of the newest capture of each hole, base mm
  std::vector<std::int64_t> input_ids;  // measurements used
  std::vector<std::string> notes;       // superseded captures, holes without a nominal, ...
};

// Collects the inputs: the newest head calibration and nominal holes, and per hole id the newest
// hole_observation (re-measured holes supersede earlier captures). Holes listed in `check_ids`
// become check holes (measured, kept out of the fit).
Result<BaseDetectionInputs> GatherBaseDetectionInputs(
    const SessionReader& reader, const std::vector<std::string>& check_ids = {});

// The options a stored base-detection result was computed with (missing fields: defaults), to start
// a re-solve from. Extra keys stored by a re-solve ("acceptance_limits", "check_ids") are ignored.
Result<BaseDetectionOptions> BaseDetectionOptionsOf(const ResultRecord& result);

// What `session resolve` does.
struct ResolveRequest {
  BaseDetectionOptions options;        // method and solver options of the re-solve
  BaseAcceptanceLimits limits;         // acceptance gate
  std::vector<std::string> check_ids;  // holes to keep out of the fit
  std::string who = "engineer";        // recorded as author and in the audit log
  OpenOptions open;                    // older files: where the migrated copy goes
};

struct ResolveOutcome {
  std::int64_t result_id = 0;                // the new result
  std::optional<std::int64_t> derived_from;  // the base-detection result it re-solves, if any
  BaseDetectionSummary summary;
  Acceptance acceptance;
  std::string session_path;   // the file written (a migrated copy for older files)
  std::string migrated_from;  // set when an older file was migrated first
  std::vector<std::string> notes;
};

// Re-computes the base detection of a stored session from its raw data with other options and
// stores it as a NEW result (never overwriting), with an audit entry. Failures of the solver
// (e.g. collinear holes) are returned and nothing is stored.
Result<ResolveOutcome> ResolveBaseDetection(const std::string& path, const ResolveRequest& request);

}  // namespace drillcal::session
