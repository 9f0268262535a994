#include "core/session/session_reader.h"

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
    e.message = "'" + path + "' is damaged or not a complete session: " + e.message;
    e.code = ErrorCode::kCorrupt;
    return e;
  }
  return r;
}

Result<ResultRecord> SessionReader::LatestResult(Step step) const {
  auto all = LoadResults(*db_, step);
  if (!all) return all.error();
  if (all->empty()) {
    return MakeError(ErrorCode::kNotFound, "'" + path_ + "' has no " + StepName(step) + " result");
  }
  return all->back();
}

}  // namespace drillcal::session
