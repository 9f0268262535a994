#pragma once
// Session files for the plant library tests: the synthetic base detection of the session tests
// (tests/core/session/synthetic_session.h) stored in a new file and solved through
// session::ResolveBaseDetection, so each file holds measurements with images, a result with a
// covariance, step markers and audit entries, like a real session.

#include "core/codec/json_codec.h"
#include "core/geometry/pose.h"
#include "core/session/session_reader.h"
#include "core/session/session_resolve.h"
#include "core/session/session_writer.h"
#include "tests/core/plant/pg_test_server.h"
#include "tests/core/session/synthetic_session.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace drillcal::plant::test {

// A fresh temporary folder, removed with its contents.
class TempFolder {
 public:
  TempFolder() {
    char templ[] = "/tmp/drillcal_plant_XXXXXX";
    path_ = mkdtemp(templ) ? templ : "";
  }
  ~TempFolder() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  std::string File(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Writes `path`: cell `cell`, workpiece `workpiece`, created at `created_utc`, solved by `method`.
inline void MakeSession(const std::string& path, const std::string& cell,
                        const std::string& workpiece, const std::string& created_utc,
                        BaseMethod method = BaseMethod::kLeastSquares) {
  session::SessionMetadata meta;
  meta.cell = cell;
  meta.workpiece = workpiece;
  meta.operator_name = "A. Meyer";
  meta.created_utc = created_utc;
  {
    auto w = session::SessionWriter::Create(path, meta);
    REQUIRE(w.ok());
    REQUIRE((*w)->MarkStepStarted(session::Step::kBaseDetection, "A. Meyer").ok());
    session::test::StoreBaseDetection(**w, session::test::MakeSyntheticBase());
  }
  session::ResolveRequest req;
  req.options.method = method;
  req.options.hole_sigma_mm = 0.02;
  req.who = "A. Meyer";
  auto out = session::ResolveBaseDetection(path, req);
  REQUIRE(out.ok());
}

// Adds one more result (a re-solve by `method`): the session grows, its content hash changes.
inline void Resolve(const std::string& path, BaseMethod method) {
  session::ResolveRequest req;
  req.options.method = method;
  req.options.hole_sigma_mm = 0.05;
  req.who = "engineer E";
  auto out = session::ResolveBaseDetection(path, req);
  REQUIRE(out.ok());
}

// The shared test server, started if it is not running (REQUIREs that it can be).
// The newest base-detection frame stored in session file `path` and its result id.
struct StoredFrame {
  std::int64_t result_id = 0;
  XyzAbc frame;
};
inline StoredFrame NewestFrame(const std::string& path) {
  auto r = session::SessionReader::Open(path);
  REQUIRE(r.ok());
  auto newest = (*r)->LatestResult(session::Step::kBaseDetection);
  REQUIRE(newest.ok());
  auto sum = codec::FromJson<BaseDetectionSummary>(newest->summary, "summary");
  REQUIRE(sum.ok());
  return {newest->id, XyzAbcFromRigid(sum->actual_from_nominal)};
}

inline PgTestServer& Server() {
  PgTestServer& s = PgTestServer::Shared();
  INFO(s.error());
  REQUIRE(s.ok());
  if (!s.running()) REQUIRE(s.Start().empty());
  return s;
}

}  // namespace drillcal::plant::test
