#include "ui/wizard/page_util.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>

#include <cmath>

namespace drillcal::ui {

QTableWidget* MakeTable(const QStringList& headers, QWidget* parent) {
  auto* t = new QTableWidget(0, static_cast<int>(headers.size()), parent);
  t->setHorizontalHeaderLabels(headers);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->verticalHeader()->setVisible(false);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  t->horizontalHeader()->setStretchLastSection(true);
  t->setAlternatingRowColors(true);
  return t;
}

void SetRows(QTableWidget* table, const std::vector<QStringList>& rows) {
  table->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    for (int c = 0; c < rows[r].size() && c < table->columnCount(); ++c) {
      auto* item = new QTableWidgetItem(rows[r][c]);
      bool numeric = false;
      rows[r][c].toDouble(&numeric);
      item->setTextAlignment((numeric ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter);
      table->setItem(r, c, item);
    }
  }
  table->resizeColumnsToContents();
}

QString BreakableName(const QString& name) {
  QString out;
  out.reserve(name.size() + name.size() / 4);
  for (const QChar c : name) {
    out += c;
    if (c == QLatin1Char('_') || c == QLatin1Char('-') || c == QLatin1Char('.'))
      out += QChar(0x200B);
  }
  return out;
}

QLabel* MakeSummaryLabel(QWidget* parent) {
  auto* l = new QLabel(parent);
  l->setWordWrap(true);
  l->setTextFormat(Qt::RichText);
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  l->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  l->setObjectName(QStringLiteral("ResultSummary"));
  return l;
}

std::vector<HoleOverlay> Overlays(const HoleDetectionSummary& detection,
                                  const std::map<std::string, int>& ids) {
  std::vector<HoleOverlay> out;
  for (int i = 0; i < static_cast<int>(detection.holes.size()); ++i) {
    const DetectedHole& h = detection.holes[i];
    HoleOverlay o;
    o.centre_px = QPointF(h.centre_px.x(), h.centre_px.y());
    o.semi_axes_px = QSizeF(h.semi_major_px, h.semi_minor_px);
    o.angle_deg = h.angle_deg;
    for (const auto& [id, index] : ids) {
      if (index == i) o.id = QString::fromStdString(id);
    }
    if (!ids.empty() && o.id.isEmpty()) o.colour = QColor(255, 160, 0);  // not on the plate
    out.push_back(o);
  }
  return out;
}

CameraFrame StillFrame(const cv::Mat& image, std::vector<HoleOverlay> holes) {
  CameraFrame f;
  f.image = image;
  f.sequence = 0;
  f.holes = std::move(holes);
  return f;
}

}  // namespace drillcal::ui
