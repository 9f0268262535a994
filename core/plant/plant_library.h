#pragma once
// Reading the plant library (docs/PLANT_LIBRARY.md): the sessions of every cell with the filters
// of a folder's library (session::SessionFilter, same meaning), and the trend of the stored
// compensation frames of one cell, as the review's trend picks them (per session the newest
// base-detection result of a method or of any method, in session date order). Read-only: works
// with the reviewers' role.

#include "core/basedetect/base_detection.h"
#include "core/common/result.h"
#include "core/geometry/pose.h"
#include "core/plant/pg_connection.h"
#include "core/session/session_library.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::plant {

// One session row of the library.
struct LibrarySession {
  std::string uuid, kind, cell, workpiece, operator_name, software_version;
  std::string started_utc, finished_utc;  // ISO 8601 UTC with ms ("" when not finished)
  bool complete = false;
  std::string status;
  std::optional<Verdict> verdict;  // newest base-detection result, if any
  std::string content_hash, source_host, source_path, published_utc;
  int revision = 0;  // 1 + how often it was replaced by a grown copy
  std::int64_t measurements = 0, results = 0, audit = 0;
};

// Which part of a listing: at most `limit` sessions (0: every one) after the first `offset`, in
// the listing's order (newest first).
struct LibraryPaging {
  std::int64_t limit = 0;
  std::int64_t offset = 0;
};

// Sessions matching `filter` (cell, workpiece, operator: case-insensitive substrings; dates as in
// a folder; verdict of the newest base-detection result), newest first, the part `paging` asks
// for (filter and paging are applied by the server). filter.recursive is meaningless here and
// ignored. Bad dates and a negative limit or offset are kInvalidArgument.
Result<std::vector<LibrarySession>> ListLibrary(PgConnection& db,
                                                const session::SessionFilter& filter = {},
                                                const LibraryPaging& paging = {});

// How many sessions match `filter` (as ListLibrary), counted by the server.
Result<std::int64_t> CountLibrary(PgConnection& db, const session::SessionFilter& filter = {});

// Every cell, workpiece and operator name of the library (sorted, distinct, none empty) and the
// number of sessions: what the review's filter choosers offer without listing every session.
struct LibraryNames {
  std::vector<std::string> cells, workpieces, operators;
  std::int64_t sessions = 0;
};
Result<LibraryNames> ListLibraryNames(PgConnection& db);

// One session's frame on the trend.
struct LibraryFramePoint {
  std::string session_uuid, started_utc, cell, workpiece, operator_name;
  std::int64_t result_id = 0;
  std::string method, verdict;
  XyzAbc frame;  // actual_from_nominal, KUKA X, Y, Z (mm), A, B, C (deg)
  // 1-sigma of [tx, ty, tz (mm), rx, ry, rz (deg)] when the result has a covariance.
  std::optional<std::array<double, 6>> sigma;
};

// The trend of cell `cell` (exact name), of one workpiece when `workpiece` is not empty: per
// session the newest base-detection result of `method` (any method when nullopt), oldest session
// first.
Result<std::vector<LibraryFramePoint>> LibraryTrend(PgConnection& db, const std::string& cell,
                                                    const std::string& workpiece = "",
                                                    std::optional<BaseMethod> method = {});

}  // namespace drillcal::plant
