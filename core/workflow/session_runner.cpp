#include "core/workflow/session_runner.h"

#include "core/common/format.h"
#include "core/session/session_types.h"
#include "core/workflow/procedure_util.h"

#include <utility>

namespace drillcal::workflow {

using session::Step;

namespace {
// The measurements go through `observer` (when given; it passes them on) to `sink`.
MeasurementSink& Through(MeasurementSink* observer, MeasurementSink& sink) {
  return observer != nullptr ? *observer : sink;
}
}  // namespace

SessionRunner::SessionRunner(CalibrationSession& state, session::SessionWriter* writer,
                             std::string who)
    : state_(state), writer_(writer), who_(std::move(who)) {
  if (writer_ != nullptr) session_sink_ = std::make_unique<SessionSink>(*writer_);
}

MeasurementSink& SessionRunner::sink() {
  if (session_sink_) return *session_sink_;
  return null_sink_;
}

Status SessionRunner::Begin(Step step) {
  if (auto s = state_.CanRun(step); !s) return s;
  if (writer_ == nullptr) return Ok{};
  return writer_->MarkStepStarted(step, who_);
}

Result<PositionStepResult> SessionRunner::RunPosition(CellIo& io, MeasurementSink* measurements) {
  if (auto s = Begin(Step::kPositionCalibration); !s) return s.error();
  auto r = RunPositionCalibration(io, state_.cfg(), Through(measurements, sink()));
  if (!r) return r.error();
  if (writer_ != nullptr) {
    if (auto s = StorePosition(*writer_, *session_sink_, *r, who_); !s) return s.error();
  }
  state_.SetPosition(*r);  // the direction calibration and the base runs are out of date now
  return r;
}

Result<DirectionStepResult> SessionRunner::RunDirection(CellIo& io, MeasurementSink* measurements) {
  if (auto s = Begin(Step::kDirectionCalibration); !s) return s.error();
  auto r =
      RunDirectionCalibration(io, state_.cfg(), *state_.position(), Through(measurements, sink()));
  if (!r) return r.error();
  if (writer_ != nullptr) {
    if (auto s = StoreDirection(*writer_, *session_sink_, *r, who_); !s) return s.error();
  }
  state_.SetDirection(*r);
  return r;
}

Status SessionRunner::RunLaser(CellIo& io, MeasurementSink* measurements) {
  if (auto s = Begin(Step::kLaserCalibration); !s) return s;
  auto l = RunLaserCalibration(io, state_.cfg(), Through(measurements, sink()));
  if (!l) return l.error();
  if (writer_ != nullptr) {
    if (auto s = StoreLaser(*writer_, *session_sink_, *l, who_); !s) return s;
    if (auto s = writer_->MarkStepStarted(Step::kLaserZeroing, who_); !s) return s;
  }
  auto z = RunLaserZero(io, state_.cfg(), Through(measurements, sink()));
  if (!z) return z.error();
  // The number the frame's prediction uses, beside the readings' own scatter.
  z->acceptance.reasons.push_back(
      Format("in the uncertainty budget s_z0 is uncertain by %.4f mm (the readings' mean with the "
             "robot's error along the approach axis at the zero pose)",
             detail::LaserZeroSigmaMm(state_.cfg(), z->summary, l->summary.beam_angle_deg)));
  if (writer_ != nullptr) {
    if (auto s = StoreLaserZero(*writer_, *session_sink_, *z, who_); !s) return s;
  }
  state_.SetLaser(*l, *z);
  return Ok{};
}

Result<BaseRun> SessionRunner::RunBase(CellIo& io, BaseChoice choice,
                                       MeasurementSink* measurements) {
  if (auto s = Begin(Step::kBaseDetection); !s) return s.error();
  const HeadCalibration head = *state_.Head();  // CanRun checked steps 1-3
  const CellConfig cfg = state_.BaseConfig(choice);
  auto r = RunBaseDetection(io, cfg, head, Through(measurements, sink()));
  if (!r) return r.error();
  std::map<BaseMethod, std::int64_t> ids;
  if (writer_ != nullptr) {
    if (auto s = StoreBase(*writer_, *session_sink_, *r, who_, &ids); !s) return s.error();
  }
  return state_.AddBaseRun(choice, std::move(*r), std::move(ids), session::NowUtc());
}

Result<ProcedureRun> SessionRunner::RunAll(
    CellIo& io, const std::function<void(const std::string&)>& progress) {
  auto say = [&](const char* s) {
    if (progress) progress(s);
  };
  say("1/5 position calibration");
  if (auto r = RunPosition(io); !r) return r.error();
  say("2/5 direction calibration");
  if (auto r = RunDirection(io); !r) return r.error();
  say("3/5 laser calibration and 4/5 laser zero");
  if (auto s = RunLaser(io); !s) return s.error();
  say("5/5 base detection");
  auto base = RunBase(io, BaseChoice::kThreeHole);
  if (!base) return base.error();
  ProcedureRun run;
  run.position = *state_.position();
  run.direction = *state_.direction();
  run.laser = *state_.laser();
  run.zero = *state_.zero();
  run.head = *state_.Head();
  run.base = std::move(base->result);
  return run;
}

Result<ProcedureRun> RunWholeProcedure(CellIo& io, const CellConfig& cfg,
                                       session::SessionWriter* writer, const std::string& who,
                                       const std::function<void(const std::string&)>& progress) {
  CalibrationSession state(writer != nullptr ? writer->path() : std::string(), cfg);
  SessionRunner runner(state, writer, who);
  return runner.RunAll(io, progress);
}

}  // namespace drillcal::workflow
