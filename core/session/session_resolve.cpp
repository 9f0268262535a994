#include "core/session/session_resolve.h"

#include "core/session/json_codec.h"
#include "core/session/measurement_kinds.h"

#include <algorithm>
#include <map>

namespace drillcal::session {

Result<BaseDetectionInputs> GatherBaseDetectionInputs(const SessionReader& reader,
                                                      const std::vector<std::string>& check_ids) {
  auto all = reader.Measurements(Step::kBaseDetection);
  if (!all) return all.error();
  BaseDetectionInputs in;
  const MeasurementRecord* cal_rec = nullptr;
  const MeasurementRecord* nominal_rec = nullptr;
  std::map<std::string, const MeasurementRecord*> newest;  // hole id -> newest capture
  std::vector<std::string> order;                          // first-capture order of hole ids
  for (const auto& m : *all) {
    if (m.kind == kinds::kHeadCalibration) cal_rec = &m;
    if (m.kind == kinds::kNominalHoles) nominal_rec = &m;
    if (m.kind == kinds::kHoleObservation) {
      auto c = FromJson<HoleCapture>(m.payload, "measurement " + std::to_string(m.id));
      if (!c) return c.error();
      if (newest.count(c->hole_id)) {
        in.notes.push_back("hole " + c->hole_id + ": measurement " +
                           std::to_string(newest[c->hole_id]->id) +
                           " superseded by the re-measurement " + std::to_string(m.id));
      } else {
        order.push_back(c->hole_id);
      }
      newest[c->hole_id] = &m;
    }
  }
  if (!cal_rec) {
    return MakeError(
        ErrorCode::kNotFound,
        "the session stores no head calibration (kind 'head_calibration' in base_detection); "
        "it cannot be re-solved");
  }
  if (!nominal_rec) {
    return MakeError(
        ErrorCode::kNotFound,
        "the session stores no nominal holes (kind 'nominal_holes'); it cannot be re-solved");
  }
  if (newest.empty())
    return MakeError(ErrorCode::kNotFound, "the session has no hole observations to re-solve");
  auto cal = FromJson<HeadCalibrationSnapshot>(cal_rec->payload,
                                               "measurement " + std::to_string(cal_rec->id));
  if (!cal) return cal.error();
  if (auto v = cal->calibration.Validate(); !v.ok()) {
    return MakeError(ErrorCode::kInvalidArgument, "stored head calibration (measurement " +
                                                      std::to_string(cal_rec->id) +
                                                      "): " + v.error().message);
  }
  auto nominal = FromJson<NominalHoles>(nominal_rec->payload,
                                        "measurement " + std::to_string(nominal_rec->id));
  if (!nominal) return nominal.error();
  in.calibration = cal->calibration;
  in.nominal = nominal->holes;
  in.input_ids = {cal_rec->id, nominal_rec->id};
  for (const auto& id : check_ids) {
    auto it = std::find_if(in.nominal.begin(), in.nominal.end(),
                           [&](const Hole& h) { return h.id == id; });
    if (it == in.nominal.end()) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "check hole '" + id + "' is not a nominal hole of this session");
    }
    it->role = HoleRole::kCheck;
  }
  for (const auto& id : order) {
    const MeasurementRecord* m = newest[id];
    auto c = FromJson<HoleCapture>(m->payload, "measurement " + std::to_string(m->id));
    if (!c) return c.error();
    auto nom = std::find_if(in.nominal.begin(), in.nominal.end(),
                            [&](const Hole& h) { return h.id == id; });
    if (nom == in.nominal.end()) {
      in.notes.push_back("hole " + id + " (measurement " + std::to_string(m->id) +
                         ") has no nominal hole; not used");
      continue;
    }
    Hole h;
    h.id = id;
    h.p_mm = HoleInBase(c->observation, in.calibration);
    h.normal = c->normal;
    h.weight = nom->weight;
    h.role = nom->role;
    in.measured.push_back(h);
    in.input_ids.push_back(m->id);
  }
  std::sort(in.input_ids.begin(), in.input_ids.end());
  return in;
}

Result<BaseDetectionOptions> BaseDetectionOptionsOf(const ResultRecord& result) {
  if (result.step != Step::kBaseDetection) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "result " + std::to_string(result.id) + " is not a base detection");
  }
  auto o = FromJson<BaseDetectionOptions>(result.options,
                                          "options of result " + std::to_string(result.id));
  if (!o) return o.error();
  o->method = ParseBaseMethod(result.method).value_or(o->method);
  return *o;
}

Result<ResolveOutcome> ResolveBaseDetection(const std::string& path,
                                            const ResolveRequest& request) {
  if (auto v = request.options.Validate(); !v.ok()) return v.error();
  ResolveOutcome out;
  BaseDetectionInputs inputs;
  {
    auto reader = SessionReader::Open(path);
    if (!reader) return reader.error();
    auto gathered = GatherBaseDetectionInputs(**reader, request.check_ids);
    if (!gathered) return gathered.error();
    inputs = std::move(*gathered);
    auto previous = (*reader)->LatestResult(Step::kBaseDetection);
    if (previous) out.derived_from = previous->id;
  }
  auto summary = DetectBase(inputs.nominal, inputs.measured, request.options);
  if (!summary) return summary.error();
  out.summary = *summary;
  out.acceptance = AcceptBaseDetection(out.summary, request.limits);
  out.notes = inputs.notes;

  // Solve first, open for writing only with a result in hand (an older file is migrated here).
  auto writer = SessionWriter::Open(path, request.open);
  if (!writer) return writer.error();
  out.session_path = (*writer)->path();
  out.migrated_from = (*writer)->migrated_from();
  NewResult r;
  r.step = Step::kBaseDetection;
  r.method = BaseMethodName(request.options.method);
  // The options are stored as BaseDetectionOptions JSON (what FromJson<BaseDetectionOptions>
  // reads), with the acceptance limits and check holes of the re-solve alongside.
  r.options = ToJson(request.options);
  r.options["acceptance_limits"] = ToJson(request.limits);
  r.options["check_ids"] = request.check_ids;
  r.options["resolved"] = true;
  r.summary = ToJson(out.summary);
  r.verdict = out.acceptance.verdict;
  r.reasons = out.acceptance.reasons;
  r.input_ids = inputs.input_ids;
  r.derived_from = out.derived_from;
  r.created_by = request.who;
  auto id = (*writer)->AddResult(r);
  if (!id) return id.error();
  out.result_id = *id;
  const XyzAbc c = XyzAbcFromRigid(out.summary.actual_from_nominal);
  nlohmann::json details = {{"result_id", *id},
                            {"method", r.method},
                            {"verdict", VerdictName(out.acceptance.verdict)},
                            {"actual_from_nominal", c},
                            {"rms_mm", out.summary.rms_mm}};
  if (out.derived_from) details["derived_from"] = *out.derived_from;
  std::string what =
      "re-solved base detection with method " + r.method + " as result " + std::to_string(*id);
  if (out.derived_from) what += " (earlier result " + std::to_string(*out.derived_from) + " kept)";
  auto audit = (*writer)->Audit(request.who, Step::kBaseDetection, what, details);
  if (!audit) return audit.error();
  return out;
}

}  // namespace drillcal::session
