// The base page's plan panel (docs/UNCERTAINTY.md, "Plan for the tolerance"): before measuring it
// shows what the core's PredictBasePlanOptions returns for the cell's holes, the captures per hole
// and the tolerance, green when the plan meets it, amber when not; the spin box compares another
// number of captures; a session file's cell configuration and head calibration feed it.
#include "core/sim/virtual_cell.h"
#include "core/workflow/open_session.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"
#include "tests/ui/ui_test_app.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/step_page.h"

#include <QSpinBox>
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <string>

using namespace drillcal;
using namespace drillcal::ui;

TEST_CASE("The base page shows the plan the core predicts, and its options") {
  test::App();
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = 5;
  vc.noise.robot_repeatability_mm = 0.08;
  vc.noise.laser_noise_mm = 0.02;
  sim::VirtualCell cell(vc);
  workflow::CellConfig cfg = workflow::CellConfigForVirtualCell(cell);
  workflow::SimCellIo io(cell);
  auto run = workflow::RunWholeProcedure(io, cfg);
  REQUIRE(run.ok());

  BaseDetectionPage page;
  CHECK(page.planText().contains("steps 1-3"));
  const QString before = page.planText();
  page.setPlanInputs(cfg, run->head);
  // Not predicted in the GUI thread: nothing changes until the background prediction reports.
  CHECK(page.planText() == before);
  REQUIRE(page.waitForPlan());
  CHECK(page.planRepeatsBox()->value() == 1);
  auto want = workflow::PredictBasePlanOptions(cfg, run->head, 1);
  REQUIRE(want.ok());
  const QString text = page.planText();
  CAPTURE(text.toStdString());
  CHECK(text.contains("Fit holes: P1, P2, P3; check holes: P4"));
  CHECK(text.contains(QString::number(want->chosen.worst_radius99_mm, 'f', 4)));
  CHECK(text.contains("tolerance 0.100 mm"));
  CHECK(text.contains("Option: 2 captures per hole"));
  CHECK(text.contains("Option: P4 as fit hole(s)"));
  const QString green = VerdictColour(Verdict::kGreen).name();
  const QString amber = VerdictColour(Verdict::kAmber).name();
  CHECK(text.contains(want->chosen.meets_tolerance ? green : amber));
  CHECK_FALSE(text.contains("the cell file's repeats_per_hole is"));

  // Another number of captures: the prediction for it, said to be a comparison.
  page.planRepeatsBox()->setValue(3);
  REQUIRE(page.waitForPlan());
  auto three = workflow::PredictBasePlanOptions(cfg, run->head, 3);
  REQUIRE(three.ok());
  CHECK(page.planText().contains(QString::number(three->chosen.worst_radius99_mm, 'f', 4)));
  CHECK(page.planText().contains(
      "the step measures this many; the cell file's repeats_per_hole is 1"));

  // A generous tolerance is green, an impossible one amber with no number of captures meeting it.
  workflow::CellConfig loose = cfg;
  loose.program_hole_tolerance_mm = 1.0;
  page.setPlanInputs(loose, run->head);
  REQUIRE(page.waitForPlan());
  CHECK(page.planText().contains(green));
  CHECK(page.planText().contains("meets the tolerance"));
  workflow::CellConfig tight = cfg;
  tight.program_hole_tolerance_mm = 0.005;
  page.setPlanInputs(tight, run->head);
  REQUIRE(page.waitForPlan());
  CHECK(page.planText().contains(amber));
  CHECK(page.planText().contains("No number of captures up to 10"));
}

TEST_CASE("The plan panel reads its inputs from a session file") {
  test::App();
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = 6;
  sim::VirtualCell cell(vc);
  workflow::CellConfig cfg = workflow::CellConfigForVirtualCell(cell);
  cfg.repeats_per_hole = 2;
  workflow::SimCellIo io(cell);
  const std::string path = "/tmp/drillcal_plan_panel_" + std::to_string(::getpid()) + ".drillcal";
  std::remove(path.c_str());
  {
    workflow::NewSession request;
    request.cell = cfg.cell_name;
    request.operator_name = "A. Meyer";
    request.device_config = {{"cell_config", workflow::CellConfigToJson(cfg)}};  // as the GUI
    auto s = workflow::OpenSession::Create(path, request, cfg);
    REQUIRE(s.ok());
    REQUIRE((*s)->runner().RunAll(io).ok());
  }
  BaseDetectionPage page;
  CHECK_FALSE(page.loadPlanFromSession(QStringLiteral("/nonexistent/x.drillcal")));
  REQUIRE(page.loadPlanFromSession(QString::fromStdString(path)));
  REQUIRE(page.waitForPlan());
  CHECK(page.planRepeatsBox()->value() == 2);
  CHECK(page.planText().contains("2 capture(s) per hole"));
  CHECK(page.planText().contains("(8 captures)"));
  std::remove(path.c_str());
}
