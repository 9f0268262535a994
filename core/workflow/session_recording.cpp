#include "core/workflow/session_recording.h"

#include "core/codec/json_codec.h"
#include "core/codec/json_fields.h"
#include "core/common/format.h"
#include "core/session/measurement_kinds.h"

#include <algorithm>
#include <cmath>

namespace drillcal::codec {
template <>
struct FieldsOf<workflow::HoleTime> {
  using T = workflow::HoleTime;
  static constexpr auto fields =
      std::make_tuple(Required("id", &T::id), Optional("measurement_id", &T::measurement_id),
                      Required("duration_s", &T::duration_s));
};
template <>
struct FieldsOf<workflow::StepTime> {
  using T = workflow::StepTime;
  static constexpr auto fields = std::make_tuple(
      Required("clock", &T::clock), Optional("started_s", &T::started_s),
      Optional("completed_s", &T::completed_s), Required("duration_s", &T::duration_s),
      Optional("holes", &T::holes), Optional("after_last_hole_s", &T::after_last_hole_s));
};
}  // namespace drillcal::codec

namespace drillcal::workflow {

using session::Step;

namespace {
// The audit entry of a step's cycle time: details {"cycle_time": StepTime}.
constexpr const char* kCycleTimeKey = "cycle_time";
// The payload key of every measurement's cell time.
constexpr const char* kCellTimeKey = "cell_time_s";
}  // namespace

SessionSink::SessionSink(session::SessionWriter& writer)
    : writer_(writer),
      step_observer_(std::make_shared<const session::SessionWriter::StepObserver>(
          [this](Step step, bool completed) {
            if (!completed) StepStarted(step);
          })),
      now_s_(WallClockS) {
  writer_.SetStepObserver(step_observer_);
}

void SessionSink::UseClock(std::function<double()> now_s, std::string kind) {
  now_s_ = now_s ? std::move(now_s) : std::function<double()>(WallClockS);
  clock_ = std::move(kind);
  ++clock_generation_;
}

void SessionSink::StepStarted(Step step) {
  started_[step] = Started{now_s_(), clock_generation_};
  holes_[step].clear();
}

Result<std::int64_t> SessionSink::Record(Step step, const std::string& kind,
                                         const nlohmann::json& payload, const cv::Mat& image) {
  // The cell clock when the measurement was taken (payloads are read leniently about keys, so an
  // older drillcal reads these files too).
  const double t = now_s_();
  nlohmann::json stamped = payload;
  if (stamped.is_object()) stamped[kCellTimeKey] = t;
  auto id = image.empty() ? writer_.AddMeasurement(step, kind, stamped)
                          : writer_.AddMeasurement(step, kind, stamped, image);
  if (!id) return id.error();
  ids_[step].push_back(*id);
  if (kind == session::kinds::kHoleObservation && stamped.is_object())
    holes_[step].push_back({stamped.value("hole_id", std::string()), *id, t});
  return *id;
}

std::optional<StepTime> SessionSink::StepTimeSoFar(Step step) {
  const auto it = started_.find(step);
  if (it == started_.end() || it->second.clock_generation != clock_generation_) return std::nullopt;
  StepTime st;
  st.clock = clock_;
  st.started_s = it->second.t_s;
  st.completed_s = now_s_();
  st.duration_s = st.completed_s - st.started_s;
  double previous = st.started_s;
  for (const HoleStamp& h : holes_[step]) {
    st.holes.push_back({h.id, h.measurement_id, h.t_s - previous});
    previous = h.t_s;
  }
  if (!st.holes.empty()) st.after_last_hole_s = st.completed_s - previous;
  return st;
}

Status SessionSink::StoreStepTime(Step step, const std::string& who) {
  const std::optional<StepTime> st = StepTimeSoFar(step);
  if (!st) return Ok{};
  const std::string what = Format(
      "%s took %.1f s (%s)", session::InfoOf(step).title, st->duration_s,
      st->clock == "modelled" ? "the virtual cell's modelled cycle time" : "measured wall time");
  auto a = writer_.Audit(who, step, what, {{kCycleTimeKey, codec::detail::Write(*st)}});
  if (!a) return a.error();
  started_.erase(step);
  holes_.erase(step);
  return Ok{};
}

SessionTimes StoredSessionTimes(const std::vector<session::AuditRecord>& audit) {
  SessionTimes out;
  for (const session::AuditRecord& a : audit) {  // oldest first: a newer entry replaces
    if (!a.step || !a.details.is_object() || !a.details.contains(kCycleTimeKey)) continue;
    StepTime st;
    try {
      codec::detail::Read(a.details.at(kCycleTimeKey), st);
    } catch (const std::exception&) {
      continue;  // not one this drillcal can read: not recorded
    }
    if (!std::isfinite(st.duration_s) || st.duration_s < 0) continue;
    out.steps[*a.step] = std::move(st);
  }
  for (const auto& [step, st] : out.steps) {
    out.total_s += st.duration_s;
    if (out.clock.empty()) {
      out.clock = st.clock;
    } else if (out.clock != st.clock) {
      out.clock = "mixed";
    }
  }
  return out;
}

void SessionSink::Adopt(Step step, const std::vector<std::int64_t>& ids) {
  std::vector<std::int64_t> merged;
  for (const std::int64_t id : ids)
    if (std::find(merged.begin(), merged.end(), id) == merged.end()) merged.push_back(id);
  for (const std::int64_t id : ids_[step])
    if (std::find(merged.begin(), merged.end(), id) == merged.end()) merged.push_back(id);
  ids_[step] = std::move(merged);
}

namespace {
Status Store(session::SessionWriter& w, SessionSink& sink, Step step, const std::string& method,
             const nlohmann::json& options, const nlohmann::json& summary, const Acceptance& acc,
             const std::string& who) {
  auto r = w.AddResult(step, method, options, summary, acc, sink.ids(step), who);
  if (!r) return r.error();
  if (auto s = sink.StoreStepTime(step, who); !s) return s;
  return w.MarkStepCompleted(step, who);
}
}  // namespace

Status StorePosition(session::SessionWriter& w, SessionSink& sink, const PositionStepResult& r,
                     const std::string& who) {
  // Per identified hole: its fitted ellipse, centre uncertainty and identification residual, so a
  // resumed or reviewed session shows the same table and overlay as the live one.
  nlohmann::json holes = nlohmann::json::array();
  for (const auto& [id, index] : r.identification.detection_index) {
    if (index < 0 || index >= static_cast<int>(r.capture.detection.holes.size())) continue;
    const DetectedHole& h = r.capture.detection.holes[index];
    nlohmann::json e = {{"id", id},
                        {"centre_px", {h.centre_px.x(), h.centre_px.y()}},
                        {"semi_major_px", h.semi_major_px},
                        {"semi_minor_px", h.semi_minor_px},
                        {"angle_deg", h.angle_deg},
                        {"sigma_px", h.sigma_px}};
    if (auto res = r.identification.residuals_px.find(id);
        res != r.identification.residuals_px.end())
      e["residual_px"] = {res->second.x(), res->second.y()};
    holes.push_back(e);
  }
  nlohmann::json summary = {{"scale", codec::ToJson(r.scale)},
                            {"position", codec::ToJson(r.position)},
                            {"identification",
                             {{"rms_px", r.identification.rms_px},
                              {"rotation_deg", r.identification.rotation_deg},
                              {"missing_ids", r.identification.missing_ids},
                              {"warnings", r.identification.warnings},
                              {"holes", holes}}}};
  return Store(w, sink, Step::kPositionCalibration, "plate_scale+position",
               nlohmann::json::object(), summary, r.acceptance, who);
}

Status StoreDirection(session::SessionWriter& w, SessionSink& sink, const DirectionStepResult& r,
                      const std::string& who) {
  nlohmann::json moves = nlohmann::json::array();
  for (const auto& m : r.moves) moves.push_back(codec::ToJson(m));
  nlohmann::json summary = {{"summary", codec::ToJson(r.summary)},
                            {"plate_only", codec::ToJson(r.plate_only)},
                            {"sighting_used", r.sighting_used},
                            {"moves", moves}};
  return Store(w, sink, Step::kDirectionCalibration, r.sighting_used ? "moves+sighting" : "moves",
               nlohmann::json::object(), summary, r.acceptance, who);
}

Status StoreLaser(session::SessionWriter& w, SessionSink& sink, const LaserStepResult& r,
                  const std::string& who) {
  return Store(w, sink, Step::kLaserCalibration, "lsq_slope", nlohmann::json::object(),
               codec::ToJson(r.summary), r.acceptance, who);
}

Status StoreLaserZero(session::SessionWriter& w, SessionSink& sink, const LaserZeroStepResult& r,
                      const std::string& who) {
  return Store(w, sink, Step::kLaserZeroing, "mean", nlohmann::json::object(),
               codec::ToJson(r.summary), r.acceptance, who);
}

Status StoreBase(session::SessionWriter& w, SessionSink& sink, const BaseStepResult& r,
                 const std::string& who, std::map<BaseMethod, std::int64_t>* result_ids,
                 const DerivedBase* derived, const StoredZone* zone) {
  // The session's verdict and the default of a re-solve are its newest base-detection result, so
  // the primary frame (the one exported) is stored last: least squares when it was solved, else
  // direct, else two-hole.
  std::vector<BaseMethod> order;
  for (const auto& [method, s] : r.frames) order.push_back(method);
  const auto rank = [](BaseMethod m) {
    return m == BaseMethod::kLeastSquares ? 2 : m == BaseMethod::kDirect ? 1 : 0;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](BaseMethod a, BaseMethod b) { return rank(a) < rank(b); });
  for (const BaseMethod method : order) {
    const BaseDetectionSummary& s = r.frames.at(method);
    // The options the frame was solved with and the limits it was judged by (the layout
    // session::StoredBaseRunOf reads back).
    nlohmann::json options = codec::ToJson(r.options.at(method));
    options["acceptance_limits"] = codec::ToJson(r.limits);
    if (!r.excluded.empty()) options["excluded_holes"] = r.excluded;
    if (zone != nullptr)
      options["zone"] = {
          {"index", zone->index}, {"name", zone->name}, {"base_index", zone->base_index}};
    session::NewResult nr;
    nr.step = Step::kBaseDetection;
    nr.method = BaseMethodName(method);
    nr.summary = codec::ToJson(s);
    nr.verdict = r.acceptance.at(method).verdict;
    nr.reasons = r.acceptance.at(method).reasons;
    nr.input_ids = derived != nullptr                         ? derived->inputs
                   : zone != nullptr && !zone->inputs.empty() ? zone->inputs
                                                              : sink.ids(Step::kBaseDetection);
    nr.created_by = who;
    if (derived != nullptr) {
      if (derived->derived_from > 0) nr.derived_from = derived->derived_from;
      options["change"] = derived->change;
    }
    nr.options = std::move(options);
    auto id = w.AddResult(nr);
    if (!id) return id.error();
    if (result_ids != nullptr) (*result_ids)[method] = *id;
  }
  for (const auto& [method, why] : r.errors) {
    if (auto a = w.Audit(who, Step::kBaseDetection,
                         std::string(BaseMethodName(method)) + " could not be solved: " + why);
        !a)
      return a.error();
  }
  // The zones of one step 4 complete it together, with the last one.
  if (zone != nullptr && !zone->last) return Ok{};
  // A re-solve of a stored run measures nothing new (or one hole again): the run keeps the cycle
  // time it was measured in.
  if (derived == nullptr) {
    if (auto s = sink.StoreStepTime(Step::kBaseDetection, who); !s) return s;
  }
  return w.MarkStepCompleted(Step::kBaseDetection, who);
}

Result<std::optional<StoredZone>> StoredZoneOf(const nlohmann::json& options,
                                               const std::string& of) {
  if (!options.is_object() || !options.contains("zone")) return std::optional<StoredZone>();
  const nlohmann::json& z = options["zone"];
  if (!z.is_object() || !z.contains("index") || !z["index"].is_number_integer() ||
      !z.contains("name") || !z["name"].is_string() || !z.contains("base_index") ||
      !z["base_index"].is_number_integer() || z["index"].get<int>() < 0)
    return MakeError(
        ErrorCode::kParse,
        "zone of " + of + ": not {\"index\": n >= 0, \"name\": text, \"base_index\": n}");
  StoredZone out;
  out.index = z["index"].get<int>();
  out.name = z["name"].get<std::string>();
  out.base_index = z["base_index"].get<int>();
  return std::optional<StoredZone>(std::move(out));
}

}  // namespace drillcal::workflow
