#pragma once

// Writing a base frame to a live controller. core/ defines the interface and the procedure (gate,
// write, read back, compare, audit); devices/ implements FrameWriter over its protocol client
// (e.g. KUKAVARPROXY: write BASE_DATA[n], read it back).

#include "core/basedetect/acceptance.h"
#include "core/common/result.h"
#include "core/export/frame_export.h"
#include "core/export/plausibility_gate.h"
#include "core/geometry/pose.h"

#include <functional>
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
  // Reads base `index` as the controller holds it now (mm/deg). Errors are kDevice / kTimeout.
  virtual Result<XyzAbc> ReadBase(int index) = 0;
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
  // The frame being written, as the operator confirms it: its own verdict and where it comes from
  // ("run 2, least squares (three-hole), stored ..., result 17"). Recorded in the audit log.
  Acceptance frame_acceptance;
  std::string frame_description;
};

// What the operator is shown before the controller is changed: where, the value held now (read
// first) and the value that replaces it, and the verdict of the frame.
struct WritePreview {
  std::string target;  // the controller (FrameWriter::Describe)
  int base_index = 1;
  std::string name;        // BASE_NAME written with it
  XyzAbc current;          // BASE_DATA[n] as read before the write
  XyzAbc replacement;      // the value that will be written (C * BASE_nominal)
  FrameDifference change;  // between `current` and `replacement`
  Acceptance verdict;      // the export verdict (frame verdict combined with the gate's)
  bool gate_overridden = false;
  std::string frame_description;
};

// Asks the operator; true writes, false leaves the controller untouched.
using ConfirmWrite = std::function<bool(const WritePreview& preview)>;

// The verdict of an export: the frame's own verdict combined with the plausibility gate's (a
// correction beyond the limits is red, with the reason; an engineer's override is named). Never
// better than the frame's verdict.
Acceptance ExportVerdict(const Acceptance& frame, const PlausibilityCheck& gate,
                         const std::optional<Override>& override_decision);

// Outcome of a verified write.
struct RobotWriteOutcome {
  XyzAbc written;              // what was sent (mm, deg)
  XyzAbc read_back;            // what the controller returned
  FrameDifference difference;  // between written and read back
  bool overridden = false;     // the plausibility gate was overridden
  XyzAbc previous;             // what the controller held before (read first)
  Acceptance verdict;          // ExportVerdict of the frame written
};

// Gate -> read the current value -> operator confirmation -> write -> read back -> compare ->
// audit. Refused frames are not written (kRefused), nor is a write the operator cancels (kRefused,
// the controller untouched); a device failure or a read-back mismatch is kDevice. Every outcome is
// recorded in `audit`; when the audit log cannot be written before the write, nothing is written.
// `confirm` may only be empty where the caller obtained the operator's consent to this exact
// write otherwise (tests).
Result<RobotWriteOutcome> WriteBaseToRobot(FrameWriter& writer, const RobotWriteRequest& request,
                                           AuditSink& audit, const ConfirmWrite& confirm = {});

}  // namespace drillcal::robot_export
