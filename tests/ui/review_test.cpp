// The engineer's session review on real session files made by the procedure on the virtual cell.
#include "core/codec/json_codec.h"
#include "core/geometry/pose.h"
#include "core/session/measurement_kinds.h"
#include "core/session/session_reader.h"
#include "tests/ui/review_fixture.h"
#include "tests/ui/ui_test_app.h"
#include "ui/camera_view.h"
#include "ui/frame_trend_plot.h"
#include "ui/laser_fit_plot.h"
#include "ui/review/compare_view.h"
#include "ui/review/library_panel.h"
#include "ui/review/resolve_panel.h"
#include "ui/review/review_page.h"
#include "ui/review/session_detail_view.h"
#include "ui/review/session_table_model.h"
#include "ui/review/trend_view.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QPushButton>
#include <QScatterSeries>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <catch2/catch.hpp>

namespace drillcal::ui {
namespace {

using session::Step;

std::unique_ptr<session::SessionReader> Reader(const QString& path) {
  auto r = session::SessionReader::Open(path.toStdString());
  if (!r) FAIL(r.error().message);
  return std::move(*r);
}

// The newest stored base-detection result of `method`, decoded straight from the file.
std::pair<session::ResultRecord, BaseDetectionSummary> StoredResult(const QString& path,
                                                                    const std::string& method) {
  auto results = Reader(path)->Results(Step::kBaseDetection);
  REQUIRE(results.ok());
  const session::ResultRecord* pick = nullptr;
  for (const auto& r : *results)
    if (r.method == method) pick = &r;
  REQUIRE(pick != nullptr);
  auto s = codec::FromJson<BaseDetectionSummary>(pick->summary);
  REQUIRE(s.ok());
  return {*pick, *s};
}

// A review page as the app shows it: 11 pt base font at 1920 x 1080.
std::unique_ptr<ReviewPage> ShownPage() {
  QApplication& app = test::App();
  QFont f = app.font();
  if (f.pointSizeF() < 11.0) f.setPointSizeF(11.0);
  app.setFont(f);
  auto page = std::make_unique<ReviewPage>();
  page->resize(1920, 1080);
  page->show();
  REQUIRE(QTest::qWaitForWindowExposed(page.get()));
  page->activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(page.get()));  // for the keyboard shortcuts
  return page;
}

// Writes DRILLCAL_SCREENSHOT_DIR/name.png when that variable is set.
void Screenshot(QWidget* w, const char* name) {
  const QString dir = qEnvironmentVariable("DRILLCAL_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  test::Pump(150);
  REQUIRE(w->grab().save(dir + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png")));
}

// Waits until the library has listed the folder with its current filters.
void Listed(LibraryPanel* lib) {
  QElapsedTimer t;
  t.start();
  while (lib->isListing()) {
    if (t.elapsed() > 20000) FAIL("the library did not finish listing within 20 s");
    test::Pump(5);
  }
}

QString Text(QAbstractItemModel* m, int row, int col) {
  return m->index(row, col).data().toString();
}

TEST_CASE(
    "review library lists every session with its verdict and state, damaged files with a reason") {
  const auto& fx = test::Fixture();
  auto page = ShownPage();
  page->setLibraryDirectory(fx.dir);
  Listed(page->library());
  LibraryPanel* lib = page->library();
  const QStringList paths = lib->visiblePaths();
  REQUIRE(paths.size() == 6);
  QAbstractItemModel* m = lib->table()->model();
  for (int row = 0; row < m->rowCount(); ++row) {
    const QString path = m->index(row, 0).data(SessionTableModel::kPathRole).toString();
    INFO(path.toStdString());
    const QString state = Text(m, row, SessionTableModel::kState);
    if (path == fx.garbage_file || path == fx.truncated_file) {
      CHECK(state == QStringLiteral("damaged"));
      const QString reason = Text(m, row, SessionTableModel::kRemark);  // the reason, in words
      CHECK(reason.contains(path == fx.garbage_file ? QStringLiteral("not a drillcal session")
                                                    : QStringLiteral("truncated")));
      continue;
    }
    auto reader = Reader(path);
    auto latest = reader->LatestResult(Step::kBaseDetection);
    if (path == fx.other_session) {
      CHECK_FALSE(latest.ok());
      CHECK(Text(m, row, SessionTableModel::kVerdict) == QStringLiteral("-"));
      CHECK(state == QStringLiteral("resumable"));
      CHECK(Text(m, row, SessionTableModel::kRemark).contains(QStringLiteral("laser_calibration")));
      continue;
    }
    REQUIRE(latest.ok());
    CHECK(Text(m, row, SessionTableModel::kVerdict) ==
          QString::fromLatin1(VerdictName(latest->verdict)));
    CHECK(m->index(row, SessionTableModel::kVerdict)
              .data(Qt::BackgroundRole)
              .value<QBrush>()
              .color() == review::VerdictBackground(latest->verdict));
    CHECK(state == QStringLiteral("complete"));
    CHECK(Text(m, row, SessionTableModel::kCell) == QStringLiteral("Cell 3 / KR500"));
  }
  CHECK(lib->statusText().contains(QStringLiteral("2 cannot be read")));
  lib->table()->sortByColumn(SessionTableModel::kDate, Qt::DescendingOrder);
  lib->selectPaths({fx.trend_sessions[0], fx.trend_sessions[2]});
  Screenshot(page.get(), "review_library");

  // Keyboard: Tab walks the filters in reading order, then the table; Ctrl+3 / Ctrl+4 switch tabs.
  lib->searchEdit()->setFocus();
  test::Pump(20);
  std::vector<QWidget*> order;
  for (int i = 0; i < 6; ++i) {
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QWidget* f = QApplication::focusWidget();
    // An editable combo box gives the focus to its line edit.
    order.push_back(f && qobject_cast<QComboBox*>(f->parentWidget()) ? f->parentWidget() : f);
  }
  CHECK(order == std::vector<QWidget*>{lib->cellCombo(), lib->workpieceCombo(),
                                       lib->operatorCombo(), lib->verdictCombo(), lib->fromCheck(),
                                       lib->fromEdit()});
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_3, Qt::ControlModifier);
  CHECK(page->tabs()->currentIndex() == ReviewPage::kCompareTab);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_4, Qt::ControlModifier);
  CHECK(page->tabs()->currentIndex() == ReviewPage::kTrendTab);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_1, Qt::ControlModifier);
  CHECK(page->tabs()->currentIndex() == ReviewPage::kLibraryTab);

  // F5 re-reads the folder: a session copied in afterwards appears.
  QTemporaryDir folder;
  REQUIRE(folder.isValid());
  REQUIRE(QFile::copy(fx.trend_sessions[0], folder.filePath(QStringLiteral("a.drillcal"))));
  REQUIRE(lib->setDirectory(folder.path()));
  Listed(lib);
  CHECK(lib->visiblePaths().size() == 1);
  REQUIRE(QFile::copy(fx.trend_sessions[1], folder.filePath(QStringLiteral("b.drillcal"))));
  lib->table()->setFocus();
  QTest::keyClick(lib->table(), Qt::Key_F5);
  Listed(lib);
  CHECK(lib->visiblePaths().size() == 2);

  // A folder that does not exist: an empty table and the reason, no crash.
  CHECK_FALSE(lib->setDirectory(fx.dir + QStringLiteral("/no such folder")));
  CHECK(lib->visiblePaths().isEmpty());
  CHECK(lib->statusText().contains(QStringLiteral("not a folder")));
}

TEST_CASE("review library filters by cell, workpiece, operator, verdict, dates and text") {
  const auto& fx = test::Fixture();
  auto page = ShownPage();
  page->setLibraryDirectory(fx.dir);
  Listed(page->library());
  LibraryPanel* lib = page->library();
  REQUIRE(lib->visiblePaths().size() == 6);

  lib->cellCombo()->setCurrentText(QStringLiteral("kr360"));
  Listed(lib);
  CHECK(lib->visiblePaths() == QStringList{fx.other_session});
  lib->clearFilters();
  Listed(lib);
  lib->workpieceCombo()->setCurrentText(QStringLiteral("WING"));
  Listed(lib);
  CHECK(lib->visiblePaths().size() == 3);
  lib->operatorCombo()->setCurrentText(QStringLiteral("anna"));
  Listed(lib);
  QStringList anna = lib->visiblePaths();
  anna.sort();
  CHECK(anna == QStringList{fx.trend_sessions[0], fx.trend_sessions[2]});
  lib->clearFilters();
  Listed(lib);

  lib->fromEdit()->setDate(QDate(2026, 11, 10));
  lib->toEdit()->setDate(QDate(2026, 12, 1));
  lib->fromCheck()->setChecked(true);
  lib->toCheck()->setChecked(true);
  Listed(lib);
  QStringList dated = lib->visiblePaths();
  dated.sort();
  CHECK(dated == QStringList{fx.trend_sessions[1], fx.trend_sessions[2]});  // 'to' keeps that day
  lib->clearFilters();
  Listed(lib);

  // Verdict: the sessions whose newest base-detection result has the verdict of session 1.
  const Verdict v = Reader(fx.trend_sessions[0])->LatestResult(Step::kBaseDetection)->verdict;
  QStringList expected;
  for (const QString& p : fx.trend_sessions)
    if (Reader(p)->LatestResult(Step::kBaseDetection)->verdict == v) expected << p;
  lib->verdictCombo()->setCurrentIndex(
      lib->verdictCombo()->findData(QString::fromLatin1(VerdictName(v))));
  Listed(lib);
  QStringList by_verdict = lib->visiblePaths();
  by_verdict.sort();
  expected.sort();
  CHECK(by_verdict == expected);
  lib->clearFilters();
  Listed(lib);

  QTest::keyClicks(lib->searchEdit(), QStringLiteral("ben c"));
  CHECK(lib->visiblePaths() == QStringList{fx.trend_sessions[1]});
  lib->searchEdit()->clear();
  QTest::keyClicks(lib->searchEdit(), QStringLiteral("garbage"));  // file names are searched too
  CHECK(lib->visiblePaths() == QStringList{fx.garbage_file});
  lib->clearFilters();
  Listed(lib);
  CHECK(lib->visiblePaths().size() == 6);
}

TEST_CASE("review detail shows each step with its images, results, diagnostics and audit log") {
  const auto& fx = test::Fixture();
  auto page = ShownPage();
  page->setLibraryDirectory(fx.dir);
  Listed(page->library());
  QSignalSpy opened(page.get(), &ReviewPage::sessionOpened);
  const QString path = fx.trend_sessions[0];
  QString error;
  REQUIRE(page->openSession(path, &error));
  CHECK(opened.count() == 1);
  CHECK(page->tabs()->currentIndex() == ReviewPage::kDetailTab);
  SessionDetailView* d = page->detail();
  auto reader = Reader(path);
  REQUIRE(d->stepList()->count() ==
          static_cast<int>(reader->Session()->metadata.planned_steps.size()));
  for (Step st : {Step::kPositionCalibration, Step::kDirectionCalibration, Step::kLaserCalibration,
                  Step::kBaseDetection}) {
    INFO(session::StepName(st));
    REQUIRE(d->selectStep(st));
    auto ms = reader->Measurements(st);
    REQUIRE(ms.ok());
    int images = 0;
    for (const auto& x : *ms) images += x.image_bytes > 0;
    CHECK(d->imageCount() == images);
    CHECK(d->thumbnailList()->count() == images);
    auto results = reader->Results(st);
    REQUIRE(results.ok());
    CHECK(d->stepResults().size() == results->size());
  }
  // Laser calibration: no images, the gauge readings and the stored fit in the plot.
  REQUIRE(d->selectStep(Step::kLaserCalibration));
  auto gauges = reader->Measurements(Step::kLaserCalibration, "laser_gauge");
  REQUIRE(gauges.ok());
  REQUIRE_FALSE(gauges->empty());
  CHECK(d->laserPlot()->isVisible());
  CHECK(d->laserPlot()->problem().isEmpty());
  REQUIRE(d->laserPlot()->pointSeries()->count() == static_cast<int>(gauges->size()));
  for (std::size_t i = 0; i < gauges->size(); ++i) {
    auto g = codec::FromJson<session::LaserGaugeReading>((*gauges)[i].payload);
    REQUIRE(g.ok());
    CHECK(d->laserPlot()->pointSeries()->at(static_cast<int>(i)) ==
          QPointF(g->gauge_height_mm, g->reading_mm));
  }
  CHECK(d->laserPlot()->fitSeries()->count() == 2);
  Screenshot(page.get(), "review_detail_laser");

  REQUIRE(d->selectStep(Step::kPositionCalibration));
  CHECK_FALSE(d->laserPlot()->isVisible());
  REQUIRE(d->imageCount() == 1);
  REQUIRE(d->showImage(0));
  CHECK(d->imageView()->imageSize() == QSize(1600, 1200));
  CHECK(d->imageView()->message().isEmpty());
  {
    // The stored hole centres are drawn where they are: a green centre cross on each.
    auto plate = reader->Measurements(Step::kPositionCalibration, "plate_image");
    REQUIRE(plate.ok());
    REQUIRE(plate->size() == 1);
    auto cap = codec::FromJson<session::PlateCapture>(plate->front().payload);
    REQUIRE(cap.ok());
    REQUIRE(cap->holes.size() >= 3);
    test::Pump(50);
    const QImage shot = d->imageView()->grab().toImage();
    for (const auto& [id, px] : cap->holes) {
      INFO(id);
      const QPointF c = d->imageView()->viewTransform().WidgetFromImage(QPointF(px.x(), px.y()));
      // Each of the four arms of the cross (9 px long, fixed screen size) is green.
      int arms = 0;
      for (const QPoint arm : {QPoint(6, 0), QPoint(-6, 0), QPoint(0, 6), QPoint(0, -6)}) {
        bool green = false;
        for (int k = -1; k <= 1; ++k) {
          const double dpr = shot.devicePixelRatio();  // the grab is in device pixels
          const QPoint q = (QPointF(c.x() + arm.x(), c.y() + arm.y()) * dpr).toPoint() +
                           (arm.x() != 0 ? QPoint(0, k) : QPoint(k, 0));
          const QColor colour = shot.pixelColor(q);
          green = green || (colour.green() > 150 && colour.red() < 120 && colour.blue() < 150);
        }
        arms += green;
      }
      CHECK(arms == 4);
    }
  }
  CHECK(d->resultsBrowser()->toPlainText().contains(QStringLiteral("Pixel scale")));
  Screenshot(page.get(), "review_detail_position");

  REQUIRE(d->selectStep(Step::kBaseDetection));
  REQUIRE(d->imageCount() >= 3);
  REQUIRE(d->showImage(1));
  const QString text = d->resultsBrowser()->toPlainText();
  for (const char* part : {"Per-hole residuals", "Inter-hole distances", "Uncertainty", "RMS",
                           "Predicted error at the program's holes", "lsq", "direct"}) {
    INFO(part);
    CHECK(text.contains(QString::fromLatin1(part)));
  }
  const auto [lsq, lsq_summary] = StoredResult(path, "lsq");
  CHECK(text.contains(QString::number(lsq_summary.rms_mm, 'f', 4)));
  for (const auto& reason : lsq.reasons)
    CHECK(text.contains(QString::fromStdString(reason).left(40)));
  auto audit = reader->AuditLog();
  REQUIRE(audit.ok());
  CHECK(d->auditTable()->rowCount() == static_cast<int>(audit->size()));
  Screenshot(page.get(), "review_detail_base");

  // Keyboard: Ctrl+1 back to the library, Enter on a row opens that session.
  QTest::keyClick(page.get(), Qt::Key_1, Qt::ControlModifier);
  CHECK(page->tabs()->currentIndex() == ReviewPage::kLibraryTab);
  QTableView* table = page->library()->table();
  table->setFocus();
  const int row = static_cast<int>(page->library()->visiblePaths().indexOf(fx.trend_sessions[2]));
  REQUIRE(row >= 0);
  table->setCurrentIndex(table->model()->index(row, 0));
  QTest::keyClick(table, Qt::Key_Return);
  CHECK(page->tabs()->currentIndex() == ReviewPage::kDetailTab);
  CHECK(d->currentPath() == fx.trend_sessions[2]);
  CHECK(opened.count() == 2);

  // An interrupted session: its later steps are not started and have nothing to show.
  REQUIRE(page->openSession(fx.other_session, &error));
  REQUIRE(d->selectStep(Step::kBaseDetection));
  CHECK(d->imageCount() == 0);
  CHECK(d->stepResults().empty());
  CHECK(d->resultsBrowser()->toPlainText().contains(QStringLiteral("no stored result")));
  CHECK(d->stepList()->currentItem()->text().contains(QStringLiteral("not started")));
  REQUIRE(d->selectStep(Step::kDirectionCalibration));
  CHECK(d->imageCount() > 0);

  // A damaged file is refused with its reason, the view stays usable.
  CHECK_FALSE(page->openSession(fx.garbage_file, &error));
  CHECK_FALSE(error.isEmpty());
}

TEST_CASE("review re-solve with another method appends a new result and keeps the old ones") {
  const auto& fx = test::Fixture();
  const QString path = test::CopyToTemp(fx.trend_sessions[1]);
  auto before = Reader(path)->Results();
  REQUIRE(before.ok());
  auto page = ShownPage();
  QString error;
  REQUIRE(page->openSession(path, &error));
  SessionDetailView* d = page->detail();
  QTest::keyClick(page.get(), Qt::Key_R, Qt::ControlModifier);
  CHECK(d->currentStep() == Step::kBaseDetection);
  ResolvePanel* rp = d->resolvePanel();
  CHECK(rp->engineerEdit()->isReadOnly());  // the name is the signed-in engineer's, not typed
  rp->methodCombo()->setCurrentIndex(rp->methodCombo()->findData(QStringLiteral("direct")));
  rp->sigmaSpin()->setValue(0.02);
  REQUIRE(rp->resolveButton()->isEnabled());
  QSignalSpy done(rp, &ResolvePanel::resolved);
  QSignalSpy failed(rp, &ResolvePanel::failed);
  // An operator's sign-in is refused: nothing is re-solved.
  QString refusal;
  rp->setSignInHandler(
      test::SignInOnce(test::kOperator, test::kOperatorPassword, QString(), &refusal));
  rp->resolveButton()->click();
  CHECK_FALSE(rp->busy());
  CHECK(refusal.contains(QStringLiteral("only an engineer or an administrator may re-solve")));
  CHECK(rp->message().contains(QStringLiteral("Not re-solved")));
  REQUIRE(Reader(path)->Results()->size() == before->size());
  // The engineer's is accepted.
  rp->setSignInHandler(test::SignInAsEngineer());
  rp->resolveButton()->click();
  CHECK(rp->busy());  // the solve runs off the GUI thread
  REQUIRE(done.wait(30000));
  CHECK(failed.isEmpty());
  const qint64 id = done.at(0).at(1).toLongLong();

  auto after = Reader(path)->Results();
  REQUIRE(after.ok());
  REQUIRE(after->size() == before->size() + 1);
  for (std::size_t i = 0; i < before->size(); ++i) {
    CHECK((*after)[i].id == (*before)[i].id);
    CHECK((*after)[i].summary == (*before)[i].summary);
    CHECK((*after)[i].verdict == (*before)[i].verdict);
  }
  const auto& added = after->back();
  CHECK(added.id == id);
  CHECK(added.method == "direct");
  CHECK(added.created_by == "E. Engineer (engineer)");
  CHECK(added.derived_from.has_value());
  auto o = session::BaseDetectionOptionsOf(added);
  REQUIRE(o.ok());
  CHECK(o->hole_sigma_mm == 0.02);
  auto audit = Reader(path)->AuditLog();
  REQUIRE(audit.ok());
  CHECK(audit->back().who == "E. Engineer (engineer)");
  CHECK(rp->engineerEdit()->text() == QStringLiteral("E. Engineer (engineer)"));
  // Shown next to the old ones: one column per base-detection result.
  int base_results = 0;
  for (const auto& r : *after) base_results += r.step == Step::kBaseDetection;
  CHECK(d->sideBySideTable()->columnCount() == base_results);
  CHECK(d->sideBySideTable()
            ->horizontalHeaderItem(base_results - 1)
            ->text()
            .contains(QStringLiteral("#%1").arg(id)));
  Screenshot(page.get(), "review_resolve");

  // A re-solve the solver refuses (two fit holes left for lsq) stores nothing and says why.
  rp->methodCombo()->setCurrentIndex(rp->methodCombo()->findData(QStringLiteral("lsq")));
  REQUIRE(rp->checkHoleBox(QStringLiteral("P1")) != nullptr);
  REQUIRE(rp->checkHoleBox(QStringLiteral("P2")) != nullptr);
  int holes = 0;
  for (const char* id : {"P1", "P2", "P3", "P4", "P5", "P6"})
    holes += rp->checkHoleBox(QString::fromLatin1(id)) != nullptr;
  for (int i = 1; i <= holes - 2; ++i)
    rp->checkHoleBox(QStringLiteral("P%1").arg(i))->setChecked(true);
  rp->resolveButton()->click();
  REQUIRE(failed.wait(30000));
  CHECK_FALSE(failed.at(0).at(0).toString().isEmpty());
  CHECK(rp->message().startsWith(QStringLiteral("Not stored")));
  auto unchanged = Reader(path)->Results();
  REQUIRE(unchanged.ok());
  CHECK(unchanged->size() == after->size());
}

TEST_CASE("review compare shows both frames, their difference, residuals and calibration") {
  const auto& fx = test::Fixture();
  auto page = ShownPage();
  page->setLibraryDirectory(fx.dir);
  Listed(page->library());
  const QString a = fx.trend_sessions[0], b = fx.trend_sessions[2];
  page->library()->selectPaths({a, b});
  QTest::keyClick(page->library()->table(), Qt::Key_M, Qt::ControlModifier);
  CHECK(page->tabs()->currentIndex() == ReviewPage::kCompareTab);
  CompareView* c = page->compareView();
  REQUIRE(c->frameA().has_value());
  REQUIRE(c->frameB().has_value());
  const auto xa = XyzAbcFromRigid(StoredResult(a, "lsq").second.actual_from_nominal).ToArray();
  const auto xb = XyzAbcFromRigid(StoredResult(b, "lsq").second.actual_from_nominal).ToArray();
  QTableWidget* t = c->frameTable();
  REQUIRE(t->rowCount() == 6);
  for (int i = 0; i < 6; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double tol = i < 3 ? 1e-4 : 1e-6;
    CHECK(t->item(i, 0)->text().toDouble() == Approx(xa[k]).margin(tol));
    CHECK(t->item(i, 1)->text().toDouble() == Approx(xb[k]).margin(tol));
    CHECK(t->item(i, 2)->text().toDouble() == Approx(xb[k] - xa[k]).margin(tol));
  }
  // The sessions differ by 0.9 mm along the workpiece X: the difference shows it.
  CHECK(std::hypot(xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]) > 0.5);
  REQUIRE(c->calibrationTable()->rowCount() == 6);
  CHECK(c->calibrationTable()->item(0, 0)->text().toDouble() > 40);  // px/mm of the head
  const auto sa = StoredResult(a, "lsq").second;
  CHECK(c->residualTable()->rowCount() ==
        static_cast<int>(sa.residuals.size() + sa.check_residuals.size()));
  Screenshot(page.get(), "review_compare");
}

TEST_CASE("review trend plots one point per session of the cell and workpiece in date order") {
  const auto& fx = test::Fixture();
  auto page = ShownPage();
  page->setLibraryDirectory(fx.dir);
  Listed(page->library());
  REQUIRE(page->showTrendOf(fx.trend_sessions[1]));
  CHECK(page->tabs()->currentIndex() == ReviewPage::kTrendTab);
  TrendView* tv = page->trendView();
  REQUIRE(tv->frames().size() == 3);
  QLineSeries* x = tv->plot()->componentSeries(0);
  REQUIRE(x->count() == 3);
  for (int i = 0; i < 3; ++i) {
    const QDateTime when = QDateTime::fromString(fx.created_utc[i], Qt::ISODateWithMs);
    CHECK(static_cast<qint64>(x->at(i).x()) == when.toMSecsSinceEpoch());
    const auto f =
        XyzAbcFromRigid(StoredResult(fx.trend_sessions[i], "lsq").second.actual_from_nominal);
    CHECK(x->at(i).y() == Approx(f.x).margin(1e-9));
    CHECK(tv->plot()->componentSeries(3)->at(i).y() == Approx(f.a).margin(1e-9));
  }
  CHECK(tv->pointTable()->rowCount() == 3);
  Screenshot(page.get(), "review_trend");
  // The change since the first session: the same points, less the first.
  tv->changeCheck()->setChecked(true);
  const auto first =
      XyzAbcFromRigid(StoredResult(fx.trend_sessions[0], "lsq").second.actual_from_nominal);
  const auto last =
      XyzAbcFromRigid(StoredResult(fx.trend_sessions[2], "lsq").second.actual_from_nominal);
  REQUIRE(x->count() == 3);
  CHECK(x->at(0).y() == 0.0);
  CHECK(x->at(2).y() == Approx(last.x - first.x).margin(1e-9));
  CHECK(tv->plot()->componentSeries(3)->at(2).y() == Approx(last.a - first.a).margin(1e-9));
  Screenshot(page.get(), "review_trend_change");
  // The other cell's interrupted session has no frame to plot.
  CHECK_FALSE(page->showTrendOf(fx.other_session));
}

}  // namespace
}  // namespace drillcal::ui
