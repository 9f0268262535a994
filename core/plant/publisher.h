#pragma once
// Publishing one session to the plant library (docs/PLANT_LIBRARY.md): the whole session in one
// transaction, keyed by its UUID and the SHA-256 of its content, so publishing is idempotent:
// a new UUID is inserted, the same UUID with the same hash changes nothing, the same UUID with a
// new hash (the session grew, a re-solve) replaces every row of that session; a kill or lost
// connection in the middle leaves the library as it was before.

#include "core/common/result.h"
#include "core/plant/pg_connection.h"
#include "core/plant/session_document.h"

#include <functional>
#include <string>

namespace drillcal::plant {

// What a publish did.
enum class PublishOutcome {
  kInserted,   // the library did not know the session
  kUnchanged,  // same UUID and content hash: nothing written
  kReplaced,   // same UUID, new content: the session's rows replaced
};
// "inserted", "unchanged", "replaced".
const char* PublishOutcomeName(PublishOutcome o);

// Called between the statements of the publish transaction with the name of the table about to
// be written ("sessions", "steps", ..., "commit"): lets a test kill the server in the middle.
using PublishHook = std::function<void(const std::string& stage)>;

// Publishes `doc` through `db` (migrating the schema first when needed). `source_host` is recorded
// with the row (which PC published it). Errors: IsUnreachable(e) when the server went away (the
// transaction is then rolled back by the server), kRefused for a role without INSERT privilege.
Result<PublishOutcome> PublishSession(PgConnection& db, const SessionDocument& doc,
                                      const std::string& source_host, const PublishHook& hook = {});

// This PC's host name (gethostname), for source_host.
std::string LocalHostName();

}  // namespace drillcal::plant
