#pragma once
// Exports for quality systems (docs/SESSIONS.md, "Quality exports"): a per-hole CSV of every stored
// base-detection run for SPC tools, and the session result as one JSON document described by
// docs/session-result.schema.json. Both are made from a session file alone.

#include "core/common/result.h"
#include "core/session/session_reader.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace drillcal::quality {

// "drillcal-session-result", version 1: the "format" and "format_version" of the JSON document.
inline constexpr const char* kSessionResultFormat = "drillcal-session-result";
inline constexpr int kSessionResultFormatVersion = 1;

// The header of the per-hole CSV, in column order (documented in docs/SESSIONS.md).
const std::vector<std::string>& QualityCsvColumns();

// The per-hole CSV of `contents`: one row per datum hole (fit, check and excluded) of each stored
// base-detection result, then one per program hole of that result; RFC 4180 quoting, CR LF line
// ends, numbers with 17 significant digits. A result whose summary cannot be decoded is an Error
// (kCorrupt) naming it.
Result<std::string> QualityCsv(const session::SessionContents& contents);

// The session result document of `contents` (see docs/session-result.schema.json).
Result<nlohmann::json> SessionResultJson(const session::SessionContents& contents);

// Reads `session_path` (SessionReader::ReadAll: a damaged, foreign or missing file is its Error)
// and returns the CSV text / the JSON document.
Result<std::string> QualityCsvOfFile(const std::string& session_path);
Result<nlohmann::json> SessionResultJsonOfFile(const std::string& session_path);

// Writes `text` to `path` through a temporary file in the same folder that is renamed over `path`
// once complete: `path` is either left as it was or holds all of `text`, never a part of it.
Status WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace drillcal::quality
