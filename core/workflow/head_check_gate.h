#pragma once

// The head-check gate of base detection (issue 15 item 5, docs/UNCERTAINTY.md "Head check"):
// base detection with a drifted head is refused until the head is recalibrated. A head check
// refuses when it found a quantity drifted and it is newer than the calibration step of the
// calibration in use that measures that quantity (pixel scale and spindle offset: step 1; camera
// rotation: step 2; laser zero: step 3b). So the latest check of the cell having failed refuses
// until the head is recalibrated, and so does any failed check newer than the calibration. An
// engineer may override (name and reason), written to the session's audit log first.
#include "core/common/result.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "core/workflow/head_check.h"

#include <optional>
#include <string>
#include <vector>

namespace drillcal::workflow {

// An engineer's decision to run base detection although a head check refuses it.
struct HeadCheckOverride {
  std::string engineer;
  std::string reason;
};

// When the calibration in use measured each quantity (ISO 8601 UTC; empty: not known, then every
// drifted check of the cell refuses).
struct CalibrationTimes {
  std::string position_utc, direction_utc, laser_zero_utc;
};

struct HeadGateDecision {
  bool refused = false;
  std::string reason;               // why, naming the checks, their times and the quantities
  std::vector<std::string> checks;  // the head-check files that refuse
};

// The gate's rule on stored checks (ListHeadChecks) against the calibration's times.
HeadGateDecision JudgeHeadChecks(const std::vector<StoredHeadCheck>& checks,
                                 const CalibrationTimes& calibration);

// The calibration times of the session in `reader`: the newest stored result of steps 1, 2 and 3b
// (a session whose head calibration came from elsewhere: when its base detection recorded it).
CalibrationTimes CalibrationTimesOf(const session::SessionReader& reader);

// The gate where base detection starts (SessionRunner::RunBase): the head checks of the session's
// cell (its stored metadata) in the session file's folder against the session's calibration
// times. Refused (kRefused, the reason; the refusal audited in the session) unless `override_`
// names an engineer and a reason, which is audited before Ok. No writer (a session measured
// without a file): no folder to look in, Ok.
Status GateBaseDetection(session::SessionWriter* writer, const std::string& who,
                         const std::optional<HeadCheckOverride>& override_);

}  // namespace drillcal::workflow
