#pragma once

// The texts a user can read in a widget tree (labels, buttons, titles, tabs, table headers and
// cells, list and combo items, placeholders, chart titles and axes), for the translation test:
// shown in the pseudo language, every one of them must be translated (i18n/language.h).
#include <QString>
#include <QStringList>

#include <vector>

class QWidget;

namespace drillcal::ui {

struct VisibleText {
  QString where;  // the widget's class and object name ("QLabel Status")
  QString text;   // plain text (rich text reduced to its words)
};

// Every text of `root` and its visible children (only widgets visible to `root`; a table's
// visible rows up to `max_rows`).
std::vector<VisibleText> CollectVisibleTexts(const QWidget* root, int max_rows = 50);

}  // namespace drillcal::ui
