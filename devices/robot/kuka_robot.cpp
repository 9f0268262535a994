#include "devices/robot/kuka_robot.h"

#include "devices/robot/krl_value.h"
#include "devices/robot/motion_handshake.h"

#include <QTimer>

#include <cmath>
#include <cstdio>

namespace drillcal::devices {
namespace {

double Distance(const XyzAbc& a, const XyzAbc& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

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

Pending<XyzAbc> KukaRobot::ExecuteMotion(const XyzAbc& target, double velocity_mm_s,
                                         int timeout_ms) {
  const QDeadlineTimer deadline = client_.Deadline(timeout_ms);
  const std::string where = label();
  Promise<XyzAbc> done;
  // 1. The helper program must be idle: DRILLCAL_DONE == DRILLCAL_REQ.
  auto counters =
      ReadInt(kMoveRequestVar, deadline).AndThen(this, [this, deadline](const int& req) {
        return ReadInt(kMoveDoneVar, deadline)
            .Map(this, [req](const int& fin) -> Result<std::pair<int, int>> {
              return std::make_pair(req, fin);
            });
      });
  // 2. Velocity, target, then the new request number, each verified by read-back.
  auto requested = counters.AndThen(
      this,
      [this, deadline, where, target, velocity_mm_s](const std::pair<int, int>& c) -> Pending<int> {
        if (c.first != c.second) {
          return Pending<int>::Ready(MakeError(
              ErrorCode::kDevice, where + ": the motion helper has not finished request " +
                                      std::to_string(c.first) +
                                      " (DRILLCAL_DONE = " + std::to_string(c.second) +
                                      "); check that DRILLCAL_MOVE is running in the robot's "
                                      "program window and the robot is not stopped."));
        }
        const int next = NextMoveRequest(c.first);
        return WriteVerified(kMoveVelocityVar, FormatKrlReal(velocity_mm_s / 1000.0), deadline)
            .AndThen(this,
                     [this, deadline, target](const std::string&) {
                       return WriteVerified(kMoveTargetVar, FormatKrlFrame(target), deadline);
                     })
            .AndThen(this,
                     [this, deadline, next](const std::string&) {
                       return WriteVerified(kMoveRequestVar, std::to_string(next), deadline);
                     })
            .Map(this, [next](const std::string&) -> Result<int> { return next; });
      });
  // 3. Poll DRILLCAL_DONE until it reaches the request number.
  requested.Then(this, [this, done, target, timeout_ms](const Result<int>& req) {
    if (!req.ok()) {
      done.Resolve(req.error());
      return;
    }
    PollDone(done, *req, target, QDeadlineTimer(options_.motion_timeout_ms), timeout_ms);
  });
  return done.pending();
}

void KukaRobot::PollDone(Promise<XyzAbc> done, int request, XyzAbc target,
                         QDeadlineTimer motion_deadline, int timeout_ms) {
  if (motion_deadline.hasExpired()) {
    done.Resolve(MakeError(ErrorCode::kTimeout,
                           label() + ": the robot did not report the end of motion request " +
                               std::to_string(request) + " within " +
                               std::to_string(options_.motion_timeout_ms / 1000) +
                               " s; look at the controller's message window (error stop, software "
                               "limit switch, unreachable "
                               "target) and check that DRILLCAL_MOVE is running."));
    return;
  }
  const int read_ms = MinTimeout(timeout_ms < 0 ? options_.timeout_ms : timeout_ms,
                                 motion_deadline.remainingTime());
  ReadInt(kMoveDoneVar, client_.Deadline(std::max(1, read_ms)))
      .Then(this, [=, this](const Result<int>& fin) {
        if (!fin.ok()) {
          done.Resolve(fin.error());
          return;
        }
        if (*fin != request) {
          const int wait = MinTimeout(options_.poll_interval_ms, motion_deadline.remainingTime());
          QTimer::singleShot(wait, this, [=, this] {
            PollDone(done, request, target, motion_deadline, timeout_ms);
          });
          return;
        }
        FinishMotion(request, target, timeout_ms).Then(this, [done](const Result<XyzAbc>& r) {
          done.Resolve(r);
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
                   return Pending<XyzAbc>::Ready(MakeError(
                       ErrorCode::kDevice, where + ", motion request " + std::to_string(request) +
                                               ": " + MoveErrorMeaning(err) + "."));
                 }
                 return ReadPose(static_cast<int>(std::max<qint64>(1, deadline.remainingTime())));
               })
      .Map(this, [where, target, tolerance](const XyzAbc& reached) -> Result<XyzAbc> {
        const double off = Distance(reached, target);
        if (off > tolerance) {
          char buf[64];
          std::snprintf(buf, sizeof(buf), "%.2f mm", off);
          return MakeError(
              ErrorCode::kDevice,
              where + ": the robot reported the motion as finished but stands " + std::string(buf) +
                  " from the target; check the tool and base selected in DRILLCAL_MOVE.");
        }
        return reached;
      });
}

}  // namespace drillcal::devices
