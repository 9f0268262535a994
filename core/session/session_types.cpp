#include "core/session/session_types.h"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace drillcal::session {

const std::vector<Step>& AllSteps() {
  static const std::vector<Step> kAll = {Step::kPositionCalibration, Step::kDirectionCalibration,
                                         Step::kLaserCalibration,    Step::kLaserZeroing,
                                         Step::kBaseDetection,       Step::kExport};
  return kAll;
}

const char* StepName(Step step) {
  switch (step) {
    case Step::kPositionCalibration:
      return "position_calibration";
    case Step::kDirectionCalibration:
      return "direction_calibration";
    case Step::kLaserCalibration:
      return "laser_calibration";
    case Step::kLaserZeroing:
      return "laser_zeroing";
    case Step::kBaseDetection:
      return "base_detection";
    case Step::kExport:
      return "export";
  }
  return "unknown";
}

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
