#include "core/workflow/session_recording.h"

#include "core/codec/json_codec.h"

#include <algorithm>

namespace drillcal::workflow {

using session::Step;

Result<std::int64_t> SessionSink::Record(Step step, const std::string& kind,
                                         const nlohmann::json& payload, const cv::Mat& image) {
  auto id = image.empty() ? writer_.AddMeasurement(step, kind, payload)
                          : writer_.AddMeasurement(step, kind, payload, image);
  if (!id) return id.error();
  ids_[step].push_back(*id);
  return *id;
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
                 const DerivedBase* derived) {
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
    session::NewResult nr;
    nr.step = Step::kBaseDetection;
    nr.method = BaseMethodName(method);
    nr.summary = codec::ToJson(s);
    nr.verdict = r.acceptance.at(method).verdict;
    nr.reasons = r.acceptance.at(method).reasons;
    nr.input_ids = derived != nullptr ? derived->inputs : sink.ids(Step::kBaseDetection);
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
  return w.MarkStepCompleted(Step::kBaseDetection, who);
}

}  // namespace drillcal::workflow
