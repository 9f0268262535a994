#pragma once

// "Write every zone" (issue 15, item 6): the newest frame of every compensation zone of an open
// session, each written to its own robot base (KUKA BASE_DATA[n]) through
// robot_export::WriteZoneBasesToRobot, after one confirmation of every zone's old and new value and
// one sign-off: the front ends' counterpart of OpenSession::WriteToRobot for a zoned part.
#include "core/common/result.h"
#include "core/export/frame_writer.h"
#include "core/export/zone_export.h"
#include "core/workflow/calibration_session.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::workflow {

class OpenSession;

// One zone as the operator confirms it and as it was written.
struct ZoneWriteLine {
  std::string zone;
  int base_index = 0;
  FrameRef frame;                      // the zone's newest frame (its run, its method)
  robot_export::WritePreview preview;  // the value held before, the value written, its verdict
  bool written = false;                // the controller holds the new base (read back)
  XyzAbc read_back;                    // what the controller returned after the write
};

// What "write every zone" did.
struct ZoneWriteAttempt {
  // Every zone's outcome (in the zones' order), or why the write stopped: a refusal before
  // anything was written, or the zone that failed and the zones written before it (their lines
  // are `written`).
  Result<std::vector<robot_export::RobotWriteOutcome>> outcome =
      MakeError(ErrorCode::kRefused, "Nothing was written.");
  std::vector<ZoneWriteLine> zones;  // every zone (empty when refused before the previews)
  bool gate_refused = false;         // a zone's correction is beyond the plausibility limits
  bool cancelled = false;            // the operator cancelled in the confirmation or the sign-off
  std::string session_note;          // written, but the session could not record it
};

// Asks the operator once for every zone (each its name, base and preview: the value held now, the
// new value, the verdict), and the sign-off; true writes every zone, false writes none.
using ConfirmZoneWrites = std::function<bool(const std::vector<ZoneWriteLine>& zones)>;

// Writes the newest frame of every zone of `session` (CalibrationSession::NewestZoneRuns, each
// zone's method), asked for by a screen showing `session_path`, through `writer`. Refused before
// anything is read or written when the session has no zones, a zone has no exportable frame yet, a
// frame is not this session's (RobotWriteRequestFor), `may_write` refuses (audited), or a zone's
// correction is beyond the plausibility limits without `gate_override`; then every zone's base is
// read, `confirm` is asked once, and WriteZoneBasesToRobot writes and reads back zone after zone
// (each audited). On success the export step is completed.
ZoneWriteAttempt WriteZonesToRobot(OpenSession& session, robot_export::FrameWriter& writer,
                                   const std::string& session_path,
                                   const std::optional<robot_export::Override>& gate_override,
                                   const ConfirmZoneWrites& confirm,
                                   const std::function<Status()>& may_write);

}  // namespace drillcal::workflow
