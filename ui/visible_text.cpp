#include "ui/visible_text.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLegendMarker>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QTabBar>
#include <QTextDocumentFragment>
#include <QTextEdit>
#include <QValueAxis>
#include <QWidget>

namespace drillcal::ui {
namespace {

QString Plain(const QString& text) {
  if (Qt::mightBeRichText(text)) return QTextDocumentFragment::fromHtml(text).toPlainText();
  return text;
}

// "&Start" is shown as "Start".
QString WithoutMnemonic(QString s) {
  s.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
  s.remove(QLatin1Char('&'));
  s.replace(QLatin1Char('\x01'), QLatin1Char('&'));
  return s;
}

void Add(std::vector<VisibleText>& out, const QWidget* w, const QString& text) {
  const QString t = Plain(text).trimmed();
  if (t.isEmpty()) return;
  out.push_back(
      {QString::fromLatin1(w->metaObject()->className()) + QLatin1Char(' ') + w->objectName(), t});
}

void AddView(std::vector<VisibleText>& out, const QAbstractItemView* v, int max_rows) {
  const QAbstractItemModel* m = v->model();
  if (m == nullptr) return;
  for (int c = 0; c < m->columnCount(); ++c)
    Add(out, v, m->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString());
  const int rows = std::min(m->rowCount(), max_rows);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < m->columnCount(); ++c)
      Add(out, v, m->data(m->index(r, c), Qt::DisplayRole).toString());
}

void AddMenu(std::vector<VisibleText>& out, const QWidget* owner, const QMenu* menu, int depth) {
  if (depth > 3) return;
  for (const QAction* a : menu->actions()) {
    if (a->isSeparator() || !a->isVisible()) continue;
    Add(out, owner, WithoutMnemonic(a->text()));
    if (a->menu() != nullptr) AddMenu(out, owner, a->menu(), depth + 1);
  }
}

}  // namespace

std::vector<VisibleText> CollectVisibleTexts(const QWidget* root, int max_rows) {
  std::vector<VisibleText> out;
  if (root == nullptr) return out;
  QList<const QWidget*> widgets{root};
  for (const QWidget* w : root->findChildren<const QWidget*>()) widgets.append(w);
  if (root->isWindow()) Add(out, root, root->windowTitle());
  for (const QWidget* w : widgets) {
    if (w != root && !w->isVisibleTo(root)) continue;
    if (const auto* l = qobject_cast<const QLabel*>(w)) {
      Add(out, w, l->text());
    } else if (const auto* b = qobject_cast<const QAbstractButton*>(w)) {
      Add(out, w, WithoutMnemonic(b->text()));
    } else if (const auto* g = qobject_cast<const QGroupBox*>(w)) {
      Add(out, w, WithoutMnemonic(g->title()));
    } else if (const auto* t = qobject_cast<const QTabBar*>(w)) {
      for (int i = 0; i < t->count(); ++i)
        if (t->isTabVisible(i)) Add(out, w, WithoutMnemonic(t->tabText(i)));
    } else if (const auto* c = qobject_cast<const QComboBox*>(w)) {
      for (int i = 0; i < c->count(); ++i) Add(out, w, c->itemText(i));
    } else if (const auto* e = qobject_cast<const QLineEdit*>(w)) {
      if (e->text().isEmpty()) Add(out, w, e->placeholderText());
    } else if (const auto* te = qobject_cast<const QTextEdit*>(w)) {
      Add(out, w, te->toPlainText());
    } else if (const auto* mb = qobject_cast<const QMenuBar*>(w)) {
      for (const QAction* a : mb->actions()) {
        Add(out, w, WithoutMnemonic(a->text()));
        if (a->menu() != nullptr) AddMenu(out, w, a->menu(), 1);
      }
    } else if (const auto* cv = qobject_cast<const QChartView*>(w)) {
      if (const QChart* chart = cv->chart()) {
        Add(out, w, chart->title());
        for (const QAbstractAxis* axis : chart->axes()) Add(out, w, axis->titleText());
        for (const QLegendMarker* marker : chart->legend()->markers())
          if (marker->isVisible()) Add(out, w, marker->label());
      }
    }
    if (const auto* v = qobject_cast<const QAbstractItemView*>(w)) {
      if (qobject_cast<const QHeaderView*>(w) == nullptr) AddView(out, v, max_rows);
    }
  }
  return out;
}

}  // namespace drillcal::ui
