#include "core/workflow/head_check_gate.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/export/export_text.h"
#include "core/session/measurement_kinds.h"
#include "core/session/session_reader.h"

#include <filesystem>

namespace drillcal::workflow {

using robot_export::text::Trim;
using session::Step;

namespace {

// The calibration step whose time clears a drift of `quantity`, and what to re-run for it.
const std::string& TimeOf(const std::string& quantity, const CalibrationTimes& t) {
  if (quantity == kQuantityCameraRotation) return t.direction_utc;
  if (quantity == kQuantityLaserZero) return t.laser_zero_utc;
  return t.position_utc;  // pixel scale, spindle offset
}

const char* StepFor(const std::string& quantity) {
  if (quantity == kQuantityCameraRotation) return DRILLCAL_TEXT("step 2 (direction calibration)");
  if (quantity == kQuantityLaserZero) return DRILLCAL_TEXT("step 3 (laser calibration and zero)");
  return DRILLCAL_TEXT("step 1 (position calibration, then step 2)");
}

}  // namespace

HeadGateDecision JudgeHeadChecks(const std::vector<StoredHeadCheck>& checks,
                                 const CalibrationTimes& calibration) {
  HeadGateDecision d;
  std::string found, steps;
  for (const StoredHeadCheck& c : checks) {
    if (!c.complete || c.result.verdict != DriftVerdict::kDrift) continue;
    std::string quantities;
    for (const QuantityDrift& q : c.result.quantities) {
      if (q.verdict != DriftVerdict::kDrift) continue;
      const std::string& since = TimeOf(q.quantity, calibration);
      if (!since.empty() && c.checked_utc <= since) continue;  // recalibrated after the check
      quantities += (quantities.empty() ? "" : "; ") + q.reason;
      const std::string step = StepFor(q.quantity);
      if (steps.find(step) == std::string::npos) steps += (steps.empty() ? "" : ", ") + step;
    }
    if (quantities.empty()) continue;
    d.checks.push_back(c.path);
    found += Format(found.empty() ? DRILLCAL_TEXT("the head check of %s ('%s') found ")
                                  : DRILLCAL_TEXT("; and the head check of %s ('%s') found "),
                    c.checked_utc.c_str(), c.path.c_str()) +
             quantities;
  }
  if (d.checks.empty()) return d;
  d.refused = true;
  d.reason =
      DRILLCAL_TEXT(
          "Base detection is refused: the measuring head has drifted since the "
          "calibration in use: ") +
      found +
      Format(DRILLCAL_TEXT(". Recalibrate the head (%s) and run base detection again; an engineer "
                           "may override with name and reason (audited)."),
             steps.c_str());
  return d;
}

CalibrationTimes CalibrationTimesOf(const session::SessionReader& reader) {
  CalibrationTimes t;
  auto utc = [&](Step step) {
    auto r = reader.LatestResult(step);
    return r ? r->created_utc : std::string();
  };
  t.position_utc = utc(Step::kPositionCalibration);
  t.direction_utc = utc(Step::kDirectionCalibration);
  t.laser_zero_utc = utc(Step::kLaserZeroing);
  if (t.position_utc.empty() || t.direction_utc.empty() || t.laser_zero_utc.empty()) {
    // A head calibration from elsewhere: the newest one recorded by base detection.
    auto m = reader.Measurements(Step::kBaseDetection, session::kinds::kHeadCalibration);
    const std::string recorded = m && !m->empty() ? m->back().captured_utc : std::string();
    for (std::string* s : {&t.position_utc, &t.direction_utc, &t.laser_zero_utc})
      if (s->empty()) *s = recorded;
  }
  return t;
}

Status GateBaseDetection(session::SessionWriter* writer, const std::string& who,
                         const std::optional<HeadCheckOverride>& override_) {
  if (writer == nullptr) return Ok{};
  const std::string& path = writer->path();
  auto reader = session::SessionReader::Open(path);
  if (!reader)
    return MakeError(
        reader.error().code,
        DRILLCAL_TEXT("base detection: the head-check gate cannot read this session's file: ") +
            reader.error().message);
  auto s = (*reader)->Session();
  if (!s)
    return MakeError(
        s.error().code,
        DRILLCAL_TEXT("base detection: the head-check gate cannot read this session's cell: ") +
            s.error().message);
  const std::string folder = std::filesystem::absolute(path).parent_path().string();
  auto checks = ListHeadChecks(folder, s->metadata.cell);
  if (!checks)
    return MakeError(checks.error().code,
                     Format(DRILLCAL_TEXT("base detection: the head checks of cell \"%s\" cannot "
                                          "be listed: "),
                            s->metadata.cell.c_str()) +
                         checks.error().message);
  const HeadGateDecision d = JudgeHeadChecks(*checks, CalibrationTimesOf(**reader));
  if (!d.refused) return Ok{};
  const nlohmann::json files = d.checks;
  if (!override_) {
    (void)writer->Audit(who, Step::kBaseDetection, d.reason, {{"head_check_refused", files}});
    return MakeError(ErrorCode::kRefused, d.reason);
  }
  const std::string engineer = Trim(override_->engineer), why = Trim(override_->reason);
  if (engineer.empty() || why.empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     DRILLCAL_TEXT("an override of the head-check gate needs the engineer's name "
                                   "and a reason (both are written to the audit log): ") +
                         d.reason);
  auto a = writer->Audit(
      engineer, Step::kBaseDetection,
      "head-check gate overridden by " + engineer + ": " + why + " (refused because: " + d.reason +
          ")",
      {{"head_check_override", {{"engineer", engineer}, {"reason", why}, {"head_checks", files}}}});
  if (!a)
    return MakeError(a.error().code,
                     DRILLCAL_TEXT("the override could not be audited, so base detection is "
                                   "refused: ") +
                         a.error().message);
  return Ok{};
}

}  // namespace drillcal::workflow
