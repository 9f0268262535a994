#pragma once

// A look for clipped widgets, as a person would see them on a screenshot: a visible widget
// smaller than it needs for its text (buttons, labels that wrap, line edits), a widget that
// sticks out of its parent, a table that shows fewer rows than it holds (up to `min_rows`), or a
// scroll area whose view is too small to show anything. Widgets inside a scroll area's viewport
// are only checked against the scroll area itself (they can be scrolled to).
#include <QString>
#include <QStringList>

class QWidget;

namespace drillcal::ui::test {

struct LayoutCheckOptions {
  int min_table_rows = 3;       // a table holding rows shows at least this many (or all)
  int min_scroll_view_px = 60;  // a scroll area's view is at least this high and wide
  int tolerance_px = 1;
  // A resizable scroll area (e.g. the review page's) fits its content's minimum height too; off
  // where scrolling down is how the content is meant to be read (long result texts).
  bool scroll_areas_fit_height = true;
};

// One line per clipped widget: "ClassName 'objectName' (text): what is wrong"; empty when none.
QStringList ClippedWidgets(QWidget* root, const LayoutCheckOptions& options = {});

}  // namespace drillcal::ui::test
