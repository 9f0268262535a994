#include "core/session/session_reader.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/session/migration.h"
#include "core/session/schema.h"

namespace drillcal::session {

Result<std::unique_ptr<SessionReader>> SessionReader::Open(const std::string& path) {
  auto ro = OpenSessionReadOnly(path);
  if (!ro) return ro.error();
  std::unique_ptr<SessionReader> r(new SessionReader());
  r->path_ = path;
  r->probe_ = ro->probe;
  if (ro->probe.schema_version < kSchemaVersion) {
    auto mem = MigratedMemoryCopy(*ro->db, ro->probe.schema_version);
    if (!mem) {
      Error e = mem.error();
      e.message = "'" + path + "': " + e.message;
      return e;
    }
    r->db_ = std::move(*mem);
  } else {
    r->db_ = std::move(ro->db);
  }
  // A damaged schema shows up here rather than at the first query.
  auto session = LoadSession(*r->db_);
  if (!session) {
    Error e = session.error();
    e.message = Format(DRILLCAL_TEXT("'%s' is damaged or not a complete session: "), path.c_str()) +
                e.message;
    e.code = ErrorCode::kCorrupt;
    return e;
  }
  return r;
}

Result<SessionContents> SessionReader::ReadAll(const std::string& path) {
  auto r = Open(path);
  if (!r) return r.error();
  auto s = (*r)->Session();
  auto ms = (*r)->Measurements();
  auto results = (*r)->Results();
  auto audit = (*r)->AuditLog();
  auto events = (*r)->StepEvents();
  auto resume = (*r)->Resume();
  for (const Error* e : {s ? nullptr : &s.error(), ms ? nullptr : &ms.error(),
                         results ? nullptr : &results.error(), audit ? nullptr : &audit.error(),
                         events ? nullptr : &events.error(), resume ? nullptr : &resume.error()}) {
    if (e)
      return MakeError(ErrorCode::kCorrupt,
                       Format(DRILLCAL_TEXT("'%s' cannot be read: "), path.c_str()) + e->message);
  }
  SessionContents c;
  c.path = path;
  c.stored_schema_version = (*r)->stored_schema_version();
  c.session = std::move(*s);
  c.measurements = std::move(*ms);
  c.results = std::move(*results);
  c.audit = std::move(*audit);
  c.step_events = std::move(*events);
  c.resume = std::move(*resume);
  return c;
}

Result<ResultRecord> SessionReader::LatestResult(Step step) const {
  auto all = LoadResults(*db_, step);
  if (!all) return all.error();
  if (all->empty()) {
    return MakeError(ErrorCode::kNotFound,
                     Format(DRILLCAL_TEXT("'%s' has no %s result"), path_.c_str(), StepName(step)));
  }
  return all->back();
}

}  // namespace drillcal::session
