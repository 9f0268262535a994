// The catalogue that translates the core's English messages (i18n/core_catalogue.h), and the
// translation files themselves: every message of every .ts finished, every German core template
// taking the values of its English one.
#include "i18n/core_catalogue.h"

#include "i18n/language.h"
#include <QFile>
#include <QXmlStreamReader>
#include <catch2/catch.hpp>

#include <string>

using drillcal::i18n::CheckSameArguments;
using drillcal::i18n::CoreCatalogue;
using drillcal::i18n::ParseConversions;

namespace {

CoreCatalogue Sample() {
  CoreCatalogue c;
  REQUIRE(c.Add("datum hole %s: capture %d of %d", "Bezugsbohrung %s: Aufnahme %d von %d"));
  REQUIRE(c.Add("the fit rms %.3f mm is above the red limit %.3f mm",
                "der RMS-Wert %.3f mm der Anpassung liegt über der roten Grenze %.3f mm"));
  REQUIRE(c.Add("check the lens", "Objektiv prüfen"));
  REQUIRE(c.Add("step %d refused: %s", "Schritt %d abgelehnt: %s"));
  REQUIRE(c.Add("datum hole %s was not found", "Bezugsbohrung %s wurde nicht gefunden"));
  REQUIRE(c.Add("%s of %s", "%2$s zu %1$s"));
  REQUIRE(c.Add("red", "rot"));
  return c;
}

}  // namespace

TEST_CASE("i18n/catalogue translates a formatted message with its values kept") {
  const CoreCatalogue c = Sample();
  CHECK(c.Translate(std::string("datum hole B4: capture 2 of 3")).toStdString() ==
        "Bezugsbohrung B4: Aufnahme 2 von 3");
  CHECK(c.Translate(std::string("the fit rms 0.123 mm is above the red limit 0.100 mm"))
            .toStdString() ==
        "der RMS-Wert 0.123 mm der Anpassung liegt über der roten Grenze 0.100 mm");
  // Negative numbers, exponents and nan are numbers too.
  CHECK(c.Translate(std::string("the fit rms -1.5e-03 mm is above the red limit nan mm"))
            .toStdString() ==
        "der RMS-Wert -1.5e-03 mm der Anpassung liegt über der roten Grenze nan mm");
}

TEST_CASE("i18n/catalogue translates joined messages piece by piece and a reason inside one") {
  const CoreCatalogue c = Sample();
  CHECK(c.Translate(std::string("datum hole B4: capture 2 of 3; check the lens")).toStdString() ==
        "Bezugsbohrung B4: Aufnahme 2 von 3; Objektiv prüfen");
  // The %s of "step %d refused: %s" is itself a message.
  CHECK(c.Translate(std::string("step 4 refused: datum hole P2 was not found")).toStdString() ==
        "Schritt 4 abgelehnt: Bezugsbohrung P2 wurde nicht gefunden");
  // Text no template covers stays as it is.
  CHECK(c.Translate(std::string("something new; check the lens")).toStdString() ==
        "something new; Objektiv prüfen");
}

TEST_CASE("i18n/catalogue keeps a value in the middle of a template inside its own message") {
  // "datum hole %s was lost..." must not take "B4: centre ...; datum hole B5" as its %s: a value
  // never runs across the "; " that joins two messages (seen in bench_i18n's joined sample).
  CoreCatalogue c;
  REQUIRE(c.Add("datum hole %s: centre the camera on it (%.2f mm)",
                "Bezugsbohrung %s: Kamera darauf zentrieren (%.2f mm)"));
  REQUIRE(c.Add("datum hole %s was lost while centring the camera on it",
                "Bezugsbohrung %s ging beim Zentrieren der Kamera verloren"));
  CHECK(c.Translate(std::string("datum hole B4: centre the camera on it (0.42 mm); datum hole B5 "
                                "was lost while centring the camera on it"))
            .toStdString() ==
        "Bezugsbohrung B4: Kamera darauf zentrieren (0.42 mm); Bezugsbohrung B5 ging beim "
        "Zentrieren der Kamera verloren");
}

TEST_CASE("i18n/catalogue leaves words inside longer words and short templates alone") {
  const CoreCatalogue c = Sample();
  // "red" is a one-word template: only a whole message is translated.
  CHECK(c.Translate(std::string("red")).toStdString() == "rot");
  CHECK(c.Translate(std::string("the hole is red")).toStdString() == "the hole is red");
  // "check the lens" inside "recheck the lenses" is not the template.
  CHECK(c.Translate(std::string("recheck the lenses")).toStdString() == "recheck the lenses");
}

TEST_CASE("i18n/catalogue reorders numbered conversions") {
  const CoreCatalogue c = Sample();
  CHECK(c.Translate(std::string("2 of 3")).toStdString() == "2 of 3");  // leading %s: one word
  CoreCatalogue d;
  REQUIRE(d.Add("moved %.1f mm along %s", "entlang %2$s um %1$.1f mm verschoben"));
  CHECK(d.Translate(std::string("moved 3.5 mm along X")).toStdString() ==
        "entlang X um 3.5 mm verschoben");
}

TEST_CASE("i18n/catalogue refuses a translation whose values do not match") {
  CoreCatalogue c;
  auto fewer = c.Add("capture %d of %d", "Aufnahme %d");
  REQUIRE_FALSE(fewer);
  CHECK(fewer.error().message.find("does not take the 2 value(s)") != std::string::npos);
  CHECK_FALSE(c.Add("capture %d of %d", "Aufnahme %s von %d"));    // a number became a text
  CHECK_FALSE(c.Add("capture %d", "Aufnahme %q"));                 // not a conversion
  CHECK_FALSE(c.Add("capture %d of %d", "Aufnahme %2$d von %d"));  // mixed kinds
  CHECK(c.Add("capture %d of %d", "Aufnahme %1$d von %2$d"));
  CHECK(c.size() == 1);
  CHECK(CheckSameArguments("%.3f mm", "%.2f mm"));  // the precision may differ
  auto parsed = ParseConversions("%zu holes, %+6.2f%% and %-8s");
  REQUIRE(parsed);
  REQUIRE(parsed->size() == 3);
  CHECK((*parsed)[0].kind == 'u');
  CHECK((*parsed)[1].kind == 'f');
  CHECK((*parsed)[2].kind == 's');
}

TEST_CASE("i18n/catalogue reads a ts file and skips unfinished messages") {
  const QByteArray ts =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?><!DOCTYPE TS><TS version=\"2.1\">"
      "<context><name>x</name>"
      "<message><source>check the lens</source><translation>Objektiv prüfen</translation>"
      "</message>"
      "<message><source>check the laser</source>"
      "<translation type=\"unfinished\">Laser</translation></message>"
      "</context></TS>";
  auto c = CoreCatalogue::FromTs(ts);
  REQUIRE(c);
  CHECK(c->size() == 1);
  CHECK(c->Translate(std::string("check the laser")).toStdString() == "check the laser");
  auto bad = CoreCatalogue::FromTs("<TS><context><message><source>a</source>");
  REQUIRE_FALSE(bad);
  CHECK(bad.error().message.find("line") != std::string::npos);
  auto mismatch = CoreCatalogue::FromTs(
      "<TS><context><message><source>capture %d of %d</source>"
      "<translation>Aufnahme %d</translation></message></context></TS>");
  REQUIRE_FALSE(mismatch);
  CHECK(mismatch.error().message.find("1 translation(s) refused") != std::string::npos);
}

TEST_CASE("i18n/catalogue pseudo language marks what a template covers") {
  const CoreCatalogue p = CoreCatalogue::Pseudo(Sample());
  const QString t = p.Translate(std::string("datum hole B4: capture 2 of 3; a new sentence"));
  CHECK(t.toStdString() ==
        "\u27E6datum hole \u27E7B4\u27E6: capture \u27E72\u27E6 of \u27E73; a new sentence");
  // A value no template covers stands outside the markers.
  CHECK(drillcal::i18n::UncoveredWords(p.Translate(std::string("step 4 refused: the lens fell")))
            .contains("lens"));
  CHECK(drillcal::i18n::UncoveredWords(t) == QStringList{"new", "sentence"});
  CHECK(drillcal::i18n::UncoveredWords(QString::fromUtf8("\u27E6ok\u27E7 12.5 mm B4 KUKA"))
            .isEmpty());
}

namespace {

struct TsCount {
  int finished = 0;
  QStringList unfinished;
};

TsCount CountTs(const QString& path) {
  QFile f(path);
  REQUIRE(f.open(QIODevice::ReadOnly));
  QXmlStreamReader xml(&f);
  TsCount out;
  QString context, source;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) continue;
    if (xml.name() == QLatin1String("name")) context = xml.readElementText();
    if (xml.name() == QLatin1String("source")) source = xml.readElementText();
    if (xml.name() == QLatin1String("translation")) {
      const auto type = xml.attributes().value(QLatin1String("type")).toString();
      const QString text = xml.readElementText();
      if (type == QLatin1String("vanished") || type == QLatin1String("obsolete")) continue;
      if (type.isEmpty() && !text.trimmed().isEmpty())
        ++out.finished;
      else
        out.unfinished << context + QStringLiteral(": ") + source;
    }
  }
  REQUIRE_FALSE(xml.hasError());
  return out;
}

}  // namespace

TEST_CASE("i18n/every German text is translated and every core template matches its values") {
  for (const char* area :
       {"ui_main", "ui_wizard", "ui_review", "report", "core", "report_content"}) {
    const QString path =
        QStringLiteral(DRILLCAL_SOURCE_DIR "/translations/%1_de.ts").arg(QLatin1String(area));
    INFO(path.toStdString());
    const TsCount n = CountTs(path);
    INFO("not translated: " << n.unfinished.join(QStringLiteral(" | ")).left(2000).toStdString());
    CHECK(n.unfinished.isEmpty());
    CHECK(n.finished > 0);
  }
  QFile core(QStringLiteral(DRILLCAL_SOURCE_DIR "/translations/core_de.ts"));
  REQUIRE(core.open(QIODevice::ReadOnly));
  auto catalogue = CoreCatalogue::FromTs(core.readAll());
  INFO((catalogue ? std::string() : catalogue.error().message));
  REQUIRE(catalogue);
  CHECK(catalogue->size() > 100);
}

TEST_CASE("i18n/catalogue takes a message with a lone percent sign as plain text") {
  CoreCatalogue c;
  REQUIRE(c.Add("share %", "Anteil %"));
  REQUIRE(c.Add("95 % of the holes", "95 % der Bohrungen"));
  CHECK(c.Translate(std::string("share %")).toStdString() == "Anteil %");
  CHECK(c.Translate(std::string("in 95 % of the holes")).toStdString() == "in 95 % der Bohrungen");
}

TEST_CASE("i18n/uncovered words leave identifiers, numbers and paths out") {
  using drillcal::i18n::UncoveredWords;
  CHECK(UncoveredWords("drillcal_base1 base_detection 1.39e-05 -2.5E+3 /tmp/a.db x.drillcal")
            .isEmpty());
  CHECK(UncoveredWords("Name: drillcal_base1 is new") == QStringList{"Name", "is", "new"});
}
