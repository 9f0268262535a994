#include "core/plant/publish_queue.h"

#include "core/session/session_types.h"
#include "core/session/sqlite_db.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <string>
#include <utility>

namespace drillcal::plant {
namespace {

constexpr const char* kQueueSchema =
    "CREATE TABLE IF NOT EXISTS publish_queue ("
    "  path TEXT PRIMARY KEY,"
    "  attempts INTEGER NOT NULL DEFAULT 0,"
    "  enqueued_utc TEXT NOT NULL,"
    "  next_attempt_utc TEXT NOT NULL,"
    "  last_error TEXT NOT NULL DEFAULT '')";

std::string Plural(int n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

int BackoffSeconds(int attempts) {
  if (attempts <= 0) return 0;
  const int capped = std::min(attempts - 1, 7);  // 30 * 2^7 = 3840 s
  return std::min(30 << capped, 3600);
}

std::string UtcAfter(int seconds) {
  using namespace std::chrono;
  const auto t = system_clock::now() + std::chrono::seconds(seconds);
  const std::time_t tt = system_clock::to_time_t(t);
  const auto ms = duration_cast<milliseconds>(t.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, static_cast<int>(ms));
  return buf;
}

PublishQueue::PublishQueue(std::unique_ptr<session::SqliteDb> db, std::string path)
    : db_(std::move(db)), path_(std::move(path)) {}
PublishQueue::~PublishQueue() = default;

Result<std::unique_ptr<PublishQueue>> PublishQueue::Open(const std::string& path) {
  auto db = session::SqliteDb::Open(path, session::OpenMode::kCreate);
  if (!db) {
    return MakeError(ErrorCode::kIo,
                     "the publish queue '" + path + "' cannot be opened: " + db.error().message);
  }
  if (auto s = (*db)->Exec("PRAGMA busy_timeout = 5000"); !s) return s.error();
  if (auto s = (*db)->Exec(kQueueSchema); !s) {
    return MakeError(ErrorCode::kCorrupt,
                     "'" + path + "' is not a drillcal publish queue: " + s.error().message);
  }
  return std::unique_ptr<PublishQueue>(new PublishQueue(std::move(*db), path));
}

Status PublishQueue::Add(const std::string& session_path) {
  std::error_code ec;
  const std::string abs = std::filesystem::absolute(session_path, ec).lexically_normal().string();
  const std::string now = session::NowUtc();
  auto st = db_->Prepare(
      "INSERT INTO publish_queue (path, enqueued_utc, next_attempt_utc) VALUES (?1, ?2, ?2) "
      "ON CONFLICT (path) DO UPDATE SET next_attempt_utc = excluded.next_attempt_utc");
  if (!st) return st.error();
  st->Bind(1, ec ? session_path : abs).Bind(2, now);
  return st->Run();
}

Result<std::vector<QueueEntry>> PublishQueue::Pending() const {
  auto st = db_->Prepare(
      "SELECT path, attempts, enqueued_utc, next_attempt_utc, last_error FROM publish_queue "
      "ORDER BY enqueued_utc, path");
  if (!st) return st.error();
  std::vector<QueueEntry> out;
  while (true) {
    auto row = st->Step();
    if (!row) return row.error();
    if (!*row) break;
    QueueEntry e;
    e.path = st->Text(0);
    e.attempts = static_cast<int>(st->Int(1));
    e.enqueued_utc = st->Text(2);
    e.next_attempt_utc = st->Text(3);
    e.last_error = st->Text(4);
    out.push_back(std::move(e));
  }
  return out;
}

Status PublishQueue::MarkFailed(const std::string& session_path, int attempts,
                                const std::string& why) {
  auto st = db_->Prepare(
      "UPDATE publish_queue SET attempts = ?2, next_attempt_utc = ?3, last_error = ?4 "
      "WHERE path = ?1");
  if (!st) return st.error();
  st->Bind(1, session_path)
      .Bind(2, static_cast<std::int64_t>(attempts))
      .Bind(3, UtcAfter(BackoffSeconds(attempts)))
      .Bind(4, why);
  return st->Run();
}

Status PublishQueue::Remove(const std::string& session_path) {
  auto st = db_->Prepare("DELETE FROM publish_queue WHERE path = ?1");
  if (!st) return st.error();
  st->Bind(1, session_path);
  return st->Run();
}

Result<DrainReport> PublishQueue::Drain(const std::string& uri, const DrainOptions& options) {
  if (auto a = ParseServerAddress(uri); !a) return a.error();
  auto pending = Pending();
  if (!pending) return pending.error();
  const std::string now = options.now_utc.empty() ? session::NowUtc() : options.now_utc;
  std::vector<QueueEntry> due;
  for (const auto& e : *pending) {
    if (options.force || e.next_attempt_utc <= now) due.push_back(e);
  }
  DrainReport report;
  auto finish = [&]() -> Result<DrainReport> {
    auto left = Pending();
    if (!left) return left.error();
    report.remaining = static_cast<int>(left->size());
    const int published = report.inserted + report.replaced + report.unchanged;
    if (report.server_error) {
      report.message =
          report.server_error->message + ", " + Plural(report.remaining, "session") + " queued";
    } else {
      report.message = Plural(published, "session") + " published (" +
                       std::to_string(report.inserted) + " new, " +
                       std::to_string(report.replaced) + " replaced, " +
                       std::to_string(report.unchanged) + " unchanged), " +
                       Plural(report.remaining, "session") + " queued";
    }
    return report;
  };
  if (due.empty()) return finish();

  auto conn = PgConnection::Connect(uri);
  if (!conn) {
    if (!IsUnreachable(conn.error())) return conn.error();
    report.server_error = conn.error();
    for (const auto& e : due) {
      if (auto s = MarkFailed(e.path, e.attempts + 1, conn.error().message); !s) return s.error();
      ++report.failed;
    }
    return finish();
  }
  const std::string host = LocalHostName();
  for (size_t i = 0; i < due.size(); ++i) {
    const QueueEntry& e = due[i];
    auto doc = ReadSessionDocument(e.path, options.publish);
    if (!doc) {
      // The file is the truth: a file that cannot be read now stays queued with its reason.
      if (auto s = MarkFailed(e.path, e.attempts + 1, doc.error().message); !s) return s.error();
      ++report.failed;
      report.lines.push_back(e.path + ": not published: " + doc.error().message);
      continue;
    }
    auto outcome = PublishSession(**conn, *doc, host, options.hook);
    if (!outcome) {
      if (auto s = MarkFailed(e.path, e.attempts + 1, outcome.error().message); !s) {
        return s.error();
      }
      ++report.failed;
      report.lines.push_back(e.path + ": not published: " + outcome.error().message);
      if (IsUnreachable(outcome.error()) || !(*conn)->ok()) {
        // The server went away: the rest keep their place and are counted as attempted.
        report.server_error = outcome.error();
        for (size_t k = i + 1; k < due.size(); ++k) {
          if (auto s = MarkFailed(due[k].path, due[k].attempts + 1, outcome.error().message); !s) {
            return s.error();
          }
          ++report.failed;
        }
        break;
      }
      continue;
    }
    if (auto s = Remove(e.path); !s) return s.error();
    switch (*outcome) {
      case PublishOutcome::kInserted:
        ++report.inserted;
        break;
      case PublishOutcome::kReplaced:
        ++report.replaced;
        break;
      case PublishOutcome::kUnchanged:
        ++report.unchanged;
        break;
    }
    report.lines.push_back(e.path + ": " + PublishOutcomeName(*outcome) + " (" + doc->uuid + ")");
  }
  return finish();
}

}  // namespace drillcal::plant
