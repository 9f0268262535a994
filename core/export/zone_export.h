#pragma once

// Export of a zoned part's frames (issue 15, item 6): one frame per compensation zone, each its
// own robot base (KUKA BASE_DATA[n], ABB wobjdata, Fanuc UFRAME[n] through PR[n]). Every zone's
// text is a complete export of its own frame as WriteExport writes it (a $config.dat section, a
// RAPID declaration, a TP program), and is read back with ParseExport and compared before it is
// handed out.
#include "core/common/audit_sink.h"
#include "core/common/result.h"
#include "core/export/frame_export.h"
#include "core/export/frame_writer.h"

#include <string>
#include <vector>

namespace drillcal::robot_export {

// One zone's frame.
struct ZoneFrame {
  std::string zone;       // the zone's name (docs/CELL_CONFIG.md, "Zones")
  ExportRequest request;  // its correction, programmed base, base index and robot-side name
};

// One zone's export text and what reading it back gave.
struct ZoneExportText {
  std::string zone;
  int base_index = 0;
  std::string text;
  ParsedExport read_back;
  double read_back_mm = 0, read_back_deg = 0;  // |written - read back| of the robot's frame
};

// Largest difference a text may read back with: the writers' 7 decimals (ABB's 10-digit
// quaternion) give about 1e-7, so 1e-6 mm and 1e-6 deg.
inline constexpr double kZoneReadBackMm = 1e-6;
inline constexpr double kZoneReadBackDeg = 1e-6;

// Every zone's text in `format`, each read back and compared (kInternal naming the zone when a text
// does not read back within the limits). kInvalidArgument: no zones, a zone without a name, two
// zones with one name, base index or (Fanuc) position register, or a zone's request invalid for
// the format (the message names the zone: "zone 'mid': Fanuc user frame number must be 1..9").
Result<std::vector<ZoneExportText>> WriteZoneExports(ExportFormat format,
                                                     const std::vector<ZoneFrame>& zones);

// One zone's write to a live controller.
struct ZoneWrite {
  std::string zone;
  RobotWriteRequest request;  // its frame (base index, name), gate limits, who, verdict
};

// Writes every zone's base through `writer` in order, each by WriteBaseToRobot (gate, the value
// held now, `confirm`, write, read back and compare, audit). Refused before anything is written
// (kInvalidArgument) when there are no zones, two zones share a name or a base index, or a zone's
// frame is invalid for KUKA. Stops at the first zone whose write fails: the error names that zone
// and the zones already written (the controller holds their new bases).
Result<std::vector<RobotWriteOutcome>> WriteZoneBasesToRobot(FrameWriter& writer,
                                                             const std::vector<ZoneWrite>& zones,
                                                             AuditSink& audit,
                                                             const ConfirmWrite& confirm = {});

}  // namespace drillcal::robot_export
