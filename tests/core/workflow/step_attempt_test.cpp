// StepAttempt: the confirmations of one step, a declined motion's message, and the robot's way
// back to where the step started (audited), on the virtual cell without the GUI.
#include "core/workflow/step_attempt.h"

#include "core/session/session_reader.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/open_session.h"
#include "core/workflow/sim_cell_io.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

// The virtual cell's CellIo that fails its next moves when told to.
struct CountingIo : SimCellIo {
  using SimCellIo::SimCellIo;
  bool refuse_moves = false;
  std::string last_why;
  Status MoveTo(const XyzAbc& target, const std::string& why) override {
    last_why = why;
    if (refuse_moves)
      return FromDevice(MakeError(ErrorCode::kTimeout, "KRC did not answer."), ErrorSource::kRobot);
    return SimCellIo::MoveTo(target, why);
  }
};

XyzAbc Shifted(XyzAbc p, double dx_mm, double da_deg) {
  p.x += dx_mm;
  p.a += da_deg;
  return p;
}

}  // namespace

TEST_CASE("StepAttempt asks on a real cell always and on the virtual cell until told otherwise") {
  StepAttempt a;
  CHECK(a.MustAsk(false, false));
  CHECK(a.MustAsk(false, true));  // "confirm every motion" is the virtual cell's only
  CHECK(a.MustAsk(true, false));
  CHECK_FALSE(a.MustAsk(true, true));

  // "The rest of this step" on the virtual cell: no more questions in this step, asked again in the
  // next one.
  CHECK(a.Answer(true, true, true, true));
  CHECK_FALSE(a.MustAsk(true, false));
  sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  SimCellIo io(cell);
  a.Begin(session::Step::kDirectionCalibration, io);
  CHECK(a.MustAsk(true, false));

  // On a real cell "the rest of the step" does not count: every motion is asked.
  CHECK(a.Answer(true, true, true, false));
  CHECK(a.MustAsk(false, false));
}

TEST_CASE("A refusal after a declined motion says the robot made no further motion") {
  StepAttempt a;
  const Error refused = MakeError(ErrorCode::kRefused, "the operator declined the move to hole 2");
  CHECK(a.FailureMessage(refused) == refused.message);  // nothing declined: the error as it is

  CHECK_FALSE(a.Answer(true, false, false, true));  // "do not move"
  CHECK(a.declined());
  const std::string m = a.FailureMessage(refused);
  CHECK(m.find("The step was cancelled: the operator declined the move to hole 2.") == 0);
  CHECK(m.find("The robot made no further motion") != std::string::npos);
  // Other errors are not dressed as a cancellation, nor a refusal that already says what to do.
  const Error timeout = MakeError(ErrorCode::kTimeout, "The camera did not answer.");
  CHECK(a.FailureMessage(timeout) == timeout.message);
  const Error done = MakeError(ErrorCode::kRefused,
                               "Cancelled by the operator. The robot made no further motion.");
  CHECK(a.FailureMessage(done) == done.message);

  StepAttempt b;
  CHECK_FALSE(b.Answer(false, true, false, true));  // no answer (the dialog closed) declines too
  CHECK(b.declined());
}

TEST_CASE("After a stop the robot's distance from the step's start is told and it drives back") {
  sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  CountingIo io(cell);
  const std::string path = "/tmp/drillcal_attempt_" + std::to_string(::getpid()) + ".drillcal";
  std::remove(path.c_str());
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  auto session =
      OpenSession::Create(path, NewSession{cfg.cell_name, cfg.workpiece_name, "ann"}, cfg);
  REQUIRE(session.ok());

  StepAttempt a;
  CHECK_FALSE(a.AwayFromStart(io));  // no step yet
  CHECK_FALSE(a.ReturnToStart(io, session->get()));
  CHECK(io.last_why.empty());  // and nothing moved

  a.Begin(session::Step::kDirectionCalibration, io);
  REQUIRE(a.start_pose());
  const XyzAbc start = *a.start_pose();
  CHECK_FALSE(a.AwayFromStart(io));  // still there

  // Within 0.05 mm / 0.01 deg counts as where it started.
  REQUIRE(io.MoveTo(Shifted(start, 0.03, 0.005), "nudge"));
  CHECK_FALSE(a.AwayFromStart(io));

  REQUIRE(io.MoveTo(Shifted(start, 12.0, 0.5), "the step's second position"));
  auto away = a.AwayFromStart(io);
  REQUIRE(away);
  CHECK(away->distance_mm == Approx(12.0).margin(1e-6));
  CHECK(away->rotation_deg == Approx(0.5).margin(1e-6));
  CHECK(away->now.x == Approx(start.x + 12.0).margin(1e-9));

  // A failed way back keeps the device and says what it was.
  io.refuse_moves = true;
  Status s = a.ReturnToStart(io, session->get());
  REQUIRE_FALSE(s);
  CHECK(s.error().source == ErrorSource::kRobot);
  CHECK(s.error().code == ErrorCode::kTimeout);
  CHECK(s.error().message ==
        "The robot did not return to the step's start pose: KRC did not answer.");

  io.refuse_moves = false;
  REQUIRE(a.ReturnToStart(io, session->get()));
  CHECK(io.last_why == "back to where the direction calibration started");
  CHECK_FALSE(a.AwayFromStart(io));
  REQUIRE((*session)->Close());

  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto log = (*reader)->AuditLog();
  REQUIRE(log.ok());
  int returns = 0;
  for (const session::AuditRecord& r : *log)
    if (r.what ==
        "robot returned to the start pose of the direction calibration after it stopped") {
      ++returns;
      CHECK(r.who == "ann");
      CHECK(r.step == session::Step::kDirectionCalibration);
    }
  CHECK(returns == 1);  // the failed way back is not recorded as a return
  std::remove(path.c_str());
}

TEST_CASE("The laser step is named as the operator runs it") {
  CHECK(OperatorStepName(session::Step::kLaserCalibration) == "laser calibration and zero");
  CHECK(OperatorStepName(session::Step::kPositionCalibration) == "position calibration");
}
