#include "core/plant/plant_schema.h"

#include <string>

namespace drillcal::plant {
namespace {

// Key of the advisory lock that serialises migrations on one database ("drillcal" in ASCII).
constexpr const char* kMigrationLock = "SELECT pg_advisory_xact_lock(7237117661611716460)";

constexpr const char* kBootstrap =
    "CREATE SCHEMA IF NOT EXISTS drillcal;"
    "CREATE TABLE IF NOT EXISTS drillcal.schema_version ("
    "  version integer PRIMARY KEY,"
    "  description text NOT NULL,"
    "  applied_utc timestamptz NOT NULL DEFAULT now())";

// Version 1: one row per session and a table per kind of content, each row keyed by the session
// and the id it has in the session file, so a session is there whole or not at all.
constexpr const char* kV1Tables = R"sql(
CREATE TABLE drillcal.sessions (
  uuid uuid PRIMARY KEY,
  content_hash text NOT NULL CHECK (content_hash ~ '^[0-9a-f]{64}$'),
  kind text NOT NULL,
  cell text NOT NULL,
  workpiece text NOT NULL,
  operator_name text NOT NULL,
  software_version text NOT NULL,
  started_utc timestamptz NOT NULL,
  finished_utc timestamptz,
  complete boolean NOT NULL,
  status text NOT NULL,
  verdict text,
  verdict_result_id bigint,
  file_schema_version integer NOT NULL,
  planned_steps text[] NOT NULL,
  notes text NOT NULL,
  device_config jsonb NOT NULL,
  source_host text NOT NULL,
  source_path text NOT NULL,
  images_included boolean NOT NULL,
  counts jsonb NOT NULL,
  document jsonb NOT NULL,
  first_published_utc timestamptz NOT NULL DEFAULT now(),
  published_utc timestamptz NOT NULL DEFAULT now(),
  revision integer NOT NULL DEFAULT 1
);
CREATE INDEX sessions_cell_started ON drillcal.sessions (cell, started_utc);
CREATE INDEX sessions_started ON drillcal.sessions (started_utc);

CREATE TABLE drillcal.steps (
  session_uuid uuid NOT NULL REFERENCES drillcal.sessions ON DELETE CASCADE,
  step text NOT NULL,
  status text NOT NULL,
  completed_utc timestamptz,
  measurements integer NOT NULL,
  results integer NOT NULL,
  latest_result_id bigint,
  verdict text,
  reasons jsonb NOT NULL,
  PRIMARY KEY (session_uuid, step)
);

CREATE TABLE drillcal.step_events (
  session_uuid uuid NOT NULL REFERENCES drillcal.sessions ON DELETE CASCADE,
  id bigint NOT NULL,
  step text NOT NULL,
  completed boolean NOT NULL,
  at_utc timestamptz NOT NULL,
  who text NOT NULL,
  PRIMARY KEY (session_uuid, id)
);

CREATE TABLE drillcal.measurements (
  session_uuid uuid NOT NULL REFERENCES drillcal.sessions ON DELETE CASCADE,
  id bigint NOT NULL,
  step text NOT NULL,
  kind text NOT NULL,
  captured_utc timestamptz NOT NULL,
  software_version text NOT NULL,
  payload jsonb NOT NULL,
  image_bytes bigint NOT NULL,
  PRIMARY KEY (session_uuid, id)
);

CREATE TABLE drillcal.images (
  session_uuid uuid NOT NULL,
  measurement_id bigint NOT NULL,
  png bytea NOT NULL,
  PRIMARY KEY (session_uuid, measurement_id),
  FOREIGN KEY (session_uuid, measurement_id)
    REFERENCES drillcal.measurements (session_uuid, id) ON DELETE CASCADE
);

CREATE TABLE drillcal.results (
  session_uuid uuid NOT NULL REFERENCES drillcal.sessions ON DELETE CASCADE,
  id bigint NOT NULL,
  step text NOT NULL,
  method text NOT NULL,
  created_utc timestamptz NOT NULL,
  created_by text NOT NULL,
  software_version text NOT NULL,
  verdict text NOT NULL,
  reasons jsonb NOT NULL,
  options jsonb NOT NULL,
  summary jsonb NOT NULL,
  input_ids jsonb NOT NULL,
  derived_from bigint,
  PRIMARY KEY (session_uuid, id)
);

CREATE TABLE drillcal.frames (
  session_uuid uuid NOT NULL,
  result_id bigint NOT NULL,
  method text NOT NULL,
  created_utc timestamptz NOT NULL,
  verdict text NOT NULL,
  x_mm double precision NOT NULL,
  y_mm double precision NOT NULL,
  z_mm double precision NOT NULL,
  a_deg double precision NOT NULL,
  b_deg double precision NOT NULL,
  c_deg double precision NOT NULL,
  sigma_tx_mm double precision,
  sigma_ty_mm double precision,
  sigma_tz_mm double precision,
  sigma_rx_deg double precision,
  sigma_ry_deg double precision,
  sigma_rz_deg double precision,
  covariance jsonb,
  rms_mm double precision NOT NULL,
  max_mm double precision NOT NULL,
  check_rms_mm double precision NOT NULL,
  check_max_mm double precision NOT NULL,
  calibration_id bigint,
  calibration_source text NOT NULL,
  PRIMARY KEY (session_uuid, result_id),
  FOREIGN KEY (session_uuid, result_id)
    REFERENCES drillcal.results (session_uuid, id) ON DELETE CASCADE
);

CREATE TABLE drillcal.holes (
  session_uuid uuid NOT NULL,
  result_id bigint NOT NULL,
  hole text NOT NULL,
  hole_kind text NOT NULL,
  nominal_x_mm double precision, nominal_y_mm double precision, nominal_z_mm double precision,
  measured_x_mm double precision, measured_y_mm double precision, measured_z_mm double precision,
  fitted_x_mm double precision, fitted_y_mm double precision, fitted_z_mm double precision,
  residual_x_mm double precision, residual_y_mm double precision, residual_z_mm double precision,
  residual_mm double precision,
  sigma_x_mm double precision, sigma_y_mm double precision, sigma_z_mm double precision,
  radius95_mm double precision,
  PRIMARY KEY (session_uuid, result_id, hole_kind, hole),
  FOREIGN KEY (session_uuid, result_id)
    REFERENCES drillcal.frames (session_uuid, result_id) ON DELETE CASCADE
);

CREATE TABLE drillcal.audit (
  session_uuid uuid NOT NULL REFERENCES drillcal.sessions ON DELETE CASCADE,
  id bigint NOT NULL,
  at_utc timestamptz NOT NULL,
  who text NOT NULL,
  step text,
  what text NOT NULL,
  details jsonb NOT NULL,
  PRIMARY KEY (session_uuid, id)
);
)sql";

// Version 2: the reviewers' read-only group role and the publishers' writer role. Roles belong to
// the whole server: a connecting user that may not create roles gets a NOTICE instead (the DBA
// creates them, docs/PLANT_LIBRARY.md) and the grants follow once they exist.
constexpr const char* kV2Roles = R"sql(
DO $$
DECLARE
  can_create boolean;
BEGIN
  SELECT rolcreaterole OR rolsuper INTO can_create FROM pg_roles WHERE rolname = current_user;
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'drillcal_reviewer') THEN
    IF can_create THEN
      CREATE ROLE drillcal_reviewer NOLOGIN;
    ELSE
      RAISE NOTICE 'drillcal: role drillcal_reviewer not created (% may not create roles)', current_user;
    END IF;
  END IF;
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'drillcal_writer') THEN
    IF can_create THEN
      CREATE ROLE drillcal_writer NOLOGIN;
    ELSE
      RAISE NOTICE 'drillcal: role drillcal_writer not created (% may not create roles)', current_user;
    END IF;
  END IF;
  IF EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'drillcal_reviewer') THEN
    GRANT USAGE ON SCHEMA drillcal TO drillcal_reviewer;
    GRANT SELECT ON ALL TABLES IN SCHEMA drillcal TO drillcal_reviewer;
    ALTER DEFAULT PRIVILEGES IN SCHEMA drillcal GRANT SELECT ON TABLES TO drillcal_reviewer;
  END IF;
  IF EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'drillcal_writer') THEN
    GRANT USAGE ON SCHEMA drillcal TO drillcal_writer;
    GRANT SELECT, INSERT, UPDATE, DELETE ON ALL TABLES IN SCHEMA drillcal TO drillcal_writer;
    ALTER DEFAULT PRIVILEGES IN SCHEMA drillcal
      GRANT SELECT, INSERT, UPDATE, DELETE ON TABLES TO drillcal_writer;
  END IF;
END
$$;
)sql";

// Version 3: the plant's users for sign-in and sign-off (docs/ROLES.md), in a schema of their own,
// "drillcal_auth": the grants on every table of schema "drillcal" (the reviewers' SELECT, also
// migration 2's default privileges) never reach the password hashes. Only the writers (the cell
// PCs, which verify passwords) get the table; the reviewers get nothing on it.
constexpr const char* kV3Users = R"sql(
CREATE SCHEMA drillcal_auth;
REVOKE ALL ON SCHEMA drillcal_auth FROM PUBLIC;
CREATE TABLE drillcal_auth.users (
  name text PRIMARY KEY CHECK (length(name) BETWEEN 1 AND 64 AND name = btrim(name)),
  role text NOT NULL CHECK (role IN ('operator', 'engineer', 'administrator')),
  password_hash text NOT NULL CHECK (password_hash LIKE '$argon2id$%'),
  failed_attempts integer NOT NULL DEFAULT 0 CHECK (failed_attempts >= 0),
  locked_until_utc timestamptz,
  created_utc timestamptz NOT NULL DEFAULT now(),
  changed_utc timestamptz NOT NULL DEFAULT now()
);
CREATE UNIQUE INDEX users_name_any_case ON drillcal_auth.users (lower(name));
REVOKE ALL ON drillcal_auth.users FROM PUBLIC;
)sql";

// Migration 3's grants (run again by GrantRoles): the writers may use the users table, the
// reviewers may not (revoked in case a DBA granted it by hand).
constexpr const char* kV3UserGrants = R"sql(
DO $$
BEGIN
  IF EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'drillcal_writer') THEN
    GRANT USAGE ON SCHEMA drillcal_auth TO drillcal_writer;
    GRANT SELECT, INSERT, UPDATE, DELETE ON drillcal_auth.users TO drillcal_writer;
  END IF;
  IF EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'drillcal_reviewer') THEN
    REVOKE ALL ON drillcal_auth.users FROM drillcal_reviewer;
    REVOKE ALL ON SCHEMA drillcal_auth FROM drillcal_reviewer;
  END IF;
END
$$;
)sql";

// Migration 3 whole: the table and its grants.
const std::string& V3Sql() {
  static const std::string sql = std::string(kV3Users) + kV3UserGrants;
  return sql;
}

Result<int> ReadVersion(PgConnection& db) {
  auto exists = db.Exec("SELECT to_regclass('drillcal.schema_version') IS NOT NULL");
  if (!exists) return exists.error();
  if (exists->Text(0, 0) != "t") return 0;
  auto v = db.Exec("SELECT coalesce(max(version), 0) FROM drillcal.schema_version");
  if (!v) return v.error();
  return std::stoi(v->Text(0, 0));
}

}  // namespace

const std::vector<Migration>& Migrations() {
  static const std::vector<Migration> list = {
      {1, "sessions, steps, step events, measurements, images, results, frames, holes, audit",
       kV1Tables},
      {2, "roles drillcal_reviewer (SELECT only) and drillcal_writer", kV2Roles},
      {3, "users (sign-in and sign-off) in schema drillcal_auth, for drillcal_writer only",
       V3Sql().c_str()},
  };
  return list;
}

int CurrentPlantSchemaVersion() { return Migrations().back().version; }

Result<int> StoredPlantSchemaVersion(PgConnection& db) { return ReadVersion(db); }

Result<MigrationReport> ApplyMigrations(PgConnection& db, int up_to) {
  const int target = up_to > 0 ? up_to : CurrentPlantSchemaVersion();
  auto stored = ReadVersion(db);
  if (!stored) return stored.error();
  MigrationReport report;
  report.from_version = report.to_version = *stored;
  if (*stored > CurrentPlantSchemaVersion()) {
    return MakeError(ErrorCode::kUnsupported,
                     "the plant library on " + db.address().Label() + " has schema version " +
                         std::to_string(*stored) + ", newer than this drillcal's " +
                         std::to_string(CurrentPlantSchemaVersion()) + ": update drillcal");
  }
  for (const Migration& m : Migrations()) {
    if (m.version <= report.to_version || m.version > target) continue;
    if (auto s = db.Run("BEGIN"); !s) return s.error();
    auto fail = [&](const Error& e) -> Error {
      (void)db.Run("ROLLBACK");
      Error out = e;
      out.message =
          "migration " + std::to_string(m.version) + " of the plant library: " + e.message;
      return out;
    };
    if (auto s = db.Exec(kMigrationLock); !s) return fail(s.error());
    if (auto s = db.Run(kBootstrap); !s) return fail(s.error());
    auto now = ReadVersion(db);  // another publisher may have applied it meanwhile
    if (!now) return fail(now.error());
    if (*now < m.version) {
      if (auto s = db.Run(m.sql); !s) return fail(s.error());
      if (auto s = db.Exec("INSERT INTO drillcal.schema_version (version, description) "
                           "VALUES ($1, $2)",
                           {std::to_string(m.version), std::string(m.description)});
          !s) {
        return fail(s.error());
      }
    }
    if (auto s = db.Run("COMMIT"); !s) return fail(s.error());
    report.to_version = m.version;
  }
  if (report.to_version >= 2 && report.from_version < 2) {
    auto roles = db.Exec("SELECT count(*) FROM pg_roles WHERE rolname IN ($1, $2)",
                         {std::string(kReviewerRole), std::string(kWriterRole)});
    if (roles && roles->Text(0, 0) != "2") {
      report.notes.push_back(
          "roles drillcal_reviewer and drillcal_writer are missing (the connecting user may not "
          "create roles): create them as docs/PLANT_LIBRARY.md says, then run drillcal-cli library "
          "migrate");
    }
  }
  return report;
}

Status GrantRoles(PgConnection& db) {
  auto v = ReadVersion(db);
  if (!v) return v.error();
  if (*v < 2) return MakeError(ErrorCode::kNotFound, "the plant library has no schema yet");
  if (auto s = db.Run(kV2Roles); !s) return s;
  // Migration 2's grants on every table of schema drillcal do not reach drillcal_auth.users.
  if (*v >= 3) return db.Run(kV3UserGrants);
  return Ok{};
}

Status CheckPlantSchema(PgConnection& db) {
  auto v = ReadVersion(db);
  if (!v) return v.error();
  if (*v == 0) {
    return MakeError(ErrorCode::kNotFound, "the database on " + db.address().Label() +
                                               " holds no plant library yet (publish a session "
                                               "to create it)");
  }
  if (*v != CurrentPlantSchemaVersion()) {
    return MakeError(ErrorCode::kUnsupported,
                     "the plant library on " + db.address().Label() + " has schema version " +
                         std::to_string(*v) + ", this drillcal reads version " +
                         std::to_string(CurrentPlantSchemaVersion()) +
                         (*v < CurrentPlantSchemaVersion() ? ": publish once to migrate it"
                                                           : ": update drillcal"));
  }
  return Ok{};
}

}  // namespace drillcal::plant
