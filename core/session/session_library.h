#pragma once

#include "core/basedetect/acceptance.h"
#include "core/common/result.h"
#include "core/session/session_types.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::session {

// Which sessions a library search keeps; empty fields match everything.
struct SessionFilter {
  std::string from_date;  // keep sessions created on or after ("2024-05-01" or full ISO 8601 UTC)
  std::string to_date;    // keep sessions created on or before (a date includes that whole day)
  std::string cell;       // case-insensitive substring of the cell name
  std::string workpiece;  // case-insensitive substring of the workpiece
  std::string operator_name;       // case-insensitive substring of the operator
  std::optional<Verdict> verdict;  // verdict of the newest base-detection result
  bool recursive = false;          // also search sub-folders
  // Checks the date formats.
  Status Validate() const;
};

// One session file found in a folder.
struct SessionListing {
  std::string path;
  bool readable = false;
  std::string error;  // why it could not be read (readable == false)
  std::string uuid, created_utc, cell, workpiece, operator_name, software_version;
  int schema_version = 0;
  std::int64_t measurements = 0, results = 0;
  std::optional<Verdict> verdict;  // newest base-detection result, if any
  std::optional<std::int64_t> verdict_result_id;
  ResumePoint resume;
  // Set by workflow::AnnotateHeadChecks for a shift head check's file (ListSessions leaves them
  // empty): kind "head check", its verdict as a colour (within green, not judged amber, drift red)
  // and summary its one-line result or why it did not finish.
  std::string kind, summary;
};

// Session files ("*.drillcal") in `dir`, newest first, matching `filter`; files that cannot be read
// are listed with their reason when no filter field is set (they cannot match one). Read-only.
Result<std::vector<SessionListing>> ListSessions(const std::string& dir,
                                                 const SessionFilter& filter = {});

}  // namespace drillcal::session
