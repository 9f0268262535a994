#pragma once

#include "core/common/result.h"

#include <optional>
#include <string>
#include <vector>

namespace drillcal {

// A CSV table: a header row and data rows, each remembering its 1-based line number in the file.
struct CsvTable {
  std::vector<std::string> header;
  struct Row {
    int line = 0;
    std::vector<std::string> fields;
  };
  std::vector<Row> rows;
  // Column index of a header name (case-insensitive, trimmed), or -1.
  int Column(const std::string& name) const;
};

// Parses CSV text (RFC 4180 quoting, CR LF or LF, UTF-8 BOM, blank lines and '#' comment lines
// skipped, fields trimmed). `source` names the input in messages ("nominal.csv").
Result<CsvTable> ParseCsv(const std::string& text, const std::string& source);

// Reads and parses a CSV file; a missing or unreadable file is an Io error naming the path.
Result<CsvTable> ReadCsvFile(const std::string& path);

// Parses a finite decimal number (no trailing garbage, no NaN/inf), or nullopt.
std::optional<double> ParseFiniteDouble(const std::string& text);

}  // namespace drillcal
