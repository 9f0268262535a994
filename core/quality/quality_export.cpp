#include "core/quality/quality_export.h"

#include "core/basedetect/base_detection.h"
#include "core/codec/json_codec.h"
#include "core/common/format.h"
#include "core/common/text.h"
#include "core/geometry/pose.h"
#include "core/session/measurement_kinds.h"
#include "core/session/session_resolve.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <system_error>

namespace drillcal::quality {
namespace {

using session::MeasurementRecord;
using session::ResultRecord;
using session::SessionContents;
using session::Step;

// What one stored base-detection result is, decoded for both exports.
struct HoleRow {
  std::string id;
  std::string kind;  // fit | check | excluded | program
  std::optional<Eigen::Vector3d> nominal, measured, fitted, residual;
  std::optional<double> residual_norm, normalised, p_value;
  std::optional<Eigen::Vector3d> sigma;  // 1 sigma per axis, mm
  std::optional<double> sigma_norm, radius95;
  std::string uncertainty_source;  // measured_hole | predicted_error | none
};

struct Run {
  const ResultRecord* record = nullptr;
  BaseDetectionSummary summary;
  std::optional<BaseDetectionOptions> options;
  std::optional<std::int64_t> calibration_id;
  std::string calibration_source;
  std::vector<HoleRow> holes;
};

// The measurement of `kind` the result used (the newest among its inputs); else the newest one
// stored before the result's newest input; else the newest of the session.
const MeasurementRecord* InputOfKind(const SessionContents& c, const ResultRecord& r,
                                     const char* kind) {
  const MeasurementRecord* best = nullptr;
  for (const auto& m : c.measurements) {
    if (m.kind != kind) continue;
    if (std::find(r.input_ids.begin(), r.input_ids.end(), m.id) != r.input_ids.end()) {
      if (!best || m.id > best->id) best = &m;
    }
  }
  if (best) return best;
  const std::int64_t newest_input =
      r.input_ids.empty() ? 0 : *std::max_element(r.input_ids.begin(), r.input_ids.end());
  for (const auto& m : c.measurements) {
    if (m.kind != kind) continue;
    if (newest_input > 0 && m.id > newest_input) continue;
    if (!best || m.id > best->id) best = &m;
  }
  return best;
}

// Per-axis 1 sigma of each measured hole the solve assumed: the hole covariance of the budget when
// the result has one, else the typed-in hole_sigma_mm when > 0.
std::map<std::string, Eigen::Vector3d> HoleSigmas(const std::optional<BaseDetectionOptions>& o,
                                                  const BaseDetectionSummary& s) {
  std::map<std::string, Eigen::Vector3d> out;
  if (!o) return out;
  if (o->hole_covariance && o->hole_covariance->Validate().ok()) {
    const Eigen::MatrixXd total = o->hole_covariance->Total();
    for (size_t i = 0; i < o->hole_covariance->ids.size(); ++i) {
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Index row = static_cast<Eigen::Index>(3 * i) + k;
        v[k] = std::sqrt(std::max(0.0, total(row, row)));
      }
      out[o->hole_covariance->ids[i]] = v;
    }
    return out;
  }
  if (o->hole_sigma_mm > 0) {
    auto add = [&](const std::vector<HoleResidual>& list) {
      for (const auto& r : list) out[r.id] = Eigen::Vector3d::Constant(o->hole_sigma_mm);
    };
    add(s.residuals);
    add(s.check_residuals);
    add(s.excluded_residuals);
  }
  return out;
}

Result<std::vector<Run>> DecodeRuns(const SessionContents& c) {
  std::vector<Run> runs;
  for (const auto& r : c.results) {
    if (r.step != Step::kBaseDetection) continue;
    const std::string what = "'" + c.path + "' result " + std::to_string(r.id);
    auto sum = codec::FromJson<BaseDetectionSummary>(r.summary, what + " summary");
    if (!sum) return MakeError(ErrorCode::kCorrupt, sum.error().message);
    Run run;
    run.record = &r;
    run.summary = *sum;
    if (auto o = session::BaseDetectionOptionsOf(r)) run.options = *o;

    std::map<std::string, Eigen::Vector3d> nominal;
    if (const MeasurementRecord* m = InputOfKind(c, r, session::kinds::kNominalHoles)) {
      auto nom = codec::FromJson<session::NominalHoles>(m->payload, what + " nominal holes");
      if (!nom) return MakeError(ErrorCode::kCorrupt, nom.error().message);
      for (const auto& h : nom->holes) nominal[h.id] = h.p_mm;
    }
    if (const MeasurementRecord* m = InputOfKind(c, r, session::kinds::kHeadCalibration)) {
      run.calibration_id = m->id;
      if (auto snap = codec::FromJson<session::HeadCalibrationSnapshot>(m->payload)) {
        run.calibration_source = snap->source;
      }
    }
    const auto sigmas = HoleSigmas(run.options, run.summary);
    const Rigid3& C = run.summary.actual_from_nominal;
    auto add = [&](const std::vector<HoleResidual>& list, const char* kind) {
      for (const auto& h : list) {
        HoleRow row;
        row.id = h.id;
        row.kind = kind;
        if (auto it = nominal.find(h.id); it != nominal.end()) {
          row.nominal = it->second;
          row.fitted = C * it->second;
          row.measured = *row.fitted + h.d_mm;
        }
        row.residual = h.d_mm;
        row.residual_norm = h.norm_mm;
        row.normalised = h.normalised;
        row.p_value = h.p_value;
        if (auto it = sigmas.find(h.id); it != sigmas.end()) {
          row.sigma = it->second;
          row.uncertainty_source = "measured_hole";
        } else {
          row.uncertainty_source = "none";
        }
        run.holes.push_back(std::move(row));
      }
    };
    add(run.summary.residuals, "fit");
    add(run.summary.check_residuals, "check");
    add(run.summary.excluded_residuals, "excluded");
    for (size_t i = 0; i < run.summary.target_errors.size(); ++i) {
      const TargetError& t = run.summary.target_errors[i];
      HoleRow row;
      row.id = "program hole " + std::to_string(i + 1);
      row.kind = "program";
      row.nominal = t.p_nominal_mm;
      row.fitted = C * t.p_nominal_mm;
      row.sigma = t.sigma_xyz_mm;
      row.sigma_norm = t.sigma_norm_mm;
      row.radius95 = t.radius95_mm;
      row.uncertainty_source = "predicted_error";
      run.holes.push_back(std::move(row));
    }
    runs.push_back(std::move(run));
  }
  return runs;
}

// ----------------------------------------------------------------------------------- CSV
std::string Number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string Field(const std::string& s) {
  const bool quote = s.find_first_of(",\"\r\n") != std::string::npos ||
                     (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.back() == ' ' ||
                                     s.back() == '\t' || s.front() == '#'));
  if (!quote) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
  return out;
}

void AddVector(std::vector<std::string>& f, const std::optional<Eigen::Vector3d>& v) {
  for (int k = 0; k < 3; ++k) f.push_back(v ? Number((*v)[k]) : "");
}

std::string Opt(const std::optional<double>& v) { return v ? Number(*v) : ""; }

// ----------------------------------------------------------------------------------- JSON
nlohmann::json Vec(const std::optional<Eigen::Vector3d>& v) {
  if (!v) return nullptr;
  return nlohmann::json::array({(*v)[0], (*v)[1], (*v)[2]});
}

nlohmann::json OptJson(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json FrameJson(const Rigid3& c) {
  const XyzAbc p = XyzAbcFromRigid(c);
  nlohmann::json m = nlohmann::json::array();
  const Eigen::Matrix4d mat = c.matrix();
  for (int i = 0; i < 4; ++i) {
    m.push_back(nlohmann::json::array({mat(i, 0), mat(i, 1), mat(i, 2), mat(i, 3)}));
  }
  return {{"x_mm", p.x},  {"y_mm", p.y},  {"z_mm", p.z}, {"a_deg", p.a},
          {"b_deg", p.b}, {"c_deg", p.c}, {"matrix", m}};
}

nlohmann::json RunJson(const Run& run) {
  const ResultRecord& r = *run.record;
  const BaseDetectionSummary& s = run.summary;
  nlohmann::json unc = {{"covariance", nullptr},
                        {"sigma", nullptr},
                        {"hole_sigma_mm", run.options ? nlohmann::json(run.options->hole_sigma_mm)
                                                      : nlohmann::json(nullptr)},
                        {"hole_covariance", run.options && run.options->hole_covariance}};
  if (s.covariance) {
    const auto& cov = *s.covariance;
    nlohmann::json rows = nlohmann::json::array();
    for (int i = 0; i < 6; ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (int k = 0; k < 6; ++k) row.push_back(cov(i, k));
      rows.push_back(row);
    }
    unc["covariance"] = rows;
    auto sd = [&](int i) { return std::sqrt(std::max(0.0, cov(i, i))); };
    unc["sigma"] = {{"tx_mm", sd(0)},  {"ty_mm", sd(1)},  {"tz_mm", sd(2)},
                    {"rx_deg", sd(3)}, {"ry_deg", sd(4)}, {"rz_deg", sd(5)}};
  }
  nlohmann::json holes = nlohmann::json::array(), program = nlohmann::json::array();
  for (const auto& h : run.holes) {
    if (h.kind == "program") {
      program.push_back({{"id", h.id},
                         {"nominal_mm", Vec(h.nominal)},
                         {"fitted_mm", Vec(h.fitted)},
                         {"sigma_mm", Vec(h.sigma)},
                         {"sigma_norm_mm", OptJson(h.sigma_norm)},
                         {"radius95_mm", OptJson(h.radius95)}});
    } else {
      holes.push_back({{"id", h.id},
                       {"kind", h.kind},
                       {"nominal_mm", Vec(h.nominal)},
                       {"measured_mm", Vec(h.measured)},
                       {"fitted_mm", Vec(h.fitted)},
                       {"residual_mm", Vec(h.residual)},
                       {"residual_norm_mm", OptJson(h.residual_norm)},
                       {"normalised", OptJson(h.normalised)},
                       {"p_value", OptJson(h.p_value)},
                       {"sigma_mm", Vec(h.sigma)}});
    }
  }
  nlohmann::json test = nullptr;
  if (s.residual_test) {
    test = {{"chi_square", s.residual_test->chi_square},
            {"dof", s.residual_test->dof},
            {"variance_factor", s.residual_test->variance_factor},
            {"p_value", s.residual_test->p_value}};
  }
  return {
      {"result_id", r.id},
      {"method", BaseMethodName(s.method)},
      {"created_utc", r.created_utc},
      {"created_by", r.created_by},
      {"software_version", r.software_version},
      {"verdict", VerdictName(r.verdict)},
      {"reasons", r.reasons},
      {"derived_from", r.derived_from ? nlohmann::json(*r.derived_from) : nlohmann::json(nullptr)},
      {"calibration_id",
       run.calibration_id ? nlohmann::json(*run.calibration_id) : nlohmann::json(nullptr)},
      {"calibration_source", run.calibration_source},
      {"actual_from_nominal", FrameJson(s.actual_from_nominal)},
      {"fit",
       {{"fit_ids", s.fit_ids},
        {"rms_mm", s.rms_mm},
        {"max_mm", s.max_mm},
        {"check_rms_mm", s.check_rms_mm},
        {"check_max_mm", s.check_max_mm}}},
      {"uncertainty", unc},
      {"residual_test", test},
      {"holes", holes},
      {"program_holes", program},
      {"warnings", s.warnings}};
}

}  // namespace

const std::vector<std::string>& QualityCsvColumns() {
  static const std::vector<std::string> columns = {"session_uuid",   "cell",
                                                   "workpiece",      "operator",
                                                   "result_id",      "method",
                                                   "time_utc",       "verdict",
                                                   "hole",           "hole_kind",
                                                   "nominal_x_mm",   "nominal_y_mm",
                                                   "nominal_z_mm",   "measured_x_mm",
                                                   "measured_y_mm",  "measured_z_mm",
                                                   "fitted_x_mm",    "fitted_y_mm",
                                                   "fitted_z_mm",    "residual_x_mm",
                                                   "residual_y_mm",  "residual_z_mm",
                                                   "residual_mm",    "residual_normalised",
                                                   "residual_p",     "sigma_x_mm",
                                                   "sigma_y_mm",     "sigma_z_mm",
                                                   "radius95_mm",    "uncertainty_source",
                                                   "calibration_id", "calibration_source"};
  return columns;
}

Result<std::string> QualityCsv(const SessionContents& c) {
  auto runs = DecodeRuns(c);
  if (!runs) return runs.error();
  const auto& m = c.session.metadata;
  std::string out;
  auto line = [&](const std::vector<std::string>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) {
      if (i) out += ',';
      out += Field(fields[i]);
    }
    out += "\r\n";
  };
  line(QualityCsvColumns());
  for (const Run& run : *runs) {
    for (const HoleRow& h : run.holes) {
      std::vector<std::string> f = {c.session.uuid,
                                    m.cell,
                                    m.workpiece,
                                    m.operator_name,
                                    std::to_string(run.record->id),
                                    BaseMethodName(run.summary.method),
                                    run.record->created_utc,
                                    VerdictName(run.record->verdict),
                                    h.id,
                                    h.kind};
      AddVector(f, h.nominal);
      AddVector(f, h.measured);
      AddVector(f, h.fitted);
      AddVector(f, h.residual);
      f.push_back(Opt(h.residual_norm));
      f.push_back(Opt(h.normalised));
      f.push_back(Opt(h.p_value));
      AddVector(f, h.sigma);
      f.push_back(Opt(h.radius95));
      f.push_back(h.uncertainty_source);
      f.push_back(run.calibration_id ? std::to_string(*run.calibration_id) : "");
      f.push_back(run.calibration_source);
      line(f);
    }
  }
  return out;
}

Result<nlohmann::json> SessionResultJson(const SessionContents& c) {
  auto runs = DecodeRuns(c);
  if (!runs) return runs.error();
  const auto& m = c.session.metadata;
  nlohmann::json planned = nlohmann::json::array();
  for (Step st : m.planned_steps) planned.push_back(session::StepName(st));

  nlohmann::json steps = nlohmann::json::array();
  const std::vector<Step>& list = m.planned_steps.empty() ? session::AllSteps() : m.planned_steps;
  for (Step st : list) {
    std::string status = "not_started";
    nlohmann::json completed = nullptr;
    for (const auto& e : c.step_events) {
      if (e.step != st) continue;
      status = e.completed ? "completed" : "started";
      completed = e.completed ? nlohmann::json(e.at_utc) : nlohmann::json(nullptr);
    }
    int measurements = 0, results = 0;
    for (const auto& x : c.measurements) measurements += x.step == st;
    const ResultRecord* latest = nullptr;
    for (const auto& x : c.results) {
      if (x.step != st) continue;
      ++results;
      latest = &x;
    }
    steps.push_back(
        {{"step", session::StepName(st)},
         {"status", status},
         {"completed_utc", completed},
         {"measurements", measurements},
         {"results", results},
         {"latest_result_id", latest ? nlohmann::json(latest->id) : nlohmann::json(nullptr)},
         {"verdict",
          latest ? nlohmann::json(VerdictName(latest->verdict)) : nlohmann::json(nullptr)},
         {"reasons", latest ? nlohmann::json(latest->reasons) : nlohmann::json::array()}});
  }
  nlohmann::json jr = nlohmann::json::array();
  for (const Run& run : *runs) jr.push_back(RunJson(run));
  nlohmann::json ja = nlohmann::json::array();
  for (const auto& x : c.audit) {
    ja.push_back(
        {{"id", x.id},
         {"at_utc", x.at_utc},
         {"who", x.who},
         {"step", x.step ? nlohmann::json(session::StepName(*x.step)) : nlohmann::json(nullptr)},
         {"what", x.what},
         {"details", x.details.is_object() ? x.details : nlohmann::json{{"value", x.details}}}});
  }
  return nlohmann::json{{"format", kSessionResultFormat},
                        {"format_version", kSessionResultFormatVersion},
                        {"session",
                         {{"uuid", c.session.uuid},
                          {"schema_version", c.stored_schema_version},
                          {"created_utc", m.created_utc},
                          {"cell", m.cell},
                          {"workpiece", m.workpiece},
                          {"operator", m.operator_name},
                          {"software_version", m.software_version},
                          {"planned_steps", planned},
                          {"notes", m.notes},
                          {"complete", c.resume.complete},
                          {"status", c.resume.message}}},
                        {"steps", steps},
                        {"base_detection_runs", jr},
                        {"audit", ja}};
}

Result<std::string> QualityCsvOfFile(const std::string& session_path) {
  auto all = session::SessionReader::ReadAll(session_path);
  if (!all) return all.error();
  return QualityCsv(*all);
}

Result<nlohmann::json> SessionResultJsonOfFile(const std::string& session_path) {
  auto all = session::SessionReader::ReadAll(session_path);
  if (!all) return all.error();
  return SessionResultJson(*all);
}

Status WriteFileAtomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::random_device rd;
  const fs::path tmp =
      target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(rd()));
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f)
      return MakeError(ErrorCode::kIo,
                       Format(DRILLCAL_TEXT("'%s' cannot be written"), path.c_str()));
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.flush();
    if (!f) {
      f.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      return MakeError(ErrorCode::kIo,
                       Format(DRILLCAL_TEXT("'%s' cannot be written (disk full?)"), path.c_str()));
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    return MakeError(
        ErrorCode::kIo,
        Format(DRILLCAL_TEXT("'%s' cannot be written: "), path.c_str()) + ec.message());
  }
  return Ok{};
}

}  // namespace drillcal::quality
