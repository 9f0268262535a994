#include "tests/ui/layout_check.h"

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QLayout>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QTableView>
#include <QWidget>

#include <algorithm>

namespace drillcal::ui::test {
namespace {

QString Name(const QWidget* w) {
  QString text;
  if (auto* b = qobject_cast<const QAbstractButton*>(w)) text = b->text();
  if (auto* l = qobject_cast<const QLabel*>(w)) text = l->text().left(60);
  const QWidget* p = w->parentWidget();
  while (p != nullptr && p->objectName().isEmpty()) p = p->parentWidget();
  return QStringLiteral("%1 '%2'%3 in %4")
      .arg(QString::fromLatin1(w->metaObject()->className()), w->objectName(),
           text.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(text),
           p != nullptr ? p->objectName() : QStringLiteral("?"));
}

// The least size a layout (or a resizable scroll area) gives `w`: its minimum size, minimum size
// hint and size policy together (QLayout::closestAcceptableSize to 0 x 0).
QSize Need(const QWidget* w) { return QLayout::closestAcceptableSize(w, QSize(0, 0)); }

// True when `w` lies in a scroll area's viewport below `root` (it can be scrolled to).
bool InsideScrollViewport(const QWidget* w, const QWidget* root) {
  for (const QWidget* p = w->parentWidget(); p != nullptr && p != root; p = p->parentWidget()) {
    if (auto* area = qobject_cast<const QAbstractScrollArea*>(p->parentWidget()))
      if (area->viewport() == p) return true;
  }
  return false;
}

}  // namespace

QStringList ClippedWidgets(QWidget* root, const LayoutCheckOptions& o) {
  QStringList out;
  const int tol = o.tolerance_px;
  for (QWidget* w : root->findChildren<QWidget*>()) {
    if (!w->isVisibleTo(root) || w->isWindow()) continue;
    if (qobject_cast<QScrollBar*>(w) != nullptr) continue;
    if (qobject_cast<QHeaderView*>(w->parentWidget()) != nullptr) continue;
    const bool scrolled = InsideScrollViewport(w, root);
    // Sticks out of its parent (a layout that could not fit its minimum sizes).
    if (!scrolled && w->parentWidget() != nullptr && w->parentWidget() != root) {
      const QRect pr = w->parentWidget()->rect().adjusted(-tol, -tol, tol, tol);
      if (!pr.contains(w->geometry()))
        out << QStringLiteral("%1: outside its parent (%2x%3+%4+%5 in %6x%7)")
                   .arg(Name(w))
                   .arg(w->width())
                   .arg(w->height())
                   .arg(w->x())
                   .arg(w->y())
                   .arg(w->parentWidget()->width())
                   .arg(w->parentWidget()->height());
    }
    if (scrolled) continue;
    if (auto* b = qobject_cast<QAbstractButton*>(w)) {
      if (!b->text().isEmpty() && b->width() + tol < b->minimumSizeHint().width())
        out << QStringLiteral("%1: %2 px wide, its text needs %3")
                   .arg(Name(w))
                   .arg(b->width())
                   .arg(b->minimumSizeHint().width());
    } else if (auto* l = qobject_cast<QLabel*>(w)) {
      if (l->text().isEmpty() || l->pixmap().isNull() == false) continue;
      if (l->wordWrap() && l->hasHeightForWidth()) {
        const int need = l->heightForWidth(l->contentsRect().width()) +
                         (l->height() - l->contentsRect().height());
        if (l->height() + tol < need)
          out << QStringLiteral("%1: %2 px high, its text needs %3")
                     .arg(Name(w))
                     .arg(l->height())
                     .arg(need);
      } else if (!l->wordWrap() && l->width() + tol < l->minimumSizeHint().width()) {
        out << QStringLiteral("%1: %2 px wide, its text needs %3")
                   .arg(Name(w))
                   .arg(l->width())
                   .arg(l->minimumSizeHint().width());
      }
    } else if ((qobject_cast<QLineEdit*>(w) != nullptr &&
                qobject_cast<QComboBox*>(w->parentWidget()) == nullptr &&
                qobject_cast<QAbstractSpinBox*>(w->parentWidget()) == nullptr) ||
               qobject_cast<QComboBox*>(w) != nullptr) {
      if (w->height() + tol < w->minimumSizeHint().height())
        out << QStringLiteral("%1: %2 px high, needs %3")
                   .arg(Name(w))
                   .arg(w->height())
                   .arg(w->minimumSizeHint().height());
    }
    if (auto* t = qobject_cast<QTableView*>(w)) {
      const int rows = t->model() ? t->model()->rowCount() : 0;
      const int want = std::min(rows, o.min_table_rows);
      if (want > 0) {
        const int row_h = t->verticalHeader()->defaultSectionSize();
        const int shown = t->viewport()->height() / std::max(1, row_h);
        if (shown < want)
          out << QStringLiteral("%1: shows %2 of %3 rows (at least %4 expected)")
                     .arg(Name(w))
                     .arg(shown)
                     .arg(rows)
                     .arg(want);
      }
    } else if (auto* sa = qobject_cast<QScrollArea*>(w);
               sa != nullptr && sa->widget() != nullptr && sa->widgetResizable() &&
               (Need(sa->widget()).width() > sa->viewport()->width() + tol ||
                (o.scroll_areas_fit_height && qobject_cast<QLabel*>(sa->widget()) == nullptr &&
                 Need(sa->widget()).height() > sa->viewport()->height() + tol))) {
      // A resizable scroll area that must scroll: its content does not fit. Name the innermost
      // widget that is too large (hidden tabs count: a tab widget is as large as its largest).
      // (A scroll area that holds one text label may scroll down: the text is read that way.)
      const bool wide = Need(sa->widget()).width() > sa->viewport()->width() + tol;
      auto extent = [&](const QWidget* c) { return wide ? Need(c).width() : Need(c).height(); };
      const int room = wide ? sa->viewport()->width() : sa->viewport()->height();
      const QWidget* culprit = sa->widget();
      int depth = 0;
      for (QWidget* c : sa->widget()->findChildren<QWidget*>()) {
        if (c->isWindow() || extent(c) <= room + tol) continue;
        int d = 0;
        for (const QWidget* p = c; p != sa->widget(); p = p->parentWidget()) ++d;
        if (d > depth) {
          depth = d;
          culprit = c;
        }
      }
      out << QStringLiteral("%1: its content needs %2 px of %3, it has %4 (largest: %5, %6 px)")
                 .arg(Name(w))
                 .arg(extent(sa->widget()))
                 .arg(wide ? QStringLiteral("width") : QStringLiteral("height"))
                 .arg(room)
                 .arg(Name(culprit))
                 .arg(extent(culprit));
    } else if (auto* a = qobject_cast<QAbstractScrollArea*>(w);
               a != nullptr && qobject_cast<QHeaderView*>(w) == nullptr) {
      if (a->viewport()->height() < o.min_scroll_view_px ||
          a->viewport()->width() < o.min_scroll_view_px)
        out << QStringLiteral("%1: its view is %2x%3 px")
                   .arg(Name(w))
                   .arg(a->viewport()->width())
                   .arg(a->viewport()->height());
    }
  }
  return out;
}

}  // namespace drillcal::ui::test
