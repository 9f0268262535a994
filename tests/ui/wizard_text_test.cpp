// The wizard's own messages in German (ui/wizard/worker_text.h, docs/TRANSLATION.md).
#include "core/common/format.h"
#include "tests/ui/ui_test_app.h"
#include "ui/wizard/worker_text.h"

#include "i18n/core_catalogue.h"
#include "i18n/language.h"
#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::ui;

namespace {
// The interface back in English when a test ends, whatever it checked.
struct EnglishAfter {
  ~EnglishAfter() { (void)i18n::SetLanguage(QStringLiteral("en")); }
};
}  // namespace

TEST_CASE("every worker template has a German translation taking its values") {
  test::App();
  EnglishAfter english;
  REQUIRE(static_cast<bool>(i18n::SetLanguage(QStringLiteral("de"))));
  REQUIRE(WorkerTemplates().size() >= 16);
  for (const char* t : WorkerTemplates()) {
    const QString source = QString::fromUtf8(t);
    const QString german = QCoreApplication::translate("WorkflowWorker", t);
    INFO(source.toStdString() << " -> " << german.toStdString());
    CHECK(german != source);
    CHECK(static_cast<bool>(i18n::CheckSameArguments(source, german)));
  }
}

TEST_CASE("a cancelled step's message reads German with its values kept") {
  test::App();
  EnglishAfter english;
  const std::string cancelled =
      std::string(worker_text::kCancelledByOperator) + " " + worker_text::kNoFurtherMotion;
  const std::string unconfirmed = Format(worker_text::kNotConfirmed, "Qx7 zz");
  const std::string zones = Format(worker_text::kZones, "Qx7 zz");

  REQUIRE(static_cast<bool>(i18n::SetLanguage(QStringLiteral("en"))));
  CHECK(WorkerText(cancelled).toStdString() == cancelled);
  CHECK(WorkerText(unconfirmed).toStdString() == unconfirmed);

  REQUIRE(static_cast<bool>(i18n::SetLanguage(QStringLiteral("de"))));
  CHECK(WorkerText(cancelled) ==
        QStringLiteral("Der Schritt wurde vom Bediener abgebrochen. Der Roboter hat keine "
                       "weitere Bewegung ausgeführt."));
  CHECK(
      WorkerText(unconfirmed) ==
      QStringLiteral("Der Schritt wurde abgebrochen: Der Bediener hat „Qx7 zz“ nicht bestätigt."));
  CHECK(WorkerText(zones).startsWith(QStringLiteral("Zonen der virtuellen Zelle: Qx7 zz. ")));
  // Text no template knows stays as it is.
  CHECK(WorkerText("Qx7 zz") == QStringLiteral("Qx7 zz"));

  // Back to English: the German catalogue goes with the language.
  REQUIRE(static_cast<bool>(i18n::SetLanguage(QStringLiteral("en"))));
  CHECK(WorkerText(cancelled).toStdString() == cancelled);
}
