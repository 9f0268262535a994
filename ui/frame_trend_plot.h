#pragma once

#include "core/geometry/pose.h"

#include <QDateTime>
#include <QString>
#include <QWidget>

#include <array>
#include <utility>
#include <vector>

class QChart;
class QDateTimeAxis;
class QLineSeries;
class QValueAxis;

namespace drillcal::ui {

// One session's compensation frame for the trend plot.
struct FrameTrendPoint {
  QDateTime when;   // when the session's base detection was accepted
  XyzAbc frame;     // actual_from_nominal as KUKA X, Y, Z (mm), A, B, C (deg)
  QString session;  // session id or name (tooltip)
};

// Labels of a time axis from `from` to `to`: clock time within one day (the date in the title),
// date and time within a few days, dates beyond.
struct TimeAxisStyle {
  QString format;  // QDateTime format of the tick labels
  QString title;
};
TimeAxisStyle TimeAxisFor(const QDateTime& from, const QDateTime& to);

// Trend of compensation frames across sessions of one cell/workpiece (Qt Charts): X, Y, Z in mm
// above, A, B, C in degrees below, against the session date.
class FrameTrendPlot : public QWidget {
  Q_OBJECT
 public:
  explicit FrameTrendPlot(QWidget* parent = nullptr);

  // Replaces the points (any order; drawn sorted by time). Points with an invalid date or a
  // non-finite component are left out and counted in skippedCount().
  void setPoints(std::vector<FrameTrendPoint> points);
  // Points left out by the last setPoints.
  int skippedCount() const { return skipped_; }
  // Series of component i (0..5 = x, y, z, a, b, c); x values are ms since the epoch.
  QLineSeries* componentSeries(int i) const { return series_.at(i); }
  // Title shown above the plots.
  void setTitle(const QString& title);
  // Tick label format of the time axes chosen for the points shown.
  const QString& timeFormat() const { return time_format_; }
  // Range of the time axes.
  std::pair<QDateTime, QDateTime> timeRange() const;

 private:
  QChart* translation_ = nullptr;
  QChart* rotation_ = nullptr;
  std::array<QLineSeries*, 6> series_{};
  QDateTimeAxis* t_time_ = nullptr;
  QDateTimeAxis* r_time_ = nullptr;
  QValueAxis* t_value_ = nullptr;
  QValueAxis* r_value_ = nullptr;
  int skipped_ = 0;
  QString time_format_;
};

}  // namespace drillcal::ui
