#include "core/export/plausibility_gate.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/export/frame_export.h"

#include <cmath>

namespace drillcal::robot_export {

Status PlausibilityLimits::Validate() const {
  if (!(std::isfinite(max_translation_mm) && max_translation_mm > 0) ||
      !(std::isfinite(max_rotation_deg) && max_rotation_deg > 0)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     DRILLCAL_TEXT("plausibility limits must be positive numbers (mm, deg)"));
  }
  for (const NamedPoint& p : points) {
    if (!p.p_mm.allFinite())
      return MakeError(ErrorCode::kInvalidArgument,
                       Format(DRILLCAL_TEXT("the plausibility gate's point '%s' is not finite"),
                              p.name.c_str()));
  }
  return Ok{};
}

PlausibilityCheck CheckPlausibility(const Rigid3& c, const PlausibilityLimits& limits) {
  PlausibilityCheck out;
  out.rotation_deg = RotationAngleDeg(c.linear());
  if (const auto shift = LargestShift(c, limits.points)) {
    out.translation_mm = shift->mm;
    out.at = shift->at;
  } else {
    out.translation_mm = c.translation().norm();
  }
  if (!c.matrix().allFinite()) {
    out.within = false;
    out.reason = DRILLCAL_TEXT("the correction frame has non-finite values");
    return out;
  }
  const bool translation_over = !(out.translation_mm <= limits.max_translation_mm);
  const bool rotation_over = !(out.rotation_deg <= limits.max_rotation_deg);
  out.within = !translation_over && !rotation_over;
  // The last sentence carries the advice, in one template with it: a hole's name inside a
  // sentence that the advice follows would otherwise be read as running into the advice by the
  // catalogue of the translations (i18n/core_catalogue.h).
  const std::string moved = FormatFixed(out.translation_mm, 3),
                    limit_mm = FormatFixed(limits.max_translation_mm, 3),
                    turned = FormatFixed(out.rotation_deg, 4),
                    limit_deg = FormatFixed(limits.max_rotation_deg, 4);
  if (translation_over) {
    const bool last = !rotation_over;
    if (out.at.empty()) {
      out.reason = Format(
          last ? DRILLCAL_TEXT("the correction translation of %s mm exceeds the plausibility limit "
                               "of %s mm (a wrong hole, wrong nominal data or a wrong base is more "
                               "likely than a real offset; check the measurement, or have an "
                               "engineer override)")
               : DRILLCAL_TEXT("the correction translation of %s mm exceeds the plausibility limit "
                               "of %s mm"),
          moved.c_str(), limit_mm.c_str());
    } else {
      out.reason = Format(
          last ? DRILLCAL_TEXT("the correction displacement at %s of %s mm exceeds the "
                               "plausibility limit of %s mm (a wrong hole, wrong nominal data or a "
                               "wrong base is more likely than a real offset; check the "
                               "measurement, or have an engineer override)")
               : DRILLCAL_TEXT("the correction displacement at %s of %s mm exceeds the "
                               "plausibility limit of %s mm"),
          out.at.c_str(), moved.c_str(), limit_mm.c_str());
    }
  }
  if (rotation_over) {
    if (!out.reason.empty()) out.reason += "; ";
    out.reason += Format(DRILLCAL_TEXT("the correction rotation of %s deg exceeds the plausibility "
                                       "limit of %s deg (a wrong hole, wrong nominal data or a "
                                       "wrong base is more likely than a real offset; check the "
                                       "measurement, or have an engineer override)"),
                         turned.c_str(), limit_deg.c_str());
  }
  return out;
}

Status ApplyPlausibilityGate(const Rigid3& c, const PlausibilityLimits& limits,
                             const std::optional<Override>& decision, AuditSink* audit,
                             const std::string& context, const std::string& who) {
  if (auto s = limits.Validate(); !s.ok()) return s;
  const PlausibilityCheck check = CheckPlausibility(c, limits);
  if (check.within) return Ok{};
  const XyzAbc f = XyzAbcFromRigid(c);
  nlohmann::json details = {{"context", context},
                            {"translation_mm", check.translation_mm},
                            {"translation_at", check.at.empty() ? "robot-base origin" : check.at},
                            {"rotation_deg", check.rotation_deg},
                            {"limit_translation_mm", limits.max_translation_mm},
                            {"limit_rotation_deg", limits.max_rotation_deg},
                            {"actual_from_nominal", {f.x, f.y, f.z, f.a, f.b, f.c}},
                            {"reason", check.reason}};
  const bool valid_override = decision && !decision->engineer.empty() && !decision->reason.empty();
  if (!valid_override) {
    if (audit) {
      // Recording a refusal is best effort: the refusal stands either way.
      (void)audit->Record(who, "plausibility gate refused " + context, details);
    }
    std::string msg = DRILLCAL_TEXT("refused: ") + check.reason;
    if (decision)
      msg += std::string("; ") +
             DRILLCAL_TEXT("an override needs both the engineer's name and a reason");
    return MakeError(ErrorCode::kRefused, msg);
  }
  if (!c.matrix().allFinite())
    return MakeError(ErrorCode::kRefused, DRILLCAL_TEXT("refused: ") + check.reason + "; " +
                                              DRILLCAL_TEXT("cannot be overridden"));
  details["override_engineer"] = decision->engineer;
  details["override_reason"] = decision->reason;
  if (!audit) {
    return MakeError(
        ErrorCode::kRefused,
        DRILLCAL_TEXT(
            "refused: an override must be recorded in an audit log, and none is available"));
  }
  if (auto s = audit->Record(decision->engineer, "plausibility override for " + context, details);
      !s.ok()) {
    return MakeError(
        ErrorCode::kRefused,
        DRILLCAL_TEXT("refused: the override could not be recorded (") + s.error().message + ")");
  }
  return Ok{};
}

}  // namespace drillcal::robot_export
