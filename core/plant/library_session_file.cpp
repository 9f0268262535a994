#include "core/plant/library_session_file.h"

#include "core/plant/plant_schema.h"
#include "core/plant/session_document.h"
#include "core/session/file_util.h"
#include "core/session/schema.h"
#include "core/session/sqlite_db.h"

#include <libpq-fe.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <utility>

namespace drillcal::plant {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A timestamptz column as the ISO 8601 UTC text of the session files (milliseconds, as NowUtc).
std::string Iso(const std::string& column) {
  return "to_char(" + column + " AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"')";
}

// The text of a jsonb column as the compact JSON the session files hold.
Result<std::string> JsonText(const PgRows& r, int row, int col, const std::string& what) {
  const json j = json::parse(r.Text(row, col), nullptr, false);
  if (j.is_discarded())
    return MakeError(ErrorCode::kCorrupt, "the library's " + what + " is not JSON");
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::vector<std::uint8_t> FromHex(const std::string& hex) {
  auto nibble = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return 0;
  };
  std::vector<std::uint8_t> out(hex.size() / 2);
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<std::uint8_t>(nibble(hex[2 * i]) * 16 + nibble(hex[2 * i + 1]));
  return out;
}

std::string ReadSmallFile(const fs::path& p) {
  std::ifstream in(p);
  std::string s;
  std::getline(in, s);
  return s;
}

// Everything the library holds of one session, read in one snapshot.
struct LibraryRows {
  std::string content_hash, software_version;
  bool images_included = false;
  int file_schema_version = 0;
  std::optional<PgRows> session, measurements, images, results, events, audit;
};

Result<LibraryRows> ReadRows(PgConnection& db, const std::string& uuid) {
  LibraryRows out;
  // One snapshot: a publisher replacing the session meanwhile is seen wholly or not at all.
  if (auto s = db.Run("BEGIN ISOLATION LEVEL REPEATABLE READ READ ONLY"); !s) return s.error();
  auto fail = [&](Error e) -> Error {
    if (db.ok()) (void)db.Run("ROLLBACK");
    e.message = "reading session " + uuid + " from the library: " + e.message;
    return e;
  };
  const std::vector<PgParam> p = {uuid};
  const std::string where = " WHERE session_uuid = $1::uuid ORDER BY ";
  auto session = db.Exec(
      "SELECT content_hash, images_included, file_schema_version, cell, workpiece, "
      "operator_name, software_version, " +
          Iso("started_utc") +
          ", notes, device_config::text, array_to_json(planned_steps)::text "
          "FROM drillcal.sessions WHERE uuid = $1::uuid",
      p);
  if (!session) return fail(session.error());
  if (session->rows() != 1) {
    (void)db.Run("ROLLBACK");
    return MakeError(ErrorCode::kNotFound, "the plant library has no session " + uuid);
  }
  auto measurements = db.Exec("SELECT id, step, kind, " + Iso("captured_utc") +
                                  ", software_version, payload::text, image_bytes FROM "
                                  "drillcal.measurements" +
                                  where + "id",
                              p);
  if (!measurements) return fail(measurements.error());
  auto images = db.Exec(
      "SELECT measurement_id, encode(png, 'hex') FROM drillcal.images" + where + "measurement_id",
      p);
  if (!images) return fail(images.error());
  auto results = db.Exec("SELECT id, step, method, " + Iso("created_utc") +
                             ", created_by, software_version, verdict, reasons::text, "
                             "options::text, summary::text, input_ids::text, derived_from FROM "
                             "drillcal.results" +
                             where + "id",
                         p);
  if (!results) return fail(results.error());
  auto events = db.Exec("SELECT id, step, completed, " + Iso("at_utc") +
                            ", who FROM drillcal.step_events" + where + "id",
                        p);
  if (!events) return fail(events.error());
  auto audit = db.Exec("SELECT id, " + Iso("at_utc") +
                           ", who, step, what, details::text FROM drillcal.audit" + where + "id",
                       p);
  if (!audit) return fail(audit.error());
  if (auto s = db.Run("COMMIT"); !s) return fail(s.error());
  out.content_hash = session->Text(0, 0);
  out.images_included = session->Text(0, 1) == "t";
  out.file_schema_version = std::stoi("0" + session->Text(0, 2));
  out.software_version = session->Text(0, 6);
  out.session.emplace(std::move(*session));
  out.measurements.emplace(std::move(*measurements));
  out.images.emplace(std::move(*images));
  out.results.emplace(std::move(*results));
  out.events.emplace(std::move(*events));
  out.audit.emplace(std::move(*audit));
  return out;
}

// Writes the rows as a current-schema session file at `path` (which must not exist).
Status WriteSessionFile(const std::string& path, const std::string& uuid, const LibraryRows& rows,
                        const std::string& origin) {
  using session::SqliteDb;
  auto opened = SqliteDb::Open(path, session::OpenMode::kCreate);
  if (!opened) return opened.error();
  SqliteDb& db = **opened;
  const std::string pragmas = "PRAGMA application_id = " + std::to_string(session::kApplicationId) +
                              "; PRAGMA user_version = " + std::to_string(session::kSchemaVersion) +
                              ";";
  if (auto s = db.Exec(pragmas); !s.ok()) return s.error();
  session::SqliteTransaction tx(db);
  if (!tx.begin_status().ok()) return tx.begin_status().error();
  if (auto s = db.Exec(session::CurrentSchemaSql()); !s.ok()) return s.error();
  auto run = [&](const std::string& sql, auto&& bind) -> Status {
    auto st = db.Prepare(sql);
    if (!st) return st.error();
    bind(*st);
    return st->Run();
  };
  // Text or NULL.
  auto text_or_null = [](session::SqliteStatement& st, int i, const PgRows& r, int row, int col) {
    if (r.IsNull(row, col))
      st.BindNull(i);
    else
      st.Bind(i, r.Text(row, col));
  };
  if (auto s = run("INSERT INTO meta(key, value) VALUES ('format', 'drillcal-session'), "
                   "('created_by_version', ?1), ('copied_from', ?2)",
                   [&](auto& st) { st.Bind(1, rows.software_version).Bind(2, origin); });
      !s.ok())
    return s.error();

  const PgRows& se = *rows.session;
  auto device_config = JsonText(se, 0, 9, "device configuration");
  if (!device_config) return device_config.error();
  auto planned = JsonText(se, 0, 10, "planned steps");
  if (!planned) return planned.error();
  if (auto s = run("INSERT INTO session(id, uuid, created_utc, cell, workpiece, operator, "
                   "software_version, device_config_json, planned_steps_json, notes) VALUES (1, "
                   "?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)",
                   [&](auto& st) {
                     st.Bind(1, uuid)
                         .Bind(2, se.Text(0, 7))
                         .Bind(3, se.Text(0, 3))
                         .Bind(4, se.Text(0, 4))
                         .Bind(5, se.Text(0, 5))
                         .Bind(6, se.Text(0, 6))
                         .Bind(7, *device_config)
                         .Bind(8, *planned)
                         .Bind(9, se.Text(0, 8));
                   });
      !s.ok())
    return s.error();

  std::map<std::string, std::string> png_hex;
  for (int i = 0; i < rows.images->rows(); ++i)
    png_hex[rows.images->Text(i, 0)] = rows.images->Text(i, 1);
  const PgRows& m = *rows.measurements;
  for (int i = 0; i < m.rows(); ++i) {
    auto payload = JsonText(m, i, 5, "payload of measurement " + m.Text(i, 0));
    if (!payload) return payload.error();
    const auto png = png_hex.find(m.Text(i, 0));
    if (auto s = run("INSERT INTO measurement(id, step, kind, captured_utc, software_version, "
                     "payload_json, image_png) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
                     [&](auto& st) {
                       st.Bind(1, static_cast<std::int64_t>(std::stoll(m.Text(i, 0))))
                           .Bind(2, m.Text(i, 1))
                           .Bind(3, m.Text(i, 2))
                           .Bind(4, m.Text(i, 3))
                           .Bind(5, m.Text(i, 4))
                           .Bind(6, *payload);
                       if (png != png_hex.end())
                         st.BindBlob(7, FromHex(png->second));
                       else
                         st.BindNull(7);
                     });
        !s.ok())
      return s.error();
  }

  const PgRows& r = *rows.results;
  for (int i = 0; i < r.rows(); ++i) {
    const std::string where = "result " + r.Text(i, 0);
    auto reasons = JsonText(r, i, 7, "reasons of " + where);
    auto options = JsonText(r, i, 8, "options of " + where);
    auto summary = JsonText(r, i, 9, "summary of " + where);
    if (!reasons) return reasons.error();
    if (!options) return options.error();
    if (!summary) return summary.error();
    const std::int64_t id = std::stoll(r.Text(i, 0));
    if (auto s = run("INSERT INTO result(id, step, method, created_utc, created_by, "
                     "software_version, options_json, summary_json, verdict, reasons_json, "
                     "derived_from) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)",
                     [&](auto& st) {
                       st.Bind(1, id)
                           .Bind(2, r.Text(i, 1))
                           .Bind(3, r.Text(i, 2))
                           .Bind(4, r.Text(i, 3))
                           .Bind(5, r.Text(i, 4))
                           .Bind(6, r.Text(i, 5))
                           .Bind(7, *options)
                           .Bind(8, *summary)
                           .Bind(9, r.Text(i, 6))
                           .Bind(10, *reasons);
                       text_or_null(st, 11, r, i, 11);
                     });
        !s.ok())
      return s.error();
    const json inputs = json::parse(r.Text(i, 10), nullptr, false);
    if (!inputs.is_array())
      return MakeError(ErrorCode::kCorrupt, "the library's inputs of " + where + " are no list");
    for (const auto& in : inputs) {
      if (!in.is_number_integer())
        return MakeError(ErrorCode::kCorrupt, "the library's inputs of " + where + " are no ids");
      if (auto s = run("INSERT INTO result_input(result_id, measurement_id) VALUES (?1, ?2)",
                       [&](auto& st) { st.Bind(1, id).Bind(2, in.get<std::int64_t>()); });
          !s.ok())
        return s.error();
    }
  }

  const PgRows& e = *rows.events;
  for (int i = 0; i < e.rows(); ++i) {
    if (auto s = run("INSERT INTO step_event(id, step, event, at_utc, who) VALUES (?1, ?2, ?3, "
                     "?4, ?5)",
                     [&](auto& st) {
                       st.Bind(1, static_cast<std::int64_t>(std::stoll(e.Text(i, 0))))
                           .Bind(2, e.Text(i, 1))
                           .Bind(3, std::string(e.Text(i, 2) == "t" ? "completed" : "started"))
                           .Bind(4, e.Text(i, 3))
                           .Bind(5, e.Text(i, 4));
                     });
        !s.ok())
      return s.error();
  }

  const PgRows& a = *rows.audit;
  for (int i = 0; i < a.rows(); ++i) {
    auto details = JsonText(a, i, 5, "details of audit entry " + a.Text(i, 0));
    if (!details) return details.error();
    if (auto s = run("INSERT INTO audit(id, at_utc, who, step, what, details_json) VALUES (?1, "
                     "?2, ?3, ?4, ?5, ?6)",
                     [&](auto& st) {
                       st.Bind(1, static_cast<std::int64_t>(std::stoll(a.Text(i, 0))))
                           .Bind(2, a.Text(i, 1))
                           .Bind(3, a.Text(i, 2));
                       text_or_null(st, 4, a, i, 3);
                       st.Bind(5, a.Text(i, 4)).Bind(6, *details);
                     });
        !s.ok())
      return s.error();
  }
  return tx.Commit();
}

// The hash of the document read from the file at `path`, with what cannot match by construction
// taken from the library (see FetchSessionFile).
Result<std::string> HashOfFile(const std::string& path, const LibraryRows& rows) {
  PublishOptions options;
  options.include_images = rows.images_included;
  auto doc = ReadSessionDocument(path, options);
  if (!doc) return doc.error();
  json& c = doc->content;
  std::map<std::string, std::string> image_bytes;
  const PgRows& m = *rows.measurements;
  for (int i = 0; i < m.rows(); ++i) image_bytes[m.Text(i, 0)] = m.Text(i, 6);
  for (auto& x : c["measurements"]) {
    const auto it = image_bytes.find(std::to_string(x["id"].get<std::int64_t>()));
    if (it != image_bytes.end() && x["image_bytes"].get<std::int64_t>() == 0 && !it->second.empty())
      x["image_bytes"] = std::stoll(it->second);
  }
  if (rows.file_schema_version > 0) {
    c["session"]["file_schema_version"] = rows.file_schema_version;
    c["document"]["session"]["schema_version"] = rows.file_schema_version;
  }
  return Sha256Hex(c.dump(-1, ' ', false, json::error_handler_t::replace));
}

std::string SafeName(const std::string& s) {
  std::string out;
  for (char ch : s) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '.' || ch == '-';
    out += ok ? ch : '_';
  }
  return out;
}

bool LooksLikeUuid(const std::string& s) {
  if (s.size() != 36) return false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    const bool dash = i == 8 || i == 13 || i == 18 || i == 23;
    if (dash ? ch != '-' : !std::isxdigit(static_cast<unsigned char>(ch))) return false;
  }
  return true;
}

}  // namespace

Result<std::unique_ptr<PgConnection>> ConnectReadOnly(const std::string& uri) {
  auto c = PgConnection::Connect(uri);
  if (!c) return c.error();
  if (auto s = (*c)->Run("SET SESSION CHARACTERISTICS AS TRANSACTION READ ONLY"); !s)
    return s.error();
  return c;
}

Status CheckPlantUri(const std::string& uri) {
  if (auto a = ParseServerAddress(uri); !a) return a.error();
  char* err = nullptr;
  PQconninfoOption* opts = PQconninfoParse(uri.c_str(), &err);
  if (err) PQfreemem(err);
  bool password = false;
  for (PQconninfoOption* o = opts; o && o->keyword; ++o)
    password = password || (std::string(o->keyword) == "password" && o->val && *o->val);
  if (opts) PQconninfoFree(opts);
  if (password) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "it holds a password; keep the password in ~/.pgpass of this PC's user "
                     "instead (the settings are stored as plain text)");
  }
  return Ok{};
}

Result<std::string> LibraryCacheFolder(const std::string& cache_root, const std::string& uri) {
  auto a = ParseServerAddress(uri);
  if (!a) return a.error();
  if (cache_root.empty())
    return MakeError(ErrorCode::kInvalidArgument, "no cache folder for the plant library given");
  const std::string name = SafeName(a->host + "_" + a->port + "_" + a->dbname);
  return (fs::path(cache_root) / name).string();
}

Result<LibrarySessionFile> FetchSessionFile(PgConnection& db, const std::string& uuid,
                                            const std::string& cache_dir) {
  if (!LooksLikeUuid(uuid))
    return MakeError(ErrorCode::kInvalidArgument, "'" + uuid + "' is not a session UUID");
  std::error_code ec;
  fs::create_directories(cache_dir, ec);
  if (ec) {
    return MakeError(ErrorCode::kIo, "cannot create the plant library's cache folder '" +
                                         cache_dir + "': " + ec.message());
  }
  const fs::path file = fs::path(cache_dir) / (uuid + session::kSessionExtension);
  const fs::path hash_file = fs::path(cache_dir) / (uuid + ".sha256");
  if (auto s = CheckPlantSchema(db); !s) return s.error();
  // First only the hash: a cached file of the same content is not fetched again.
  auto head = db.Exec(
      "SELECT s.content_hash, s.images_included, (SELECT count(*) FROM drillcal.measurements m "
      "WHERE m.session_uuid = s.uuid AND m.image_bytes > 0 AND NOT EXISTS (SELECT 1 FROM "
      "drillcal.images i WHERE i.session_uuid = m.session_uuid AND i.measurement_id = m.id)) "
      "FROM drillcal.sessions s WHERE s.uuid = $1::uuid",
      {uuid});
  if (!head) return head.error();
  if (head->rows() != 1)
    return MakeError(ErrorCode::kNotFound, "the plant library has no session " + uuid);
  LibrarySessionFile out;
  out.uuid = uuid;
  out.path = file.string();
  out.content_hash = head->Text(0, 0);
  out.images_included = head->Text(0, 1) == "t";
  out.images_missing = std::stoll("0" + head->Text(0, 2));
  if (fs::exists(file, ec) && ReadSmallFile(hash_file) == out.content_hash) {
    out.from_cache = true;
    return out;
  }
  auto rows = ReadRows(db, uuid);
  if (!rows) return rows.error();
  out.content_hash = rows->content_hash;
  out.images_included = rows->images_included;
  const fs::path part = fs::path(cache_dir) /
                        (uuid + "." + session::NewUuid() + ".part" + session::kSessionExtension);
  auto cleanup = [&] {
    std::error_code e;
    fs::remove(part, e);
    fs::remove(part.string() + "-journal", e);
  };
  const std::string origin = "plant library " + db.address().Label() + "/" + db.address().dbname +
                             " at hash " + rows->content_hash;
  if (auto s = WriteSessionFile(part.string(), uuid, *rows, origin); !s.ok()) {
    cleanup();
    Error e = s.error();
    e.message =
        "writing session " + uuid + " from the library to '" + part.string() + "': " + e.message;
    return e;
  }
  auto hash = HashOfFile(part.string(), *rows);
  if (!hash) {
    cleanup();
    return hash.error();
  }
  if (*hash != rows->content_hash) {
    cleanup();
    return MakeError(ErrorCode::kCorrupt,
                     "session " + uuid + " read back from the library has content hash " +
                         hash->substr(0, 12) + "..., the library's is " +
                         rows->content_hash.substr(0, 12) +
                         "...: the library's rows do not make that session (not opened)");
  }
  fs::permissions(part, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read,
                  fs::perm_options::replace, ec);
  fs::rename(part, file, ec);
  if (ec) {
    cleanup();
    return MakeError(ErrorCode::kIo,
                     "cannot move the session into '" + file.string() + "': " + ec.message());
  }
  {
    std::ofstream h(hash_file, std::ios::trunc);
    h << rows->content_hash << "\n";
    if (!h) return MakeError(ErrorCode::kIo, "cannot write '" + hash_file.string() + "'");
  }
  return out;
}

int PruneSessionCache(const std::string& cache_dir, const std::vector<std::string>& keep) {
  const std::set<std::string> k(keep.begin(), keep.end());
  std::error_code ec;
  int removed = 0;
  std::vector<fs::path> drop;
  for (const auto& entry : fs::directory_iterator(cache_dir, ec)) {
    const fs::path p = entry.path();
    const std::string ext = p.extension().string();
    if (ext != session::kSessionExtension && ext != ".sha256") continue;
    std::string stem = p.stem().string();
    if (stem.size() > 36) stem = stem.substr(0, 36);  // "<uuid>.<tmp>.part"
    if (k.count(stem) == 0) drop.push_back(p);
  }
  for (const auto& p : drop) {
    std::error_code e;
    if (fs::remove(p, e) && p.extension() == session::kSessionExtension) ++removed;
  }
  return removed;
}

}  // namespace drillcal::plant
