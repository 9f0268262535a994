// The review's head-check trend: the stored checks of a folder read off the GUI thread, the
// chosen value on a control chart with core's limits and rule flags, every check in the table.
#include "ui/review/head_check_view.h"

#include "core/sim/virtual_cell.h"
#include "core/workflow/calibration_session.h"
#include "core/workflow/head_check.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"
#include "tests/ui/ui_test_app.h"
#include "ui/review/review_page.h"

#include <QComboBox>
#include <QLabel>
#include <QLineSeries>
#include <QScatterSeries>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

void Store(const std::string& folder, std::uint64_t seed, const HeadCheckReference& ref,
           const std::string& cell_name, double turn_deg = 0) {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = seed;
  vc.head.camera_rotation_deg += turn_deg;
  sim::VirtualCell cell(vc);
  SimCellIo io(cell);
  HeadCheckRequest req;
  req.folder = folder;
  req.cell = cell_name;
  req.operator_name = "shift " + std::to_string(seed);
  auto run = RunHeadCheck(io, CellConfigForVirtualCell(cell), ref, req);
  if (!run) FAIL(run.error().message);
}

}  // namespace

TEST_CASE("The review's head-check tab charts a cell's checks with core's limits and flags") {
  ui::test::App();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  const std::string folder = dir.path().toStdString();
  sim::VirtualCell cal_cell(sim::VirtualCellConfig::Default());
  const CellConfig cfg = CellConfigForVirtualCell(cal_cell);
  CalibrationSession state("", cfg);
  SessionRunner runner(state, nullptr, "test");
  SimCellIo io(cal_cell);
  REQUIRE(runner.RunPosition(io).ok());
  REQUIRE(runner.RunDirection(io).ok());
  REQUIRE(runner.RunLaser(io).ok());
  const HeadCheckReference ref = HeadCheckReferenceOf(cfg, *state.position(), *state.Head());
  for (std::uint64_t seed = 300; seed < 320; ++seed) Store(folder, seed, ref, "Cell 3");
  Store(folder, 320, ref, "Cell 3", 0.1);  // the camera turned: beyond the limits
  Store(folder, 321, ref, "Cell 7");
  Store(folder, 322, ref, "Cell 7");

  ui::ReviewPage page;
  ui::HeadCheckView* view = page.headCheckView();
  REQUIRE(view != nullptr);
  QSignalSpy loaded(view, &ui::HeadCheckView::loaded);
  view->setDirectory(dir.path());
  REQUIRE(loaded.wait(20000));
  REQUIRE(view->cellCombo()->count() == 2);
  REQUIRE(view->showCell(QStringLiteral("Cell 3")));
  REQUIRE(view->trend().checks.size() == 21);
  REQUIRE(view->checkTable()->rowCount() == 21);
  CHECK(view->checkTable()->item(20, 2)->text() == QStringLiteral("drift"));
  CHECK(view->checkTable()->item(0, 2)->text() == QStringLiteral("within"));

  // The plate rotation: limits from the first 20, the turned camera's check flagged by rule 1.
  const int rot = view->seriesCombo()->findData(QStringLiteral("plate_rotation_deg"));
  REQUIRE(rot >= 0);
  view->seriesCombo()->setCurrentIndex(rot);
  const HeadCheckSeries& s = view->trend().series[rot];
  REQUIRE(s.chart.limits.has_value());
  CHECK(view->valueSeries()->count() == 21);
  REQUIRE(view->upperLimitSeries()->count() == 2);
  CHECK(view->upperLimitSeries()->at(0).y() == Approx(s.chart.limits->upper));
  REQUIRE(view->flaggedSeries()->count() >= 1);
  CHECK(view->flaggedSeries()->at(view->flaggedSeries()->count() - 1).x() == Approx(21));
  CHECK(view->checkTable()->item(20, 7)->text().contains(QStringLiteral("rule 1")));
  CHECK(view->statusLabel()->text().contains(QStringLiteral("mean +/- 3 sigma of the first 20")));

  // Another cell with two checks: no limits yet, said so, nothing flagged.
  view->cellCombo()->setCurrentIndex(view->cellCombo()->findText(QStringLiteral("Cell 7")));
  CHECK(view->trend().checks.size() == 2);
  CHECK(view->statusLabel()->text().contains(
      QStringLiteral("limits not yet established: 2 of the 20 checks they need")));
  CHECK(view->upperLimitSeries()->count() == 0);
  CHECK(view->flaggedSeries()->count() == 0);
  page.showTab(ui::ReviewPage::kHeadCheckTab);
  CHECK(page.tabs()->currentWidget() == view);
}

TEST_CASE("The head-check tab says when a folder has no head checks") {
  ui::test::App();
  QTemporaryDir dir;
  ui::HeadCheckView view;
  QSignalSpy loaded(&view, &ui::HeadCheckView::loaded);
  view.setDirectory(dir.path());
  REQUIRE(loaded.wait(10000));
  CHECK(view.cellCombo()->count() == 0);
  CHECK(view.statusLabel()->text().contains(QStringLiteral("No head checks")));
  view.setDirectory(dir.path() + QStringLiteral("/missing"));
  REQUIRE(loaded.wait(10000));
  CHECK(view.statusLabel()->text().contains(QStringLiteral("is not a folder")));
}
