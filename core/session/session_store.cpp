#include "core/session/session_store.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/session/schema.h"

#include <algorithm>
#include <map>

namespace drillcal::session {
namespace {

Result<nlohmann::json> ParseStoredJson(const std::string& text, const std::string& where) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded())
    return MakeError(ErrorCode::kCorrupt,
                     Format(DRILLCAL_TEXT("stored JSON of %s is not valid JSON"), where.c_str()));
  return j;
}

Result<Step> ParseStoredStep(const std::string& name, const std::string& where) {
  auto step = ParseStep(name);
  if (!step)
    return MakeError(ErrorCode::kCorrupt,
                     where + Format(DRILLCAL_TEXT(" has an unknown step '%s'"), name.c_str()));
  return *step;
}

}  // namespace

Result<Verdict> ParseVerdict(const std::string& name) {
  for (Verdict v : {Verdict::kGreen, Verdict::kAmber, Verdict::kRed}) {
    if (name == VerdictName(v)) return v;
  }
  return MakeError(
      ErrorCode::kParse,
      Format(DRILLCAL_TEXT("unknown verdict '%s' (green, amber or red)"), name.c_str()));
}

Result<StoredSession> LoadSession(SqliteDb& db) {
  auto st = db.Prepare(
      "SELECT uuid, created_utc, cell, workpiece, operator, software_version, device_config_json, "
      "planned_steps_json, notes FROM session WHERE id = 1");
  if (!st) return st.error();
  auto row = st->Step();
  if (!row) return row.error();
  if (!*row)
    return MakeError(ErrorCode::kCorrupt,
                     DRILLCAL_TEXT("the session has no session record (damaged)"));
  StoredSession s;
  s.uuid = st->Text(0);
  s.metadata.created_utc = st->Text(1);
  s.metadata.cell = st->Text(2);
  s.metadata.workpiece = st->Text(3);
  s.metadata.operator_name = st->Text(4);
  s.metadata.software_version = st->Text(5);
  auto config = ParseStoredJson(st->Text(6), DRILLCAL_TEXT("the device configuration"));
  if (!config) return config.error();
  s.metadata.device_config = std::move(*config);
  auto planned = ParseStoredJson(st->Text(7), DRILLCAL_TEXT("the planned steps"));
  if (!planned) return planned.error();
  if (!planned->is_array())
    return MakeError(ErrorCode::kCorrupt, DRILLCAL_TEXT("the planned steps are not a list"));
  for (const auto& p : *planned) {
    if (!p.is_string())
      return MakeError(ErrorCode::kCorrupt, DRILLCAL_TEXT("a planned step is not a name"));
    auto step = ParseStoredStep(p.get<std::string>(), DRILLCAL_TEXT("the planned steps"));
    if (!step) return step.error();
    s.metadata.planned_steps.push_back(*step);
  }
  if (s.metadata.planned_steps.empty()) s.metadata.planned_steps = AllSteps();
  s.metadata.notes = st->Text(8);
  return s;
}

Result<std::vector<MeasurementRecord>> LoadMeasurements(SqliteDb& db, std::optional<Step> step,
                                                        const std::string& kind) {
  auto st = db.Prepare(
      "SELECT id, step, kind, captured_utc, software_version, payload_json, length(image_png) FROM "
      "measurement "
      "WHERE (?1 IS NULL OR step = ?1) AND (?2 = '' OR kind = ?2) ORDER BY id");
  if (!st) return st.error();
  if (step) {
    st->Bind(1, std::string(StepName(*step)));
  } else {
    st->BindNull(1);
  }
  st->Bind(2, kind);
  std::vector<MeasurementRecord> out;
  while (true) {
    auto row = st->Step();
    if (!row) return row.error();
    if (!*row) break;
    MeasurementRecord m;
    m.id = st->Int(0);
    const std::string where =
        Format(DRILLCAL_TEXT("measurement %lld"), static_cast<long long>(m.id));
    auto s = ParseStoredStep(st->Text(1), where);
    if (!s) return s.error();
    m.step = *s;
    m.kind = st->Text(2);
    m.captured_utc = st->Text(3);
    m.software_version = st->Text(4);
    auto payload = ParseStoredJson(st->Text(5), where);
    if (!payload) return payload.error();
    m.payload = std::move(*payload);
    m.image_bytes = st->IsNull(6) ? 0 : st->Int(6);
    out.push_back(std::move(m));
  }
  return out;
}

Result<std::vector<std::uint8_t>> LoadImage(SqliteDb& db, std::int64_t measurement_id) {
  auto st = db.Prepare("SELECT image_png FROM measurement WHERE id = ?1");
  if (!st) return st.error();
  st->Bind(1, measurement_id);
  auto row = st->Step();
  if (!row) return row.error();
  if (!*row)
    return MakeError(ErrorCode::kNotFound, Format(DRILLCAL_TEXT("no measurement with id %lld"),
                                                  static_cast<long long>(measurement_id)));
  return st->IsNull(0) ? std::vector<std::uint8_t>() : st->Blob(0);
}

Result<std::vector<ResultRecord>> LoadResults(SqliteDb& db, std::optional<Step> step) {
  std::map<std::int64_t, std::vector<std::int64_t>> inputs;
  {
    auto in = db.Prepare(
        "SELECT result_id, measurement_id FROM result_input ORDER BY result_id, measurement_id");
    if (!in) return in.error();
    while (true) {
      auto row = in->Step();
      if (!row) return row.error();
      if (!*row) break;
      inputs[in->Int(0)].push_back(in->Int(1));
    }
  }
  auto st = db.Prepare(
      "SELECT id, step, method, created_utc, created_by, software_version, options_json, "
      "summary_json, verdict, "
      "reasons_json, derived_from FROM result WHERE (?1 IS NULL OR step = ?1) ORDER BY id");
  if (!st) return st.error();
  if (step) {
    st->Bind(1, std::string(StepName(*step)));
  } else {
    st->BindNull(1);
  }
  std::vector<ResultRecord> out;
  while (true) {
    auto row = st->Step();
    if (!row) return row.error();
    if (!*row) break;
    ResultRecord r;
    r.id = st->Int(0);
    const std::string where = Format(DRILLCAL_TEXT("result %lld"), static_cast<long long>(r.id));
    auto s = ParseStoredStep(st->Text(1), where);
    if (!s) return s.error();
    r.step = *s;
    r.method = st->Text(2);
    r.created_utc = st->Text(3);
    r.created_by = st->Text(4);
    r.software_version = st->Text(5);
    auto options = ParseStoredJson(
        st->Text(6), Format(DRILLCAL_TEXT("result %lld (options)"), static_cast<long long>(r.id)));
    if (!options) return options.error();
    r.options = std::move(*options);
    auto summary = ParseStoredJson(
        st->Text(7), Format(DRILLCAL_TEXT("result %lld (summary)"), static_cast<long long>(r.id)));
    if (!summary) return summary.error();
    r.summary = std::move(*summary);
    auto verdict = ParseVerdict(st->Text(8));
    if (!verdict) return MakeError(ErrorCode::kCorrupt, where + ": " + verdict.error().message);
    r.verdict = *verdict;
    auto reasons = ParseStoredJson(
        st->Text(9), Format(DRILLCAL_TEXT("result %lld (reasons)"), static_cast<long long>(r.id)));
    if (!reasons) return reasons.error();
    for (const auto& reason : *reasons) {
      if (reason.is_string()) r.reasons.push_back(reason.get<std::string>());
    }
    if (!st->IsNull(10)) r.derived_from = st->Int(10);
    r.input_ids = inputs[r.id];
    out.push_back(std::move(r));
  }
  return out;
}

Result<std::vector<AuditRecord>> LoadAudit(SqliteDb& db) {
  auto st = db.Prepare("SELECT id, at_utc, who, step, what, details_json FROM audit ORDER BY id");
  if (!st) return st.error();
  std::vector<AuditRecord> out;
  while (true) {
    auto row = st->Step();
    if (!row) return row.error();
    if (!*row) break;
    AuditRecord a;
    a.id = st->Int(0);
    a.at_utc = st->Text(1);
    a.who = st->Text(2);
    if (!st->IsNull(3)) {
      auto s = ParseStoredStep(
          st->Text(3), Format(DRILLCAL_TEXT("audit entry %lld"), static_cast<long long>(a.id)));
      if (!s) return s.error();
      a.step = *s;
    }
    a.what = st->Text(4);
    auto details = ParseStoredJson(
        st->Text(5), Format(DRILLCAL_TEXT("audit entry %lld"), static_cast<long long>(a.id)));
    if (!details) return details.error();
    a.details = std::move(*details);
    out.push_back(std::move(a));
  }
  return out;
}

Result<std::vector<StepEvent>> LoadStepEvents(SqliteDb& db) {
  auto st = db.Prepare("SELECT id, step, event, at_utc, who FROM step_event ORDER BY id");
  if (!st) return st.error();
  std::vector<StepEvent> out;
  while (true) {
    auto row = st->Step();
    if (!row) return row.error();
    if (!*row) break;
    StepEvent e;
    e.id = st->Int(0);
    auto s = ParseStoredStep(
        st->Text(1), Format(DRILLCAL_TEXT("step marker %lld"), static_cast<long long>(e.id)));
    if (!s) return s.error();
    e.step = *s;
    e.completed = st->Text(2) == "completed";
    e.at_utc = st->Text(3);
    e.who = st->Text(4);
    out.push_back(std::move(e));
  }
  return out;
}

Result<ResumePoint> ComputeResume(SqliteDb& db) {
  auto session = LoadSession(db);
  if (!session) return session.error();
  auto events = LoadStepEvents(db);
  if (!events) return events.error();
  std::map<Step, bool> completed;  // latest marker per step wins
  for (const auto& e : *events) completed[e.step] = e.completed;
  ResumePoint rp;
  for (Step s : session->metadata.planned_steps) {
    if (!completed[s]) {
      rp.step = s;
      break;
    }
  }
  rp.complete = !rp.step.has_value();
  auto last = db.QueryInt("SELECT coalesce(max(id), 0) FROM measurement");
  if (!last) return last.error();
  rp.last_measurement_id = *last;
  if (rp.complete) {
    rp.message = DRILLCAL_TEXT("complete: every planned step is completed");
    return rp;
  }
  auto st = db.Prepare("SELECT count(*) FROM measurement WHERE step = ?1");
  if (!st) return st.error();
  st->Bind(1, std::string(StepName(*rp.step)));
  auto row = st->Step();
  if (!row) return row.error();
  rp.measurements_in_step = static_cast<int>(st->Int(0));
  rp.message =
      rp.measurements_in_step == 1
          ? Format(DRILLCAL_TEXT("resume at %s (%d measurement already taken in this step)"),
                   StepName(*rp.step), rp.measurements_in_step)
          : Format(DRILLCAL_TEXT("resume at %s (%d measurements already taken in this step)"),
                   StepName(*rp.step), rp.measurements_in_step);
  return rp;
}

Result<SessionCounts> CountRows(SqliteDb& db) {
  SessionCounts c;
  auto get = [&](const char* sql, std::int64_t& into) -> Status {
    auto v = db.QueryInt(sql);
    if (!v) return v.error();
    into = *v;
    return Ok{};
  };
  for (auto s : {get("SELECT count(*) FROM measurement", c.measurements),
                 get("SELECT count(*) FROM measurement WHERE image_png IS NOT NULL", c.images),
                 get("SELECT count(*) FROM result", c.results),
                 get("SELECT count(*) FROM audit", c.audit_entries),
                 get("SELECT count(*) FROM step_event", c.step_events)}) {
    if (!s.ok()) return s.error();
  }
  return c;
}

Result<std::vector<std::string>> FindDamage(SqliteDb& db) {
  std::vector<std::string> problems;
  auto integrity = db.QueryTextColumn("PRAGMA integrity_check(20)");
  if (!integrity) {
    problems.push_back(DRILLCAL_TEXT("integrity check could not run: ") +
                       integrity.error().message);
    return problems;
  }
  if (!(integrity->size() == 1 && (*integrity)[0] == "ok")) {
    for (const auto& line : *integrity)
      problems.push_back(DRILLCAL_TEXT("integrity check: ") + line);
    return problems;
  }
  auto tables = db.QueryTextColumn("SELECT name FROM sqlite_schema WHERE type = 'table'");
  if (!tables) return tables.error();
  for (const char* const* t = RequiredTables(); *t; ++t) {
    if (std::find(tables->begin(), tables->end(), *t) == tables->end()) {
      problems.push_back(Format(DRILLCAL_TEXT("table '%s' is missing"), *t));
    }
  }
  if (!problems.empty()) return problems;
  auto fk = db.Prepare("PRAGMA foreign_key_check");
  if (!fk) return fk.error();
  while (true) {
    auto row = fk->Step();
    if (!row) return row.error();
    if (!*row) break;
    problems.push_back(Format(DRILLCAL_TEXT("table '%s' row %s refers to a missing '%s' row"),
                              fk->Text(0).c_str(), fk->Text(1).c_str(), fk->Text(2).c_str()));
  }
  auto sessions = db.QueryInt("SELECT count(*) FROM session");
  if (!sessions) return sessions.error();
  if (*sessions != 1) problems.push_back(DRILLCAL_TEXT("the session record is missing"));
  if (!problems.empty()) return problems;
  // Every stored record must parse: a row a reader cannot interpret is damage too.
  if (auto x = LoadSession(db); !x) problems.push_back(x.error().message);
  if (auto x = LoadMeasurements(db); !x) problems.push_back(x.error().message);
  if (auto x = LoadResults(db); !x) problems.push_back(x.error().message);
  if (auto x = LoadAudit(db); !x) problems.push_back(x.error().message);
  if (auto x = LoadStepEvents(db); !x) problems.push_back(x.error().message);
  return problems;
}

}  // namespace drillcal::session
