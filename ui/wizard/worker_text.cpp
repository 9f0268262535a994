#include "ui/wizard/worker_text.h"

#include "i18n/core_catalogue.h"
#include "i18n/language.h"

#include <mutex>

namespace drillcal::ui {
namespace {

const std::vector<const char*> kTemplates = {
    worker_text::kNoFurtherMotion,
    worker_text::kClosing,
    worker_text::kCancelledByOperator,
    worker_text::kNotConfirmed,
    worker_text::kMixedDevices,
    worker_text::kCheckDevices,
    worker_text::kScenario,
    worker_text::kZones,
    worker_text::kNoSession,
    worker_text::kNoHeadSession,
    worker_text::kWriteNeedsSession,
    worker_text::kNothingRecorded,
    worker_text::kSignOffNotRecorded,
    worker_text::kExportNotRecorded,
    worker_text::kNoFrame,
    worker_text::kZoneReason,
};

// The worker's templates with their translations in `language` (Qt's installed translators). A
// translation that does not take the template's values is left out: the English text is shown
// rather than a value in the wrong place.
i18n::CoreCatalogue CatalogueFor() {
  i18n::CoreCatalogue c;
  for (const char* t : kTemplates) {
    const QString source = QString::fromUtf8(t);
    const QString translation = QCoreApplication::translate("WorkflowWorker", t);
    if (translation != source) (void)c.Add(source, translation);
  }
  return c;
}

}  // namespace

const std::vector<const char*>& WorkerTemplates() { return kTemplates; }

QString WorkerText(const std::string& english) {
  // Built again when the language changes (the tests switch it in one process).
  static std::mutex mutex;
  static QString language = QStringLiteral("en");  // English: the templates are the text
  static i18n::CoreCatalogue catalogue;
  QString own;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (const QString now = i18n::CurrentLanguage(); now != language) {
      catalogue = CatalogueFor();
      language = now;
    }
    own = catalogue.Translate(english);
  }
  return i18n::CoreText(own);
}

}  // namespace drillcal::ui
