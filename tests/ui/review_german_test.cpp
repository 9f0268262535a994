// The review's result view and the settings' messages in German (docs/TRANSLATION.md): the texts
// come from translations/ui_review_de.ts and ui_main_de.ts, the numbers keep the decimal point,
// and English comes back when the language is switched back.
#include "core/basedetect/base_detection.h"
#include "core/codec/json_codec.h"
#include "tests/ui/ui_test_app.h"
#include "ui/app_settings.h"
#include "ui/review/result_html.h"
#include "ui/review/review_data.h"

#include "i18n/language.h"
#include <QCoreApplication>
#include <catch2/catch.hpp>

using namespace drillcal;

namespace {

session::ResultRecord AmberBaseResult() {
  BaseDetectionSummary s;
  s.actual_from_nominal = Rigid3::Identity();
  s.actual_from_nominal.translation() = Eigen::Vector3d(1.2345, -2.5, 0.75);
  s.fit_ids = {"P1", "P2", "P3"};
  s.rms_mm = 0.0123;
  s.max_mm = 0.0201;
  session::ResultRecord r;
  r.id = 7;
  r.step = session::Step::kBaseDetection;
  r.method = "lsq";
  r.verdict = Verdict::kAmber;
  r.summary = codec::ToJson(s);
  r.created_utc = "2026-12-24T10:00:00Z";
  r.created_by = "J. Doe";
  r.software_version = "1.0";
  return r;
}

// Switches back to English when the test ends, whatever it checked.
struct EnglishAfterwards {
  ~EnglishAfterwards() { (void)i18n::SetLanguage(QStringLiteral("en")); }
};

}  // namespace

TEST_CASE("the result view of a base detection reads in German and keeps the decimal point") {
  ui::test::App();
  EnglishAfterwards english;
  const session::ResultRecord r = AmberBaseResult();
  REQUIRE(ui::review::ResultHtml(r).contains(QStringLiteral("Compensation frame")));

  REQUIRE(i18n::SetLanguage(QStringLiteral("de")).ok());
  const QString de = ui::review::ResultHtml(r);
  INFO(de.toStdString());
  CHECK(de.contains(QStringLiteral("<b>Kompensationsrahmen</b>")));
  CHECK(de.contains(QStringLiteral("Ergebnis 7")));
  CHECK(de.contains(QStringLiteral("GELB")));
  CHECK(de.contains(QStringLiteral("über 3 Bohrung(en)")));
  CHECK(de.contains(QStringLiteral("<th>Bohrung</th>")));
  CHECK(de.contains(QStringLiteral("1.2345")));  // the decimal point, as the controllers write it
  CHECK(de.contains(QStringLiteral("RMS 0.0123 mm")));
  CHECK_FALSE(de.contains(QStringLiteral("Compensation frame")));
  CHECK_FALSE(de.contains(QStringLiteral("1,2345")));
  CHECK(ui::review::VerdictText(Verdict::kGreen) == QStringLiteral("grün"));
  CHECK(ui::review::VerdictText(Verdict::kRed) == QStringLiteral("rot"));

  REQUIRE(i18n::SetLanguage(QStringLiteral("en")).ok());
  CHECK(ui::review::ResultHtml(r).contains(QStringLiteral("<b>Compensation frame</b>")));
  CHECK(ui::review::VerdictText(Verdict::kAmber) == QStringLiteral("amber"));
}

TEST_CASE("the settings problems and the tolerance names are German") {
  ui::test::App();
  EnglishAfterwards english;
  REQUIRE(i18n::SetLanguage(QStringLiteral("de")).ok());
  ui::AppSettings s;
  s.cell_name.clear();
  CHECK(s.Validate() ==
        QStringLiteral("Der Zellenname ist leer; geben Sie der Zelle einen Namen."));
  s = ui::AppSettings{};
  s.limits.rms_green_mm = 0.5;  // above its red limit
  CHECK(s.Validate() ==
        QStringLiteral("Für Ausgleichs-RMS muss die Grenze für grün kleiner als die Grenze für rot "
                       "sein."));
  for (const ui::ToleranceField& f : ui::ToleranceFields()) {
    const QString de = QCoreApplication::translate("AppSettings", f.label);
    INFO(f.label);
    CHECK(de != QLatin1String(f.label));
  }
}
