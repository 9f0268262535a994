#pragma once
// What goes into the session report (docs/REPORT.md), read from a session file's contents alone:
// plain C++ (no Qt), laid out as a PDF by report/session_report.*. Every number is already
// formatted with its unit, and with its uncertainty where the session stores one.

#include "core/common/result.h"
#include "core/session/session_reader.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::report {

// One number: "pixel scale" "50.10991" "0.00017" "px/mm" (uncertainty empty when there is none).
struct Quantity {
  std::string name, value, uncertainty, unit;
};

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each row has header.size() cells
};

// A stored image with the hole centres the session holds for it drawn on top.
struct ImageMark {
  std::string label;
  double x_px = 0, y_px = 0;
};
struct ReportImage {
  std::int64_t measurement_id = 0;
  std::string caption;
  std::vector<ImageMark> marks;
  double mark_radius_px = 0;  // the hole's radius in the image (0: a default marker)
};

// A scatter plot, optionally with the line y = intercept + slope * x.
struct Plot {
  std::string title, x_label, y_label;
  std::vector<double> x, y;
  std::optional<double> intercept, slope;
  bool zero_line = false;  // a residual plot: draw y = 0
};

// One step of the session, or one base-detection result.
struct Section {
  std::string title;
  std::string status;   // "completed", "started", "not started"; empty for a result
  std::string verdict;  // green / amber / red; empty when the step has no result
  std::string result;   // "result 7 (lsq), 2026-12-24T06:04:51.701Z, by simulation"
  std::vector<std::string> reasons;
  std::vector<Quantity> quantities;
  std::vector<Table> tables;
  std::vector<Plot> plots;
  std::vector<ReportImage> images;
  std::vector<std::string> notes;
  bool new_page = false;  // starts on a new page (each base-detection result)
};

struct ReportContent {
  std::string session_path, uuid, cell, workpiece, operator_name, software_version, created_utc;
  std::string status;  // the resume message ("complete: every planned step is completed")
  std::string notes;
  int schema_version = 0;
  // The head calibration the base detection used: where it came from and when it was stored.
  std::string calibration_source, calibration_date;
  std::vector<Quantity> calibration;
  Table steps;                    // one row per planned step: step, status, verdict, results
  std::vector<Section> sections;  // steps in order, each base-detection result after its step
  Section export_section;         // frames saved and written, with their read-back
  Table audit;                    // every audit entry; overrides marked
  int overrides = 0;              // audit entries that are overrides or acceptances
};

// The content of the report of `contents`. kCorrupt naming the result when a stored result cannot
// be decoded (the file is damaged or foreign).
Result<ReportContent> BuildReportContent(const session::SessionContents& contents);

// Number formats the report uses (tests compare with them): fixed decimals for mm, deg and px.
std::string Mm(double v);   // 4 decimals
std::string Deg(double v);  // 5 decimals
std::string Px(double v);   // 3 decimals

}  // namespace drillcal::report
