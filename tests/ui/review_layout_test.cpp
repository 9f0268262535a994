// The review step in the real window at the smallest supported size (1280x800), in English and in
// German: the library, an opened session (each of its tabs) and the trend fit the review's scroll
// area without scrolling sideways or down, nothing is clipped (layout_check.h), and the trend
// charts show every axis title and tick label in full (Qt Charts elides them with "..." when a
// chart is too small). Set DRILLCAL_UI_TEST_DUMP=DIR to get the screenshots.
#include "tests/ui/layout_check.h"
#include "tests/ui/review_fixture.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/main_window.h"
#include "ui/review/review_page.h"
#include "ui/review/session_detail_view.h"
#include "ui/ui_resources.h"
#include "ui/wizard/wizard.h"

#include "i18n/language.h"
#include <QChartView>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QHeaderView>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabWidget>
#include <QTableView>
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

using namespace drillcal;
using namespace drillcal::ui;

namespace {

// English again after a German section (the language is process-wide).
struct EnglishAfterwards {
  ~EnglishAfterwards() { (void)i18n::SetLanguage(QStringLiteral("en")); }
};

// Texts in the charts under `root` that Qt Charts shortened ("..." or an ellipsis).
QStringList ElidedChartTexts(QWidget* root) {
  QStringList out;
  for (QChartView* view : root->findChildren<QChartView*>()) {
    if (!view->isVisibleTo(root) || view->scene() == nullptr) continue;
    for (QGraphicsItem* item : view->scene()->items()) {
      auto* text = dynamic_cast<QGraphicsTextItem*>(item);
      if (text == nullptr || !text->isVisible()) continue;
      const QString t = text->toPlainText();
      if (t.contains(QChar(0x2026)) || t.contains(QStringLiteral("...")))
        out << QStringLiteral("'%1' in a %2x%3 chart")
                   .arg(t)
                   .arg(view->width())
                   .arg(view->height());
    }
  }
  return out;
}

// The review page at `size` with a session of the fixture open: every review tab (and each of
// the session's own tabs) fits the review's scroll area; nothing clipped or elided.
void CheckReview(const QString& language, const QSize& size) {
  const test::ReviewFixture& fx = test::Fixture();
  UseReadableFont(test::App());  // the application's font (11 pt at least)
  test::WizardWindow w;
  w.window.resize(size);
  w.window.goToStep(WizardStep::kReview);
  ReviewPage* review = w.wizard.reviewPage();
  REQUIRE(review != nullptr);
  review->setLibraryDirectory(fx.dir);
  test::Pump(250);
  auto* area = w.window.findChild<QScrollArea*>(QStringLiteral("ReviewScrollArea"));
  REQUIRE(area != nullptr);
  auto check = [&](const QString& what) {
    test::Pump(250);
    // Under load the layout (and the folder's listing, made off the GUI thread) may settle later
    // than 250 ms: wait for it, then check (a layout that never fits still fails below).
    test::WaitUntil(
        [&] {
          return w.window.size() == size && !area->horizontalScrollBar()->isVisible() &&
                 !area->verticalScrollBar()->isVisible() &&
                 test::ClippedWidgets(&w.window).isEmpty() && ElidedChartTexts(review).isEmpty();
        },
        10000);
    const std::string where = QStringLiteral("%1, %2 at %3x%4")
                                  .arg(what, language)
                                  .arg(size.width())
                                  .arg(size.height())
                                  .toStdString();
    INFO(where);
    INFO("review viewport " << area->viewport()->width() << "x" << area->viewport()->height()
                            << ", review minimum " << review->minimumSizeHint().width() << "x"
                            << review->minimumSizeHint().height());
    CHECK(w.window.size() == size);
    CHECK_FALSE(area->horizontalScrollBar()->isVisible());
    CHECK_FALSE(area->verticalScrollBar()->isVisible());
    const QStringList clipped = test::ClippedWidgets(&w.window);
    INFO(clipped.join(QStringLiteral("\n")).toStdString());
    CHECK(clipped.isEmpty());
    // The layout check does not look into the review's scroll area: its tables here.
    for (QTableView* t : review->findChildren<QTableView*>()) {
      if (!t->isVisibleTo(review) || t->model() == nullptr) continue;
      const int want = std::min(t->model()->rowCount(), 3);
      INFO("a table of " << t->model()->rowCount() << " rows, its view " << t->viewport()->height()
                         << " px high (the table " << t->height() << " of at least "
                         << t->minimumHeight() << "), rows of "
                         << t->verticalHeader()->defaultSectionSize());
      CHECK(t->viewport()->height() / t->verticalHeader()->defaultSectionSize() >= want);
    }
    const QStringList elided = ElidedChartTexts(review);
    INFO(elided.join(QStringLiteral("\n")).toStdString());
    CHECK(elided.isEmpty());
    test::Dump(w.window.grab().toImage(), QStringLiteral("review_layout_%1_%2_%3")
                                              .arg(what, language)
                                              .arg(size.width())
                                              .toLatin1()
                                              .constData());
  };
  review->showTab(ReviewPage::kLibraryTab);
  check(QStringLiteral("library"));
  QString error;
  REQUIRE(review->openSession(fx.trend_sessions.back(), &error));
  auto* session_tabs = review->detail()->findChild<QTabWidget*>();
  REQUIRE(session_tabs != nullptr);
  for (int t = 0; t < session_tabs->count(); ++t) {
    session_tabs->setCurrentIndex(t);
    check(QStringLiteral("session_%1").arg(t + 1));
  }
  session_tabs->setCurrentIndex(0);
  REQUIRE(review->showTrendOf(fx.trend_sessions.back()));
  check(QStringLiteral("trend"));
  review->showTab(ReviewPage::kLibraryTab);
  check(QStringLiteral("library_after"));
}

}  // namespace

TEST_CASE("the review fits 1280x800 without scrolling, in English") {
  CheckReview(QStringLiteral("en"), QSize(1280, 800));
}

TEST_CASE("the review fits 1280x800 without scrolling, in German") {
  EnglishAfterwards english;
  REQUIRE(i18n::SetLanguage(QStringLiteral("de")).ok());
  CheckReview(QStringLiteral("de"), QSize(1280, 800));
}

TEST_CASE("the review fits 1920x1080 without scrolling") {
  CheckReview(QStringLiteral("en"), QSize(1920, 1080));
}
