// Recovery in step 4 on the virtual cell, through the base page's buttons: one datum hole
// re-measured (the operator's), another excluded from the fit and included again (each signed by
// an engineer with a reason; an operator and a wrong password are refused); the frames before and
// after side by side; the session holds every observation with its state, who and why.
#include "core/session/measurement_kinds.h"
#include "core/session/session_reader.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/head_check.h"
#include "core/workflow/sim_cell_io.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/start_page.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QFile>
#include <QFileInfo>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

namespace {

struct Observation {
  std::int64_t id = 0;
  std::string hole;
  std::int64_t supersedes = 0;
  std::string reason;
};

std::vector<Observation> Observations(const QString& path) {
  std::vector<Observation> out;
  auto reader = session::SessionReader::Open(path.toStdString());
  REQUIRE(reader.ok());
  auto m = (*reader)->Measurements(session::Step::kBaseDetection, session::kinds::kHoleObservation);
  REQUIRE(m.ok());
  for (const auto& rec : *m)
    out.push_back({rec.id, rec.payload.at("hole_id").get<std::string>(),
                   rec.payload.value("supersedes", std::int64_t{0}),
                   rec.payload.value("reason", std::string())});
  return out;
}

// Clicks `button` with hole `id` selected, answering the reason dialog with `why` (a re-measure)
// or the wizard's sign-in with `sign_in` (exclude, include; default: the test engineer giving
// `why`), and waits for the step to stop; true when a new run is shown.
bool EditAndWait(Wizard& wizard, QPushButton* button, const QString& id, const QString& why,
                 SignInHandler sign_in = {}) {
  BaseDetectionPage& page = *wizard.baseDetectionPage();
  const int run = page.outcome() ? page.outcome()->run : 0;
  if (!page.selectHole(id) || !button->isEnabled()) return false;
  page.setReasonAsker(
      [why](const QString&, const QString&) { return std::optional<QString>(why); });
  wizard.setOverrideHandler(sign_in ? sign_in : SignInAsEngineer(why));
  button->click();
  WaitUntil([&] { return !page.isBusy(); }, 120000);  // set at the click, cleared at the end
  return page.outcome() && page.outcome()->run > run;
}

}  // namespace

namespace {
// The default virtual cell with P4 in the fit (four fit holes, so one may be excluded), as a
// scenario file in the test's session folder.
struct FourFitHoles : WizardWindow {
  FourFitHoles()
      : WizardWindow([](AppSettings& s) {
          s.virtual_scenario_file = s.session_directory + QStringLiteral("/four_fit.json");
          QFile f(s.virtual_scenario_file);
          if (!f.open(QIODevice::WriteOnly)) throw std::runtime_error("cannot write the scenario");
          f.write(R"({"datum_holes": [
            {"id": "P1", "p_mm": [0.0, 0.0, 0.0], "role": "fit"},
            {"id": "P2", "p_mm": [600.0, 0.0, 0.0], "role": "fit"},
            {"id": "P3", "p_mm": [0.0, 400.0, 0.0], "role": "fit"},
            {"id": "P4", "p_mm": [600.0, 400.0, 1.5], "role": "fit"}]})");
        }) {}
};
}  // namespace

TEST_CASE_METHOD(
    FourFitHoles,
    "base page: re-measure one hole, an engineer excludes another with a reason and includes it "
    "again, an operator is refused") {
  REQUIRE(StartSession(window, wizard));
  wizard.controller().setAutoConfirm(true);
  REQUIRE(Calibrate(wizard));
  REQUIRE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  BaseDetectionPage& page = *wizard.baseDetectionPage();
  const QString path = wizard.controller().sessionPath();
  REQUIRE(page.outcome()->run == 1);
  // The table lists every hole, most suspect first, with its share of the 3-sigma envelope.
  QTableWidget* table = page.holeTable();
  REQUIRE(table->rowCount() == 4);
  CHECK(page.outcome()->review.size() == 4);
  const std::vector<Observation> first = Observations(path);
  REQUIRE(first.size() == 4);
  const QString remeasured = QString::fromStdString(first[1].hole);
  const QString excluded = QString::fromStdString(first[2].hole);

  // An empty reason changes nothing.
  CHECK_FALSE(EditAndWait(wizard, page.remeasureButton(), remeasured, QStringLiteral("   ")));
  CHECK(page.message().contains(QStringLiteral("say why")));
  CHECK(Observations(path).size() == 4);

  // Re-measure: the robot drives back, a fifth observation supersedes the old one.
  REQUIRE(
      EditAndWait(wizard, page.remeasureButton(), remeasured, QStringLiteral("chip on the edge")));
  CHECK(page.outcome()->run == 2);
  CHECK(page.outcome()->before_run == 1);
  INFO(page.comparisonText().toStdString());
  CHECK(page.comparisonText().contains(QStringLiteral("against run 1")));
  const std::vector<Observation> second = Observations(path);
  REQUIRE(second.size() == 5);
  CHECK(second.back().hole == remeasured.toStdString());
  CHECK(second.back().supersedes == first[1].id);
  CHECK(second.back().reason == "chip on the edge");

  // Excluding changes the frame: an operator's sign-in and a wrong password are refused, nothing
  // is stored.
  QString refusal;
  CHECK_FALSE(
      EditAndWait(wizard, page.excludeButton(), excluded, QStringLiteral("burr ring"),
                  SignInOnce(kOperator, kOperatorPassword, QStringLiteral("burr ring"), &refusal)));
  CHECK(
      refusal.contains(QStringLiteral("O. Perator is an operator: only an engineer or an "
                                      "administrator may re-solve a base detection")));
  CHECK(page.message().contains(QStringLiteral("Nothing was changed")));
  CHECK(page.message().contains(QStringLiteral("O. Perator is an operator")));
  CHECK_FALSE(EditAndWait(
      wizard, page.excludeButton(), excluded, QStringLiteral("burr ring"),
      SignInOnce(kEngineer, QStringLiteral("not-the-password"), "burr ring", &refusal)));
  CHECK(page.message().contains(QStringLiteral("Wrong password for E. Engineer")));
  // Cancelled: nothing changed either.
  CHECK_FALSE(EditAndWait(
      wizard, page.excludeButton(), excluded, QStringLiteral("burr ring"),
      [](const SignInRequest&) -> std::optional<SignInAnswer> { return std::nullopt; }));
  CHECK(page.message().contains(QStringLiteral("only with an engineer's sign-in and a reason")));
  CHECK(page.outcome()->run == 2);
  CHECK(CountAudit(path, "excluded from the fit") == 0);

  // Exclude another hole signed by the engineer with a reason: run 3 solves without it, the
  // button offers to include it.
  REQUIRE(EditAndWait(wizard, page.excludeButton(), excluded, QStringLiteral("burr ring")));
  CHECK(page.outcome()->run == 3);
  CHECK(page.outcome()->result.excluded.count(excluded.toStdString()) == 1);
  const auto& lsq = page.outcome()->result.frames.at(BaseMethod::kLeastSquares);
  CHECK(std::find(lsq.fit_ids.begin(), lsq.fit_ids.end(), excluded.toStdString()) ==
        lsq.fit_ids.end());
  REQUIRE(lsq.excluded_residuals.size() == 1);
  REQUIRE(page.selectHole(excluded));
  CHECK(page.excludeButton()->text().contains(QStringLiteral("Include")));
  // A second exclusion would leave two fit holes: refused, nothing stored.
  const QString another = QString::fromStdString(first[0].hole);
  CHECK_FALSE(EditAndWait(wizard, page.excludeButton(), another, QStringLiteral("test")));
  CHECK(page.message().contains(QStringLiteral("at least 3")));
  CHECK(page.outcome()->run == 3);
  // Include it again: run 4 fits all four.
  REQUIRE(EditAndWait(wizard, page.excludeButton(), excluded, QStringLiteral("burr removed")));
  CHECK(page.outcome()->run == 4);
  CHECK(page.outcome()->result.excluded.empty());

  // The session holds every observation (none deleted) and who did what and why.
  CHECK(Observations(path).size() == 5);
  CHECK(CountAudit(path, "re-measured by Tester: chip on the edge") == 1);
  CHECK(CountAudit(path, "excluded from the fit by E. Engineer (engineer): burr ring") == 1);
  CHECK(CountAudit(path, "included in the fit again by E. Engineer (engineer): burr removed") == 1);
  CHECK(CountAudit(path, "by O. Perator") == 0);
  auto reader = session::SessionReader::Open(path.toStdString());
  REQUIRE(reader.ok());
  auto results = (*reader)->Results(session::Step::kBaseDetection);
  REQUIRE(results.ok());
  bool stored_exclusion = false;
  for (const auto& r : *results)
    stored_exclusion =
        stored_exclusion || (r.options.contains("excluded_holes") &&
                             r.options["excluded_holes"].contains(excluded.toStdString()));
  CHECK(stored_exclusion);
  CHECK(results->back().derived_from.has_value());
  CHECK(results->back().created_by == "E. Engineer (engineer)");  // the include's engineer
  // The export offers the newest run by default (the operator did not pick another).
  window.goToStep(WizardStep::kExport);
  REQUIRE(WaitUntil([&] { return wizard.exportPage()->frame().has_value(); }, 10000));
  CHECK(wizard.exportPage()->frame()->ref.run == 4);
}

TEST_CASE_METHOD(WizardWindow,
                 "step 4 measures with the plan panel's captures per hole and audits the choice") {
  REQUIRE(wizard.controller().setAutoConfirm(true));
  REQUIRE(StartSession(window, wizard));
  REQUIRE(Calibrate(wizard));
  window.goToStep(WizardStep::kBase);
  BaseDetectionPage* base = wizard.baseDetectionPage();
  REQUIRE(base != nullptr);
  REQUIRE(WaitUntil([&] { return base->planText().contains("capture(s) per hole"); }, 60000));
  CHECK(base->planRepeatsBox()->value() == 1);  // the virtual cell's file says 1
  base->planRepeatsBox()->setValue(2);
  REQUIRE(base->waitForPlan());
  CHECK(base->planText().contains("the step measures this many"));
  REQUIRE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  const QString path = wizard.controller().sessionPath();
  CHECK(CountAudit(path, "captures per datum hole: 2, chosen on the plan panel") == 1);
  // Two stored observations per datum hole: each second one names its first.
  auto reader = session::SessionReader::Open(path.toStdString());
  REQUIRE(reader.ok());
  auto m = (*reader)->Measurements(session::Step::kBaseDetection, session::kinds::kHoleObservation);
  REQUIRE(m.ok());
  int firsts = 0, repeats = 0;
  for (const auto& rec : *m) {
    if (rec.payload.value("repeat_of", std::int64_t{0}) > 0)
      ++repeats;
    else
      ++firsts;
  }
  CHECK(firsts >= 3);
  CHECK(repeats == firsts);
}

TEST_CASE_METHOD(WizardWindow,
                 "a drifted head check refuses step 4 until an engineer overrides it with a "
                 "reason, which is audited") {
  REQUIRE(wizard.controller().setAutoConfirm(true));
  REQUIRE(StartSession(window, wizard));
  REQUIRE(Calibrate(wizard));
  const QString path = wizard.controller().sessionPath();
  // A shift check of this cell, newer than the calibration, found the camera turned by 0.1 deg.
  std::string cell_name;
  {
    auto reader = session::SessionReader::Open(path.toStdString());
    REQUIRE(reader.ok());
    auto s = (*reader)->Session();
    REQUIRE(s.ok());
    cell_name = s->metadata.cell;
  }
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = 77;
  const workflow::CellConfig cfg = workflow::CellConfigForVirtualCell(sim::VirtualCell(vc));
  auto ref = workflow::HeadCheckReferenceFromSession(path.toStdString(), cfg);
  if (!ref) FAIL(ref.error().message);
  vc.head.camera_rotation_deg += 0.1;
  sim::VirtualCell turned(vc);
  workflow::SimCellIo io(turned);
  workflow::HeadCheckRequest req;
  req.folder = QFileInfo(path).absolutePath().toStdString();
  req.cell = cell_name;
  auto check = workflow::RunHeadCheck(io, workflow::CellConfigForVirtualCell(turned), *ref, req);
  if (!check) FAIL(check.error().message);
  REQUIRE(check->result.verdict == workflow::DriftVerdict::kDrift);

  BaseDetectionPage* base = wizard.baseDetectionPage();
  REQUIRE_FALSE(base->headCheckOverrideButton()->isVisible());
  CHECK_FALSE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  REQUIRE(WaitUntil([&] { return base->headCheckOverrideButton()->isVisible(); }, 10000));
  CHECK(CountMeasurements(path, session::Step::kBaseDetection) == 0);  // nothing moved or measured

  // Without a reason: no override (the sign-in asks again until it gives up).
  wizard.setOverrideHandler(test::SignInAsEngineer(QStringLiteral("  ")));
  base->headCheckOverrideButton()->click();
  CHECK(base->headCheckOverrideButton()->isVisible());
  CHECK_FALSE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  // An operator may not override it.
  wizard.setOverrideHandler(test::SignInAs(test::kOperator, test::kOperatorPassword,
                                           QStringLiteral("plate re-clamped, rotation checked")));
  REQUIRE(WaitUntil([&] { return base->headCheckOverrideButton()->isVisible(); }, 10000));
  base->headCheckOverrideButton()->click();
  CHECK(base->headCheckOverrideButton()->isVisible());
  // With an engineer's sign-in and a reason: step 4 runs and the override is in the audit log
  // with the verified name and role.
  wizard.setOverrideHandler(
      test::SignInAsEngineer(QStringLiteral("plate re-clamped, rotation checked")));
  REQUIRE(WaitUntil([&] { return base->headCheckOverrideButton()->isVisible(); }, 10000));
  base->headCheckOverrideButton()->click();
  CHECK_FALSE(base->headCheckOverrideButton()->isVisible());
  REQUIRE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  CHECK(CountAudit(path,
                   "head-check gate overridden by E. Engineer (engineer): plate re-clamped") == 1);
  CHECK(CountAudit(path, "overridden by O. Perator") == 0);
}

TEST_CASE_METHOD(WizardWindow,
                 "the start page runs a shift head check against the cell's calibration in use") {
  REQUIRE(wizard.controller().setAutoConfirm(true));
  StartPage* start = window.startPage();
  REQUIRE(start != nullptr);
  // No calibration of this cell yet: a clear message, nothing measured.
  start->headCheckButton()->click();
  REQUIRE(WaitUntil([&] { return start->message().contains("Head check not done"); }, 60000));
  CHECK(start->message().contains("Calibrate the head"));
  CHECK(start->headCheckButton()->isEnabled());
  // After steps 1-3 of a session the check compares with them and is stored as its own file.
  REQUIRE(StartSession(window, wizard));
  REQUIRE(Calibrate(wizard));
  window.goToStep(WizardStep::kStart);
  start = window.startPage();
  REQUIRE(start != nullptr);
  start->headCheckButton()->click();
  REQUIRE(WaitUntil([&] { return start->message().contains("Stored in"); }, 120000));
  INFO(start->message().toStdString());
  CHECK(start->message().contains("within"));
  const QString stored = start->message().section(QStringLiteral("Stored in "), 1).chopped(1);
  CHECK(QFileInfo::exists(stored));
  CHECK(QFileInfo(stored).fileName().startsWith(QStringLiteral("headcheck_")));
}
