#include "core/workflow/calibration_session.h"

#include "core/codec/json_codec.h"
#include "core/common/format.h"
#include "core/common/text.h"
#include "core/workflow/zones.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <tuple>

namespace drillcal::workflow {

const char* BaseChoiceName(BaseChoice choice) {
  return choice == BaseChoice::kTwoHole ? DRILLCAL_TEXT("two-hole") : DRILLCAL_TEXT("three-hole");
}

BaseMethod PrimaryMethod(BaseChoice choice) {
  return choice == BaseChoice::kTwoHole ? BaseMethod::kTwoHole : BaseMethod::kLeastSquares;
}

std::string ExportCandidate::Describe() const {
  std::string v = VerdictName(acceptance.verdict);
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::toupper(c); });
  std::string s = Format(DRILLCAL_TEXT("run %d, %s (%s)"), ref.run, BaseMethodName(ref.method),
                         BaseChoiceName(choice));
  if (!zone.empty()) s += Format(DRILLCAL_TEXT(", zone '%s'"), zone.c_str());
  s += Format(DRILLCAL_TEXT(", stored %s, result %lld, verdict %s"), stored_utc.c_str(),
              static_cast<long long>(result_id), v.c_str());
  return s + (predicted.empty() ? std::string() : "; " + predicted);
}

namespace {
// The worst program hole's rms radial error and 95 % radius, as the base page and the CLI say it.
std::string PredictedAtProgramHoles(const std::vector<TargetError>& errors) {
  if (errors.empty()) return {};
  double worst = 0, worst95 = 0;
  for (const TargetError& t : errors) {
    worst = std::max(worst, t.sigma_norm_mm);
    worst95 = std::max(worst95, t.radius95_mm);
  }
  return Format(DRILLCAL_TEXT("predicted error at the %zu program holes up to %.4f mm rms radial, "
                              "95 %% within %.4f mm"),
                errors.size(), worst, worst95);
}
}  // namespace

CalibrationSession::CalibrationSession(std::string path, CellConfig cfg)
    : path_(std::move(path)), cfg_(std::move(cfg)) {}

CalibrationSession CalibrationSession::Resumed(std::string path, const RestoredSession& r,
                                               const CellConfig& fallback) {
  CalibrationSession s(std::move(path), r.cell_config ? *r.cell_config : fallback);
  s.position_ = r.position;
  s.direction_ = r.direction;
  s.laser_ = r.laser;
  s.zero_ = r.zero;
  s.restored_head_ = r.head;
  if (!r.resume_holes.empty() && r.resume_head) {
    // Kept only when the head calibration in use is the one they were measured with (compared as
    // stored: the same numbers, field by field).
    const std::optional<HeadCalibration> now = s.Head();
    if (now && codec::ToJson(*now) == codec::ToJson(*r.resume_head)) {
      s.kept_holes_ = r.resume_holes;
      s.kept_input_ids_ = r.resume_input_ids;
    } else {
      s.kept_holes_note_ = Format(
          DRILLCAL_TEXT(
              "%d datum hole(s) measured before the interruption are not kept: they were measured "
              "with another head calibration than the session's steps 1-3 give now"),
          static_cast<int>(r.resume_holes.size()));
    }
  }
  for (const RestoredZoneRun& z : r.zone_runs) {
    BaseRunOrigin origin;
    origin.zone = z.zone;
    s.AddBaseRun(BaseChoice::kThreeHole, z.base, z.result_ids, z.stored_utc, origin);
  }
  if (r.base) {
    const bool three = r.base->frames.count(BaseMethod::kLeastSquares) > 0 ||
                       r.base->frames.count(BaseMethod::kDirect) > 0 ||
                       r.base->errors.count(BaseMethod::kLeastSquares) > 0;
    s.AddBaseRun(three ? BaseChoice::kThreeHole : BaseChoice::kTwoHole, *r.base, r.base_result_ids,
                 r.base_stored_utc);
  }
  return s;
}

Status CalibrationSession::CanRun(session::Step step) const {
  switch (step) {
    case session::Step::kPositionCalibration:
    case session::Step::kLaserCalibration:
    case session::Step::kLaserZeroing:
      return Ok{};
    case session::Step::kDirectionCalibration:
      if (!position_)
        return MakeError(ErrorCode::kInvalidArgument,
                         "Run the position calibration (step 1) of this session first.");
      return Ok{};
    case session::Step::kBaseDetection:
      if (!Head())
        return MakeError(ErrorCode::kInvalidArgument,
                         "Complete steps 1 to 3 of this session first: base detection needs the "
                         "head calibration.");
      return Ok{};
    case session::Step::kExport:
      if (ExportCandidates().empty())
        return MakeError(ErrorCode::kInvalidArgument,
                         "This session has no base-detection frame to export yet: run step 4 "
                         "first.");
      return Ok{};
  }
  return Ok{};
}

void CalibrationSession::MarkRunsOutdated() {
  for (BaseRun& r : runs_) r.outdated = true;
  restored_head_.reset();
}

void CalibrationSession::SetPosition(PositionStepResult r) {
  DropKeptHoles();
  position_ = std::move(r);
  direction_.reset();  // it used the previous position calibration
  MarkRunsOutdated();
}

void CalibrationSession::SetDirection(DirectionStepResult r) {
  DropKeptHoles();
  direction_ = std::move(r);
  MarkRunsOutdated();
}

void CalibrationSession::SetLaser(LaserStepResult laser, LaserZeroStepResult zero) {
  DropKeptHoles();
  laser_ = std::move(laser);
  zero_ = std::move(zero);
  MarkRunsOutdated();
}

std::string CalibrationSession::KeptHolesSummary() const {
  if (kept_holes_.empty()) return kept_holes_note_;
  std::string kept, rest;
  for (const DatumMeasurement& d : kept_holes_) kept += (kept.empty() ? "" : ", ") + d.id;
  for (const Hole& h : cfg_.datum_holes) {
    const bool done = std::any_of(kept_holes_.begin(), kept_holes_.end(),
                                  [&](const DatumMeasurement& d) { return d.id == h.id; });
    if (!done) rest += (rest.empty() ? "" : ", ") + h.id;
  }
  const bool many = kept_holes_.size() > 1;
  if (rest.empty())
    return Format(many ? DRILLCAL_TEXT("Datum holes %s were measured before the interruption and "
                                       "are kept; measuring continues with the frames (every hole "
                                       "is measured).")
                       : DRILLCAL_TEXT("Datum hole %s was measured before the interruption and is "
                                       "kept; measuring continues with the frames (every hole is "
                                       "measured)."),
                  kept.c_str());
  return Format(many ? DRILLCAL_TEXT("Datum holes %s were measured before the interruption and are "
                                     "kept; measuring continues with %s.")
                     : DRILLCAL_TEXT("Datum hole %s was measured before the interruption and is "
                                     "kept; measuring continues with %s."),
                kept.c_str(), rest.c_str());
}

void CalibrationSession::DropKeptHoles() {
  kept_holes_.clear();
  kept_input_ids_.clear();
}

std::optional<HeadCalibration> CalibrationSession::Head() const {
  if (position_ && direction_ && laser_ && zero_)
    return AssembleHeadCalibration(cfg_, *position_, *direction_, *laser_, *zero_);
  return restored_head_;
}

std::optional<ProcedureRun> CalibrationSession::ProcedureRunOf(const BaseRun& run) const {
  const std::optional<HeadCalibration> head = Head();
  if (!position_ || !direction_ || !laser_ || !zero_ || !head) return std::nullopt;
  return ProcedureRun{*position_, *direction_, *laser_, *zero_, *head, run.result};
}

CellConfig CalibrationSession::BaseConfig(BaseChoice choice) const {
  CellConfig cfg = cfg_;
  if (choice == BaseChoice::kTwoHole && cfg.datum_holes.size() > 2) cfg.datum_holes.resize(2);
  return cfg;
}

CellConfig CalibrationSession::RunConfig(const BaseRun& run) const {
  if (run.zone >= 0) {
    auto z = ZoneConfig(cfg_, static_cast<std::size_t>(run.zone));
    if (z) return *z;
  }
  return BaseConfig(run.choice);
}

std::vector<const BaseRun*> CalibrationSession::NewestZoneRuns() const {
  std::vector<const BaseRun*> out(cfg_.zones.size(), nullptr);
  for (const BaseRun& r : runs_) {
    if (r.zone < 0 || r.zone >= static_cast<int>(out.size()) || r.outdated) continue;
    out[r.zone] = &r;  // runs_ is oldest first
  }
  return out;
}

const BaseRun& CalibrationSession::AddBaseRun(BaseChoice choice, BaseStepResult result,
                                              std::map<BaseMethod, std::int64_t> result_ids,
                                              std::string stored_utc, BaseRunOrigin origin) {
  DropKeptHoles();
  BaseRun run;
  run.choice = choice;
  run.zone = origin.zone;
  if (run.zone >= 0 && run.zone < static_cast<int>(cfg_.zones.size()))
    run.zone_name = cfg_.zones[run.zone].name;
  const CellConfig cfg = RunConfig(run);
  run.number = static_cast<int>(runs_.size()) + 1;
  run.result = std::move(result);
  run.nominal_holes = cfg.datum_holes;
  run.program_holes = cfg.program_holes;
  run.base_from_workpiece_nominal = RigidFromXyzAbc(cfg.nominal_base);
  run.base_index = cfg.base_index;
  run.stored_utc = std::move(stored_utc);
  run.result_ids = std::move(result_ids);
  run.derived_from = origin.derived_from;
  run.change = std::move(origin.change);
  runs_.push_back(std::move(run));
  return runs_.back();
}

const BaseRun* CalibrationSession::Run(int number) const {
  if (number < 1 || number > static_cast<int>(runs_.size())) return nullptr;
  return &runs_[number - 1];
}

std::optional<ExportCandidate> CalibrationSession::Candidate(const FrameRef& ref) const {
  if (ref.run < 1 || ref.run > static_cast<int>(runs_.size())) return std::nullopt;
  const BaseRun& run = runs_[ref.run - 1];
  if (run.outdated) return std::nullopt;
  auto frame = run.result.frames.find(ref.method);
  auto id = run.result_ids.find(ref.method);
  // Only a frame stored in this session's file can be exported (its result id proves it).
  if (frame == run.result.frames.end() || id == run.result_ids.end() || id->second <= 0)
    return std::nullopt;
  ExportCandidate c;
  c.ref = ref;
  c.choice = run.choice;
  c.session_path = path_;
  c.result_id = id->second;
  c.stored_utc = run.stored_utc;
  auto acc = run.result.acceptance.find(ref.method);
  if (acc != run.result.acceptance.end()) {
    c.acceptance = acc->second;
  } else {
    c.acceptance.Raise(Verdict::kRed, "the frame has no stored verdict");
  }
  c.actual_from_nominal = frame->second.actual_from_nominal;
  c.base_from_workpiece_nominal = run.base_from_workpiece_nominal;
  c.base_index = run.base_index;
  c.zone = run.zone_name;
  c.part_points = PartPoints(run.nominal_holes, run.program_holes);
  c.predicted = PredictedAtProgramHoles(frame->second.target_errors);
  return c;
}

std::vector<ExportCandidate> CalibrationSession::ExportCandidates() const {
  std::vector<ExportCandidate> out;
  for (auto run = runs_.rbegin(); run != runs_.rend(); ++run) {
    for (BaseMethod m : {BaseMethod::kLeastSquares, BaseMethod::kDirect, BaseMethod::kTwoHole}) {
      if (auto c = Candidate({run->number, m})) out.push_back(*c);
    }
  }
  return out;
}

std::optional<ExportCandidate> CalibrationSession::DefaultExport() const {
  const auto all = ExportCandidates();
  if (all.empty()) return std::nullopt;
  const auto rank = [](BaseMethod m) {
    return m == BaseMethod::kLeastSquares ? 0 : m == BaseMethod::kDirect ? 1 : 2;
  };
  const auto key = [&](const ExportCandidate& c) {
    return std::make_tuple(static_cast<int>(c.acceptance.verdict), rank(c.ref.method), -c.ref.run);
  };
  return *std::min_element(all.begin(), all.end(),
                           [&](const auto& a, const auto& b) { return key(a) < key(b); });
}

namespace {
std::string FileName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}
}  // namespace

Result<robot_export::RobotWriteRequest> CalibrationSession::RobotWriteRequestFor(
    const std::string& session_path, const FrameRef& ref,
    const std::optional<robot_export::Override>& gate_override, const std::string& who) const {
  if (session_path != path_) {
    // The mechanism that keeps a frame of another session off the robot: only what THIS session
    // stored is written.
    return MakeError(ErrorCode::kRefused, "Nothing was written: the frame belongs to session " +
                                              FileName(session_path) +
                                              ", but the open session is " + FileName(path_) +
                                              ". Export a frame of the open session.");
  }
  const std::optional<ExportCandidate> frame = Candidate(ref);
  if (!frame) {
    return MakeError(ErrorCode::kRefused,
                     "Nothing was written: this session has no current stored " +
                         std::string(BaseMethodName(ref.method)) + " frame of run " +
                         std::to_string(ref.run) +
                         " (run the base detection of this session, step 4, first).");
  }
  const std::string file = FileName(path_);
  robot_export::RobotWriteRequest rq;
  rq.frame.actual_from_nominal = frame->actual_from_nominal;
  rq.frame.nominal_base = frame->base_from_workpiece_nominal;
  rq.frame.base_index = frame->base_index;
  rq.frame.comment = "drillcal session " + file + ", " + frame->Describe();
  rq.limits.max_translation_mm = limits().plausible_translation_mm;
  rq.limits.max_rotation_deg = limits().plausible_rotation_deg;
  rq.limits.points = frame->part_points;
  rq.override_decision = gate_override;
  rq.who = who;
  rq.frame_acceptance = frame->acceptance;
  rq.frame_description = frame->Describe() + Format(DRILLCAL_TEXT(", session %s"), file.c_str());
  return rq;
}

}  // namespace drillcal::workflow
