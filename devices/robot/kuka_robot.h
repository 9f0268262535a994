#pragma once
// A KUKA robot through KUKAVARPROXY: $POS_ACT, KRL variables, BASE_DATA[n] writes with
// read-back verification, and motion through the drillcal_move.src handshake
// (see motion_handshake.h).

#include "devices/common/endpoint.h"
#include "devices/robot/kvp_client.h"
#include "devices/robot/motion_handshake.h"
#include "devices/robot/robot.h"

#include <QDeadlineTimer>

namespace drillcal::devices {

// Options of a KUKA robot connection.
struct KukaRobotOptions {
  int timeout_ms = 2000;              // one deadline per call (all its reads and writes)
  int motion_timeout_ms = 120000;     // longest wait for DRILLCAL_DONE after a motion request
  int poll_interval_ms = 50;          // how often DRILLCAL_DONE is read while moving
  double arrival_tolerance_mm = 0.5;  // $POS_ACT after the motion must be this close to the target
  // DRILLCAL_MOVE must take a request (DRILLCAL_ACK) within this, in AUT/EXT; in T1/T2 the
  // operator presses Start on the pendant first, so it may take up to manual_ack_timeout_ms. A
  // request is valid (its deadline) this long plus one second, on the helper's clock.
  int ack_timeout_ms = 3000;
  int manual_ack_timeout_ms = 30000;
  int state_poll_every = 4;  // during a motion, $PRO_STATE1/$MODE_OP/$OV_PRO every N-th poll
  MotionGateOptions gate;
};

// A KUKA KR C4 / KR C5 robot through KUKAVARPROXY and the drillcal_move helper program.
class KukaRobot : public Robot {
  Q_OBJECT

 public:
  KukaRobot(HostPort endpoint, KukaRobotOptions options = {}, QObject* parent = nullptr);

  Pending<XyzAbc> ReadPose(int timeout_ms = -1) override;
  Pending<std::string> ReadVariable(const std::string& name, int timeout_ms = -1) override;
  Pending<std::string> WriteVariable(const std::string& name, const std::string& value,
                                     int timeout_ms = -1) override;
  Pending<XyzAbc> WriteFrame(const std::string& name, const XyzAbc& frame,
                             int timeout_ms = -1) override;
  std::string label() const override { return client_.label(); }
  Pending<std::string> CheckReadyToMove(int timeout_ms = -1) override;

  // WriteFrame("BASE_DATA[n]", ...) for n in 1..32 (the base a robot program selects).
  Pending<XyzAbc> WriteBaseData(int n, const XyzAbc& frame, int timeout_ms = -1);
  // $MODE_OP, $OV_PRO, $PERI_RDY, $PRO_STATE1 and $STOPMESS (one deadline for all five).
  Pending<ControllerState> ReadControllerState(int timeout_ms = -1);

  // The KUKAVARPROXY client underneath.
  KukaVarProxyClient& client() { return client_; }
  const KukaRobotOptions& options() const { return options_; }

 protected:
  Pending<XyzAbc> ExecuteMotion(const XyzAbc& target, double velocity_mm_s,
                                int timeout_ms) override;

 private:
  Pending<std::string> WriteVerified(const std::string& name, const std::string& value,
                                     QDeadlineTimer deadline);
  Pending<int> ReadInt(const std::string& name, QDeadlineTimer deadline);
  // Polls DRILLCAL_ACK until the helper took `request`; withdraws it after ack_timeout_ms.
  void PollAck(Promise<int> taken, int request, QDeadlineTimer ack_deadline, int timeout_ms,
               int ack_ms);
  struct MotionWatch {
    int request = 0;
    XyzAbc target;
    QDeadlineTimer motion_deadline;
    int timeout_ms = -1;
    std::string mode;  // $MODE_OP when the motion started
    int polls = 0;
  };
  void PollDone(Promise<XyzAbc> done, MotionWatch watch);
  // Withdraws `request` (DRILLCAL_CANCEL): never taken later, aborted when it runs; then resolves
  // `done` with `why`.
  void Withdraw(Promise<XyzAbc> done, int request, Error why);
  Pending<XyzAbc> FinishMotion(int request, XyzAbc target, int timeout_ms);

  KukaRobotOptions options_;
  KukaVarProxyClient client_;
};

}  // namespace drillcal::devices
