#include "core/workflow/session_runner.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/export/export_text.h"
#include "core/session/session_types.h"
#include "core/workflow/procedure_util.h"
#include "core/workflow/zones.h"

#include <algorithm>
#include <utility>

namespace drillcal::workflow {

using robot_export::text::Trim;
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
  z->acceptance.reasons.push_back(Format(
      DRILLCAL_TEXT(
          "in the uncertainty budget s_z0 is uncertain by %.4f mm (the readings' mean with the "
          "robot's position error along the approach axis and its turn at the zero pose)"),
      detail::LaserZeroSigmaMm(state_.cfg(), z->summary, l->summary.beam_angle_deg,
                               state_.position().has_value()
                                   ? state_.position()->position.spindle_in_visual_mm.norm()
                                   : 0.0)));
  if (writer_ != nullptr) {
    if (auto s = StoreLaserZero(*writer_, *session_sink_, *z, who_); !s) return s;
  }
  state_.SetLaser(*l, *z);
  return Ok{};
}

Result<HeadCalibration> SessionRunner::BeginBase(CellConfig& cfg, int repeats_per_hole) {
  if (repeats_per_hole < 0 || repeats_per_hole > kMaxRepeatsPerHole)
    return MakeError(ErrorCode::kInvalidArgument,
                     Format(DRILLCAL_TEXT("Captures per datum hole must be 1..%d, not %d."),
                            kMaxRepeatsPerHole, repeats_per_hole));
  if (auto s = state_.CanRun(Step::kBaseDetection); !s) return s.error();
  head_check_refused_ = false;
  if (auto s = GateBaseDetection(writer_, who_, head_override_); !s) {
    head_check_refused_ = s.error().code == ErrorCode::kRefused;
    return s.error();
  }
  if (auto s = Begin(Step::kBaseDetection); !s) return s.error();
  if (repeats_per_hole > 0 && repeats_per_hole != cfg.repeats_per_hole) {
    if (writer_ != nullptr) {
      auto a = writer_->Audit(
          who_, Step::kBaseDetection,
          Format(
              DRILLCAL_TEXT(
                  "captures per datum hole: %d, chosen on the plan panel (the cell file says %d)"),
              repeats_per_hole, cfg.repeats_per_hole),
          {{"repeats_per_hole", repeats_per_hole},
           {"cell_file_repeats_per_hole", cfg.repeats_per_hole}});
      if (!a) return a.error();
    }
    cfg.repeats_per_hole = repeats_per_hole;
  }
  return *state_.Head();  // CanRun checked steps 1-3
}

Result<BaseRun> SessionRunner::RunBase(CellIo& io, BaseChoice choice, MeasurementSink* measurements,
                                       int repeats_per_hole) {
  if (!state_.cfg().zones.empty())
    return MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("This cell's configuration splits the part into %zu compensation "
                             "zones: step 4 measures them zone by zone (each with its own frame)."),
               state_.cfg().zones.size()));
  CellConfig cfg = state_.BaseConfig(choice);
  auto began = BeginBase(cfg, repeats_per_hole);
  if (!began) return began.error();
  const HeadCalibration head = *began;
  // A resumed step 4 keeps the holes it had measured (those of this choice's datum holes); their
  // stored observations and the calibration they were measured with are inputs of the result.
  std::vector<DatumMeasurement> kept;
  for (const DatumMeasurement& d : state_.kept_holes()) {
    if (std::any_of(cfg.datum_holes.begin(), cfg.datum_holes.end(),
                    [&](const Hole& h) { return h.id == d.id; }))
      kept.push_back(d);
  }
  if (!kept.empty() && session_sink_) {
    std::vector<std::int64_t> ids = state_.kept_input_ids();
    for (const DatumMeasurement& d : kept)
      if (d.measurement_id > 0) ids.push_back(d.measurement_id);
    session_sink_->Adopt(Step::kBaseDetection, ids);
  }
  auto r = RunBaseDetection(io, cfg, head, Through(measurements, sink()), kept);
  if (!r) return r.error();
  std::map<BaseMethod, std::int64_t> ids;
  if (writer_ != nullptr) {
    if (auto s = StoreBase(*writer_, *session_sink_, *r, who_, &ids); !s) return s.error();
  }
  return state_.AddBaseRun(choice, std::move(*r), std::move(ids), session::NowUtc());
}

Result<std::vector<BaseRun>> SessionRunner::RunZones(CellIo& io, MeasurementSink* measurements,
                                                     int repeats_per_hole) {
  if (state_.cfg().zones.empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     DRILLCAL_TEXT("This cell's configuration defines no compensation zones: the "
                                   "whole part is one frame (run step 4 as usual)."));
  if (auto problems = CheckZones(state_.cfg()); !problems.empty())
    return MakeError(ErrorCode::kInvalidArgument, Format(DRILLCAL_TEXT("cell configuration: %s: "),
                                                         problems.front().path.c_str()) +
                                                      problems.front().message);
  CellConfig cfg = state_.cfg();
  auto began = BeginBase(cfg, repeats_per_hole);
  if (!began) return began.error();
  auto zones = RunZonedBaseDetection(io, cfg, *began, Through(measurements, sink()));
  if (!zones) return zones.error();
  // Each zone's inputs: everything step 4 recorded except the other zones' hole observations.
  std::vector<std::int64_t> all;
  if (session_sink_) all = session_sink_->ids(Step::kBaseDetection);
  auto hole_ids = [](const BaseStepResult& b) {
    std::vector<std::int64_t> ids;
    for (const DatumMeasurement& d : b.holes) {
      if (d.measurement_id > 0) ids.push_back(d.measurement_id);
      for (const DatumRepeat& r : d.repeats)
        if (r.measurement_id > 0) ids.push_back(r.measurement_id);
    }
    return ids;
  };
  std::vector<std::vector<std::int64_t>> zone_holes;  // before the results move into the state
  for (const ZoneStepResult& z : *zones) zone_holes.push_back(hole_ids(z.base));
  std::vector<BaseRun> out;
  for (std::size_t i = 0; i < zones->size(); ++i) {
    ZoneStepResult& z = (*zones)[i];
    std::map<BaseMethod, std::int64_t> ids;
    if (writer_ != nullptr) {
      StoredZone sz;
      sz.index = static_cast<int>(i);
      sz.name = z.zone.name;
      sz.base_index = z.zone.base_index;
      sz.last = i + 1 == zones->size();
      std::vector<std::int64_t> others;
      for (std::size_t k = 0; k < zones->size(); ++k)
        if (k != i) others.insert(others.end(), zone_holes[k].begin(), zone_holes[k].end());
      for (std::int64_t id : all)
        if (std::find(others.begin(), others.end(), id) == others.end()) sz.inputs.push_back(id);
      if (auto s = StoreBase(*writer_, *session_sink_, z.base, who_, &ids, nullptr, &sz); !s)
        return s.error();
    }
    BaseRunOrigin origin;
    origin.zone = static_cast<int>(i);
    out.push_back(state_.AddBaseRun(BaseChoice::kThreeHole, std::move(z.base), std::move(ids),
                                    session::NowUtc(), origin));
  }
  return out;
}

Result<const BaseRun*> SessionRunner::Editable(int run, const std::string& id,
                                               const std::string& why) const {
  const BaseRun* r = state_.Run(run);
  if (r == nullptr)
    return MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("There is no base-detection run %d in this session."), run));
  if (r->outdated)
    return MakeError(
        ErrorCode::kRefused,
        Format(DRILLCAL_TEXT("Run %d is out of date (steps 1-3 were measured again after it): "
                             "measure step 4 again instead."),
               run));
  if (r->result_ids.empty() || writer_ == nullptr)
    return MakeError(
        ErrorCode::kRefused,
        Format(DRILLCAL_TEXT("Run %d is not stored in a session file, so it cannot be re-solved."),
               run));
  if (std::none_of(r->result.holes.begin(), r->result.holes.end(),
                   [&](const DatumMeasurement& d) { return d.id == id; }))
    return MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("'%s' is not a datum hole measured in run %d."), id.c_str(), run));
  if (Trim(why).empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     "Say why: the reason is stored with the session and shown in its report.");
  return r;
}

Result<BaseRun> SessionRunner::StoreDerived(const BaseRun& from, BaseStepResult r,
                                            const std::string& change, const std::string& by) {
  const std::string& who = by.empty() ? who_ : by;
  const CellConfig cfg = state_.RunConfig(from);
  SolveAllMethods(cfg, &r);
  if (r.frames.empty()) {
    std::string why;
    for (const auto& [m, e] : r.errors)
      why += std::string(why.empty() ? "" : "; ") + BaseMethodName(m) + ": " + e;
    return MakeError(
        ErrorCode::kInvalidArgument,
        DRILLCAL_TEXT("No frame could be solved after this change, so nothing was stored (") + why +
            ").");
  }
  // The step stays completed: a re-solve amends it (StoreBase marks it completed again).
  DerivedBase derived;
  for (const DatumMeasurement& d : r.holes)
    if (d.measurement_id > 0) derived.inputs.push_back(d.measurement_id);
  const auto primary = from.result_ids.find(PrimaryMethod(from.choice));
  derived.derived_from =
      primary != from.result_ids.end() ? primary->second : from.result_ids.begin()->second;
  derived.change = change;
  std::map<BaseMethod, std::int64_t> ids;
  std::optional<StoredZone> zone;
  if (from.zone >= 0) zone = StoredZone{from.zone, from.zone_name, from.base_index, {}, true};
  if (auto s = StoreBase(*writer_, *session_sink_, r, who, &ids, &derived, zone ? &*zone : nullptr);
      !s)
    return s.error();
  if (auto a = writer_->Audit(who, Step::kBaseDetection,
                              Format(DRILLCAL_TEXT("%s (run %d from run %d)"), change.c_str(),
                                     static_cast<int>(state_.base_runs().size()) + 1, from.number),
                              {{"derived_from_run", from.number}, {"change", change}});
      !a)
    return a.error();
  // `from` is a run of state_: its fields are read before AddBaseRun appends (and may move) runs.
  return state_.AddBaseRun(from.choice, std::move(r), std::move(ids), session::NowUtc(),
                           {from.number, change, from.zone});
}

Result<BaseRun> SessionRunner::RemeasureHole(CellIo& io, int run, const std::string& id,
                                             const std::string& why,
                                             MeasurementSink* measurements) {
  auto from = Editable(run, id, why);
  if (!from) return from.error();
  const BaseRun& f = **from;
  const CellConfig cfg = state_.RunConfig(f);
  auto nominal = std::find_if(cfg.datum_holes.begin(), cfg.datum_holes.end(),
                              [&](const Hole& h) { return h.id == id; });
  if (nominal == cfg.datum_holes.end())
    return MakeError(ErrorCode::kInvalidArgument,
                     Format(DRILLCAL_TEXT("'%s' is not a datum hole of this session's cell "
                                          "configuration."),
                            id.c_str()));
  auto old = std::find_if(f.result.holes.begin(), f.result.holes.end(),
                          [&](const DatumMeasurement& d) { return d.id == id; });
  const HeadCalibration head = f.result.head;
  auto m = MeasureDatumHole(io, cfg, head, *nominal, old->p_base, old->normal.has_value(),
                            Through(measurements, sink()), {}, old->measurement_id, Trim(why));
  if (!m) {
    (void)writer_->Audit(
        who_, Step::kBaseDetection,
        Format(DRILLCAL_TEXT("%s could not be re-measured (%s); run %d is unchanged"), id.c_str(),
               m.error().message.c_str(), run));
    return m.error();
  }
  BaseStepResult r = f.result;
  for (DatumMeasurement& d : r.holes)
    if (d.id == id) d = *m;
  const std::string change =
      Format(DRILLCAL_TEXT("%s re-measured by %s: %s (measurement %lld supersedes %lld)"),
             id.c_str(), who_.c_str(), Trim(why).c_str(), static_cast<long long>(m->measurement_id),
             static_cast<long long>(old->measurement_id));
  return StoreDerived(f, std::move(r), change);
}

Result<BaseRun> SessionRunner::ExcludeHole(int run, const std::string& id, const std::string& why,
                                           const std::string& by) {
  auto from = Editable(run, id, why);
  if (!from) return from.error();
  const BaseRun& f = **from;
  if (f.result.excluded.count(id))
    return MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("%s is already excluded from run %d's frames."), id.c_str(), run));
  const CellConfig cfg = state_.RunConfig(f);
  auto nominal = std::find_if(cfg.datum_holes.begin(), cfg.datum_holes.end(),
                              [&](const Hole& h) { return h.id == id; });
  if (nominal != cfg.datum_holes.end() && nominal->role == HoleRole::kCheck)
    return MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("%s is a check hole: it is not in the fit, so it cannot be excluded "
                             "from it."),
               id.c_str()));
  if (f.choice == BaseChoice::kTwoHole)
    return MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("The two-hole method uses both of its holes; re-measure %s "
                             "instead."),
               id.c_str()));
  int fit_left = 0;
  for (const Hole& h : cfg.datum_holes) {
    if (h.role != HoleRole::kFit || h.id == id || f.result.excluded.count(h.id)) continue;
    if (std::any_of(f.result.holes.begin(), f.result.holes.end(),
                    [&](const DatumMeasurement& d) { return d.id == h.id; }))
      ++fit_left;
  }
  if (fit_left < 3)
    return MakeError(
        ErrorCode::kInvalidArgument,
        Format(fit_left == 1
                   ? DRILLCAL_TEXT("Excluding %s would leave %d fit hole; the three-hole "
                                   "methods need at least 3. Re-measure %s instead.")
                   : DRILLCAL_TEXT("Excluding %s would leave %d fit holes; the three-hole "
                                   "methods need at least 3. Re-measure %s instead."),
               id.c_str(), fit_left, id.c_str()));
  BaseStepResult r = f.result;
  r.excluded[id] = Trim(why);
  const std::string& who = by.empty() ? who_ : by;
  return StoreDerived(f, std::move(r),
                      Format(DRILLCAL_TEXT("%s excluded from the fit by %s: %s"), id.c_str(),
                             who.c_str(), Trim(why).c_str()),
                      who);
}

Result<BaseRun> SessionRunner::IncludeHole(int run, const std::string& id, const std::string& why,
                                           const std::string& by) {
  auto from = Editable(run, id, why);
  if (!from) return from.error();
  const BaseRun& f = **from;
  if (!f.result.excluded.count(id))
    return MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("%s is not excluded from run %d's frames."), id.c_str(), run));
  BaseStepResult r = f.result;
  r.excluded.erase(id);
  const std::string& who = by.empty() ? who_ : by;
  return StoreDerived(f, std::move(r),
                      Format(DRILLCAL_TEXT("%s included in the fit again by %s: %s"), id.c_str(),
                             who.c_str(), Trim(why).c_str()),
                      who);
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
  ProcedureRun run;
  if (!state_.cfg().zones.empty()) {
    say("5/5 base detection, zone by zone");
    auto zones = RunZones(io);
    if (!zones) return zones.error();
    for (BaseRun& z : *zones) run.zones.push_back({z.zone, z.zone_name, std::move(z.result)});
  } else {
    say("5/5 base detection");
    auto base = RunBase(io, BaseChoice::kThreeHole);
    if (!base) return base.error();
    run.base = std::move(base->result);
  }
  run.position = *state_.position();
  run.direction = *state_.direction();
  run.laser = *state_.laser();
  run.zero = *state_.zero();
  run.head = *state_.Head();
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
