#pragma once

// The review's trend of the head checks of one cell (issue 15 item 5): the stored checks of the
// library folder (core/workflow/head_check.h, read off the GUI thread), one measured value at a
// time on a control chart whose centre line, limits and Western Electric flags come from core
// (core/uncertainty/control_chart.h), and every check in a table with its verdict per quantity.
// Shows only what core computed.
#include "core/workflow/head_check.h"
#include "ui/review/review_tab.h"

#include <QFutureWatcher>
#include <QString>
#include <QWidget>

#include <vector>

class QChart;
class QChartView;
class QComboBox;
class QLabel;
class QLineSeries;
class QScatterSeries;
class QTableWidget;

namespace drillcal::ui {

class HeadCheckView : public ReviewTab {
  Q_OBJECT
 public:
  explicit HeadCheckView(QWidget* parent = nullptr);

  // Reads the head checks of `dir` off the GUI thread; loaded() when they are in.
  void setDirectory(const QString& dir);
  // Shows cell `cell`'s checks (exact name); false when the folder has none of it.
  bool showCell(const QString& cell);

  // Parts, for tests.
  QComboBox* cellCombo() const { return cell_; }
  QComboBox* seriesCombo() const { return series_; }
  QTableWidget* checkTable() const { return table_; }
  QLabel* statusLabel() const { return status_; }
  QLineSeries* valueSeries() const { return values_; }
  QScatterSeries* flaggedSeries() const { return flagged_; }
  QLineSeries* upperLimitSeries() const { return upper_; }
  // The trend on screen (the chosen cell's).
  const workflow::HeadCheckTrend& trend() const { return trend_; }

 signals:
  void loaded();

 private:
  struct Loaded {
    std::vector<workflow::StoredHeadCheck> checks;
    QString error;
  };
  void onLoaded();
  void redraw();

  QString dir_;
  std::vector<workflow::StoredHeadCheck> all_;
  workflow::HeadCheckTrend trend_;
  QFutureWatcher<Loaded> watcher_;
  QComboBox* cell_ = nullptr;
  QComboBox* series_ = nullptr;
  QLabel* status_ = nullptr;
  QChart* chart_ = nullptr;
  QChartView* view_ = nullptr;
  QLineSeries* values_ = nullptr;
  QScatterSeries* flagged_ = nullptr;
  QLineSeries* centre_ = nullptr;
  QLineSeries* upper_ = nullptr;
  QLineSeries* lower_ = nullptr;
  QTableWidget* table_ = nullptr;
  bool filling_ = false;
};

}  // namespace drillcal::ui
