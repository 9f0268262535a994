#pragma once
// The robot interface: current TCP pose, named variables, frame writes with read-back
// verification, and operator-confirmed motion. A motion can only start from a MotionApproval,
// which only exists if the operator confirmed a MotionProposal that was shown first; the base
// class enforces this for every implementation (single use, in order, expiry, robot not moved).

#include "core/geometry/pose.h"
#include "devices/common/pending.h"

#include <QDeadlineTimer>
#include <QObject>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::devices {

// A planned motion the operator must see and confirm before it starts.
struct MotionProposal {
  uint64_t id = 0;
  std::vector<XyzAbc>
      targets;               // TCP targets in the robot program's $BASE (mm, deg), visited in order
  XyzAbc start;              // TCP pose when the proposal was made
  double velocity_mm_s = 0;  // path velocity
  // Largest straight-line distance of one motion (mm), including start -> first target.
  double LargestStepMm() const;
  // Lines the GUI/CLI shows before asking for confirmation.
  std::string Describe() const;
};

// Proof that the operator confirmed one proposal; it can only be made from the proposal itself.
class MotionApproval {
 public:
  // The operator saw `proposal` (its Describe() text) on screen and confirmed it.
  static MotionApproval ConfirmedByOperator(const MotionProposal& proposal);

 private:
  friend class Robot;
  MotionApproval() = default;
  uint64_t id_ = 0;
  std::vector<XyzAbc> targets_;
  double velocity_mm_s_ = 0;
};

// Limits of the motion gate.
struct MotionGateOptions {
  double max_velocity_mm_s = 250.0;   // proposals above this are refused
  double pose_tolerance_mm = 2.0;     // the TCP must still be this close to where the step starts
  int approval_validity_ms = 600000;  // an approval expires after this long (10 min)
};

// A robot: pose, variables, verified frame writes and operator-confirmed motion.
class Robot : public QObject {
  Q_OBJECT

 public:
  explicit Robot(MotionGateOptions gate = {}, QObject* parent = nullptr);
  ~Robot() override = default;

  // Current TCP pose ($POS_ACT: the program's $TOOL in its $BASE), mm and degrees.
  virtual Pending<XyzAbc> ReadPose(int timeout_ms = -1) = 0;
  // A named variable's value string as the controller prints it.
  virtual Pending<std::string> ReadVariable(const std::string& name, int timeout_ms = -1) = 0;
  // Writes a value, reads it back and compares (numbers within single precision); returns the
  // value read back. One deadline covers the write and the read-back.
  virtual Pending<std::string> WriteVariable(const std::string& name, const std::string& value,
                                             int timeout_ms = -1) = 0;
  // Writes a FRAME variable (e.g. "BASE_DATA[3]"), reads it back, parses and compares every
  // component within single-precision tolerance; returns the frame read back (mm, deg).
  virtual Pending<XyzAbc> WriteFrame(const std::string& name, const XyzAbc& frame,
                                     int timeout_ms = -1) = 0;
  // "KUKA controller HOST:PORT".
  virtual std::string label() const = 0;
  // Whether the controller may move now (operating mode, drives, override, stop messages, the
  // helper program); the state in one line, or why not (kRefused). Asked before a motion is even
  // shown to the operator. Default: no such checks (simulated robots in tests).
  virtual Pending<std::string> CheckReadyToMove(int timeout_ms = -1);

  // Reads the current pose and makes a proposal to show the operator; refuses non-finite
  // targets and velocities outside (0, max_velocity_mm_s]. Replaces any earlier proposal.
  Pending<MotionProposal> ProposeMotion(std::vector<XyzAbc> targets, double velocity_mm_s,
                                        int timeout_ms = -1);
  // Moves to target `step` of the approved proposal; steps run in order, each once, one at a
  // time, and only while the TCP is still where the step starts. Returns the pose reached.
  Pending<XyzAbc> MoveApproved(const MotionApproval& approval, size_t step, int timeout_ms = -1);
  // Withdraws the outstanding proposal (its approval becomes useless).
  void CancelProposal() { outstanding_.reset(); }
  // True while a motion runs.
  bool moving() const { return moving_; }

 protected:
  // Runs one motion to `target` at `velocity_mm_s`; only called through MoveApproved.
  virtual Pending<XyzAbc> ExecuteMotion(const XyzAbc& target, double velocity_mm_s,
                                        int timeout_ms) = 0;

 private:
  struct Outstanding {
    MotionProposal proposal;
    size_t next_step = 0;
    QDeadlineTimer expiry;
  };
  Error Refused(const std::string& why) const;

  MotionGateOptions gate_;
  std::optional<Outstanding> outstanding_;
  uint64_t next_id_ = 1;
  bool moving_ = false;
};

}  // namespace drillcal::devices
