// drillcal-cli library: the plant-wide library on PostgreSQL (docs/PLANT_LIBRARY.md): publish
// session files through the local publish queue, list the library with a folder's filters, the
// trend of one cell's frames, what is still queued, and the schema migration for the DBA.
#include "app/cli/cli_io.h"
#include "app/cli/command.h"
#include "core/plant/plant_library.h"
#include "core/plant/plant_schema.h"
#include "core/plant/publish_queue.h"
#include "core/session/schema.h"
#include "core/session/session_library.h"
#include "core/session/session_reader.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace drillcal::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The one setting: the database URI, from --db or else the environment.
constexpr const char* kDbEnv = "DRILLCAL_PLANT_DB";

struct DbArgs {
  std::string db;
  // --db, else $DRILLCAL_PLANT_DB; "" with a message when neither is set.
  std::string Uri() const {
    if (!db.empty()) return db;
    const char* env = std::getenv(kDbEnv);
    return env ? env : "";
  }
};

int NoDb() {
  PrintError(
      "library: give --db URI (or set DRILLCAL_PLANT_DB), e.g. "
      "--db postgresql://drillcal@db.plant/drillcal");
  return kExitBadInput;
}

// The queue file: --queue, else in --folder, else beside the first session file.
std::string QueueFile(const std::string& queue, const std::string& folder,
                      const std::vector<std::string>& files) {
  if (!queue.empty()) return queue;
  if (!folder.empty()) return (fs::path(folder) / plant::kQueueFileName).string();
  if (!files.empty()) {
    const fs::path dir = fs::path(files.front()).parent_path();
    return ((dir.empty() ? fs::path(".") : dir) / plant::kQueueFileName).string();
  }
  return "";
}

std::unique_ptr<plant::PgConnection> Connect(const std::string& uri, int& exit_code) {
  auto c = plant::PgConnection::Connect(uri);
  if (!c) {
    exit_code = ReportError(c.error());
    return nullptr;
  }
  return std::move(*c);
}

// ------------------------------------------------------------------------------------ publish
struct PublishArgs : DbArgs {
  std::vector<std::string> files;
  std::string folder, queue;
  bool images = false, json = false;
};

int RunPublish(const PublishArgs& a) {
  if (a.files.empty() && a.folder.empty() && a.queue.empty()) {
    PrintError("library publish: give session files, --folder DIR or --queue FILE");
    return kExitBadInput;
  }
  const std::string uri = a.Uri();
  if (uri.empty()) return NoDb();
  if (auto addr = plant::ParseServerAddress(uri); !addr) return ReportError(addr.error());
  std::vector<std::string> files = a.files;
  bool bad_input = false;
  if (!a.folder.empty()) {
    auto list = session::ListSessions(a.folder);
    if (!list) return ReportError(list.error());
    for (const auto& l : *list) {
      if (l.readable) {
        files.push_back(l.path);
      } else {
        PrintError(l.path + ": not queued: " + l.error);
        bad_input = true;
      }
    }
  }
  // Only session files are queued: a damaged or foreign file is reported, not retried for ever.
  std::vector<std::string> good;
  for (const auto& f : files) {
    auto probe = session::SessionReader::Open(f);
    if (!probe) {
      PrintError(f + ": not queued: " + probe.error().message);
      bad_input = true;
      continue;
    }
    good.push_back(f);
  }
  auto queue = plant::PublishQueue::Open(QueueFile(a.queue, a.folder, a.files));
  if (!queue) return ReportError(queue.error());
  for (const auto& f : good) {
    if (auto s = (*queue)->Add(f); !s) return ReportError(s.error());
  }
  plant::DrainOptions options;
  options.publish.include_images = a.images;
  auto report = (*queue)->Drain(uri, options);
  if (!report) return ReportError(report.error());
  if (a.json) {
    PrintJson({{"inserted", report->inserted},
               {"replaced", report->replaced},
               {"unchanged", report->unchanged},
               {"failed", report->failed},
               {"queued", report->remaining},
               {"queue", (*queue)->path()},
               {"sessions", report->lines},
               {"message", report->message}});
  } else {
    for (const auto& l : report->lines) std::printf("%s\n", l.c_str());
  }
  if (report->server_error) {
    PrintError(report->message);
    return kExitDevice;
  }
  if (!a.json) std::printf("%s\n", report->message.c_str());
  if (report->failed > 0) return kExitFailure;
  return bad_input ? kExitBadInput : kExitOk;
}

// ------------------------------------------------------------------------------------ list
struct ListArgs : DbArgs {
  std::string cell, workpiece, op, verdict, since, to;
  bool json = false;
};

int RunList(const ListArgs& a) {
  const std::string uri = a.Uri();
  if (uri.empty()) return NoDb();
  session::SessionFilter f;
  f.cell = a.cell;
  f.workpiece = a.workpiece;
  f.operator_name = a.op;
  f.from_date = a.since;
  f.to_date = a.to;
  if (!a.verdict.empty()) {
    auto v = session::ParseVerdict(a.verdict);
    if (!v) {
      return ReportError(
          MakeError(ErrorCode::kInvalidArgument, "--verdict must be green, amber or red"));
    }
    f.verdict = *v;
  }
  if (auto s = f.Validate(); !s) return ReportError(s.error());
  int exit_code = kExitOk;
  auto db = Connect(uri, exit_code);
  if (!db) return exit_code;
  auto list = plant::ListLibrary(*db, f);
  if (!list) return ReportError(list.error());
  if (a.json) {
    json out = json::array();
    for (const auto& s : *list) {
      out.push_back({{"uuid", s.uuid},
                     {"kind", s.kind},
                     {"started_utc", s.started_utc},
                     {"finished_utc", s.finished_utc.empty() ? json() : json(s.finished_utc)},
                     {"cell", s.cell},
                     {"workpiece", s.workpiece},
                     {"operator", s.operator_name},
                     {"software_version", s.software_version},
                     {"complete", s.complete},
                     {"status", s.status},
                     {"verdict", s.verdict ? json(VerdictName(*s.verdict)) : json()},
                     {"measurements", s.measurements},
                     {"results", s.results},
                     {"content_hash", s.content_hash},
                     {"revision", s.revision},
                     {"published_utc", s.published_utc},
                     {"source_host", s.source_host},
                     {"source_path", s.source_path}});
    }
    PrintJson(out);
    return kExitOk;
  }
  std::printf("%-24s %-7s %-20s %-20s %-14s %-16s %s\n", "started (UTC)", "verdict", "cell",
              "workpiece", "operator", "from", "uuid");
  for (const auto& s : *list) {
    std::printf("%-24s %-7s %-20s %-20s %-14s %-16s %s\n", s.started_utc.c_str(),
                s.verdict ? VerdictName(*s.verdict) : "-", s.cell.c_str(), s.workpiece.c_str(),
                s.operator_name.c_str(), s.source_host.c_str(), s.uuid.c_str());
  }
  std::printf("%zu session%s\n", list->size(), list->size() == 1 ? "" : "s");
  return kExitOk;
}

// ------------------------------------------------------------------------------------ trend
struct TrendArgs : DbArgs {
  std::string cell, workpiece, method;
  bool json = false;
};

int RunTrend(const TrendArgs& a) {
  const std::string uri = a.Uri();
  if (uri.empty()) return NoDb();
  std::optional<BaseMethod> method;
  if (!a.method.empty()) {
    method = ParseBaseMethod(a.method);
    if (!method) {
      return ReportError(
          MakeError(ErrorCode::kInvalidArgument, "--method must be lsq, direct or two-hole"));
    }
  }
  int exit_code = kExitOk;
  auto db = Connect(uri, exit_code);
  if (!db) return exit_code;
  auto trend = plant::LibraryTrend(*db, a.cell, a.workpiece, method);
  if (!trend) return ReportError(trend.error());
  if (a.json) {
    json out = json::array();
    for (const auto& p : *trend) {
      json sigma;
      if (p.sigma) {
        const auto& s = *p.sigma;
        sigma = {{"tx_mm", s[0]},  {"ty_mm", s[1]},  {"tz_mm", s[2]},
                 {"rx_deg", s[3]}, {"ry_deg", s[4]}, {"rz_deg", s[5]}};
      }
      out.push_back({{"session_uuid", p.session_uuid},
                     {"started_utc", p.started_utc},
                     {"cell", p.cell},
                     {"workpiece", p.workpiece},
                     {"operator", p.operator_name},
                     {"result_id", p.result_id},
                     {"method", p.method},
                     {"verdict", p.verdict},
                     {"actual_from_nominal",
                      {{"x_mm", p.frame.x},
                       {"y_mm", p.frame.y},
                       {"z_mm", p.frame.z},
                       {"a_deg", p.frame.a},
                       {"b_deg", p.frame.b},
                       {"c_deg", p.frame.c}}},
                     {"sigma", sigma}});
    }
    PrintJson(out);
    return kExitOk;
  }
  // The review's trend table: mm to 4 decimals, degrees to 6.
  std::printf("%-24s %-22s %10s %10s %10s %11s %11s %11s  %s\n", "started (UTC)", "result", "X mm",
              "Y mm", "Z mm", "A deg", "B deg", "C deg", "session");
  for (const auto& p : *trend) {
    const std::string result = "#" + std::to_string(p.result_id) + " " + p.method + " " + p.verdict;
    std::printf("%-24s %-22s %10.4f %10.4f %10.4f %11.6f %11.6f %11.6f  %s\n",
                p.started_utc.c_str(), result.c_str(), p.frame.x, p.frame.y, p.frame.z, p.frame.a,
                p.frame.b, p.frame.c, p.session_uuid.c_str());
  }
  std::printf("%zu session%s of %s\n", trend->size(), trend->size() == 1 ? "" : "s",
              a.cell.c_str());
  return kExitOk;
}

// ------------------------------------------------------------------------------------ queue
struct QueueArgs {
  std::string folder, queue;
  bool json = false;
};

int RunQueue(const QueueArgs& a) {
  const std::string file = QueueFile(a.queue, a.folder.empty() ? "." : a.folder, {});
  std::error_code ec;
  std::vector<plant::QueueEntry> pending;
  if (fs::exists(file, ec)) {
    auto q = plant::PublishQueue::Open(file);
    if (!q) return ReportError(q.error());
    auto p = (*q)->Pending();
    if (!p) return ReportError(p.error());
    pending = std::move(*p);
  }
  if (a.json) {
    json out = json::array();
    for (const auto& e : pending) {
      out.push_back({{"path", e.path},
                     {"attempts", e.attempts},
                     {"enqueued_utc", e.enqueued_utc},
                     {"next_attempt_utc", e.next_attempt_utc},
                     {"last_error", e.last_error}});
    }
    PrintJson(out);
    return kExitOk;
  }
  for (const auto& e : pending) {
    std::printf("%s  attempts %d, next %s%s%s\n", e.path.c_str(), e.attempts,
                e.next_attempt_utc.c_str(), e.last_error.empty() ? "" : ": ", e.last_error.c_str());
  }
  std::printf("%zu session%s queued in %s\n", pending.size(), pending.size() == 1 ? "" : "s",
              file.c_str());
  return kExitOk;
}

// ------------------------------------------------------------------------------------ migrate
int RunMigrate(const DbArgs& a) {
  const std::string uri = a.Uri();
  if (uri.empty()) return NoDb();
  int exit_code = kExitOk;
  auto db = Connect(uri, exit_code);
  if (!db) return exit_code;
  auto report = plant::ApplyMigrations(*db);
  if (!report) return ReportError(report.error());
  if (report->notes.empty()) {
    if (auto s = plant::GrantRoles(*db); !s) return ReportError(s.error());
  }
  std::printf("plant library on %s: schema version %d -> %d\n", db->address().Label().c_str(),
              report->from_version, report->to_version);
  for (const auto& n : report->notes) std::printf("note: %s\n", n.c_str());
  return kExitOk;
}

void Setup(CLI::App& app, int& exit_code) {
  CLI::App* lib = app.add_subcommand(
      "library", "The plant-wide library on PostgreSQL: publish, list, trend, queue, migrate");
  lib->require_subcommand(1);
  const std::string db_help =
      "database URI (default: $DRILLCAL_PLANT_DB), e.g. "
      "postgresql://drillcal@db.plant/drillcal";

  auto p = std::make_shared<PublishArgs>();
  CLI::App* publish =
      lib->add_subcommand("publish",
                          "Queue session files and publish every queued session (retried while the "
                          "server is unreachable; --queue FILE alone retries that queue)");
  publish->add_option("SESSION", p->files, "session files");
  publish->add_option("--folder", p->folder, "every *.drillcal in this folder");
  publish->add_option("--db", p->db, db_help);
  publish->add_option("--queue", p->queue,
                      "publish queue file (default: drillcal-publish-queue.sqlite in --folder "
                      "or beside the first session)");
  publish->add_flag("--images", p->images, "also publish the PNG images");
  publish->add_flag("--json", p->json, "print one JSON object");
  publish->callback([p, &exit_code] { exit_code = RunPublish(*p); });

  auto l = std::make_shared<ListArgs>();
  CLI::App* list =
      lib->add_subcommand("list", "Sessions of every cell in the library, newest first");
  list->add_option("--db", l->db, db_help);
  list->add_option("--cell", l->cell, "cell name contains (case-insensitive)");
  list->add_option("--workpiece", l->workpiece, "workpiece contains (case-insensitive)");
  list->add_option("--operator", l->op, "operator contains (case-insensitive)");
  list->add_option("--verdict", l->verdict,
                   "verdict of the newest base-detection result: green | amber | red");
  list->add_option("--since,--from", l->since, "started on or after (YYYY-MM-DD or ISO 8601 UTC)");
  list->add_option("--to", l->to, "started on or before (a date includes the whole day)");
  list->add_flag("--json", l->json, "print a JSON array");
  list->callback([l, &exit_code] { exit_code = RunList(*l); });

  auto t = std::make_shared<TrendArgs>();
  CLI::App* trend = lib->add_subcommand(
      "trend", "The compensation frame of one cell's sessions over time (the review's trend)");
  trend->add_option("--db", t->db, db_help);
  trend->add_option("--cell", t->cell, "cell name (exact)")->required();
  trend->add_option("--workpiece", t->workpiece, "only this workpiece (exact)");
  trend->add_option("--method", t->method,
                    "newest result of this method: lsq | direct | two-hole (default: any)");
  trend->add_flag("--json", t->json, "print a JSON array (full precision, with 1-sigma)");
  trend->callback([t, &exit_code] { exit_code = RunTrend(*t); });

  auto q = std::make_shared<QueueArgs>();
  CLI::App* queue = lib->add_subcommand("queue", "Sessions still to be published (read-only)");
  queue->add_option("--folder", q->folder, "sessions folder holding the queue (default: .)");
  queue->add_option("--queue", q->queue, "publish queue file");
  queue->add_flag("--json", q->json, "print a JSON array");
  queue->callback([q, &exit_code] { exit_code = RunQueue(*q); });

  auto m = std::make_shared<DbArgs>();
  CLI::App* migrate = lib->add_subcommand(
      "migrate",
      "Create or update the library's schema and grant the drillcal_reviewer and "
      "drillcal_writer roles (as the database owner)");
  migrate->add_option("--db", m->db, db_help);
  migrate->callback([m, &exit_code] { exit_code = RunMigrate(*m); });
}

const bool kRegistered = RegisterCommand(74, &Setup);

}  // namespace
}  // namespace drillcal::cli
