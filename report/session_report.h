#pragma once
// The session report as a PDF (docs/REPORT.md): made from the session file alone with Qt's own PDF
// writer (QTextDocument laid out on a QPdfWriter), images with their hole overlays and the laser
// plots drawn with QPainter. Needs a QGuiApplication (fonts); no widgets.

#include "core/common/result.h"

#include <string>

namespace drillcal::report {

// SHA-256 of the file's bytes as 64 lower-case hex digits; kIo naming the file when it cannot be
// read. Opens the file read-only (never locks or modifies it).
Result<std::string> FileSha256(const std::string& path);

struct ReportFile {
  std::string path;    // the PDF written
  std::string sha256;  // of the session file
  int pages = 0;
};

// Reads `session_path` read-only and writes its report to `pdf_path`, through a temporary file in
// the same folder that is renamed over `pdf_path` once complete: on any error (a damaged, foreign
// or missing session, a folder that cannot be written) `pdf_path` is left as it was. The errors
// name the file and the problem.
Result<ReportFile> WriteSessionReport(const std::string& session_path, const std::string& pdf_path);

}  // namespace drillcal::report
