#include "core/plant/session_document.h"

#include "core/quality/quality_export.h"
#include "core/workflow/head_check.h"

#include <openssl/evp.h>

#include <string>
#include <utility>

namespace drillcal::plant {
namespace {

using nlohmann::json;
using session::Step;

std::string Base64(const std::vector<std::uint8_t>& bytes) {
  std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()), bytes.data(),
                                static_cast<int>(bytes.size()));
  out.resize(static_cast<size_t>(n));
  return out;
}

// A JSON array [x, y, z] (or null) as three columns prefix_x_mm, prefix_y_mm, prefix_z_mm.
void Split(json& row, const std::string& prefix, const json& v) {
  static const char* axes[] = {"_x_mm", "_y_mm", "_z_mm"};
  for (int k = 0; k < 3; ++k) {
    row[prefix + axes[k]] = (v.is_array() && v.size() == 3) ? v[static_cast<size_t>(k)] : json();
  }
}

json Or(const json& obj, const char* key) {
  return (obj.is_object() && obj.contains(key)) ? obj.at(key) : json();
}

std::string KindOf(const json& device_config) {
  const json k = Or(device_config, workflow::kSessionKindKey);
  return k.is_string() ? k.get<std::string>() : std::string("calibration");
}

// The library keeps JSON as jsonb, whose numbers are PostgreSQL numerics: they have no negative
// zero. -0.0 (a rotation of "-0" degrees, say) is published as 0.0, so that the hash is of what
// the library holds and a session read back from it has the same hash (library_session_file.h).
void PositiveZeros(json& j) {
  if (j.is_number_float()) {
    if (j.get<double>() == 0.0) j = 0.0;
  } else if (j.is_structured()) {
    for (auto& x : j) PositiveZeros(x);
  }
}

}  // namespace

std::string Sha256Hex(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &n, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < n; ++i) {
    out += hex[md[i] >> 4];
    out += hex[md[i] & 15];
  }
  return out;
}

Result<SessionDocument> BuildSessionDocument(const session::SessionContents& c, bool with_images,
                                             const SessionImages& images) {
  auto doc = quality::SessionResultJson(c);
  if (!doc) return doc.error();
  const auto& m = c.session.metadata;

  // The newest base-detection result decides the session's verdict (as in `session list`).
  json verdict, verdict_result;
  for (const auto& r : c.results) {
    if (r.step != Step::kBaseDetection) continue;
    verdict = VerdictName(r.verdict);
    verdict_result = r.id;
  }
  json finished;
  if (c.resume.complete) {
    for (const auto& e : c.step_events) {
      if (e.completed) finished = e.at_utc;  // events are in order: the last completion
    }
  }
  json planned = json::array();
  for (Step st : m.planned_steps) planned.push_back(session::StepName(st));

  json out;
  out["session"] = {{"uuid", c.session.uuid},
                    {"kind", KindOf(m.device_config)},
                    {"cell", m.cell},
                    {"workpiece", m.workpiece},
                    {"operator_name", m.operator_name},
                    {"software_version", m.software_version},
                    {"started_utc", m.created_utc},
                    {"finished_utc", finished},
                    {"complete", c.resume.complete},
                    {"status", c.resume.message},
                    {"verdict", verdict},
                    {"verdict_result_id", verdict_result},
                    {"file_schema_version", c.stored_schema_version},
                    {"planned_steps", planned},
                    {"notes", m.notes},
                    {"device_config", m.device_config},
                    {"images_included", with_images}};

  json steps = json::array();
  for (const auto& s : (*doc)["steps"]) {
    steps.push_back({{"step", s["step"]},
                     {"status", s["status"]},
                     {"completed_utc", s["completed_utc"]},
                     {"measurements", s["measurements"]},
                     {"results", s["results"]},
                     {"latest_result_id", s["latest_result_id"]},
                     {"verdict", s["verdict"]},
                     {"reasons", s["reasons"]}});
  }
  out["steps"] = steps;

  json events = json::array();
  for (const auto& e : c.step_events) {
    events.push_back({{"id", e.id},
                      {"step", session::StepName(e.step)},
                      {"completed", e.completed},
                      {"at_utc", e.at_utc},
                      {"who", e.who}});
  }
  out["step_events"] = events;

  json measurements = json::array(), imgs = json::array();
  for (const auto& x : c.measurements) {
    measurements.push_back({{"id", x.id},
                            {"step", session::StepName(x.step)},
                            {"kind", x.kind},
                            {"captured_utc", x.captured_utc},
                            {"software_version", x.software_version},
                            {"payload", x.payload},
                            {"image_bytes", x.image_bytes}});
    if (!with_images) continue;
    if (auto it = images.find(x.id); it != images.end() && !it->second.empty()) {
      imgs.push_back({{"measurement_id", x.id}, {"png_base64", Base64(it->second)}});
    }
  }
  out["measurements"] = measurements;
  out["images"] = imgs;

  json results = json::array();
  for (const auto& r : c.results) {
    results.push_back({{"id", r.id},
                       {"step", session::StepName(r.step)},
                       {"method", r.method},
                       {"created_utc", r.created_utc},
                       {"created_by", r.created_by},
                       {"software_version", r.software_version},
                       {"verdict", VerdictName(r.verdict)},
                       {"reasons", r.reasons},
                       {"options", r.options},
                       {"summary", r.summary},
                       {"input_ids", r.input_ids},
                       {"derived_from", r.derived_from ? json(*r.derived_from) : json()}});
  }
  out["results"] = results;

  // Frames and holes: the base-detection runs of the session result JSON (core/quality), so the
  // library's numbers are the export's.
  json frames = json::array(), holes = json::array();
  for (const auto& run : (*doc)["base_detection_runs"]) {
    const json& f = run["actual_from_nominal"];
    const json& unc = run["uncertainty"];
    const json sigma = Or(unc, "sigma");
    json row = {{"result_id", run["result_id"]},
                {"method", run["method"]},
                {"created_utc", run["created_utc"]},
                {"verdict", run["verdict"]},
                {"x_mm", f["x_mm"]},
                {"y_mm", f["y_mm"]},
                {"z_mm", f["z_mm"]},
                {"a_deg", f["a_deg"]},
                {"b_deg", f["b_deg"]},
                {"c_deg", f["c_deg"]},
                {"covariance", Or(unc, "covariance")},
                {"rms_mm", run["fit"]["rms_mm"]},
                {"max_mm", run["fit"]["max_mm"]},
                {"check_rms_mm", run["fit"]["check_rms_mm"]},
                {"check_max_mm", run["fit"]["check_max_mm"]},
                {"calibration_id", run["calibration_id"]},
                {"calibration_source", run["calibration_source"]}};
    for (const char* k : {"tx_mm", "ty_mm", "tz_mm", "rx_deg", "ry_deg", "rz_deg"}) {
      row[std::string("sigma_") + k] = Or(sigma, k);
    }
    frames.push_back(row);
    auto add_hole = [&](const json& h, const json& kind) {
      json hr = {{"result_id", run["result_id"]},
                 {"hole", h["id"]},
                 {"hole_kind", kind},
                 {"residual_mm", Or(h, "residual_norm_mm")},
                 {"radius95_mm", Or(h, "radius95_mm")}};
      Split(hr, "nominal", Or(h, "nominal_mm"));
      Split(hr, "measured", Or(h, "measured_mm"));
      Split(hr, "fitted", Or(h, "fitted_mm"));
      Split(hr, "residual", Or(h, "residual_mm"));
      Split(hr, "sigma", Or(h, "sigma_mm"));
      holes.push_back(hr);
    };
    for (const auto& h : run["holes"]) add_hole(h, h["kind"]);
    for (const auto& h : run["program_holes"]) add_hole(h, "program");
  }
  out["frames"] = frames;
  out["holes"] = holes;

  json audit = json::array();
  for (const auto& a : (*doc)["audit"]) {
    audit.push_back({{"id", a["id"]},
                     {"at_utc", a["at_utc"]},
                     {"who", a["who"]},
                     {"step", a["step"]},
                     {"what", a["what"]},
                     {"details", a["details"]}});
  }
  out["audit"] = audit;
  out["counts"] = {{"steps", steps.size()},
                   {"step_events", events.size()},
                   {"measurements", measurements.size()},
                   {"images", imgs.size()},
                   {"results", results.size()},
                   {"frames", frames.size()},
                   {"holes", holes.size()},
                   {"audit", audit.size()}};
  out["document"] = *doc;
  PositiveZeros(out);

  SessionDocument d;
  d.uuid = c.session.uuid;
  d.source_path = c.path;
  // Not-UTF-8 text typed into an old file is published as U+FFFD rather than refused.
  d.content_hash = Sha256Hex(out.dump(-1, ' ', false, json::error_handler_t::replace));
  d.content = std::move(out);
  return d;
}

Result<SessionDocument> ReadSessionDocument(const std::string& path,
                                            const PublishOptions& options) {
  auto contents = session::SessionReader::ReadAll(path);
  if (!contents) return contents.error();
  SessionImages images;
  if (options.include_images) {
    auto reader = session::SessionReader::Open(path);
    if (!reader) return reader.error();
    for (const auto& m : contents->measurements) {
      if (m.image_bytes <= 0) continue;
      auto png = (*reader)->Image(m.id);
      if (!png) return png.error();
      images[m.id] = std::move(*png);
    }
  }
  return BuildSessionDocument(*contents, options.include_images, images);
}

}  // namespace drillcal::plant
