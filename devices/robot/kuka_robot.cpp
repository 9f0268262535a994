#include "devices/robot/kuka_robot.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "devices/robot/krl_value.h"
#include "devices/robot/motion_handshake.h"

#include <QTimer>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

namespace drillcal::devices {
namespace {

double Distance(const XyzAbc& a, const XyzAbc& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

// The shortest wait for one reading of DRILLCAL_ACK (a KVP round trip on a busy controller).
constexpr qint64 kMinAckReadMs = 500;

int MinTimeout(int a_ms, qint64 b_ms) {
  return static_cast<int>(std::max<qint64>(0, std::min<qint64>(a_ms, b_ms)));
}

}  // namespace

KukaRobot::KukaRobot(HostPort endpoint, KukaRobotOptions options, QObject* parent)
    : Robot(options.gate, parent),
      options_(options),
      client_(std::move(endpoint), KvpClientOptions{options.timeout_ms}, this) {}

Pending<XyzAbc> KukaRobot::ReadPose(int timeout_ms) {
  const std::string where = label();
  return client_.Read(kPoseVar, timeout_ms)
      .Map(this, [where](const std::string& v) -> Result<XyzAbc> {
        auto p = ParseKrlFrame(v);
        if (!p.ok())
          return MakeError(p.error().code,
                           where + ", reading $POS_ACT: " + p.error().message + ".");
        return p;
      });
}

Pending<std::string> KukaRobot::ReadVariable(const std::string& name, int timeout_ms) {
  return client_.Read(name, timeout_ms);
}

Pending<std::string> KukaRobot::WriteVariable(const std::string& name, const std::string& value,
                                              int timeout_ms) {
  return WriteVerified(name, value, client_.Deadline(timeout_ms));
}

Pending<std::string> KukaRobot::WriteVerified(const std::string& name, const std::string& value,
                                              QDeadlineTimer deadline) {
  const std::string where = label() + ", verifying " + name;
  return client_.Write(name, value, deadline)
      .AndThen(this,
               [this, name, deadline](const std::string&) { return client_.Read(name, deadline); })
      .Map(this, [value, where](const std::string& back) -> Result<std::string> {
        Status same = CompareWrittenValue(value, back);
        if (!same.ok()) {
          return MakeError(
              same.error().code,
              where + ": " + same.error().message +
                  "; the write is NOT confirmed, check that no robot program overwrites the "
                  "variable and that its declared type matches.");
        }
        return back;
      });
}

Pending<XyzAbc> KukaRobot::WriteFrame(const std::string& name, const XyzAbc& frame,
                                      int timeout_ms) {
  Status valid = ValidateFrame(frame, "frame for " + name);
  if (!valid.ok()) return Pending<XyzAbc>::Ready(valid.error());
  const std::string written = FormatKrlFrame(frame);
  const std::string where = label() + ", verifying " + name;
  return WriteVerified(name, written, client_.Deadline(timeout_ms))
      .Map(this, [where](const std::string& back) -> Result<XyzAbc> {
        auto f = ParseKrlFrame(back);
        if (!f.ok()) return MakeError(f.error().code, where + ": " + f.error().message + ".");
        return f;
      });
}

Pending<XyzAbc> KukaRobot::WriteBaseData(int n, const XyzAbc& frame, int timeout_ms) {
  if (n < 1 || n > 32) {
    return Pending<XyzAbc>::Ready(
        MakeError(ErrorCode::kInvalidArgument,
                  "base number " + std::to_string(n) + " is outside BASE_DATA[1..32]"));
  }
  return WriteFrame("BASE_DATA[" + std::to_string(n) + "]", frame, timeout_ms);
}

Pending<int> KukaRobot::ReadInt(const std::string& name, QDeadlineTimer deadline) {
  const std::string where = label() + ", reading " + name;
  return client_.Read(name, deadline).Map(this, [where](const std::string& v) -> Result<int> {
    auto n = ParseKrlReal(v);
    if (!n.ok() || std::abs(*n) > 2147483647.0 || *n != std::floor(*n)) {
      return MakeError(
          ErrorCode::kParse,
          where + ": '" + v + "' is not an INT; check that drillcal_move.dat is loaded.");
    }
    return static_cast<int>(*n);
  });
}

Pending<ControllerState> KukaRobot::ReadControllerState(int timeout_ms) {
  const QDeadlineTimer deadline = client_.Deadline(timeout_ms);
  auto state = std::make_shared<ControllerState>();
  auto trim = [](std::string v) {
    while (!v.empty() && (v.back() == ' ' || v.back() == '\r' || v.back() == '\n')) v.pop_back();
    while (!v.empty() && v.front() == ' ') v.erase(v.begin());
    return v;
  };
  return client_.Read("$MODE_OP", deadline)
      .AndThen(this,
               [this, state, deadline, trim](const std::string& v) {
                 state->mode = trim(v);
                 return client_.Read("$OV_PRO", deadline);
               })
      .AndThen(this,
               [this, state, deadline](const std::string& v) {
                 auto n = ParseKrlReal(v);
                 state->override_pct = n.ok() ? static_cast<int>(std::lround(*n)) : -1;
                 return client_.Read("$PERI_RDY", deadline);
               })
      .AndThen(this,
               [this, state, deadline, trim](const std::string& v) {
                 state->drives_ready = trim(v) == "TRUE";
                 return client_.Read("$PRO_STATE1", deadline);
               })
      .AndThen(this,
               [this, state, deadline, trim](const std::string& v) {
                 state->program_state = trim(v);
                 return client_.Read("$STOPMESS", deadline);
               })
      .Map(this, [state, trim](const std::string& v) -> Result<ControllerState> {
        state->stop_message = trim(v) == "TRUE";
        return *state;
      });
}

Pending<std::string> KukaRobot::CheckReadyToMove(int timeout_ms) {
  const std::string where = label();
  return ReadControllerState(timeout_ms)
      .Map(this, [where](const ControllerState& s) -> Result<std::string> {
        if (auto ok = CheckMotionPreconditions(s, where); !ok.ok()) return ok.error();
        return DescribeControllerState(s);
      });
}

Pending<XyzAbc> KukaRobot::ExecuteMotion(const XyzAbc& target, double velocity_mm_s,
                                         int timeout_ms) {
  const QDeadlineTimer deadline = client_.Deadline(timeout_ms);
  const std::string where = label();
  Promise<XyzAbc> done;
  auto mode = std::make_shared<std::string>();
  auto ack_ms = std::make_shared<int>(options_.ack_timeout_ms);
  // 1. The controller may move: mode, drives, override, no stop message, the helper running.
  auto ready = ReadControllerState(timeout_ms)
                   .Map(this, [this, where, mode, ack_ms](const ControllerState& s) -> Result<int> {
                     if (auto ok = CheckMotionPreconditions(s, where); !ok.ok()) return ok.error();
                     *mode = s.mode;
                     if (s.mode == "#T1" || s.mode == "#T2")
                       *ack_ms = options_.manual_ack_timeout_ms;
                     return 0;
                   });
  // 2. The helper program must be idle (DRILLCAL_DONE == DRILLCAL_REQ); its clock for the
  // deadline.
  auto counters = ready.AndThen(this, [this, deadline](const int&) {
    return ReadInt(kMoveRequestVar, deadline).AndThen(this, [this, deadline](const int& req) {
      return ReadInt(kMoveDoneVar, deadline).AndThen(this, [this, deadline, req](const int& fin) {
        return ReadInt(kMoveBeatVar, deadline)
            .Map(this, [req, fin](const int& beat) -> Result<std::array<int, 3>> {
              return std::array<int, 3>{req, fin, beat};
            });
      });
    });
  });
  // 3. Velocity, target, deadline, then the new request number, each verified by read-back.
  auto requested = counters.AndThen(
      this,
      [this, deadline, where, target, velocity_mm_s,
       ack_ms](const std::array<int, 3>& c) -> Pending<int> {
        if (c[0] != c[1]) {
          return Pending<int>::Ready(MakeError(
              ErrorCode::kDevice,
              where + Format(DRILLCAL_TEXT(": the motion helper has not finished request %d "
                                           "(DRILLCAL_DONE = %d); check that DRILLCAL_MOVE is "
                                           "running in the robot's program window and the robot "
                                           "is not stopped."),
                             c[0], c[1])));
        }
        const int next = NextMoveRequest(c[0]);
        const int valid_until = c[2] + (*ack_ms + 1000) / kMoveBeatPeriodMs;
        return WriteVerified(kMoveVelocityVar, FormatKrlReal(velocity_mm_s / 1000.0), deadline)
            .AndThen(this,
                     [this, deadline, target](const std::string&) {
                       return WriteVerified(kMoveTargetVar, FormatKrlFrame(target), deadline);
                     })
            .AndThen(this,
                     [this, deadline, valid_until](const std::string&) {
                       return WriteVerified(kMoveDeadlineVar, std::to_string(valid_until),
                                            deadline);
                     })
            .AndThen(this,
                     [this, deadline, next](const std::string&) {
                       return WriteVerified(kMoveRequestVar, std::to_string(next), deadline);
                     })
            .Map(this, [next](const std::string&) -> Result<int> { return next; });
      });
  // 4. The helper takes it (DRILLCAL_ACK) within seconds, or it is withdrawn; 5. DRILLCAL_DONE.
  requested.Then(this, [this, done, target, timeout_ms, mode, ack_ms](const Result<int>& req) {
    if (!req.ok()) {
      done.Resolve(req.error());
      return;
    }
    const int request = *req;
    Promise<int> taken;
    PollAck(taken, request, QDeadlineTimer(*ack_ms), timeout_ms, *ack_ms);
    taken.pending().Then(this,
                         [this, done, request, target, timeout_ms, mode](const Result<int>& ack) {
                           if (!ack.ok()) return Withdraw(done, request, ack.error());
                           MotionWatch w;
                           w.request = request;
                           w.target = target;
                           w.motion_deadline = QDeadlineTimer(options_.motion_timeout_ms);
                           w.timeout_ms = timeout_ms;
                           w.mode = *mode;
                           PollDone(done, w);
                         });
  });
  return done.pending();
}

void KukaRobot::PollAck(Promise<int> taken, int request, QDeadlineTimer ack_deadline,
                        int timeout_ms, int ack_ms) {
  // Each read gets a whole reply time, also the last one of the window: cut to the few ms left
  // of the window it timed out on a slow controller, and the operator read "no reply" where the
  // answer is that the helper did not take the request.
  const int read_ms = MinTimeout(timeout_ms < 0 ? options_.timeout_ms : timeout_ms,
                                 std::max<qint64>(kMinAckReadMs, ack_deadline.remainingTime()));
  const auto not_taken = [this, request, ack_ms] {
    return MakeError(ErrorCode::kTimeout,
                     label() + Format(DRILLCAL_TEXT(": the helper program DRILLCAL_MOVE did not "
                                                    "take motion request %d within %d s: it is "
                                                    "not running or it is stopped (T1: hold the "
                                                    "enabling switch and press Start; look at the "
                                                    "program window and $PRO_STATE1)"),
                                      request, ack_ms / 1000));
  };
  ReadInt(kMoveAckVar, client_.Deadline(std::max(1, read_ms)))
      .Then(this, [=, this](const Result<int>& ack) {
        if (!ack.ok()) {
          // The window is over and the controller was slow to answer: the request was not
          // taken in time (said first), and why the last look could not tell.
          if (ack.error().code == ErrorCode::kTimeout && ack_deadline.hasExpired()) {
            Error e = not_taken();
            e.message += DRILLCAL_TEXT(" (the last read of DRILLCAL_ACK got no reply either: ") +
                         ack.error().message + ")";
            taken.Resolve(e);
          } else {
            taken.Resolve(ack.error());
          }
          return;
        }
        if (*ack == request) {
          taken.Resolve(request);
          return;
        }
        if (ack_deadline.hasExpired()) {
          taken.Resolve(not_taken());
          return;
        }
        QTimer::singleShot(options_.poll_interval_ms, this, [=, this] {
          PollAck(taken, request, ack_deadline, timeout_ms, ack_ms);
        });
      });
}

void KukaRobot::Withdraw(Promise<XyzAbc> done, int request, Error why) {
  // DRILLCAL_CANCEL = request: the helper drops it if it takes it later and aborts it if it runs.
  const std::string where = label();
  WriteVerified(kMoveCancelVar, std::to_string(request), client_.Deadline(options_.timeout_ms))
      .Then(this, [done, why, where, request](const Result<std::string>& w) {
        Error e = why;
        if (w.ok()) {
          e.message += "; the request was withdrawn (DRILLCAL_CANCEL " + std::to_string(request) +
                       "): it will not run later.";
        } else {
          e.message += "; WITHDRAWING request " + std::to_string(request) + " FAILED (" +
                       w.error().message +
                       "): its deadline still drops it, but check the robot before pressing Start.";
        }
        done.Resolve(e);
      });
}

void KukaRobot::PollDone(Promise<XyzAbc> done, MotionWatch w) {
  if (w.motion_deadline.hasExpired()) {
    return Withdraw(
        done, w.request,
        MakeError(ErrorCode::kTimeout,
                  label() + Format(DRILLCAL_TEXT(": the robot did not report the end of motion "
                                                 "request %d within %d s; look at the "
                                                 "controller's message window (error stop, "
                                                 "software limit switch, unreachable target) and "
                                                 "check that DRILLCAL_MOVE is running"),
                                   w.request, options_.motion_timeout_ms / 1000)));
  }
  const int read_ms = MinTimeout(w.timeout_ms < 0 ? options_.timeout_ms : w.timeout_ms,
                                 w.motion_deadline.remainingTime());
  ReadInt(kMoveDoneVar, client_.Deadline(std::max(1, read_ms)))
      .Then(this, [=, this](const Result<int>& fin) mutable {
        if (!fin.ok()) {
          done.Resolve(fin.error());
          return;
        }
        if (*fin == w.request) {
          FinishMotion(w.request, w.target, w.timeout_ms)
              .Then(this, [done](const Result<XyzAbc>& r) { done.Resolve(r); });
          return;
        }
        auto again = [=, this]() mutable {
          const int wait = MinTimeout(options_.poll_interval_ms, w.motion_deadline.remainingTime());
          QTimer::singleShot(wait, this, [=, this] { PollDone(done, w); });
        };
        if (++w.polls % std::max(1, options_.state_poll_every) != 0) return again();
        // A stopped program, another operating mode or override 0 during the motion ends the
        // step: the request is withdrawn so it cannot continue when Start is pressed again.
        ReadControllerState(read_ms).Then(this, [=,
                                                 this](const Result<ControllerState>& s) mutable {
          if (!s.ok()) {
            done.Resolve(s.error());
            return;
          }
          std::string why;
          if (s->program_state != "#P_ACTIVE")
            why = Format(DRILLCAL_TEXT("the robot program stopped during the motion "
                                       "($PRO_STATE1 %s)"),
                         s->program_state.c_str());
          else if (s->mode != w.mode)
            why = Format(DRILLCAL_TEXT("the operating mode changed from %s to %s during the "
                                       "motion"),
                         w.mode.c_str(), s->mode.c_str());
          else if (s->override_pct <= 0)
            why = "the program override was set to 0 % during the motion";
          else if (s->stop_message)
            why = DRILLCAL_TEXT("a stop message became active during the motion ($STOPMESS)");
          if (why.empty()) return again();
          Withdraw(
              done, w.request,
              MakeError(ErrorCode::kRefused,
                        label() + Format(DRILLCAL_TEXT(", motion request %d: "), w.request) + why +
                            "; " + DRILLCAL_TEXT("the step stops here, check where the robot is")));
        });
      });
}

Pending<XyzAbc> KukaRobot::FinishMotion(int request, XyzAbc target, int timeout_ms) {
  const QDeadlineTimer deadline = client_.Deadline(timeout_ms);
  const std::string where = label();
  const double tolerance = options_.arrival_tolerance_mm;
  return ReadInt(kMoveErrorVar, deadline)
      .AndThen(this,
               [this, deadline, where, request](const int& err) -> Pending<XyzAbc> {
                 if (err != 0) {
                   return Pending<XyzAbc>::Ready(
                       MakeError(ErrorCode::kDevice,
                                 where + Format(DRILLCAL_TEXT(", motion request %d: "), request) +
                                     MoveErrorMeaning(err) + "."));
                 }
                 return ReadPose(static_cast<int>(std::max<qint64>(1, deadline.remainingTime())));
               })
      .Map(this, [where, target, tolerance](const XyzAbc& reached) -> Result<XyzAbc> {
        const double off = Distance(reached, target);
        if (off > tolerance) {
          return MakeError(
              ErrorCode::kDevice,
              where + Format(DRILLCAL_TEXT(": the robot reported the motion as finished but stands "
                                           "%.2f mm from the target; check the tool and base "
                                           "selected in DRILLCAL_MOVE."),
                             off));
        }
        return reached;
      });
}

}  // namespace drillcal::devices
