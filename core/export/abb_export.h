#pragma once

// ABB RAPID: PERS wobjdata with the frame in the user frame (uframe) and an identity object frame.

#include "core/common/result.h"
#include "core/export/frame_export.h"

#include <string>

namespace drillcal::robot_export {

// RAPID pose aggregate "[[x,y,z],[q1,q2,q3,q4]]" (mm; normalised scalar-first quaternion, q1 >= 0).
std::string FormatRapidPose(const Rigid3& frame);

// Parses a RAPID pose aggregate; the quaternion must be normalised to 1e-6.
Result<Rigid3> ParseRapidPose(const std::string& value);

// "PERS wobjdata <name>:=[FALSE,TRUE,"",[uframe],[[0,0,0],[1,0,0,0]]];" with comment lines.
Result<std::string> WriteAbb(const ExportRequest& request);
// Reads the first PERS/TASK PERS/CONST wobjdata declaration; frame = uframe * oframe.
Result<ParsedExport> ParseAbb(const std::string& text);

}  // namespace drillcal::robot_export
