#include "core/session/session_types.h"

#include "core/common/text.h"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace drillcal::session {

namespace {
// The one table of the steps: session/JSON name, title, the operator's step (laser calibration
// and zeroing are one step and one screen for the operator), that step's title and file slug.
const StepInfo kSteps[] = {
    {Step::kPositionCalibration, "position_calibration", DRILLCAL_TEXT("position calibration"), 1,
     DRILLCAL_TEXT("Position calibration"), "1_position"},
    {Step::kDirectionCalibration, "direction_calibration", DRILLCAL_TEXT("direction calibration"),
     2, DRILLCAL_TEXT("Direction calibration"), "2_direction"},
    {Step::kLaserCalibration, "laser_calibration", DRILLCAL_TEXT("laser calibration"), 3,
     DRILLCAL_TEXT("Laser calibration & zero"), "3_laser"},
    {Step::kLaserZeroing, "laser_zeroing", DRILLCAL_TEXT("laser zero"), 3,
     DRILLCAL_TEXT("Laser calibration & zero"), "3_laser"},
    {Step::kBaseDetection, "base_detection", DRILLCAL_TEXT("base detection"), 4,
     DRILLCAL_TEXT("Base detection"), "4_base"},
    {Step::kExport, "export", DRILLCAL_TEXT("export"), 5, DRILLCAL_TEXT("Export"), "5_export"},
};
}  // namespace

const std::vector<Step>& AllSteps() {
  static const std::vector<Step> kAll = [] {
    std::vector<Step> all;
    for (const StepInfo& i : kSteps) all.push_back(i.step);
    return all;
  }();
  return kAll;
}

const StepInfo& InfoOf(Step step) {
  for (const StepInfo& i : kSteps) {
    if (i.step == step) return i;
  }
  return kSteps[0];  // unreachable for a valid Step
}

const char* StepName(Step step) { return InfoOf(step).name; }

std::optional<Step> ParseStep(const std::string& name) {
  for (Step s : AllSteps()) {
    if (name == StepName(s)) return s;
  }
  return std::nullopt;
}

std::string NowUtc() {
  using namespace std::chrono;
  const auto now = system_clock::now();
  const std::time_t secs = system_clock::to_time_t(now);
  const auto ms = duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return buf;
}

}  // namespace drillcal::session
