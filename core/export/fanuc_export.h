#pragma once

// Fanuc: a TP program (.ls) that fills PR[n] with X, Y, Z, W, P, R and sets UFRAME[k]=PR[n].

#include "core/common/result.h"
#include "core/export/frame_export.h"

#include <string>

namespace drillcal::robot_export {

// The .ls text; the correction and BASE_nominal are carried in remark lines ("! C.X=...").
Result<std::string> WriteFanuc(const ExportRequest& request);
// Reads the PR[n,i] assignments, the UFRAME[k]=PR[n] line and the remarks back.
Result<ParsedExport> ParseFanuc(const std::string& text);

}  // namespace drillcal::robot_export
