#pragma once

// The plausibility gate in front of every export and robot write: a correction beyond the limits
// (default 50 mm / 2 deg) is refused with the reason unless an engineer overrides it, and the
// override is recorded in the audit log.

#include "core/common/audit_sink.h"
#include "core/common/result.h"
#include "core/geometry/pose.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace drillcal::robot_export {

// Limits on the correction C = actual_from_nominal.
struct PlausibilityLimits {
  double max_translation_mm = 50.0;  // the largest |C p - p| over `points` (|t| of C without)
  double max_rotation_deg = 2.0;     // rotation angle of C
  // Where the displacement |C p - p| is judged (robot base, mm): the datum and program holes of
  // the part. |t| of C, used when there are none, is the displacement at the base origin and
  // includes the lever arm of the rotation about it (1 deg at 3 m is 52 mm).
  std::vector<NamedPoint> points;
  // Checks the limits are positive and finite.
  Status Validate() const;
};

// How large a correction is, and whether it is within the limits.
struct PlausibilityCheck {
  bool within = true;
  double translation_mm = 0;  // the largest displacement at the points, or |t| without points
  std::string at;             // the point where it is largest (empty: |t|)
  double rotation_deg = 0;
  std::string reason;  // empty when within; else which limit and by how much
};

// Measures `actual_from_nominal` against `limits`.
PlausibilityCheck CheckPlausibility(const Rigid3& actual_from_nominal,
                                    const PlausibilityLimits& limits);

// An engineer's decision to pass a frame beyond the limits.
struct Override {
  std::string engineer;  // who takes responsibility (non-empty)
  std::string reason;    // why the large correction is right (non-empty)
};

// The gate: Ok when within the limits; Ok after recording an audit entry when an override is given;
// otherwise kRefused with the reason (the refusal is recorded too when `audit` is given).
// `context` names what is being gated ("export kuka", "write BASE_DATA[3]").
Status ApplyPlausibilityGate(const Rigid3& actual_from_nominal, const PlausibilityLimits& limits,
                             const std::optional<Override>& override_decision, AuditSink* audit,
                             const std::string& context, const std::string& who);

}  // namespace drillcal::robot_export
