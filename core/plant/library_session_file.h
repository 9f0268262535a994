#pragma once
// Reading one session back out of the plant library (docs/PLANT_LIBRARY.md, "Reviewing from the
// database"): the library's rows of a session are written into a session file of the current
// schema in a cache folder, so the review reads it with core/session's SessionReader unchanged.
// The file is checked against the library: the document built from it (session_document.h) must
// have the content hash the library stores, else it is removed and the difference is the error.
// The file is made read-only: nothing the review does goes back to the database.

#include "core/common/result.h"
#include "core/plant/pg_connection.h"

#include <memory>
#include <string>
#include <vector>

namespace drillcal::plant {

// Connects to `uri` for reading only: every transaction of the connection is READ ONLY, so even
// a writer's login cannot change the library through it (the review's connection).
Result<std::unique_ptr<PgConnection>> ConnectReadOnly(const std::string& uri);

// Checks a database URI for a setting that is stored as plain text: it must parse (libpq) and
// must not hold a password (that belongs in ~/.pgpass). kInvalidArgument with the reason (no
// password in the message).
Status CheckPlantUri(const std::string& uri);

// One session of the library as a file.
struct LibrarySessionFile {
  std::string uuid;
  std::string path;                 // the session file in the cache folder
  std::string content_hash;         // the library's, which the file's content matches
  bool images_included = false;     // false: the images were not published, the file has none
  std::int64_t images_missing = 0;  // measurements whose image the library does not hold
  bool from_cache = false;          // the file was already there with this content hash
};

// The cache folder of `uri` below `cache_root`: one folder per server and database
// ("<root>/<host>_<port>_<dbname>"), never with the user or password in its name.
Result<std::string> LibraryCacheFolder(const std::string& cache_root, const std::string& uri);

// Writes session `uuid` of the library into `cache_dir` as "<uuid>.drillcal" (with a
// "<uuid>.sha256" beside it naming the content hash), unless it is already there with the
// library's current content hash. kNotFound when the library has no such session; kCorrupt when
// the file's content does not match the library's hash (the file is then removed). The content
// that cannot match by construction is left out of the comparison and said here: a measurement's
// image size when the images were not published (the file has no image), and the schema version
// of a file that was published from an older schema (the file is of the current one).
Result<LibrarySessionFile> FetchSessionFile(PgConnection& db, const std::string& uuid,
                                            const std::string& cache_dir);

// Removes the cached files of sessions not in `keep` (uuids) from `cache_dir`: a session deleted
// from the library leaves the cache with the next full listing. Returns how many were removed.
int PruneSessionCache(const std::string& cache_dir, const std::vector<std::string>& keep);

}  // namespace drillcal::plant
