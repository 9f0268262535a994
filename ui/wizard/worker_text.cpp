#include "ui/wizard/worker_text.h"

#include "i18n/language.h"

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
    worker_text::kNothingToFinish,
    worker_text::kNoFrame,
    worker_text::kZoneReason,
};

}  // namespace

const std::vector<const char*>& WorkerTemplates() { return kTemplates; }

void AddWorkerTemplates() {
  static const bool added = [] {
    i18n::AddQtTemplates("WorkflowWorker", kTemplates);
    return true;
  }();
  (void)added;
}

QString WorkerText(const std::string& english) {
  AddWorkerTemplates();
  return i18n::CoreText(english);
}

}  // namespace drillcal::ui
