// The German catalogue of the core's messages (translations/core_de.ts, docs/TRANSLATION.md):
// it loads with no refused translation, and real messages of the core come out in German with
// their values kept and no English sentence left over.
#include "core/auth/user_store.h"
#include "core/basedetect/acceptance.h"
#include "core/basedetect/base_detection.h"
#include "core/export/frame_writer.h"
#include "core/export/plausibility_gate.h"
#include "core/session/session_reader.h"
#include "core/sim/virtual_cell.h"
#include "core/uncertainty/control_chart.h"
#include "core/uncertainty/hole_budget.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/cell_config_file.h"
#include "core/workflow/step_acceptance.h"
#include "devices/camera/insight_codec.h"
#include "devices/laser/keyence_codec.h"
#include "devices/robot/krl_value.h"
#include "devices/robot/kvp_codec.h"

#include "i18n/core_catalogue.h"
#include "i18n/language.h"
#include <QFile>
#include <QRegularExpression>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

using drillcal::Acceptance;
using drillcal::Verdict;
using drillcal::i18n::CoreCatalogue;

namespace {

QByteArray ReadTs() {
  QFile f(QStringLiteral(DRILLCAL_SOURCE_DIR "/translations/core_de.ts"));
  REQUIRE(f.open(QIODevice::ReadOnly));
  return f.readAll();
}

const CoreCatalogue& German() {
  static const CoreCatalogue catalogue = [] {
    auto c = CoreCatalogue::FromTs(ReadTs());
    if (!c) FAIL("translations/core_de.ts: " << c.error().message);
    return *c;
  }();
  return catalogue;
}

// English words of a message that no template covered: the words outside the pseudo catalogue's
// markers (numbers, units, ids and names in capitals do not count; i18n::UncoveredWords).
QStringList Uncovered(const std::string& english) {
  return drillcal::i18n::UncoveredWords(CoreCatalogue::Pseudo(German()).Translate(english));
}

// `english` in German: every word covered by a template, the text changed, and each of
// `values` (numbers, ids, names) still in it.
QString CheckGerman(const std::string& english, const std::vector<QString>& values) {
  INFO("English: " << english);
  const QString german = German().Translate(english);
  INFO("German: " << german.toStdString());
  // The values are data (a user's name stands outside the markers like a number).
  QStringList uncovered = Uncovered(english);
  for (const QString& v : values) uncovered.removeAll(v);
  CHECK(uncovered.join(QLatin1Char(' ')).toStdString() == "");
  CHECK(german != QString::fromStdString(english));
  for (const QString& v : values) CHECK(german.contains(v));
  return german;
}

}  // namespace

TEST_CASE("core_de.ts loads with every translation taking its template's values") {
  auto c = CoreCatalogue::FromTs(ReadTs());
  INFO((c ? std::string() : c.error().message));
  REQUIRE(c.ok());
  // Every message of the file is in the catalogue (none unfinished: the file is complete).
  const QString ts = QString::fromUtf8(ReadTs());
  CHECK(!ts.contains(QStringLiteral("type=\"unfinished\"")));
  CHECK(c->size() >= static_cast<std::size_t>(ts.count(QStringLiteral("<message>")) / 2));
}

TEST_CASE("a red base-detection verdict reads in German with its numbers") {
  drillcal::BaseDetectionSummary s;
  s.method = drillcal::BaseMethod::kLeastSquares;
  for (const char* id : {"B1", "B2", "B3", "B4"}) {
    drillcal::HoleResidual r;
    r.id = id;
    r.norm_mm = 0.5;
    s.residuals.push_back(r);
  }
  s.rms_mm = 0.5;
  s.max_mm = 0.6;
  s.distances.push_back({"B1", "B2", 100.0, 100.4, 0.4});
  s.part_shift = drillcal::PointShift{300.0, "datum hole B3"};
  const Acceptance acc = drillcal::AcceptBaseDetection(s);
  REQUIRE(acc.verdict == Verdict::kRed);
  REQUIRE(acc.reasons.size() >= 3);
  const QString first = CheckGerman(acc.reasons.front(), {QStringLiteral("0.500")});
  CHECK(first.contains(QStringLiteral("Ausgleichs-Residuum")));
  bool distance = false, shift = false;
  for (const std::string& r : acc.reasons) {
    const QString german = CheckGerman(r, {});
    if (german.startsWith(QStringLiteral("Abstand B1-B2"))) distance = true;
    if (german.contains(QStringLiteral("an Bezugsbohrung B3"))) shift = true;
  }
  CHECK(distance);
  CHECK(shift);
}

TEST_CASE("step acceptance and the plausibility gate read in German") {
  drillcal::LaserCalibrationSummary laser;
  laser.rms_mm = 0.2;
  laser.beam_angle_deg = 30;
  laser.residuals_mm = {0.1, -0.2};
  const Acceptance a = drillcal::workflow::AcceptLaser(laser);
  REQUIRE(a.verdict == Verdict::kRed);
  for (const std::string& r : a.reasons) CheckGerman(r, {});

  drillcal::robot_export::PlausibilityLimits limits;
  limits.points = {{"datum hole H1", Eigen::Vector3d(1000, 0, 0)}};
  drillcal::Rigid3 c = drillcal::Rigid3::Identity();
  c.translation() = Eigen::Vector3d(80, 0, 0);
  const auto gate = drillcal::robot_export::CheckPlausibility(c, limits);
  REQUIRE(!gate.within);
  const Acceptance verdict = drillcal::robot_export::ExportVerdict(
      Acceptance{}, gate, drillcal::robot_export::Override{"Eva Ingenieur", "fixture moved"});
  REQUIRE(verdict.reasons.size() == 2);
  const QString refused = CheckGerman(verdict.reasons[0], {QStringLiteral("80.000")});
  CHECK(
      refused.startsWith(QStringLiteral("Plausibilitätsprüfung: die Korrekturverschiebung an "
                                        "Bezugsbohrung H1 von 80.000 mm")));
  const QString overridden = German().Translate(verdict.reasons[1]);
  CHECK(overridden.toStdString() ==
        "die Plausibilitätsprüfung wurde von Ingenieur Eva Ingenieur übersteuert: fixture moved");
}

TEST_CASE("the control chart rules read in German") {
  drillcal::ControlLimits l;
  l.baseline_count = 5;
  l.centre = 1.0;
  l.sigma = 0.01;
  const std::vector<double> values = {1.0, 1.0, 1.05};
  const auto flags = drillcal::WesternElectricFlags(values, 2, l);
  REQUIRE(!flags.empty());
  const QString german = CheckGerman(flags.front().reason, {QStringLiteral("1.05")});
  CHECK(german.contains(QStringLiteral("Eingriffsgrenze")));
}

TEST_CASE("the uncertainty budget's inputs read in German") {
  namespace in = drillcal::budget_input;
  for (const char* name :
       {in::kDetector, in::kLaserReading, in::kRobotPosition, in::kRobotOrientation,
        in::kPixelScale, in::kSpindle, in::kCameraRotation, in::kBeamAngle, in::kLaserZero,
        in::kRobotAbsOrientation, in::kRobotAbsGradient, in::kDatumTolerance}) {
    CheckGerman(name, {});
  }
}

TEST_CASE("sign-in refusals read in German") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("drillcal_i18n_users_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  drillcal::auth::UserStore store((dir / "users.json").string());
  REQUIRE(store.AddFirstAdministrator("Ada", "admin-pass-1").ok());
  REQUIRE(
      store.AddUser({"Ada", "admin-pass-1"}, "Otto", drillcal::auth::Role::kOperator, "otto-pass-1")
          .ok());
  const auto low = store.SignIn("Otto", "otto-pass-1", drillcal::auth::Action::kAcceptResult);
  REQUIRE(low.status == drillcal::auth::SignInStatus::kRoleTooLow);
  CHECK(German().Translate(low.message).toStdString() ==
        "Otto ist Bediener: nur ein Ingenieur oder ein Administrator darf ein nicht grünes "
        "Ergebnis annehmen.");
  const auto wrong = store.SignIn("Otto", "not-the-password", drillcal::auth::Action::kResolve);
  REQUIRE(wrong.status == drillcal::auth::SignInStatus::kWrongPassword);
  CheckGerman(wrong.message, {QStringLiteral("Otto")});
  std::filesystem::remove_all(dir);
}

TEST_CASE("malformed robot, laser and camera answers read in German") {
  using namespace drillcal::devices;
  // A KUKAVARPROXY reply whose tail is none of the three the protocol knows.
  KvpReply reply;
  reply.id = 7;
  reply.function = 0;
  reply.value = "{X 1.5}";
  std::string bytes = EncodeKvpReply(reply);
  bytes[bytes.size() - 3] = 0x07;
  const auto tail = DecodeKvpReply(bytes, 7, KvpFunction::kRead);
  REQUIRE(tail.complete());
  REQUIRE(!tail.result->ok());
  const QString german = CheckGerman(tail.result->error().message, {});
  INFO(german.toStdString());
  CHECK(german.startsWith(
      QStringLiteral("fehlerhafte KUKAVARPROXY-Antwort (Antwortschluss 07 01 00 statt")));
  // The answer to another request id.
  const auto id = DecodeKvpReply(bytes, 8, KvpFunction::kRead);
  REQUIRE(id.complete());
  CHECK(CheckGerman(id.result->error().message, {})
            .contains(QStringLiteral("Nachrichtennummer 7 statt 8")));

  // A KRL value the controller cut off, and a frame of the wrong type.
  const auto cut = ParseKrlFrame("{X 1.5, Y 2");
  REQUIRE(!cut.ok());
  CheckGerman(cut.error().message, {});
  const auto axis = ParseKrlFrame("{E6AXIS: A1 0, A2 -90, A3 90, A4 0, A5 0, A6 0}");
  REQUIRE(!axis.ok());
  CHECK(CheckGerman(axis.error().message, {}).contains(QStringLiteral("einen E6AXIS-Wert")));
  const auto differs = CompareWrittenValue("{X 1.0, Y 2.0}", "{X 1.0, Y 2.5}");
  REQUIRE(!differs.ok());
  CHECK(CheckGerman(differs.error().message, {})
            .contains(QStringLiteral("in der Komponente Y vom geschriebenen ab")));

  // A truncated DL-EN1 value and an error answer of the unit.
  const auto en1 = ParseEn1Value("+12345", En1Format{});
  REQUIRE(!en1.ok());
  CHECK(CheckGerman(en1.error().message, {})
            .contains(QStringLiteral("kein DL-EN1-Wert (Vorzeichen und 9 Ziffern; er hat 5")));
  const auto er = DecodeKeyenceLine("ER,M0,031\r\n", "M0");
  REQUIRE(er.complete());
  REQUIRE(!er.result->ok());
  CHECK(CheckGerman(er.result->error().message, {})
            .startsWith(QStringLiteral("das Gerät antwortete ER,M0,031: Betriebsartfehler (031)")));
  CheckGerman(KeyenceSpecialValueMessage(KeyenceValueKind::kOverRange, "+099999999"), {});

  // The camera's status answers.
  CheckGerman(InSightStatusMeaning(-2, "SE8"), {});
  CheckGerman(InSightStatusMeaning(-6, "RB"), {});
}

TEST_CASE("a bad cell configuration reads in German, line by line") {
  const drillcal::sim::VirtualCell cell(drillcal::sim::VirtualCellConfig::Default());
  const nlohmann::json good =
      drillcal::workflow::CellConfigToJson(drillcal::workflow::CellConfigForVirtualCell(cell));
  // The lines as the loader shows them (one message, a line per problem).
  const auto german = [](const nlohmann::json& j, std::size_t at_least,
                         const std::vector<QString>& values) {
    const auto r = drillcal::workflow::CheckCellConfigText(j.dump(2), "cell.json");
    REQUIRE(!r.ok());
    const auto lines = r.Lines();
    CHECK(lines.size() >= at_least);
    std::string all;
    for (const std::string& line : lines) all += (all.empty() ? "" : "\n") + line;
    const QString text = CheckGerman(all, values);
    INFO(text.toStdString());
    return text;
  };
  // Values out of range and two datum holes at one spot.
  nlohmann::json j = good;
  j["search_step_mm"] = 200;
  j["base_index"] = 40;
  j["datum_holes"][1]["p_mm"] = j["datum_holes"][0]["p_mm"];
  const QString ranges = german(j, 3, {QStringLiteral("P1"), QStringLiteral("P2")});
  CHECK(ranges.contains(
      QStringLiteral("search_step_mm: ist 200 mm, mehr als 100 mm: ein Spiralsuchschritt ist ein "
                     "Bruchteil des Kamerabilds")));
  CHECK(ranges.contains(QStringLiteral("base_index: muss 1..32 sein")));
  CHECK(
      ranges.contains(QStringLiteral("Bezugsbohrung 'P2' liegt 0.000 mm von Bezugsbohrung 'P1'")));
  // A wrong type, a missing pose component and a misspelt key.
  j = good;
  j["laser_samples"] = "ten";
  j["plate_calibration_pose"].erase("c");
  j["serach_rings"] = 3;
  j.erase("search_step_mm");
  const QString types = german(j, 4, {});
  CHECK(types.contains(
      QStringLiteral("laser_samples: muss eine ganze Zahl sein, ist aber ein Text")));
  CHECK(types.contains(QStringLiteral("fehlt: die Komponente c der Pose (deg)")));
  CHECK(types.contains(QStringLiteral(
      "search_step_mm: fehlt: der Schritt der Spiralsuche, mm; eine Zelldatei muss es angeben")));
  CHECK(types.contains(
      QStringLiteral("unbekannter Schlüssel 'serach_rings' (meinten Sie 'search_rings'?)")));
}

TEST_CASE("damaged session files read in German") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("drillcal_i18n_sessions_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& bytes) {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  };
  // Not a database at all.
  const auto text = drillcal::session::SessionReader::Open(write("notes.drillcal", "notes\n"));
  REQUIRE(!text.ok());
  CHECK(CheckGerman(text.error().message, {})
            .contains(QStringLiteral("ist keine drillcal-Sitzung (keine SQLite-Datenbankdatei)")));
  // An SQLite header cut off after 200 bytes.
  std::string header(200, '\0');
  header.replace(0, 16, std::string("SQLite format 3\0", 16));
  header[16] = 0x10;  // page size 4096
  header[31] = 2;     // two pages
  const auto cut = drillcal::session::SessionReader::Open(write("cut.drillcal", header));
  REQUIRE(!cut.ok());
  CHECK(CheckGerman(cut.error().message, {})
            .contains(QStringLiteral("ist abgeschnitten oder beschädigt: 200 Bytes, aber ihr Kopf "
                                     "beschreibt 2 Seiten zu 4096 Bytes")));
  // A missing file.
  const auto missing = drillcal::session::SessionReader::Open((dir / "missing.drillcal").string());
  REQUIRE(!missing.ok());
  CheckGerman(missing.error().message, {});
  std::filesystem::remove_all(dir);
}

TEST_CASE("base detection refusals read in German") {
  drillcal::HoleList nominal, measured;
  for (int k = 0; k < 4; ++k) {
    drillcal::Hole h;
    h.id = "P" + std::to_string(k + 1);
    h.p_mm = Eigen::Vector3d(100.0 * k, 50.0 * (k % 2), 0);
    nominal.push_back(h);
    if (k < 2) measured.push_back(h);
  }
  drillcal::BaseDetectionOptions options;
  const auto unmeasured = drillcal::DetectBase(nominal, measured, options);
  REQUIRE(!unmeasured.ok());
  CHECK(CheckGerman(unmeasured.error().message, {}).toStdString() ==
        "Sollbohrung(en) P3, P4 wurden nicht gemessen");
  measured = nominal;
  measured[2].weight = -1;
  const auto weight = drillcal::DetectBase(nominal, measured, options);
  REQUIRE(!weight.ok());
  CHECK(CheckGerman(weight.error().message, {}).toStdString() ==
        "gemessene Bohrung 'P3' hat ein Gewicht, das keine positive Zahl ist");
  measured = nominal;
  options.method = drillcal::BaseMethod::kTwoHole;
  const auto normal = drillcal::DetectBase(nominal, measured, options);
  REQUIRE(!normal.ok());
  CheckGerman(normal.error().message, {});
}
