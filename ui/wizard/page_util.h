#pragma once

// Small display helpers shared by the wizard pages (tables, numbers, detection overlays).
#include "core/vision/hole_detector.h"
#include "ui/frame_source.h"
#include "ui/number_text.h"

#include <QString>
#include <QStringList>

#include <map>
#include <string>
#include <vector>

class QLabel;
class QTableWidget;
class QWidget;

namespace drillcal::ui {

// A read-only table with `headers`, numbers right-aligned, readable row height.
QTableWidget* MakeTable(const QStringList& headers, QWidget* parent);
// Replaces the rows of `table` (each row one cell per header).
void SetRows(QTableWidget* table, const std::vector<QStringList>& rows);
// A word-wrapped rich-text label for a result summary.
QLabel* MakeSummaryLabel(QWidget* parent);
// `name` (a file name, an id) with a break opportunity (U+200B) after each '_', '-' and '.', so a
// word-wrapped label can break it instead of running past its edge.
QString BreakableName(const QString& name);
// The detected holes as overlays; holes named in `ids` (id -> detection index) get their id.
std::vector<HoleOverlay> Overlays(const HoleDetectionSummary& detection,
                                  const std::map<std::string, int>& ids = {});
// One still frame with the detection drawn.
CameraFrame StillFrame(const cv::Mat& image, std::vector<HoleOverlay> holes);

}  // namespace drillcal::ui
