#pragma once

#include <QLayout>
#include <QWidget>

namespace drillcal::ui {

// The review page and each page of its tab widget: its height for a width is the least height
// its layout can take at that width (the height a scroll area must give it), not its preferred
// one, and a hidden page has none.
//
// The review lives in a resizable scroll area, which makes a widget with height-for-width (any
// wrapped label) at least as high as its heightForWidth(); QWidget's answer sums the preferred
// heights of everything (the library table's 30 rows, the charts), so the review scrolled down
// at 1280x800 though its minimum fitted. And a tab widget's stacked layout asks the hidden pages
// too (QStackedLayout::heightForWidth takes the largest): the compare view's wrapped text made
// every tab as high as it.
class ReviewTab : public QWidget {
 public:
  using QWidget::QWidget;
  int heightForWidth(int width) const override {
    if (isHidden()) return -1;
    return layout() != nullptr ? layout()->totalMinimumHeightForWidth(width)
                               : QWidget::heightForWidth(width);
  }
};

}  // namespace drillcal::ui
