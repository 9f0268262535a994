#include "ui/review/trend_view.h"

#include "core/geometry/pose.h"
#include "ui/frame_trend_plot.h"

#include "i18n/language.h"
#include <QCheckBox>
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

namespace drillcal::ui {

using namespace review;  // NOLINT: the review helpers
namespace {

const QChar kSep(0x1f);  // joins cell and workpiece in the chooser's data

}  // namespace

TrendView::TrendView(QWidget* parent) : ReviewTab(parent) {
  group_ = new QComboBox(this);
  group_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  method_ = new QComboBox(this);
  method_->addItem(tr("least squares (lsq)"), QStringLiteral("lsq"));
  method_->addItem(tr("direct"), QStringLiteral("direct"));
  method_->addItem(tr("two-hole"), QStringLiteral("two-hole"));
  method_->addItem(tr("newest result of any method"), QString());
  change_ = new QCheckBox(tr("Plot the &change since the first session"), this);
  plot_ = new FrameTrendPlot(this);
  table_ = new QTableWidget(this);
  table_->setColumnCount(9);
  table_->setHorizontalHeaderLabels({tr("Date (UTC)"), tr("Result"), tr("X (mm)"), tr("Y (mm)"),
                                     tr("Z (mm)"), tr("A (deg)"), tr("B (deg)"), tr("C (deg)"),
                                     tr("File")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  // Compact rows, and at least three of them below the charts (the charts take the rest).
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 8);
  // (the header about as high as a row, a horizontal scroll bar: long file names, the frame)
  table_->setMinimumHeight(4 * table_->verticalHeader()->defaultSectionSize() +
                           table_->style()->pixelMetric(QStyle::PM_ScrollBarExtent) +
                           2 * table_->frameWidth() + 2);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
  // The status beside the chooser and the change box beside the method: two rows less, the
  // charts need the height at 1280x800.
  auto* group_row = new QHBoxLayout;
  group_row->addWidget(group_);
  group_row->addSpacing(12);
  group_row->addWidget(status_, 1);
  auto* group_label = new QLabel(tr("Cell / &workpiece:"), this);
  group_label->setBuddy(group_);
  form->addRow(group_label, group_row);
  auto* method_row = new QHBoxLayout;
  method_row->addWidget(method_);
  method_row->addSpacing(12);
  method_row->addWidget(change_);
  method_row->addStretch(1);
  auto* method_label = new QLabel(tr("Me&thod:"), this);
  method_label->setBuddy(method_);
  form->addRow(method_label, method_row);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(plot_);
  split->addWidget(table_);
  split->setStretchFactor(0, 4);
  split->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 4, 6, 4);
  layout->addLayout(form);
  layout->addWidget(split, 1);
  setTabOrder(group_, method_);
  setTabOrder(method_, change_);
  setTabOrder(change_, table_);
  connect(change_, &QCheckBox::toggled, this, [this] { redraw(); });
  for (QComboBox* c : {group_, method_}) {
    connect(c, &QComboBox::currentIndexChanged, this, [this] {
      if (!filling_) redraw();
    });
  }
  redraw();
}

void TrendView::setSessions(const std::vector<session::SessionListing>& sessions) {
  sessions_.clear();
  std::set<std::pair<std::string, std::string>> groups;
  for (const auto& l : sessions) {
    if (!l.readable) continue;
    sessions_.push_back(l);
    groups.insert({l.cell, l.workpiece});
  }
  filling_ = true;
  const QString keep = group_->currentData().toString();
  group_->clear();
  for (const auto& [cell, workpiece] : groups) {
    group_->addItem(QStringLiteral("%1 / %2").arg(QString::fromStdString(cell),
                                                  QString::fromStdString(workpiece)),
                    QString::fromStdString(cell) + kSep + QString::fromStdString(workpiece));
  }
  const int i = group_->findData(keep);
  group_->setCurrentIndex(i >= 0 ? i : (group_->count() > 0 ? 0 : -1));
  filling_ = false;
  redraw();
}

bool TrendView::showTrend(const QString& cell, const QString& workpiece) {
  const int i = group_->findData(cell + kSep + workpiece);
  if (i < 0) return false;
  if (group_->currentIndex() == i)
    redraw();
  else
    group_->setCurrentIndex(i);
  return !frames_.empty();
}

void TrendView::redraw() {
  frames_.clear();
  const QStringList key = group_->currentData().toString().split(kSep);
  std::vector<FrameTrendPoint> points;
  QStringList problems;
  if (key.size() == 2) {
    const QString m = method_->currentData().toString();
    const MethodChoice method = m.isEmpty() ? std::nullopt : ParseBaseMethod(m.toStdString());
    for (const auto& l : sessions_) {
      if (QString::fromStdString(l.cell) != key[0] || QString::fromStdString(l.workpiece) != key[1])
        continue;
      auto f = LoadStoredFrame(l.path, method);
      if (!f) {
        problems << i18n::CoreText(f.error().message);
        continue;
      }
      frames_.push_back(*f);
    }
  }
  std::stable_sort(frames_.begin(), frames_.end(), [](const StoredFrame& a, const StoredFrame& b) {
    return ParseUtc(a.created_utc) < ParseUtc(b.created_utc);
  });
  table_->setRowCount(static_cast<int>(frames_.size()));
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const auto& f = frames_[i];
    FrameTrendPoint p;
    p.when = ParseUtc(f.created_utc);
    p.frame = XyzAbcFromRigid(f.summary.actual_from_nominal);
    p.session = QFileInfo(QString::fromStdString(f.path)).fileName();
    points.push_back(p);
    const int r = static_cast<int>(i);
    auto cell = [&](int c, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      if (c >= 2 && c <= 7) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    };
    cell(0, p.when.toString(QStringLiteral("yyyy-MM-dd HH:mm")));
    cell(1, QStringLiteral("#%1 %2 %3")
                .arg(f.result.id)
                .arg(QString::fromStdString(f.result.method), VerdictText(f.result.verdict)));
    const auto v = p.frame.ToArray();
    for (int c = 0; c < 6; ++c)
      cell(2 + c, QString::number(v[static_cast<std::size_t>(c)], 'f', c < 3 ? 4 : 6));
    cell(8, p.session);
  }
  table_->resizeColumnsToContents();
  const int shown = static_cast<int>(points.size());
  QString title = key.size() == 2
                      ? tr("Compensation frame of %1 / %2 across sessions").arg(key[0], key[1])
                      : tr("Compensation frame across sessions");
  if (change_->isChecked() && !points.empty()) {
    const XyzAbc first = points.front().frame;
    for (auto& p : points) {
      p.frame = XyzAbc{p.frame.x - first.x, p.frame.y - first.y, p.frame.z - first.z,
                       p.frame.a - first.a, p.frame.b - first.b, p.frame.c - first.c};
    }
    title +=
        tr(": change since %1").arg(points.front().when.toString(QStringLiteral("yyyy-MM-dd")));
  }
  plot_->setTitle(title);
  plot_->setPoints(std::move(points));
  QString status =
      key.size() == 2 ? tr("%1 session(s) of %2 / %3 in date order.").arg(shown).arg(key[0], key[1])
                      : tr("No sessions to plot.");
  if (plot_->skippedCount() > 0)
    status += tr(" %1 left out (no date or a non-finite frame).").arg(plot_->skippedCount());
  if (!problems.isEmpty()) status += QStringLiteral(" ") + problems.join(QStringLiteral("; "));
  status_->setText(status);
}

}  // namespace drillcal::ui
