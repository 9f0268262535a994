#include "core/export/frame_writer.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/export/kuka_export.h"

#include <algorithm>
#include <cmath>

namespace drillcal::robot_export {
namespace {

nlohmann::json Values(const XyzAbc& f) { return {f.x, f.y, f.z, f.a, f.b, f.c}; }

}  // namespace

FrameDifference ReadBackTolerance::For(const XyzAbc& f) const {
  const double step = std::ldexp(1.0, -24);  // half the float32 spacing relative to the value
  const double t = std::max({std::abs(f.x), std::abs(f.y), std::abs(f.z)});
  const double a = std::max({std::abs(f.a), std::abs(f.b), std::abs(f.c)});
  return FrameDifference{absolute_mm + std::sqrt(3.0) * float_steps * step * t,
                         absolute_deg + 3.0 * float_steps * step * a};
}

Acceptance ExportVerdict(const Acceptance& frame, const PlausibilityCheck& gate,
                         const std::optional<Override>& override_decision) {
  Acceptance a = frame;
  if (!gate.within) {
    a.Raise(Verdict::kRed, DRILLCAL_TEXT("plausibility gate: ") + gate.reason);
    if (override_decision)
      a.reasons.push_back(
          Format(DRILLCAL_TEXT("the plausibility gate was overridden by engineer %s: "),
                 override_decision->engineer.c_str()) +
          override_decision->reason);
  }
  return a;
}

Result<RobotWriteOutcome> WriteBaseToRobot(FrameWriter& writer, const RobotWriteRequest& req,
                                           AuditSink& audit, const ConfirmWrite& confirm) {
  if (auto s = req.frame.Validate(ExportFormat::kKuka); !s.ok()) return s.error();
  const std::string target = writer.Describe();
  const std::string context =
      "write BASE_DATA[" + std::to_string(req.frame.base_index) + "] to " + target;
  if (auto s = ApplyPlausibilityGate(req.frame.actual_from_nominal, req.limits,
                                     req.override_decision, &audit, context, req.who);
      !s.ok()) {
    return s.error();
  }
  RobotWriteOutcome out;
  const PlausibilityCheck gate = CheckPlausibility(req.frame.actual_from_nominal, req.limits);
  out.overridden = !gate.within;
  out.verdict = ExportVerdict(req.frame_acceptance, gate, req.override_decision);
  out.written = XyzAbcFromRigid(req.frame.ExportedFrame());
  const std::string base = "BASE_DATA[" + std::to_string(req.frame.base_index) + "]";
  nlohmann::json details = {{"target", target},
                            {"base_index", req.frame.base_index},
                            {"name", req.frame.EffectiveName()},
                            {"written", Values(out.written)},
                            {"correction", Values(XyzAbcFromRigid(req.frame.actual_from_nominal))},
                            {"frame", req.frame_description},
                            {"verdict", VerdictName(out.verdict.verdict)},
                            {"reasons", out.verdict.reasons}};
  if (req.frame.nominal_base)
    details["nominal_base"] = Values(XyzAbcFromRigid(*req.frame.nominal_base));
  // The value the controller holds now: shown to the operator and kept in the audit log, so the
  // write can be undone by hand.
  auto previous = writer.ReadBase(req.frame.base_index);
  if (!previous) {
    Error e = previous.error();
    if (e.code != ErrorCode::kTimeout) e.code = ErrorCode::kDevice;
    e.message = Format(DRILLCAL_TEXT("not written: %s could not be read from %s before the write "
                                     "("),
                       base.c_str(), target.c_str()) +
                e.message + ")";
    return e;
  }
  out.previous = *previous;
  details["previous"] = Values(out.previous);
  if (confirm) {
    WritePreview preview;
    preview.target = target;
    preview.base_index = req.frame.base_index;
    preview.name = req.frame.EffectiveName();
    preview.current = out.previous;
    preview.replacement = out.written;
    preview.change = CompareFrames(RigidFromXyzAbc(out.previous), RigidFromXyzAbc(out.written));
    preview.verdict = out.verdict;
    preview.gate_overridden = out.overridden;
    preview.frame_description = req.frame_description;
    if (!confirm(preview)) {
      (void)audit.Record(
          req.who, "write of " + base + " to " + target + " cancelled by the operator", details);
      return MakeError(ErrorCode::kRefused,
                       Format(DRILLCAL_TEXT("not written: the operator cancelled the write of %s"),
                              base.c_str()) +
                           "; " +
                           Format(DRILLCAL_TEXT("the controller still holds %s"),
                                  FormatKukaFrame(out.previous).c_str()));
    }
  }
  if (auto s = audit.Record(
          req.who, "writing BASE_DATA[" + std::to_string(req.frame.base_index) + "] to " + target,
          details);
      !s.ok()) {
    return MakeError(ErrorCode::kRefused,
                     DRILLCAL_TEXT("not written: the audit log could not be written (") +
                         s.error().message + ")");
  }
  auto back = writer.WriteBase(req.frame.base_index, out.written, req.frame.EffectiveName());
  if (!back) {
    details["error"] = back.error().message;
    (void)audit.Record(req.who,
                       "write of BASE_DATA[" + std::to_string(req.frame.base_index) + "] failed",
                       details);
    Error e = back.error();
    if (e.code != ErrorCode::kTimeout) e.code = ErrorCode::kDevice;
    e.message = Format(DRILLCAL_TEXT("writing BASE_DATA[%d] to %s failed: "), req.frame.base_index,
                       target.c_str()) +
                e.message + "; " +
                DRILLCAL_TEXT(
                    "the controller may hold the old or the new value, read it before "
                    "running the program");
    return e;
  }
  out.read_back = *back;
  out.difference = CompareFrames(RigidFromXyzAbc(out.written), RigidFromXyzAbc(out.read_back));
  const FrameDifference tol = req.tolerance.For(out.written);
  details["read_back"] = Values(out.read_back);
  details["difference_mm"] = out.difference.translation_mm;
  details["difference_deg"] = out.difference.rotation_deg;
  const bool match = out.difference.translation_mm <= tol.translation_mm &&
                     out.difference.rotation_deg <= tol.rotation_deg;
  if (!match) {
    (void)audit.Record(req.who, base + " read back differs from the value written", details);
    return MakeError(ErrorCode::kDevice,
                     Format(DRILLCAL_TEXT("%s on %s reads back %s, not the value written (%s mm, "
                                          "%s deg apart)"),
                            base.c_str(), target.c_str(), FormatKukaFrame(out.read_back).c_str(),
                            FormatFixed(out.difference.translation_mm, 6).c_str(),
                            FormatFixed(out.difference.rotation_deg, 6).c_str()) +
                         "; " + DRILLCAL_TEXT("do not run the program until it is corrected"));
  }
  if (auto s = audit.Record(req.who, base + " written and verified by read-back", details);
      !s.ok()) {
    return MakeError(ErrorCode::kIo,
                     Format(DRILLCAL_TEXT("%s was written and verified, but the audit log could "
                                          "not record it: "),
                            base.c_str()) +
                         s.error().message);
  }
  return out;
}

}  // namespace drillcal::robot_export
