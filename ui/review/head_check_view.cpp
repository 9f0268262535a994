#include "ui/review/head_check_view.h"

#include "ui/chart_style.h"

#include "i18n/language.h"
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <set>

namespace drillcal::ui {
namespace {

QString Q(const std::string& s) { return QString::fromStdString(s); }
// A message or title the core formats in English, in the interface language.
QString C(const std::string& s) { return i18n::CoreText(s); }

QString DriftText(workflow::DriftVerdict v) {
  switch (v) {
    case workflow::DriftVerdict::kWithin:
      return QCoreApplication::translate("HeadCheckView", "within");
    case workflow::DriftVerdict::kDrift:
      return QCoreApplication::translate("HeadCheckView", "drift");
    case workflow::DriftVerdict::kNotJudged:
      break;
  }
  return QCoreApplication::translate("HeadCheckView", "not judged");
}

// "drift +0.0540 / 0.0085" of one quantity of a check.
QString QuantityCell(const workflow::HeadCheckResult& r, const char* quantity) {
  const workflow::QuantityDrift* q = r.Find(quantity);
  if (q == nullptr) return QStringLiteral("-");
  if (q->verdict == workflow::DriftVerdict::kNotJudged) return DriftText(q->verdict);
  return QStringLiteral("%1 %2 / %3")
      .arg(DriftText(q->verdict))
      .arg(q->drift, 0, 'g', 4)
      .arg(q->limit, 0, 'g', 3);
}

}  // namespace

HeadCheckView::HeadCheckView(QWidget* parent) : ReviewTab(parent) {
  cell_ = new QComboBox(this);
  cell_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  series_ = new QComboBox(this);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  chart_ = new QChart;
  StyleChart(chart_);
  values_ = new QLineSeries(chart_);
  values_->setName(tr("head checks"));
  values_->setPointsVisible(true);
  flagged_ = new QScatterSeries(chart_);
  flagged_->setName(tr("Western Electric rule broken"));
  flagged_->setColor(QColor(200, 30, 30));
  flagged_->setMarkerSize(12);
  centre_ = new QLineSeries(chart_);
  centre_->setName(tr("centre line"));
  upper_ = new QLineSeries(chart_);
  upper_->setName(tr("control limits (mean +/- 3 sigma of the first 20)"));
  lower_ = new QLineSeries(chart_);
  for (QLineSeries* s : {centre_, upper_, lower_}) {
    QPen pen(s == centre_ ? QColor(60, 120, 60) : QColor(200, 120, 0));
    pen.setStyle(Qt::DashLine);
    pen.setWidth(2);
    s->setPen(pen);
  }
  for (QAbstractSeries* s :
       std::initializer_list<QAbstractSeries*>{values_, flagged_, centre_, upper_, lower_})
    chart_->addSeries(s);
  chart_->legend()->markers(lower_).front()->setVisible(false);
  auto* x = new QValueAxis(chart_);
  auto* y = new QValueAxis(chart_);
  StyleAxis(x, tr("check (oldest first)"));
  StyleAxis(y, QString());
  x->setLabelFormat(QStringLiteral("%d"));
  chart_->addAxis(x, Qt::AlignBottom);
  chart_->addAxis(y, Qt::AlignLeft);
  for (QAbstractSeries* s : chart_->series()) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
  view_ = new QChartView(chart_, this);
  view_->setRenderHint(QPainter::Antialiasing);
  table_ = new QTableWidget(this);
  table_->setColumnCount(9);
  table_->setHorizontalHeaderLabels({tr("Checked (UTC)"), tr("Operator"), tr("Verdict"),
                                     tr("Pixel scale"), tr("Spindle offset"), tr("Camera rotation"),
                                     tr("Laser zero"), tr("Rules (this value)"), tr("File")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->resizeColumnsToContents();  // the headers readable while the table is empty
  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  form->addRow(tr("&Cell:"), cell_);
  form->addRow(tr("&Value:"), series_);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(view_);
  split->addWidget(table_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(status_);
  layout->addWidget(split, 1);
  connect(&watcher_, &QFutureWatcher<Loaded>::finished, this, &HeadCheckView::onLoaded);
  connect(cell_, &QComboBox::currentIndexChanged, this, [this] {
    if (!filling_) showCell(cell_->currentText());
  });
  connect(series_, &QComboBox::currentIndexChanged, this, [this] {
    if (!filling_) redraw();
  });
  status_->setText(tr("No sessions folder chosen."));
}

void HeadCheckView::setDirectory(const QString& dir) {
  dir_ = dir;
  status_->setText(tr("Reading the head checks of %1 ...").arg(dir));
  const std::string d = dir.toStdString();
  watcher_.setFuture(QtConcurrent::run([d]() {
    Loaded l;
    auto checks = workflow::ListHeadChecks(d, std::string());
    if (checks)
      l.checks = std::move(*checks);
    else
      l.error = C(checks.error().message);
    return l;
  }));
}

void HeadCheckView::onLoaded() {
  const Loaded l = watcher_.result();
  all_ = l.checks;
  std::set<std::string> cells;
  for (const auto& c : all_) cells.insert(c.cell);
  const QString was = cell_->currentText();
  filling_ = true;
  cell_->clear();
  for (const auto& c : cells) cell_->addItem(Q(c));
  filling_ = false;
  if (!l.error.isEmpty()) {
    trend_ = {};
    status_->setText(l.error);
    redraw();
  } else if (cells.empty()) {
    trend_ = {};
    status_->setText(
        tr("No head checks in %1 (drillcal-cli headcheck stores them there).").arg(dir_));
    redraw();
  } else {
    const int keep = cell_->findText(was);
    showCell(cell_->itemText(keep >= 0 ? keep : 0));
  }
  emit loaded();
}

bool HeadCheckView::showCell(const QString& cell) {
  std::vector<workflow::StoredHeadCheck> mine;
  for (const auto& c : all_)
    if (Q(c.cell) == cell) mine.push_back(c);
  auto t = workflow::TrendOfHeadChecks(mine);
  if (!t) {
    trend_ = {};
    status_->setText(C(t.error().message));
    redraw();
    return false;
  }
  trend_ = std::move(*t);
  filling_ = true;
  if (cell_->currentText() != cell) cell_->setCurrentIndex(cell_->findText(cell));
  const int series = std::max(0, series_->currentIndex());
  series_->clear();
  for (const auto& s : trend_.series) series_->addItem(C(s.title), Q(s.key));
  series_->setCurrentIndex(std::min(series, series_->count() - 1));
  filling_ = false;
  redraw();
  return !mine.empty();
}

void HeadCheckView::redraw() {
  for (QXYSeries* s : std::initializer_list<QXYSeries*>{values_, flagged_, centre_, upper_, lower_})
    s->clear();
  table_->setRowCount(0);
  const int si = series_->currentIndex();
  if (si < 0 || si >= static_cast<int>(trend_.series.size())) return;
  const workflow::HeadCheckSeries& s = trend_.series[si];
  const std::vector<ChartPoint>& pts = s.chart.points;
  double lo = 0, hi = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    values_->append(static_cast<double>(i + 1), pts[i].value);
    if (!pts[i].flags.empty()) flagged_->append(static_cast<double>(i + 1), pts[i].value);
    lo = i == 0 ? pts[i].value : std::min(lo, pts[i].value);
    hi = i == 0 ? pts[i].value : std::max(hi, pts[i].value);
  }
  const double n = std::max<double>(1.0, static_cast<double>(pts.size()));
  int flagged_points = 0;
  for (const ChartPoint& p : pts) flagged_points += !p.flags.empty();
  if (s.chart.limits) {
    const ControlLimits& l = *s.chart.limits;
    for (auto [line, v] : {std::pair{centre_, l.centre}, {upper_, l.upper}, {lower_, l.lower}}) {
      line->append(1.0, v);
      line->append(n, v);
    }
    lo = std::min(lo, l.lower);
    hi = std::max(hi, l.upper);
    status_->setText(tr("%1 checks of cell %2; %3: centre %4, limits %5 .. %6 (mean +/- 3 sigma "
                        "of the first %7); %8 point(s) break a Western Electric rule.")
                         .arg(trend_.checks.size())
                         .arg(cell_->currentText(), C(s.title))
                         .arg(l.centre, 0, 'g', 8)
                         .arg(l.lower, 0, 'g', 8)
                         .arg(l.upper, 0, 'g', 8)
                         .arg(l.baseline_count)
                         .arg(flagged_points));
  } else {
    status_->setText(tr("%1 checks of cell %2; %3: %4.")
                         .arg(trend_.checks.size())
                         .arg(cell_->currentText(), C(s.title), C(s.chart.note)));
  }
  PadRange(lo, hi, 0.1, 1e-6);
  auto axes = chart_->axes();
  for (QAbstractAxis* a : axes) {
    auto* v = qobject_cast<QValueAxis*>(a);
    if (v == nullptr) continue;
    if (a->orientation() == Qt::Horizontal) {
      // One tick per check (every k-th beyond 10): the "%d" labels of a fixed tick count read
      // "0 0 0 0 1" or "0 1 1 2 2".
      const int checks = std::max(1, static_cast<int>(n));
      v->setRange(0.5, checks + 0.5);
      v->setTickType(QValueAxis::TicksDynamic);
      v->setTickAnchor(1);
      v->setTickInterval(std::max(1, (checks + 9) / 10));
    } else
      v->setRange(lo, hi);
  }
  chart_->setTitle(C(s.title));
  table_->setRowCount(static_cast<int>(trend_.checks.size() + trend_.incomplete.size()));
  int row = 0;
  for (std::size_t i = 0; i < trend_.checks.size(); ++i, ++row) {
    const workflow::StoredHeadCheck& c = trend_.checks[i];
    QString rules;
    if (i < pts.size()) {
      for (const RuleFlag& f : pts[i].flags)
        rules += (rules.isEmpty() ? QString() : QStringLiteral("; ")) +
                 tr("rule %1: %2").arg(f.rule).arg(C(f.reason));
    }
    const QStringList cells = {Q(c.checked_utc),
                               Q(c.operator_name),
                               DriftText(c.result.verdict),
                               QuantityCell(c.result, workflow::kQuantityPixelScale),
                               QuantityCell(c.result, workflow::kQuantitySpindle),
                               QuantityCell(c.result, workflow::kQuantityCameraRotation),
                               QuantityCell(c.result, workflow::kQuantityLaserZero),
                               rules,
                               Q(c.path)};
    for (int col = 0; col < cells.size(); ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      if (col == 2) item->setToolTip(C(c.result.summary));
      table_->setItem(row, col, item);
    }
  }
  for (const workflow::StoredHeadCheck& c : trend_.incomplete) {
    table_->setItem(row, 0, new QTableWidgetItem(Q(c.checked_utc)));
    table_->setItem(row, 1, new QTableWidgetItem(Q(c.operator_name)));
    table_->setItem(row, 2, new QTableWidgetItem(tr("did not finish")));
    table_->setItem(row, 7, new QTableWidgetItem(C(c.error)));
    table_->setItem(row, 8, new QTableWidgetItem(Q(c.path)));
    ++row;
  }
  table_->resizeColumnsToContents();
}

}  // namespace drillcal::ui
