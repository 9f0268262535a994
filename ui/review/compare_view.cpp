#include "ui/review/compare_view.h"

#include "core/geometry/pose.h"
#include "ui/number_text.h"

#include "i18n/language.h"
#include <QComboBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace drillcal::ui {

using namespace review;  // NOLINT: the review helpers
namespace {

QTableWidgetItem* Cell(const QString& text, bool right = true) {
  auto* i = new QTableWidgetItem(text);
  i->setFlags(i->flags() & ~Qt::ItemIsEditable);
  if (right) i->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return i;
}

QTableWidgetItem* NumCell(double v, int decimals) { return Cell(Num(v, decimals)); }

QTableWidget* MakeTable(QWidget* parent, const QStringList& columns) {
  auto* t = new QTableWidget(parent);
  t->setColumnCount(columns.size());
  t->setHorizontalHeaderLabels(columns);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  t->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  return t;
}

QString SessionLabel(const session::SessionListing& l) {
  const QDateTime t = ParseUtc(l.created_utc);
  return QStringLiteral("%1  %2 / %3  (%4)")
      .arg(t.isValid() ? t.toString(QStringLiteral("yyyy-MM-dd HH:mm")) : QStringLiteral("?"),
           QString::fromStdString(l.cell), QString::fromStdString(l.workpiece),
           QFileInfo(QString::fromStdString(l.path)).fileName());
}

}  // namespace

CompareView::CompareView(QWidget* parent) : ReviewTab(parent) {
  session_a_ = new QComboBox(this);
  session_b_ = new QComboBox(this);
  for (QComboBox* c : {session_a_, session_b_}) {
    c->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    c->setMinimumContentsLength(40);
  }
  method_ = new QComboBox(this);
  method_->addItem(tr("least squares (lsq)"), QStringLiteral("lsq"));
  method_->addItem(tr("direct"), QStringLiteral("direct"));
  method_->addItem(tr("two-hole"), QStringLiteral("two-hole"));
  method_->addItem(tr("newest result of any method"), QString());
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  frames_ = MakeTable(this, {tr("Session A"), tr("Session B"), tr("B - A")});
  residuals_ = MakeTable(this, {tr("role"), tr("|d| A (mm)"), tr("|d| B (mm)"), tr("B - A (mm)")});
  residuals_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  calibration_ = MakeTable(this, {tr("Session A"), tr("Session B"), tr("B - A")});

  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
  form->addRow(tr("Session &A:"), session_a_);
  form->addRow(tr("Session &B:"), session_b_);
  form->addRow(tr("Me&thod:"), method_);
  auto titled = [&](const QString& title, QTableWidget* t) {
    auto* w = new QWidget(this);
    auto* l = new QVBoxLayout(w);
    l->setContentsMargins(0, 0, 0, 0);
    auto* label = new QLabel(QStringLiteral("<b>%1</b>").arg(title), w);
    label->setWordWrap(true);  // a long title must not take the other table's width
    l->addWidget(label);
    l->addWidget(t, 1);
    return w;
  };
  auto* grid = new QGridLayout;
  // The frame and the holes' residuals side by side (the same width each), the calibration's
  // parameters below them over the whole width: its long row names beside three numbers elided
  // the numbers in half of a 1280 px screen.
  grid->addWidget(titled(tr("Compensation frame actual_from_nominal (mm, deg)"), frames_), 0, 0);
  grid->addWidget(titled(tr("Per-hole residuals |measured - C nominal|"), residuals_), 0, 1);
  grid->addWidget(titled(tr("Calibration parameters"), calibration_), 1, 0, 1, 2);
  grid->setRowStretch(2, 1);
  grid->setColumnStretch(0, 1);
  grid->setColumnStretch(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(summary_);
  layout->addLayout(grid, 1);
  setTabOrder(session_a_, session_b_);
  setTabOrder(session_b_, method_);
  setTabOrder(method_, frames_);
  setTabOrder(frames_, calibration_);
  setTabOrder(calibration_, residuals_);

  for (QComboBox* c : {session_a_, session_b_, method_}) {
    connect(c, &QComboBox::currentIndexChanged, this, [this] {
      if (!filling_) recompare();
    });
  }
  clearTables(tr("Choose two sessions (in the library: select two rows and press Ctrl+M)."));
}

void CompareView::setSessions(const std::vector<session::SessionListing>& sessions) {
  filling_ = true;
  for (QComboBox* c : {session_a_, session_b_}) {
    const QString keep = c->currentData().toString();
    c->clear();
    for (const auto& l : sessions) {
      if (!l.readable) continue;
      c->addItem(SessionLabel(l), QString::fromStdString(l.path));
    }
    const int i = c->findData(keep);
    c->setCurrentIndex(i >= 0 ? i : -1);
  }
  filling_ = false;
}

bool CompareView::compare(const QString& a, const QString& b, QString* error) {
  filling_ = true;
  for (auto [c, p] : {std::pair{session_a_, a}, std::pair{session_b_, b}}) {
    int i = c->findData(p);
    if (i < 0) {
      c->addItem(QFileInfo(p).fileName(), p);
      i = c->count() - 1;
    }
    c->setCurrentIndex(i);
  }
  filling_ = false;
  recompare();
  if (!a_ || !b_) {
    if (error) *error = summary_->text();
    return false;
  }
  return true;
}

void CompareView::clearTables(const QString& why) {
  a_.reset();
  b_.reset();
  summary_->setText(why);
  for (QTableWidget* t : {frames_, residuals_, calibration_}) t->setRowCount(0);
}

namespace {

// Shrinks a table to its rows, so that the three tables sit together without empty space.
void FitHeight(QTableWidget* t) {
  int h = t->horizontalHeader()->height() + 2 * t->frameWidth() + 2;
  for (int r = 0; r < t->rowCount(); ++r) h += t->rowHeight(r);
  t->setFixedHeight(std::max(h, 80));
}

}  // namespace

void CompareView::recompare() {
  const QString pa = session_a_->currentData().toString();
  const QString pb = session_b_->currentData().toString();
  if (pa.isEmpty() || pb.isEmpty()) {
    clearTables(tr("Choose two sessions."));
    return;
  }
  const QString m = method_->currentData().toString();
  const MethodChoice method = m.isEmpty() ? std::nullopt : ParseBaseMethod(m.toStdString());
  auto fa = LoadStoredFrame(pa.toStdString(), method);
  auto fb = LoadStoredFrame(pb.toStdString(), method);
  if (!fa || !fb) {
    clearTables(tr("Cannot compare: %1")
                    .arg(i18n::CoreText(!fa ? fa.error().message : fb.error().message)));
    return;
  }
  a_ = *fa;
  b_ = *fb;

  // Frames.
  const XyzAbc xa = XyzAbcFromRigid(a_->summary.actual_from_nominal);
  const XyzAbc xb = XyzAbcFromRigid(b_->summary.actual_from_nominal);
  const auto va = xa.ToArray(), vb = xb.ToArray();
  const QStringList names = {tr("X (mm)"),  tr("Y (mm)"),  tr("Z (mm)"),
                             tr("A (deg)"), tr("B (deg)"), tr("C (deg)")};
  frames_->setRowCount(6);
  frames_->setVerticalHeaderLabels(names);
  for (int i = 0; i < 6; ++i) {
    const int d = i < 3 ? 4 : 6;
    const auto k = static_cast<std::size_t>(i);
    frames_->setItem(i, 0, NumCell(va[k], d));
    frames_->setItem(i, 1, NumCell(vb[k], d));
    frames_->setItem(i, 2, NumCell(vb[k] - va[k], d));
  }
  const FrameDifference diff =
      CompareFrames(a_->summary.actual_from_nominal, b_->summary.actual_from_nominal);
  summary_->setText(
      tr("A: result %1 (%2, %3) of %4 &middot; B: result %5 (%6, %7) of %8<br>"
         "A<sup>-1</sup>&middot;B moves by <b>%9 mm</b> and turns by <b>%10 deg</b>.")
          .arg(a_->result.id)
          .arg(QString::fromStdString(a_->result.method), VerdictText(a_->result.verdict),
               QString::fromStdString(a_->created_utc))
          .arg(b_->result.id)
          .arg(QString::fromStdString(b_->result.method), VerdictText(b_->result.verdict),
               QString::fromStdString(b_->created_utc))
          .arg(diff.translation_mm, 0, 'f', 4)
          .arg(diff.rotation_deg, 0, 'f', 5));

  // Residuals by hole id.
  struct Pair {
    QString role;
    std::optional<double> a, b;
  };
  std::map<std::string, Pair> holes;
  auto collect = [&](const BaseDetectionSummary& s, bool is_a) {
    for (const auto* list : {&s.residuals, &s.check_residuals}) {
      for (const auto& r : *list) {
        Pair& p = holes[r.id];
        const QString role = list == &s.residuals ? tr("fit") : tr("check");
        if (p.role.isEmpty())
          p.role = role;
        else if (p.role != role && !p.role.contains(QLatin1Char('/')))
          p.role += QStringLiteral("/") + role;
        (is_a ? p.a : p.b) = r.norm_mm;
      }
    }
  };
  collect(a_->summary, true);
  collect(b_->summary, false);
  residuals_->setRowCount(static_cast<int>(holes.size()));
  QStringList ids;
  int row = 0;
  for (const auto& [id, p] : holes) {
    ids << QString::fromStdString(id);
    residuals_->setItem(row, 0, Cell(p.role, false));
    residuals_->setItem(row, 1, p.a ? NumCell(*p.a, 4) : Cell(QStringLiteral("-")));
    residuals_->setItem(row, 2, p.b ? NumCell(*p.b, 4) : Cell(QStringLiteral("-")));
    residuals_->setItem(row, 3, p.a && p.b ? NumCell(*p.b - *p.a, 4) : Cell(QStringLiteral("-")));
    ++row;
  }
  residuals_->setVerticalHeaderLabels(ids);

  // Calibration parameters of the head calibration each base detection used.
  const QStringList cal_names = {tr("pixel scale (px/mm)"),    tr("spindle x (visual mm)"),
                                 tr("spindle y (visual mm)"),  tr("camera rotation theta (deg)"),
                                 tr("laser beam angle (deg)"), tr("laser zero s_z0 (mm)")};
  auto values =
      [](const std::optional<HeadCalibration>& h) -> std::optional<std::array<double, 6>> {
    if (!h) return std::nullopt;
    return std::array<double, 6>{
        h->px_per_mm,           h->spindle_in_visual_mm.x(), h->spindle_in_visual_mm.y(),
        h->camera_rotation_deg, h->laser_beam_angle_deg,     h->laser_zero_mm};
  };
  const auto ca = values(a_->head), cb = values(b_->head);
  calibration_->setRowCount(6);
  calibration_->setVerticalHeaderLabels(cal_names);
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    calibration_->setItem(i, 0, ca ? NumCell((*ca)[k], 5) : Cell(tr("not stored")));
    calibration_->setItem(i, 1, cb ? NumCell((*cb)[k], 5) : Cell(tr("not stored")));
    calibration_->setItem(i, 2,
                          ca && cb ? NumCell((*cb)[k] - (*ca)[k], 5) : Cell(QStringLiteral("-")));
  }
  for (QTableWidget* t : {frames_, residuals_, calibration_}) {
    t->resizeRowsToContents();
    FitHeight(t);
  }
}

}  // namespace drillcal::ui
