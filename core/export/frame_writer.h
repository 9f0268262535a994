#pragma once

// Writing a base frame to a live controller. core/ defines the interface and the procedure (gate,
// write, read back, compare, audit); devices/ implements FrameWriter over its protocol client
// (e.g. KUKAVARPROXY: write BASE_DATA[n], read it back).

#include "core/common/result.h"
#include "core/export/frame_export.h"
#include "core/export/plausibility_gate.h"
#include "core/geometry/pose.h"

#include <optional>
#include <string>

namespace drillcal::robot_export {

// A controller that stores base frames (implemented in devices/, no Qt types here).
class FrameWriter {
 public:
  virtual ~FrameWriter() = default;
  // Human description of the target ("KUKA KRC4 192.168.1.10:7000").
  virtual std::string Describe() const = 0;
  // Writes base `index` (KUKA BASE_DATA[index], mm/deg) and returns what the controller holds
  // afterwards, read back in a separate request. Errors are kDevice / kTimeout.
  virtual Result<XyzAbc> WriteBase(int index, const XyzAbc& base, const std::string& name) = 0;
};

// How close the read-back must be. The controller stores REAL (32-bit float): a value v comes back
// rounded to about |v| * 6e-8, so the default allows 4 float steps plus a small absolute margin.
struct ReadBackTolerance {
  double absolute_mm = 1e-4;   // absolute translation margin, mm
  double absolute_deg = 1e-5;  // absolute rotation margin, deg
  double float_steps = 4;      // multiples of 2^-24 * |value| allowed per component
  // Translation and rotation limits for a written frame `f`.
  FrameDifference For(const XyzAbc& f) const;
};

// What to write and under which rules.
struct RobotWriteRequest {
  ExportRequest frame;                        // correction (+ BASE_nominal), base index, name
  PlausibilityLimits limits;                  // the gate on the correction
  std::optional<Override> override_decision;  // an engineer's override of the gate
  ReadBackTolerance tolerance;
  std::string who;  // operator, recorded in the audit log
};

// Outcome of a verified write.
struct RobotWriteOutcome {
  XyzAbc written;              // what was sent (mm, deg)
  XyzAbc read_back;            // what the controller returned
  FrameDifference difference;  // between written and read back
  bool overridden = false;     // the plausibility gate was overridden
};

// Gate -> write -> read back -> compare -> audit. Refused frames are not written (kRefused); a
// device failure or a read-back mismatch is kDevice. Every outcome is recorded in `audit`; when the
// audit log cannot be written before the write, nothing is written.
Result<RobotWriteOutcome> WriteBaseToRobot(FrameWriter& writer, const RobotWriteRequest& request,
                                           AuditSink& audit);

}  // namespace drillcal::robot_export
