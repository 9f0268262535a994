#pragma once
// The publish queue (docs/PLANT_LIBRARY.md, "Queue"): a small SQLite file next to the sessions
// that lists the session files still to be published. The session file stays the truth: the queue
// holds only paths, each publish reads the file as it is then. Entries leave the queue only when
// the library holds that content (inserted, replaced or already there); while the server is
// unreachable they stay, with the attempt count and a back-off before the next automatic try.

#include "core/common/result.h"
#include "core/plant/publisher.h"
#include "core/plant/session_document.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::session {
class SqliteDb;
}

namespace drillcal::plant {

// The queue file's name in a sessions folder.
inline constexpr const char* kQueueFileName = "drillcal-publish-queue.sqlite";

// One pending session.
struct QueueEntry {
  std::string path;  // absolute path of the session file
  int attempts = 0;  // failed attempts so far
  std::string enqueued_utc;
  std::string next_attempt_utc;  // not retried automatically before (ISO 8601 UTC)
  std::string last_error;        // why the last attempt failed ("" before the first)
};

// Seconds to wait after the n-th failed attempt (n >= 1): 30 s doubling up to one hour.
int BackoffSeconds(int attempts);

// ISO 8601 UTC with milliseconds of now + `seconds` (as session::NowUtc()).
std::string UtcAfter(int seconds);

// How Drain works.
struct DrainOptions {
  bool force = false;   // also entries whose back-off has not expired
  std::string now_utc;  // "" = the clock (tests pass a time)
  PublishOptions publish;
  PublishHook hook;  // passed to PublishSession (tests)
};

// What one Drain did.
struct DrainReport {
  int inserted = 0, replaced = 0, unchanged = 0;
  int failed = 0;                     // attempted and still queued
  int remaining = 0;                  // entries left in the queue afterwards
  std::vector<std::string> lines;     // one per attempted session: "<path>: inserted (<uuid>)"
  std::optional<Error> server_error;  // the server was unreachable or lost (entries kept)
  // One sentence: "3 sessions published, 0 queued" or
  // "server db.plant:5432 unreachable: ..., 3 sessions queued".
  std::string message;
};

class PublishQueue {
 public:
  // Opens (creating when missing) the queue file `path`.
  static Result<std::unique_ptr<PublishQueue>> Open(const std::string& path);
  ~PublishQueue();
  PublishQueue(const PublishQueue&) = delete;
  PublishQueue& operator=(const PublishQueue&) = delete;

  // Queues `session_path` (made absolute; a path already queued is due again at once).
  Status Add(const std::string& session_path);
  // Pending entries, oldest first.
  Result<std::vector<QueueEntry>> Pending() const;
  // Publishes the due entries to `uri`. A bad URI or a refused login is the Error (nothing
  // changes); an unreachable server is a report with server_error set (every due entry's attempt
  // counted, its back-off started); a session file that cannot be read stays queued with its
  // reason (counted in failed).
  Result<DrainReport> Drain(const std::string& uri, const DrainOptions& options = {});

  const std::string& path() const { return path_; }

 private:
  PublishQueue(std::unique_ptr<session::SqliteDb> db, std::string path);
  Status MarkFailed(const std::string& session_path, int attempts, const std::string& why);
  Status Remove(const std::string& session_path);
  std::unique_ptr<session::SqliteDb> db_;
  std::string path_;
};

}  // namespace drillcal::plant
