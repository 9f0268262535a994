#pragma once

// JSON and CSV exports with full double precision (shortest exact text): the correction, and when
// given BASE_nominal and the corrected base, each as XYZABC, quaternion and (JSON) matrix.

#include "core/common/result.h"
#include "core/export/frame_export.h"

#include <string>

namespace drillcal::robot_export {

// {"format": "drillcal-frame-export", "format_version": 1, "actual_from_nominal": {...}, ...}.
Result<std::string> WriteJsonExport(const ExportRequest& request);
Result<ParsedExport> ParseJsonExport(const std::string& text);

// Optional "# comment" line, header line, then one row per frame:
// frame,base_index,name,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg,qw,qx,qy,qz.
Result<std::string> WriteCsvExport(const ExportRequest& request);
Result<ParsedExport> ParseCsvExport(const std::string& text);

}  // namespace drillcal::robot_export
