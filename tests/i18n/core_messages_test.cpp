// The German catalogue of the core's messages (translations/core_de.ts, docs/TRANSLATION.md):
// it loads with no refused translation, and real messages of the core come out in German with
// their values kept and no English sentence left over.
#include "core/auth/user_store.h"
#include "core/basedetect/acceptance.h"
#include "core/export/frame_writer.h"
#include "core/export/plausibility_gate.h"
#include "core/uncertainty/control_chart.h"
#include "core/uncertainty/hole_budget.h"
#include "core/workflow/step_acceptance.h"

#include "i18n/core_catalogue.h"
#include "i18n/language.h"
#include <QFile>
#include <QRegularExpression>
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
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
