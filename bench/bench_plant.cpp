// bench_plant: what paging the review's plant-database library saves (docs/PLANT_LIBRARY.md,
// "Reviewing from the database"). Publishes N synthetic sessions (copies of one solved synthetic
// session, each with a UUID of its own and its own content hash) to a PostgreSQL 15 server it
// starts in a temporary folder (tests/core/plant/pg_test_server.*), then lists them as the
// review's worker does: the sessions that match (ListLibrary) and each one read back into the
// cache folder (FetchSessionFile). It times the first page (count + newest PAGE + their files)
// against every session (the listing before paging), cold (empty cache) and warm (files cached,
// only the hashes compared), and prints the ratios. No timed assertion: the numbers are printed.
//
//   build/bin/bench_plant [--sessions N (2000)] [--page P (200)]
#include "core/plant/library_session_file.h"
#include "core/plant/pg_connection.h"
#include "core/plant/plant_library.h"
#include "core/plant/publisher.h"
#include "core/plant/session_document.h"
#include "core/session/session_resolve.h"
#include "core/session/session_writer.h"
#include "tests/core/plant/pg_test_server.h"
#include "tests/core/session/synthetic_session.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace drillcal::bench {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

int Fail(const std::string& what) {
  std::fprintf(stderr, "bench_plant: %s\n", what.c_str());
  return 2;
}

// One solved synthetic session in `path` (as the plant tests make them).
Status MakeSession(const std::string& path) {
  session::SessionMetadata meta;
  meta.cell = "Cell 3";
  meta.workpiece = "WING-1";
  meta.operator_name = "A. Meyer";
  meta.created_utc = "2026-03-01T08:00:00.000Z";
  {
    auto w = session::SessionWriter::Create(path, meta);
    if (!w) return w.error();
    if (auto s = (*w)->MarkStepStarted(session::Step::kBaseDetection, "A. Meyer"); !s) return s;
    session::test::StoreBaseDetection(**w, session::test::MakeSyntheticBase());
  }
  session::ResolveRequest req;
  req.options.method = BaseMethod::kLeastSquares;
  req.options.hole_sigma_mm = 0.02;
  req.who = "A. Meyer";
  auto out = session::ResolveBaseDetection(path, req);
  if (!out) return out.error();
  return Ok{};
}

// `doc` as session number `i`: its UUID replaced everywhere, started `i` minutes later (so the
// listing's order is the copies' order), the content hash of the new content.
plant::SessionDocument Copy(const plant::SessionDocument& doc, int i) {
  char uuid[40];
  std::snprintf(uuid, sizeof uuid, "%08x-0000-4000-8000-%012x", 0xbe0c0000u + i, i);
  std::string text = doc.content.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  for (size_t at = text.find(doc.uuid); at != std::string::npos; at = text.find(doc.uuid, at + 36))
    text.replace(at, doc.uuid.size(), uuid);
  plant::SessionDocument out = doc;
  out.uuid = uuid;
  out.content = nlohmann::json::parse(text);
  out.content_hash =
      plant::Sha256Hex(out.content.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  return out;
}

struct Listing {
  double seconds = 0;
  int listed = 0, failed = 0;
  std::int64_t matched = 0;
  std::string first_error;
};

// What the review's worker does for one listing of `limit` sessions (0: all) into `cache`.
Listing List(plant::PgConnection& db, const std::string& cache, std::int64_t limit) {
  Listing out;
  const auto t0 = Clock::now();
  auto n = plant::CountLibrary(db);
  auto rows = plant::ListLibrary(db, {}, plant::LibraryPaging{limit, 0});
  if (!n || !rows) {
    out.first_error = !n ? n.error().message : rows.error().message;
    return out;
  }
  out.matched = *n;
  for (const auto& l : *rows) {
    auto f = plant::FetchSessionFile(db, l.uuid, cache);
    ++out.listed;
    if (!f) {
      ++out.failed;
      if (out.first_error.empty()) out.first_error = f.error().message;
    }
  }
  out.seconds = Seconds(t0);
  return out;
}

void Print(const char* what, const Listing& l) {
  std::printf("  %-34s %6d sessions %9.2f s  %7.2f ms/session%s%s\n", what, l.listed, l.seconds,
              l.listed ? 1000.0 * l.seconds / l.listed : 0.0, l.failed ? "  (not read: " : "",
              l.failed ? (l.first_error + ")").c_str() : "");
}

int Run(int sessions, int page) {
  plant::test::PgTestServer& server = plant::test::PgTestServer::Shared();
  if (!server.ok()) return Fail("no PostgreSQL test server: " + server.error());
  if (!server.running()) {
    if (auto e = server.Start(); !e.empty()) return Fail("the server did not start: " + e);
  }
  const std::string db_name = server.NewDatabase();
  const std::string uri = server.Uri(db_name);
  char templ[] = "/tmp/drillcal_bench_plant_XXXXXX";
  if (!mkdtemp(templ)) return Fail("no temporary folder");
  const std::string dir = templ;
  const std::string file = dir + "/source.drillcal";
  if (auto s = MakeSession(file); !s) return Fail(s.error().message);
  auto doc = plant::ReadSessionDocument(file);
  if (!doc) return Fail(doc.error().message);
  auto conn = plant::PgConnection::Connect(uri);
  if (!conn) return Fail(conn.error().message);

  const auto t0 = Clock::now();
  for (int i = 0; i < sessions; ++i) {
    auto out = plant::PublishSession(**conn, Copy(*doc, i), "bench-pc");
    if (!out) return Fail("publish " + std::to_string(i) + ": " + out.error().message);
  }
  const double publish_s = Seconds(t0);
  std::printf("bench_plant: %d synthetic sessions published in %.1f s (%.1f ms each), page %d\n",
              sessions, publish_s, 1000.0 * publish_s / sessions, page);

  auto review = plant::ConnectReadOnly(uri);
  if (!review) return Fail(review.error().message);
  const std::string cold_page = dir + "/cache_page", cold_all = dir + "/cache_all";
  std::filesystem::create_directories(cold_page);
  std::filesystem::create_directories(cold_all);
  const Listing first = List(**review, cold_page, page);
  const Listing all = List(**review, cold_all, 0);
  const Listing first_warm = List(**review, cold_page, page);
  const Listing all_warm = List(**review, cold_all, 0);
  std::printf("listing as the review does (count, rows, each session read back into the cache):\n");
  Print("first page, cold cache", first);
  Print("every session, cold cache (before)", all);
  Print("first page, files cached", first_warm);
  Print("every session, files cached", all_warm);
  auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  std::printf("ratio every session / first page: %.1fx cold, %.1fx cached (%lld matching)\n",
              ratio(all.seconds, first.seconds), ratio(all_warm.seconds, first_warm.seconds),
              static_cast<long long>(all.matched));
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return first.failed + all.failed > 0 ? 1 : 0;
}

}  // namespace
}  // namespace drillcal::bench

int main(int argc, char** argv) {
  CLI::App app{"bench_plant: the review's plant-database listing, first page against all"};
  int sessions = 2000, page = 200;
  app.add_option("--sessions", sessions, "synthetic sessions to publish")
      ->check(CLI::Range(1, 100000));
  app.add_option("--page", page, "sessions per page")->check(CLI::Range(1, 100000));
  CLI11_PARSE(app, argc, argv);
  return drillcal::bench::Run(sessions, page);
}
