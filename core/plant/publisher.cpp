#include "core/plant/publisher.h"

#include "core/plant/plant_schema.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <string>
#include <utility>
#include <vector>

namespace drillcal::plant {
namespace {

using Columns = std::vector<std::pair<const char*, const char*>>;  // name, SQL type

const Columns& SessionColumns() {
  static const Columns c = {{"kind", "text"},
                            {"cell", "text"},
                            {"workpiece", "text"},
                            {"operator_name", "text"},
                            {"software_version", "text"},
                            {"started_utc", "timestamptz"},
                            {"finished_utc", "timestamptz"},
                            {"complete", "boolean"},
                            {"status", "text"},
                            {"verdict", "text"},
                            {"verdict_result_id", "bigint"},
                            {"file_schema_version", "integer"},
                            {"planned_steps", "text[]"},
                            {"notes", "text"},
                            {"device_config", "jsonb"},
                            {"images_included", "boolean"}};
  return c;
}

// One child table: its name, the document's array and its columns (without session_uuid).
struct ChildTable {
  const char* table;
  Columns columns;
};

const std::vector<ChildTable>& ChildTables() {
  static const std::vector<ChildTable> t = {
      {"steps",
       {{"step", "text"},
        {"status", "text"},
        {"completed_utc", "timestamptz"},
        {"measurements", "integer"},
        {"results", "integer"},
        {"latest_result_id", "bigint"},
        {"verdict", "text"},
        {"reasons", "jsonb"}}},
      {"step_events",
       {{"id", "bigint"},
        {"step", "text"},
        {"completed", "boolean"},
        {"at_utc", "timestamptz"},
        {"who", "text"}}},
      {"measurements",
       {{"id", "bigint"},
        {"step", "text"},
        {"kind", "text"},
        {"captured_utc", "timestamptz"},
        {"software_version", "text"},
        {"payload", "jsonb"},
        {"image_bytes", "bigint"}}},
      {"images", {{"measurement_id", "bigint"}, {"png_base64", "text"}}},
      {"results",
       {{"id", "bigint"},
        {"step", "text"},
        {"method", "text"},
        {"created_utc", "timestamptz"},
        {"created_by", "text"},
        {"software_version", "text"},
        {"verdict", "text"},
        {"reasons", "jsonb"},
        {"options", "jsonb"},
        {"summary", "jsonb"},
        {"input_ids", "jsonb"},
        {"derived_from", "bigint"}}},
      {"frames",
       {{"result_id", "bigint"},
        {"method", "text"},
        {"created_utc", "timestamptz"},
        {"verdict", "text"},
        {"x_mm", "double precision"},
        {"y_mm", "double precision"},
        {"z_mm", "double precision"},
        {"a_deg", "double precision"},
        {"b_deg", "double precision"},
        {"c_deg", "double precision"},
        {"sigma_tx_mm", "double precision"},
        {"sigma_ty_mm", "double precision"},
        {"sigma_tz_mm", "double precision"},
        {"sigma_rx_deg", "double precision"},
        {"sigma_ry_deg", "double precision"},
        {"sigma_rz_deg", "double precision"},
        {"covariance", "jsonb"},
        {"rms_mm", "double precision"},
        {"max_mm", "double precision"},
        {"check_rms_mm", "double precision"},
        {"check_max_mm", "double precision"},
        {"calibration_id", "bigint"},
        {"calibration_source", "text"}}},
      {"holes",
       {{"result_id", "bigint"},
        {"hole", "text"},
        {"hole_kind", "text"},
        {"nominal_x_mm", "double precision"},
        {"nominal_y_mm", "double precision"},
        {"nominal_z_mm", "double precision"},
        {"measured_x_mm", "double precision"},
        {"measured_y_mm", "double precision"},
        {"measured_z_mm", "double precision"},
        {"fitted_x_mm", "double precision"},
        {"fitted_y_mm", "double precision"},
        {"fitted_z_mm", "double precision"},
        {"residual_x_mm", "double precision"},
        {"residual_y_mm", "double precision"},
        {"residual_z_mm", "double precision"},
        {"residual_mm", "double precision"},
        {"sigma_x_mm", "double precision"},
        {"sigma_y_mm", "double precision"},
        {"sigma_z_mm", "double precision"},
        {"radius95_mm", "double precision"}}},
      {"audit",
       {{"id", "bigint"},
        {"at_utc", "timestamptz"},
        {"who", "text"},
        {"step", "text"},
        {"what", "text"},
        {"details", "jsonb"}}},
  };
  return t;
}

std::string Names(const Columns& c, const char* prefix) {
  std::string s;
  for (const auto& [name, type] : c) {
    if (!s.empty()) s += ", ";
    s += prefix;
    s += name;
  }
  return s;
}

std::string Definition(const Columns& c) {
  std::string s;
  for (const auto& [name, type] : c) {
    if (!s.empty()) s += ", ";
    s += std::string(name) + " " + type;
  }
  return s;
}

// INSERT INTO drillcal.<table> (session_uuid, cols) SELECT $1, x.cols FROM jsonb_to_recordset($2).
std::string ChildInsert(const ChildTable& t) {
  const std::string table = t.table;
  if (table == "images") {
    return "INSERT INTO drillcal.images (session_uuid, measurement_id, png) SELECT $1::uuid, "
           "x.measurement_id, decode(x.png_base64, 'base64') FROM jsonb_to_recordset($2::jsonb) "
           "AS x(" +
           Definition(t.columns) + ")";
  }
  return "INSERT INTO drillcal." + table + " (session_uuid, " + Names(t.columns, "") +
         ") SELECT $1::uuid, " + Names(t.columns, "x.") +
         " FROM jsonb_to_recordset($2::jsonb) AS x(" + Definition(t.columns) + ")";
}

std::string Dump(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

const char* PublishOutcomeName(PublishOutcome o) {
  switch (o) {
    case PublishOutcome::kInserted:
      return "inserted";
    case PublishOutcome::kUnchanged:
      return "unchanged";
    case PublishOutcome::kReplaced:
      return "replaced";
  }
  return "?";
}

std::string LocalHostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

Result<PublishOutcome> PublishSession(PgConnection& db, const SessionDocument& doc,
                                      const std::string& source_host, const PublishHook& hook) {
  if (auto m = ApplyMigrations(db); !m) return m.error();
  auto stage = [&](const char* name) {
    if (hook) hook(name);
  };
  if (auto s = db.Run("BEGIN"); !s) return s.error();
  auto fail = [&](Error e) -> Error {
    if (db.ok()) (void)db.Run("ROLLBACK");
    e.message = "publishing session " + doc.uuid + ": " + e.message;
    return e;
  };
  const std::string uuid = doc.uuid;
  const std::string row = Dump(doc.content.at("session"));
  const std::string counts = Dump(doc.content.at("counts"));
  const std::string document = Dump(doc.content.at("document"));
  const Columns& sc = SessionColumns();

  stage("sessions");
  auto inserted = db.Exec(
      "INSERT INTO drillcal.sessions (uuid, content_hash, source_host, source_path, counts, "
      "document, " +
          Names(sc, "") + ") SELECT $1::uuid, $2, $3, $4, $5::jsonb, $6::jsonb, " +
          Names(sc, "x.") + " FROM jsonb_to_record($7::jsonb) AS x(" + Definition(sc) +
          ") ON CONFLICT (uuid) DO NOTHING RETURNING 1",
      {uuid, doc.content_hash, source_host, doc.source_path, counts, document, row});
  if (!inserted) return fail(inserted.error());
  PublishOutcome outcome = PublishOutcome::kInserted;
  if (inserted->rows() == 0) {
    // Known: the row is locked until commit, so two publishers of one session take turns.
    auto known = db.Exec(
        "SELECT content_hash, counts::text FROM drillcal.sessions WHERE uuid = $1::uuid FOR "
        "UPDATE",
        {uuid});
    if (!known) return fail(known.error());
    if (known->rows() == 1 && known->Text(0, 0) == doc.content_hash) {
      if (auto s = db.Run("ROLLBACK"); !s) return s.error();
      return PublishOutcome::kUnchanged;
    }
    // A session only grows (nothing measured is ever deleted): a copy with fewer rows than the
    // library holds is an older copy (a stale file elsewhere) and does not replace the newer one.
    // Images are left out: whether they are published is a setting.
    if (known->rows() == 1) {
      const nlohmann::json stored = nlohmann::json::parse(known->Text(0, 1), nullptr, false);
      const nlohmann::json& now = doc.content.at("counts");
      if (stored.is_object()) {
        for (const auto& [table, n] : stored.items()) {
          if (table == "images" || !n.is_number_integer() || !now.contains(table) ||
              !now[table].is_number_integer() || now[table].get<long>() >= n.get<long>())
            continue;
          return fail(MakeError(
              ErrorCode::kRefused,
              "the library holds a newer copy of this session (" + table + ": " +
                  std::to_string(n.get<long>()) + " there, " +
                  std::to_string(now[table].get<long>()) +
                  " in this file): an older copy does not replace it; publish the newest file"));
        }
      }
    }
    outcome = PublishOutcome::kReplaced;
    stage("replace");
    std::string set;
    for (const auto& [name, type] : sc) set += std::string(", ") + name + " = x." + name;
    auto updated = db.Exec(
        "UPDATE drillcal.sessions SET content_hash = $2, source_host = $3, source_path = $4, "
        "counts = $5::jsonb, document = $6::jsonb, published_utc = now(), revision = revision + "
        "1" +
            set + " FROM jsonb_to_record($7::jsonb) AS x(" + Definition(sc) +
            ") WHERE uuid = $1::uuid",
        {uuid, doc.content_hash, source_host, doc.source_path, counts, document, row});
    if (!updated) return fail(updated.error());
    // Children go with their parents (images with measurements, frames and holes with results).
    for (const char* t : {"steps", "step_events", "measurements", "results", "audit"}) {
      auto del = db.Exec(
          std::string("DELETE FROM drillcal.") + t + " WHERE session_uuid = $1::uuid", {uuid});
      if (!del) return fail(del.error());
    }
  }
  for (const ChildTable& t : ChildTables()) {
    const nlohmann::json& rows = doc.content.at(t.table);
    if (rows.empty()) continue;
    stage(t.table);
    auto ins = db.Exec(ChildInsert(t), {uuid, Dump(rows)});
    if (!ins) return fail(ins.error());
    if (ins->Affected() != static_cast<long>(rows.size())) {
      return fail(MakeError(ErrorCode::kInternal, std::string("table ") + t.table + " took " +
                                                      std::to_string(ins->Affected()) + " of " +
                                                      std::to_string(rows.size()) + " rows"));
    }
  }
  stage("commit");
  if (auto s = db.Run("COMMIT"); !s) return fail(s.error());
  return outcome;
}

}  // namespace drillcal::plant
