#pragma once

#include "core/session/session_reader.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/procedure.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::workflow {

// The newest stored base-detection run of one compensation zone (issue 15 item 6).
struct RestoredZoneRun {
  int zone = 0;  // into the cell configuration's zones
  std::string name;
  BaseStepResult base;  // newest result per method of the zone; holes: those of its inputs
  std::map<BaseMethod, std::int64_t> result_ids;
  std::string stored_utc;
  std::vector<std::int64_t> inputs;  // the newest result's input measurements
};

// What a stored session already holds, decoded back into the procedure's result types so that an
// interrupted session continues where it stopped (completed steps are not repeated, datum holes
// already measured are not measured again) and a finished one can be reviewed.
struct RestoredSession {
  session::StoredSession session;
  session::ResumePoint resume;
  std::optional<CellConfig> cell_config;       // the configuration the session was run with
  std::optional<PositionStepResult> position;  // present when the step was completed
  std::optional<DirectionStepResult> direction;
  std::optional<LaserStepResult> laser;
  std::optional<LaserZeroStepResult> zero;
  std::optional<HeadCalibration> head;  // the calibration the base detection used (or assembled)
  std::vector<DatumMeasurement> holes;  // datum holes measured so far (p_base from `head`)
  std::optional<BaseStepResult> base;   // newest result per method, when the step was completed
  std::map<BaseMethod, std::int64_t> base_result_ids;  // the stored result of each method in `base`
  std::string base_stored_utc;                         // when the newest of them was stored
  // A zoned step 4: the newest run of each zone (in the zones' order); `base` then holds only
  // whole-part results stored besides them (none, usually).
  std::vector<RestoredZoneRun> zone_runs;
  // An interrupted step 4 (the resume point is base detection): the datum holes measured after its
  // head calibration was recorded, newest per id, with their measurement ids, and that head
  // calibration; resuming the step keeps them. `resume_input_ids` are the ids of that calibration
  // and of the nominal holes recorded with it (the inputs of the result besides the holes).
  std::vector<DatumMeasurement> resume_holes;
  std::optional<HeadCalibration> resume_head;
  std::vector<std::int64_t> resume_input_ids;
};

// Reads everything back (read-only); the step images are decoded from their PNGs.
Result<RestoredSession> RestoreSession(const session::SessionReader& reader);

}  // namespace drillcal::workflow
