// The wizard's step 4 and 5 on a part split into compensation zones (issue 15 item 6), end to end
// on the virtual cell with the 3 m long part (docs/examples/long_part_scenario.json) and its three
// zones (long_part_zones.json) from Settings: every zone measured, the base page's zone overview
// and each zone's frame, one base run per zone with its zone tag in the session file, and "Write
// every zone" (each zone's old -> new value confirmed, one sign-off, every BASE_DATA[n] read back
// from the virtual robot). Also the zones setting itself: stored, edited in Settings, a bad file
// refused with its problem named.
#include "core/session/session_reader.h"
#include "core/workflow/session_restore.h"
#include "devices/robot/krl_value.h"
#include "tests/ui/layout_check.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/review/session_detail_view.h"
#include "ui/settings_dialog.h"
#include "ui/start_page.h"
#include "ui/wizard/base_detection_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

namespace {

const QString kScenario =
    QStringLiteral(DRILLCAL_SOURCE_DIR "/docs/examples/long_part_scenario.json");
const QString kZones = QStringLiteral(DRILLCAL_SOURCE_DIR "/docs/examples/long_part_zones.json");

// The virtual cell with the long part and its zones, as Settings > Files sets them.
struct ZonedWizardWindow : WizardWindow {
  ZonedWizardWindow()
      : WizardWindow([](AppSettings& s) {
          s.virtual_scenario_file = kScenario;
          s.virtual_zones_file = kZones;
        }) {}
};

// The zones of long_part_zones.json: name -> base index and datum holes.
struct ZoneSpec {
  int base_index;
  QString holes;
};
const std::map<QString, ZoneSpec>& Zones() {
  static const std::map<QString, ZoneSpec> z = {
      {"A", {2, "A1, A2, A3, A4"}}, {"B", {3, "B1, B2, B3, B4"}}, {"C", {4, "C1, C2, C3, C4"}}};
  return z;
}

QString Cell(QTableWidget* t, int row, int col) {
  const QTableWidgetItem* item = t->item(row, col);
  return item ? item->text() : QString();
}

}  // namespace

TEST_CASE_METHOD(ZonedWizardWindow,
                 "the wizard measures every zone of the long part in step 4 and writes every "
                 "zone's base") {
  QApplication::setActiveWindow(&window);
  REQUIRE(wizard.controller().setAutoConfirm(true));
  std::vector<robot_export::WritePreview> confirmed;
  wizard.setWriteHandler([&](const robot_export::WritePreview& p) {
    confirmed.push_back(p);
    return true;
  });
  REQUIRE(StartSession(window, wizard));
  const QString path = wizard.controller().sessionPath();
  REQUIRE(Calibrate(wizard));

  // Step 4 by its Measure button: every zone, one run each.
  window.goToStep(WizardStep::kBase);
  BaseDetectionPage* base = wizard.baseDetectionPage();
  QTableWidget* zones = base->zoneTable();
  CHECK_FALSE(zones->isVisibleTo(base));  // no zone overview before a zoned run
  int holes_reported = 0;
  QObject::connect(&wizard.controller(), &WorkflowController::datumHoleMeasured,
                   [&](const QString& text) { holes_reported += text.contains("laser") ? 1 : 0; });
  REQUIRE(ClickAndWait(*base, 300000));
  // One outcome per zone arrives, in the zones' order: the last is zone C's.
  REQUIRE(WaitUntil([&] { return base->outcome() && base->outcome()->zone == "C"; }, 30000));
  CHECK(holes_reported == 12);

  // The zone overview: one row per zone, every one measured, with its verdict and prediction.
  CHECK(zones->isVisibleTo(base));
  REQUIRE(zones->rowCount() == 3);
  std::set<int> runs;
  for (int row = 0; row < 3; ++row) {
    const QString name = Cell(zones, row, 0);
    INFO("zone row " << row << ": " << name.toStdString());
    REQUIRE(Zones().count(name) == 1);
    const ZoneSpec& spec = Zones().at(name);
    CHECK(Cell(zones, row, 1) == QStringLiteral("BASE_DATA[%1]").arg(spec.base_index));
    CHECK(Cell(zones, row, 2) == spec.holes);
    CHECK((Cell(zones, row, 3) == "GREEN" || Cell(zones, row, 3) == "AMBER" ||
           Cell(zones, row, 3) == "RED"));
    CHECK(Cell(zones, row, 4).startsWith("run "));
    runs.insert(Cell(zones, row, 4).section(' ', 1, 1).toInt());
    CHECK(Cell(zones, row, 5).contains(" mm rms, 95 % within "));
    CHECK(Cell(zones, row, 5).endsWith(" mm"));
    CHECK(zones->item(row, 5)->toolTip().contains("at its 9 program holes"));
  }
  CHECK(runs.size() == 3);  // three different runs

  // Each zone's frame: shown by clicking its row (the first by mouse), with its holes and base.
  const QRect first = zones->visualItemRect(zones->item(0, 0));
  QTest::mouseClick(zones->viewport(), Qt::LeftButton, {}, first.center());
  REQUIRE(base->outcome().has_value());
  CHECK(base->outcome()->zone == Cell(zones, 0, 0));
  for (const auto& [name, spec] : Zones()) {
    INFO("zone " << name.toStdString());
    REQUIRE(base->showZone(name));
    REQUIRE(base->outcome().has_value());
    CHECK(base->outcome()->zone == name);
    CHECK(base->outcome()->base_index == spec.base_index);
    CHECK(base->outcome()->result.frames.count(BaseMethod::kLeastSquares) == 1);
    CHECK(base->methodText(BaseMethod::kLeastSquares).contains("Correction C"));
    QStringList ids;
    for (const Hole& h : base->outcome()->nominal_holes) ids << QString::fromStdString(h.id);
    CHECK(ids.join(", ") == spec.holes);
    // The run's virtual-cell truth: the zone's frame within 0.1 mm at its datum holes.
    const auto report = nlohmann::json::parse(base->outcome()->truth_report_json.toStdString());
    CHECK(report.at("frames").at("lsq").at("max_error_mm").get<double>() < 0.1);
    // The zone shown is the selected row; the others stay in the overview.
    REQUIRE(zones->rowCount() == 3);
    const auto selected = zones->selectionModel()->selectedRows();
    REQUIRE(selected.size() == 1);
    CHECK(Cell(zones, selected.front().row(), 0) == name);
  }
  CHECK_FALSE(base->showZone("no such zone"));
  test::Pump(300);  // the 3D view's first frame
  Dump(window.grab().toImage(), "zones_base_page");
  // Nothing of the base page with its zone overview is clipped on the smallest screen supported.
  window.resize(1280, 800);
  test::Pump(300);
  CHECK(ClippedWidgets(base).join("\n").toStdString() == "");
  Dump(window.grab().toImage(), "zones_base_page_1280x800");
  window.resize(1600, 950);

  // The session file: one stored base run per zone, with its zone tag and its own holes.
  {
    auto reader = session::SessionReader::Open(path.toStdString());
    REQUIRE(reader.ok());
    auto restored = workflow::RestoreSession(**reader);
    REQUIRE(restored.ok());
    REQUIRE(restored->zone_runs.size() == 3);
    for (const workflow::RestoredZoneRun& z : restored->zone_runs) {
      INFO("stored zone " << z.name);
      const QString name = QString::fromStdString(z.name);
      REQUIRE(Zones().count(name) == 1);
      CHECK(z.base.frames.count(BaseMethod::kLeastSquares) == 1);
      QStringList ids;
      for (const auto& h : z.base.holes) ids << QString::fromStdString(h.id);
      CHECK(ids.join(", ") == Zones().at(name).holes);
    }
  }

  // The review of the session: the newest result of every zone, each with its base.
  {
    SessionDetailView review;
    QString error;
    REQUIRE(review.openSession(path, &error));
    REQUIRE(review.selectStep(session::Step::kBaseDetection));
    const QString text = review.resultsBrowser()->toPlainText();
    INFO(text.left(600).toStdString());
    CHECK(text.contains("Compensation zones"));
    for (const auto& [name, spec] : Zones()) {
      INFO("zone " << name.toStdString());
      const QString row = QStringLiteral("%1\nBASE_DATA[%2]\nlsq\n").arg(name).arg(spec.base_index);
      CHECK(text.contains(row));
    }
  }

  // Step 5: "Write every zone": each zone's old -> new value confirmed, one sign-off, every base
  // written and read back.
  window.goToStep(WizardStep::kExport);
  ExportPage* ex = wizard.exportPage();
  QPushButton* write_all = ex->writeZonesButton();
  REQUIRE(write_all->isVisibleTo(ex));
  std::map<int, std::string> before;
  for (const auto& [name, spec] : Zones())
    before[spec.base_index] = VirtualBaseData(wizard.controller(), spec.base_index);
  std::optional<ZoneWriteReport> report;
  QObject::connect(&wizard.controller(), &WorkflowController::zoneWriteDone,
                   [&](const ZoneWriteReport& r) { report = r; });
  QTest::mouseClick(write_all, Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return report.has_value() && !ex->isBusy(); }, 60000));
  INFO(report->message.toStdString());
  REQUIRE(report->ok);
  CHECK(confirmed.size() == 3);  // every zone confirmed, before anything was written
  REQUIRE(report->zones.size() == 3);
  for (const workflow::ZoneWriteLine& z : report->zones) {
    const QString name = QString::fromStdString(z.zone);
    INFO("written zone " << z.zone);
    REQUIRE(Zones().count(name) == 1);
    CHECK(z.base_index == Zones().at(name).base_index);
    CHECK(z.written);
    // The virtual robot's BASE_DATA[n] holds what was read back, and it is the zone's new value.
    const std::string held = VirtualBaseData(wizard.controller(), z.base_index);
    CHECK(held != before[z.base_index]);
    auto parsed = devices::ParseKrlFrame(held);
    REQUIRE(parsed.ok());
    const auto got = parsed->ToArray(), sent = z.preview.replacement.ToArray(),
               back = z.read_back.ToArray();
    for (int i = 0; i < 6; ++i) {
      CHECK(std::abs(got[i] - sent[i]) < 1e-3);
      CHECK(std::abs(back[i] - sent[i]) < 1e-3);
    }
    CHECK(ex->outcomeText().contains(QStringLiteral("BASE_DATA[%1]").arg(z.base_index)));
  }
  CHECK(ex->outcomeText().contains("Every zone written and verified"));
  // One sign-off naming every zone, then one verified write per zone in the audit log.
  CHECK(CountAudit(path, "writing every zone's base: zone 'A' BASE_DATA[2]") == 1);
  CHECK(CountAudit(path, "zone 'C' BASE_DATA[4]") == 1);
  CHECK(CountAudit(path, "written and verified") == 3);
  test::Pump(100);
  Dump(window.grab().toImage(), "zones_export_page");
  window.resize(1280, 800);
  test::Pump(300);
  // (The frame's details and the outcome scroll on a small screen, as designed.)
  LayoutCheckOptions scrolling;
  scrolling.scroll_areas_fit_height = false;
  CHECK(ClippedWidgets(ex, scrolling).join("\n").toStdString() == "");
  window.resize(1600, 950);

  // A partial write: the controller refuses zone B's BASE_DATA[3]. Zone A is written again, the
  // page says that B failed and A was written before it, C is not written.
  REQUIRE(InVirtualCell(wizard.controller(), [](devices::VirtualCellHost& host) {
    host.simulators().kuka().SetReadOnly("BASE_DATA[3]");
  }));
  std::map<int, std::string> held_before;
  for (const auto& [name, spec] : Zones())
    held_before[spec.base_index] = VirtualBaseData(wizard.controller(), spec.base_index);
  report.reset();
  QTest::mouseClick(write_all, Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return report.has_value() && !ex->isBusy(); }, 60000));
  {
    INFO(report->message.toStdString());
    CHECK_FALSE(report->ok);
    CHECK_FALSE(report->cancelled);
    CHECK(report->message.contains("zone 'B' (BASE_DATA[3])"));
    CHECK(report->message.contains("the bases of zone 'A' were written before"));
    REQUIRE(report->zones.size() == 3);
    CHECK(report->zones[0].written);
    CHECK_FALSE(report->zones[1].written);
    CHECK_FALSE(report->zones[2].written);
    CHECK(VirtualBaseData(wizard.controller(), 3) == held_before[3]);
    CHECK(VirtualBaseData(wizard.controller(), 4) == held_before[4]);
    CHECK(ex->outcomeText().contains("Not every zone was written"));
    CHECK(ex->outcomeText().contains("not written"));
    REQUIRE(ex->acceptance().has_value());
    CHECK(ex->acceptance()->verdict == Verdict::kRed);
  }
  REQUIRE(InVirtualCell(wizard.controller(), [](devices::VirtualCellHost& host) {
    host.simulators().kuka().SetReadOnly("BASE_DATA[3]", false);
  }));

  // Cancelled in the confirmation of the second zone: no zone's base is written.
  std::map<int, std::string> now;
  for (const auto& [name, spec] : Zones())
    now[spec.base_index] = VirtualBaseData(wizard.controller(), spec.base_index);
  confirmed.clear();
  wizard.setWriteHandler([&](const robot_export::WritePreview& p) {
    confirmed.push_back(p);
    return confirmed.size() < 2;
  });
  report.reset();
  QTest::mouseClick(write_all, Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return report.has_value() && !ex->isBusy(); }, 60000));
  CHECK_FALSE(report->ok);
  CHECK(report->cancelled);
  CHECK(confirmed.size() == 2);
  CHECK(report->message.contains("cancelled"));
  for (const auto& [index, value] : now)
    CHECK(VirtualBaseData(wizard.controller(), index) == value);
  CHECK(ex->outcomeText().contains("Not every zone was written"));
}

// The long part's zones with a 0.01 mm plausibility limit: every zone's correction exceeds it.
struct StrictZonedWizardWindow : WizardWindow {
  StrictZonedWizardWindow()
      : WizardWindow([](AppSettings& s) {
          s.virtual_scenario_file = kScenario;
          s.virtual_zones_file = kZones;
          s.limits.plausible_translation_mm = 0.01;
        }) {}
};

TEST_CASE_METHOD(StrictZonedWizardWindow,
                 "a zone write beyond the plausibility limits is refused until an engineer "
                 "overrides it, then every zone is written") {
  QApplication::setActiveWindow(&window);
  REQUIRE(wizard.controller().setAutoConfirm(true));
  int confirmations = 0;
  wizard.setWriteHandler([&](const robot_export::WritePreview&) {
    ++confirmations;
    return true;
  });
  REQUIRE(StartSession(window, wizard));
  const QString path = wizard.controller().sessionPath();
  REQUIRE(Calibrate(wizard));
  window.goToStep(WizardStep::kBase);
  BaseDetectionPage* base = wizard.baseDetectionPage();
  REQUIRE(ClickAndWait(*base, 300000));
  REQUIRE(WaitUntil([&] { return base->outcome() && base->outcome()->zone == "C"; }, 30000));

  window.goToStep(WizardStep::kExport);
  ExportPage* ex = wizard.exportPage();
  std::map<int, std::string> before;
  for (const auto& [name, spec] : Zones())
    before[spec.base_index] = VirtualBaseData(wizard.controller(), spec.base_index);
  std::optional<ZoneWriteReport> report;
  QObject::connect(&wizard.controller(), &WorkflowController::zoneWriteDone,
                   [&](const ZoneWriteReport& r) { report = r; });
  QTest::mouseClick(ex->writeZonesButton(), Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return report.has_value() && !ex->isBusy(); }, 60000));
  INFO(report->message.toStdString());
  REQUIRE_FALSE(report->ok);
  CHECK(report->gate_refused);
  CHECK(confirmations == 0);  // refused before anything was asked or written
  REQUIRE(ex->acceptance().has_value());
  CHECK(ex->acceptance()->verdict == Verdict::kRed);
  REQUIRE(ex->overrideButton()->isVisible());

  // An operator may not override the gate: nothing is written.
  QString refusal;
  wizard.setOverrideHandler(
      SignInOnce(kOperator, kOperatorPassword, QStringLiteral("looks fine"), &refusal));
  QTest::mouseClick(ex->overrideButton(), Qt::LeftButton);
  CHECK(refusal.contains("only an engineer or an administrator may override the plausibility"));
  CHECK_FALSE(ex->gateOverride().has_value());
  for (const auto& [index, value] : before)
    CHECK(VirtualBaseData(wizard.controller(), index) == value);

  // The engineer's override writes every zone at once (each confirmed, one sign-off).
  report.reset();
  wizard.setOverrideHandler(SignInAsEngineer(QStringLiteral("long part bent on purpose")));
  QTest::mouseClick(ex->overrideButton(), Qt::LeftButton);
  REQUIRE(ex->gateOverride().has_value());
  REQUIRE(WaitUntil([&] { return report.has_value() && !ex->isBusy(); }, 60000));
  INFO(report->message.toStdString());
  REQUIRE(report->ok);
  CHECK(confirmations == 3);
  for (const workflow::ZoneWriteLine& z : report->zones) {
    INFO("zone " << z.zone);
    CHECK(z.written);
    CHECK(z.preview.gate_overridden);
    CHECK(VirtualBaseData(wizard.controller(), z.base_index) != before[z.base_index]);
  }
  // The refusal, the engineer's acceptance and the gate's override of each zone's write, by the
  // verified engineer.
  CHECK(CountAudit(path, "robot write of every zone refused by the plausibility gate") == 1);
  CHECK(CountAudit(path, "engineer override: red verdict of the export accepted (long part") == 1);
  {
    auto r = session::SessionReader::Open(path.toStdString());
    REQUIRE(r);
    auto log = (*r)->AuditLog();
    REQUIRE(log);
    int gate = 0;
    for (const auto& a : *log)
      if (a.what.find("plausibility override for write BASE_DATA[") != std::string::npos) {
        ++gate;
        CHECK(a.who == "E. Engineer (engineer)");
      }
    CHECK(gate == 3);
  }
  CHECK(CountAudit(path, "writing every zone's base") == 1);
  CHECK(CountAudit(path, "written and verified") == 3);
}

TEST_CASE("a zones file the virtual cell cannot use stops the session start and says why") {
  App();
  QTemporaryDir files;
  REQUIRE(files.isValid());
  const QString not_json = files.filePath("zones.json");
  {
    QFile f(not_json);
    REQUIRE(f.open(QIODevice::WriteOnly));
    f.write("{\"zones\": [ {\"name\": ");
  }
  struct Case {
    QString zones, scenario;
    std::vector<std::string> expect;  // what the start page's message names
  };
  const std::vector<Case> cases = {
      {files.filePath("none.json"), kScenario, {"cannot read the zones file", "none.json"}},
      {not_json, kScenario, {"zones.json is not JSON"}},
      // The long part's zones on the default virtual cell (datum holes P1-P4).
      {kZones, QString(), {"long_part_zones.json", "zones[0].datum_holes[0]", "'A1'"}},
  };
  for (const Case& c : cases) {
    INFO("zones file " << c.zones.toStdString());
    WizardWindow w([&](AppSettings& s) {
      s.virtual_scenario_file = c.scenario;
      s.virtual_zones_file = c.zones;
    });
    StartPage* start = w.window.startPage();
    REQUIRE(start != nullptr);
    REQUIRE(StartRefused(*start, QStringLiteral("Virtual cell"), 60000));
    const std::string message = start->message().toStdString();
    INFO(message);
    CHECK(message.find("The virtual cell's zones") != std::string::npos);
    CHECK(message.find("Settings > Files") != std::string::npos);
    for (const std::string& e : c.expect) CHECK(message.find(e) != std::string::npos);
    CHECK(w.wizard.controller().sessionPath().isEmpty());
  }
}

TEST_CASE("the virtual cell's zones file is a setting with its field in Settings > Files") {
  App();
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  AppSettings a;
  a.virtual_scenario_file = kScenario;
  a.virtual_zones_file = kZones;
  {
    QSettings store(dir.filePath("drillcal.ini"), QSettings::IniFormat);
    SaveSettings(a, store);
  }
  QSettings store(dir.filePath("drillcal.ini"), QSettings::IniFormat);
  const AppSettings b = LoadSettings(store);
  CHECK(b.virtual_zones_file == kZones);
  CHECK(b.virtual_scenario_file == kScenario);

  SettingsDialog d(b);
  REQUIRE(d.virtualZonesEdit() != nullptr);
  CHECK(d.virtualZonesEdit()->text() == kZones);
  CHECK(d.virtualScenarioEdit()->text() == kScenario);
  d.virtualZonesEdit()->setText(QStringLiteral("  /srv/zones.json "));
  CHECK(d.settings().virtual_zones_file == "/srv/zones.json");
  CHECK(d.settings().virtual_scenario_file == kScenario);
  d.restoreDefaults();
  CHECK(d.settings().virtual_zones_file.isEmpty());
  CHECK(d.settings().virtual_scenario_file.isEmpty());
}
