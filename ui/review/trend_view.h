#pragma once

#include "core/session/session_library.h"
#include "ui/review/review_data.h"
#include "ui/review/review_tab.h"

#include <QString>
#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QTableWidget;

namespace drillcal::ui {

class FrameTrendPlot;

// Trend of the stored compensation frames across the sessions of one cell and workpiece, in
// session date order (FrameTrendPlot), with the points listed in a table.
class TrendView : public ReviewTab {
  Q_OBJECT
 public:
  // Empty until setSessions.
  explicit TrendView(QWidget* parent = nullptr);

  // Sessions to draw from (readable ones; the cell/workpiece chooser offers their pairs).
  void setSessions(const std::vector<session::SessionListing>& sessions);
  // Shows the trend of this cell and workpiece (exact names); false when no session matches.
  bool showTrend(const QString& cell, const QString& workpiece);
  // The frames on screen, in date order.
  const std::vector<review::StoredFrame>& frames() const { return frames_; }

  // Parts, for keyboard focus and tests.
  FrameTrendPlot* plot() const { return plot_; }
  QComboBox* groupCombo() const { return group_; }
  QComboBox* methodCombo() const { return method_; }
  // Checked: the plot shows each component's change since the first session (the table keeps the
  // stored values), so that a drift of a tenth of a millimetre is visible next to a 10 mm offset.
  QCheckBox* changeCheck() const { return change_; }
  QTableWidget* pointTable() const { return table_; }
  QLabel* statusLabel() const { return status_; }

 private:
  void redraw();

  std::vector<session::SessionListing> sessions_;
  std::vector<review::StoredFrame> frames_;
  QComboBox* group_ = nullptr;
  QComboBox* method_ = nullptr;
  QCheckBox* change_ = nullptr;
  FrameTrendPlot* plot_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* status_ = nullptr;
  bool filling_ = false;
};

}  // namespace drillcal::ui
