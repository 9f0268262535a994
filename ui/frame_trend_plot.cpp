#include "ui/frame_trend_plot.h"

#include "ui/chart_style.h"

#include <QChart>
#include <QChartView>
#include <QDateTimeAxis>
#include <QGraphicsLayout>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace drillcal::ui {
namespace {

const char* kNames[6] = {"X", "Y", "Z", "A", "B", "C"};

double Component(const XyzAbc& f, int i) { return f.ToArray()[static_cast<std::size_t>(i)]; }

}  // namespace

TimeAxisStyle TimeAxisFor(const QDateTime& from, const QDateTime& to) {
  const qint64 span = from.msecsTo(to);
  if (from.date() == to.date())
    return {QStringLiteral("HH:mm"),
            QObject::tr("Session time on %1").arg(from.date().toString(Qt::ISODate))};
  if (span < 3LL * 24 * 3600 * 1000)
    return {QStringLiteral("MM-dd HH:mm"), QObject::tr("Session date and time")};
  return {QStringLiteral("yyyy-MM-dd"), QObject::tr("Session date")};
}

FrameTrendPlot::FrameTrendPlot(QWidget* parent) : QWidget(parent) {
  auto make_chart = [&](QChart*& chart, QDateTimeAxis*& time, QValueAxis*& value, int first,
                        const QString& unit_title) {
    chart = new QChart;
    StyleChart(chart);
    time = new QDateTimeAxis(chart);
    time->setFormat(QStringLiteral("yyyy-MM-dd"));
    time->setTickCount(6);
    StyleAxis(time, tr("Session date"));
    value = new QValueAxis(chart);
    // The unit on a line of its own ("Translation<br>(mm)"): the full title fits the low charts
    // of the review at 1280x800, in German too.
    QString title = unit_title.toHtmlEscaped();
    if (const int unit = title.lastIndexOf(QStringLiteral(" (")); unit > 0)
      title.replace(unit, 1, QStringLiteral("<br>"));
    StyleAxis(value, title);
    chart->addAxis(time, Qt::AlignBottom);
    chart->addAxis(value, Qt::AlignLeft);
    for (int i = first; i < first + 3; ++i) {
      auto* s = new QLineSeries(chart);
      s->setName(QString::fromLatin1(kNames[i]));
      s->setPointsVisible(true);
      s->setPen(QPen(ComponentColour(i), 2.5));
      s->setColor(ComponentColour(i));
      chart->addSeries(s);
      s->attachAxis(time);
      s->attachAxis(value);
      series_[static_cast<std::size_t>(i)] = s;
    }
  };
  make_chart(translation_, t_time_, t_value_, 0, tr("Translation (mm)"));
  make_chart(rotation_, r_time_, r_value_, 3, tr("Rotation (deg)"));
  translation_->setTitle(tr("Compensation frame across sessions"));
  // Low enough for the review's trend tab at 1280x800 with every axis title and tick label in
  // full: the legends beside the plots, no inset around the charts, the time axis titled once
  // (below the rotations; both charts show the same time range).
  for (QChart* c : {translation_, rotation_}) {
    c->legend()->setAlignment(Qt::AlignRight);
    c->layout()->setContentsMargins(0, 0, 0, 0);
    c->setBackgroundRoundness(0);
    c->setMargins(QMargins(6, 2, 6, 2));
  }
  t_time_->setTitleVisible(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  for (QChart* c : {translation_, rotation_}) {
    auto* view = new QChartView(c, this);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(130);
    layout->addWidget(view);
  }
  setPoints({});
}

void FrameTrendPlot::setTitle(const QString& title) { translation_->setTitle(title); }

std::pair<QDateTime, QDateTime> FrameTrendPlot::timeRange() const {
  return {t_time_->min(), t_time_->max()};
}

void FrameTrendPlot::setPoints(std::vector<FrameTrendPoint> points) {
  skipped_ = 0;
  std::vector<FrameTrendPoint> ok;
  for (auto& p : points) {
    bool finite = p.when.isValid();
    for (int i = 0; i < 6; ++i) finite = finite && std::isfinite(Component(p.frame, i));
    if (finite)
      ok.push_back(std::move(p));
    else
      ++skipped_;
  }
  std::sort(ok.begin(), ok.end(), [](const auto& a, const auto& b) { return a.when < b.when; });
  for (auto* s : series_) s->clear();
  double lo[2] = {0, 0}, hi[2] = {0, 0};
  bool first[2] = {true, true};
  for (const auto& p : ok) {
    const double t = double(p.when.toMSecsSinceEpoch());
    for (int i = 0; i < 6; ++i) {
      const double v = Component(p.frame, i);
      series_[static_cast<std::size_t>(i)]->append(t, v);
      const int g = i / 3;
      lo[g] = first[g] ? v : std::min(lo[g], v);
      hi[g] = first[g] ? v : std::max(hi[g], v);
      first[g] = false;
    }
  }
  QDateTime t0 = ok.empty() ? QDateTime::currentDateTime().addDays(-7) : ok.front().when;
  QDateTime t1 = ok.empty() ? QDateTime::currentDateTime() : ok.back().when;
  // A time axis that shows time: sessions minutes apart are minutes apart on the axis, and the
  // labels carry the clock time when the sessions are on one day.
  const qint64 span = t1.toMSecsSinceEpoch() - t0.toMSecsSinceEpoch();
  const qint64 pad = std::max<qint64>(span / 20, span == 0 ? 30 * 60 * 1000 : 60 * 1000);
  t0 = t0.addMSecs(-pad);
  t1 = t1.addMSecs(pad);
  const TimeAxisStyle style = TimeAxisFor(t0, t1);
  time_format_ = style.format;
  for (QDateTimeAxis* a : {t_time_, r_time_}) {
    a->setRange(t0, t1);
    a->setFormat(style.format);
    a->setTitleText(style.title);
  }
  PadRange(lo[0], hi[0], 0.1, 0.1);
  PadRange(lo[1], hi[1], 0.1, 0.01);
  t_value_->setRange(lo[0], hi[0]);
  r_value_->setRange(lo[1], hi[1]);
  t_value_->applyNiceNumbers();
  r_value_->applyNiceNumbers();
  if (skipped_ > 0)
    rotation_->setTitle(
        tr("%1 session(s) left out: missing date or non-finite frame").arg(skipped_));
  else
    rotation_->setTitle(QString());
}

}  // namespace drillcal::ui
