#pragma once

// A real cell's configuration file (JSON, docs/CELL_CONFIG.md): read strictly, every problem named
// by its file, line and JSON path, so that no mistake in the file becomes a robot motion.

#include "core/basedetect/acceptance.h"
#include "core/common/result.h"
#include "core/workflow/cell_config.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace drillcal::workflow {

// A cell configuration read from a file, with what the caller must know about where it came from.
struct LoadedCellConfig {
  // The configuration. Its limits are the file's when limits_from_file, else the defaults of
  // BaseAcceptanceLimits, which the caller replaces by the operator's (UseSettingsLimits).
  CellConfig config;
  std::string path;       // the file (the source name given to ParseCellConfig)
  std::string cell_name;  // the file's cell_name (the session library files sessions by cell)
  bool limits_from_file = false;  // the file has `limits`: they are the cell's and are used
};

// One problem of a cell file, with its place.
struct CellConfigFileProblem {
  std::string path;     // JSON path of the field ("datum_holes[2].p_mm[2]"), "" for the file
  std::string message;  // what is wrong and what to do
  int line = 0;         // 1-based line of the field (of its object when the field is missing)
  int column = 0;       // 1-based byte column, given for JSON syntax errors; 0 otherwise
  // "FILE:LINE: path: message" ("FILE:LINE:COLUMN: message" for a syntax error; a problem without
  // a position says so).
  std::string Describe(const std::string& file) const;
};

// Everything found in a cell file: the configuration when there was no problem.
struct CellConfigFileReport {
  std::string file;
  std::optional<LoadedCellConfig> loaded;
  std::vector<CellConfigFileProblem> problems;  // in file order (by line)
  bool ok() const { return loaded.has_value(); }
  // Every problem as Describe() gives it, one per entry.
  std::vector<std::string> Lines() const;
};

// A cell file is at most this many bytes (a real one has a few kB).
inline constexpr std::size_t kMaxCellConfigFileBytes = 4u << 20;

// Reads `text` as a cell file named `source_name` in the messages: JSON syntax (with line and
// column), then every field (CellConfigSource::kCellFile: required fields, types, unknown keys),
// then the range and consistency rules. Safe on any input: never throws, never crashes.
CellConfigFileReport CheckCellConfigText(std::string_view text, const std::string& source_name);
// CheckCellConfigText on the contents of the file `path` (a file that cannot be read is one
// problem without a position).
CellConfigFileReport CheckCellConfigFile(const std::string& path);

// The same as a Result: the error's message holds every problem, one line each (at most 20, then
// how many more), the code is kIo (unreadable), kParse (syntax, types, keys) or kInvalidArgument
// (values).
Result<LoadedCellConfig> ParseCellConfig(std::string_view text, const std::string& source_name);
Result<LoadedCellConfig> LoadCellConfigFile(const std::string& path);

// Gives the configuration the operator's limits (Settings > Tolerances) unless the file has its
// own; returns which are used, as a sentence for the session's log.
std::string UseSettingsLimits(LoadedCellConfig* loaded, const BaseAcceptanceLimits& settings);

// The session library files a session under the start page's cell name, not the file's: an error
// naming both when they differ (after trimming spaces), Ok when they agree.
Status CheckCellName(const LoadedCellConfig& loaded, const std::string& session_cell_name);

}  // namespace drillcal::workflow
