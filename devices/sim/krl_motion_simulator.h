#pragma once
// The controller side of the drillcal motion handshake (resources/krl/drillcal_move.src) as a
// small component attached to a KukaVarProxyServer: it declares the handshake variables and
// $POS_ACT, watches writes to DRILLCAL_REQ, checks the move exactly as the KRL program does,
// asks a motion model where the robot actually ends up (the virtual cell adds its repeatability
// there), updates $POS_ACT after the motion time and then sets DRILLCAL_ERR and DRILLCAL_DONE.

#include "core/geometry/pose.h"
#include "devices/robot/motion_handshake.h"
#include "devices/sim/kvp_server.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <functional>
#include <optional>

namespace drillcal::devices::sim {

// The drillcal_move.src handshake on the controller side, for the KUKAVARPROXY simulator.
class KrlMotionSimulator : public QObject {
  Q_OBJECT

 public:
  // Where the TCP ends up when asked to move from `current` to `target` (mm/deg in the program's
  // $BASE); returning an error code > 0 refuses the move (the pose is then ignored).
  struct Outcome {
    XyzAbc reached;
    int error_code = 0;
  };
  using MotionModel = std::function<Outcome(const XyzAbc& current, const XyzAbc& target)>;

  struct Options {
    // The limits of drillcal_move.src as a commissioned cell has them (the shipped program has no
    // workspace box: see MoveLimits); the simulator's default box is +-3000 mm.
    MoveLimits limits = CommissionedLimits();
    int motion_time_ms = 20;      // fixed part of every motion's duration
    double time_per_mm_ms = 0.0;  // plus this per mm of travel (0: fixed duration only)
    XyzAbc initial_pose{1000.0, 0.0, 1000.0, 0.0, 90.0, 0.0};
  };

  // Declares the handshake variables and $POS_ACT on `server` and hooks into its writes.
  KrlMotionSimulator(KukaVarProxyServer* server, Options options, QObject* parent = nullptr);
  explicit KrlMotionSimulator(KukaVarProxyServer* server, QObject* parent = nullptr)
      : KrlMotionSimulator(server, Options{}, parent) {}

  // Replaces the motion model (default: the robot reaches the target exactly).
  void SetMotionModel(MotionModel model) { model_ = std::move(model); }
  // The TCP pose now (what $POS_ACT reads).
  XyzAbc pose() const { return pose_; }
  // Teleports the TCP (e.g. the virtual cell's start pose); updates $POS_ACT.
  void SetPose(const XyzAbc& pose);
  // True while a motion is in progress.
  bool moving() const { return moving_; }
  // Motions completed (arrived or refused) so far.
  int completed_requests() const { return completed_; }
  // When false the "program" is stopped ($PRO_STATE1 #P_STOP): no heartbeat, requests are not
  // taken, a running motion halts (as when the T1 enabling switch is released or the program is
  // stopped); when true again a halted motion continues, unless drillcal withdrew it
  // (DRILLCAL_CANCEL), and a waiting request is taken (dropped when its deadline passed).
  void SetRunning(bool running);
  bool running() const { return running_; }
  // The helper's clock in 0.1 s (what DRILLCAL_BEAT is copied from).
  int Clock() const;
  // Limits with the workspace box set to +-`half_mm` around the robot base (a commissioned cell).
  static MoveLimits CommissionedLimits(double half_mm = 3000.0);

 signals:
  // A motion started towards `target`.
  void motionStarted(const drillcal::XyzAbc& target);
  // A request finished with `error_code` (0: arrived at `reached`).
  void motionFinished(const drillcal::XyzAbc& reached, int error_code);

 private:
  void OnRequestWritten();
  void OnCancelWritten();
  void Beat();
  void Finish(int request, const Outcome& outcome);

  KukaVarProxyServer* server_;
  Options options_;
  MotionModel model_;
  XyzAbc pose_;
  bool moving_ = false;
  bool running_ = true;
  bool motion_due_ = false;  // the motion time has passed while the program was stopped
  int moving_request_ = 0;
  Outcome moving_outcome_;
  int completed_ = 0;
  QTimer beat_;
  QElapsedTimer clock_;
};

// $POS_ACT as the controller prints it, with S, T and E1..E6 (the externals are zero).
std::string FormatPosAct(const XyzAbc& pose, int s = 2, int t = 10);

}  // namespace drillcal::devices::sim
