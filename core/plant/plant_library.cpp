#include "core/plant/plant_library.h"

#include "core/plant/plant_schema.h"

#include <string>
#include <utility>

namespace drillcal::plant {
namespace {

// A timestamptz column as the ISO 8601 UTC text of the session files.
std::string Iso(const std::string& column) {
  return "to_char(" + column + " AT TIME ZONE 'UTC', 'YYYY-MM-DD\"T\"HH24:MI:SS.MS\"Z\"')";
}

std::optional<double> Number(const PgRows& r, int row, int col) {
  if (r.IsNull(row, col)) return std::nullopt;
  return std::stod(r.Text(row, col));
}

// The WHERE clause of a filtered listing: $1 from, $2 to (a prefix: a date includes its whole
// day), $3 cell, $4 workpiece, $5 operator, $6 verdict; an empty parameter matches everything.
std::string FilterWhere() {
  const std::string started = Iso("started_utc");
  return " WHERE ($1 = '' OR " + started + " >= $1) AND ($2 = '' OR left(" + started +
         ", length($2)) <= $2) AND strpos(lower(cell), lower($3)) > 0 "
         "AND strpos(lower(workpiece), lower($4)) > 0 AND strpos(lower(operator_name), "
         "lower($5)) > 0 AND ($6 = '' OR verdict = $6)";
}

std::vector<PgParam> FilterParams(const session::SessionFilter& filter) {
  return {filter.from_date,     filter.to_date,
          filter.cell,          filter.workpiece,
          filter.operator_name, filter.verdict ? std::string(VerdictName(*filter.verdict)) : ""};
}

}  // namespace

Result<std::vector<LibrarySession>> ListLibrary(PgConnection& db,
                                                const session::SessionFilter& filter,
                                                const LibraryPaging& paging) {
  if (auto s = filter.Validate(); !s) return s.error();
  if (paging.limit < 0 || paging.offset < 0)
    return MakeError(ErrorCode::kInvalidArgument,
                     "a library page needs a limit and an offset of 0 or more");
  if (auto s = CheckPlantSchema(db); !s) return s.error();
  std::string sql = "SELECT uuid, kind, cell, workpiece, operator_name, software_version, " +
                    Iso("started_utc") + ", " + Iso("finished_utc") +
                    ", complete, status, verdict, content_hash, source_host, source_path, " +
                    Iso("published_utc") +
                    ", revision, counts->>'measurements', counts->>'results', counts->>'audit' "
                    "FROM drillcal.sessions" +
                    FilterWhere() + " ORDER BY started_utc DESC, uuid";
  if (paging.limit > 0) sql += " LIMIT " + std::to_string(paging.limit);
  if (paging.offset > 0) sql += " OFFSET " + std::to_string(paging.offset);
  auto rows = db.Exec(sql, FilterParams(filter));
  if (!rows) return rows.error();
  std::vector<LibrarySession> out;
  for (int i = 0; i < rows->rows(); ++i) {
    LibrarySession s;
    int c = 0;
    s.uuid = rows->Text(i, c++);
    s.kind = rows->Text(i, c++);
    s.cell = rows->Text(i, c++);
    s.workpiece = rows->Text(i, c++);
    s.operator_name = rows->Text(i, c++);
    s.software_version = rows->Text(i, c++);
    s.started_utc = rows->Text(i, c++);
    s.finished_utc = rows->Text(i, c++);
    s.complete = rows->Text(i, c++) == "t";
    s.status = rows->Text(i, c++);
    const std::string v = rows->Text(i, c++);
    for (Verdict k : {Verdict::kGreen, Verdict::kAmber, Verdict::kRed}) {
      if (v == VerdictName(k)) s.verdict = k;
    }
    s.content_hash = rows->Text(i, c++);
    s.source_host = rows->Text(i, c++);
    s.source_path = rows->Text(i, c++);
    s.published_utc = rows->Text(i, c++);
    s.revision = std::stoi(rows->Text(i, c++));
    s.measurements = std::stoll("0" + rows->Text(i, c++));
    s.results = std::stoll("0" + rows->Text(i, c++));
    s.audit = std::stoll("0" + rows->Text(i, c++));
    out.push_back(std::move(s));
  }
  return out;
}

Result<std::int64_t> CountLibrary(PgConnection& db, const session::SessionFilter& filter) {
  if (auto s = filter.Validate(); !s) return s.error();
  if (auto s = CheckPlantSchema(db); !s) return s.error();
  auto rows =
      db.Exec("SELECT count(*) FROM drillcal.sessions" + FilterWhere(), FilterParams(filter));
  if (!rows) return rows.error();
  return std::stoll(rows->Text(0, 0));
}

Result<LibraryNames> ListLibraryNames(PgConnection& db) {
  if (auto s = CheckPlantSchema(db); !s) return s.error();
  LibraryNames out;
  for (auto [column, names] :
       {std::pair{"cell", &out.cells}, std::pair{"workpiece", &out.workpieces},
        std::pair{"operator_name", &out.operators}}) {
    auto rows = db.Exec(std::string("SELECT DISTINCT ") + column +
                        " FROM drillcal.sessions WHERE " + column + " <> '' ORDER BY 1");
    if (!rows) return rows.error();
    for (int i = 0; i < rows->rows(); ++i) names->push_back(rows->Text(i, 0));
  }
  auto count = db.Exec("SELECT count(*) FROM drillcal.sessions");
  if (!count) return count.error();
  out.sessions = std::stoll(count->Text(0, 0));
  return out;
}

Result<std::vector<LibraryFramePoint>> LibraryTrend(PgConnection& db, const std::string& cell,
                                                    const std::string& workpiece,
                                                    std::optional<BaseMethod> method) {
  if (cell.empty()) return MakeError(ErrorCode::kInvalidArgument, "the trend needs a cell name");
  if (auto s = CheckPlantSchema(db); !s) return s.error();
  // Per session the newest result (highest id: results are numbered in order of creation).
  const std::string sql =
      "SELECT * FROM (SELECT DISTINCT ON (s.uuid) s.uuid, " + Iso("s.started_utc") +
      " AS started, s.cell, s.workpiece, s.operator_name, f.result_id, f.method, f.verdict, "
      "f.x_mm, f.y_mm, f.z_mm, f.a_deg, f.b_deg, f.c_deg, f.sigma_tx_mm, f.sigma_ty_mm, "
      "f.sigma_tz_mm, f.sigma_rx_deg, f.sigma_ry_deg, f.sigma_rz_deg, s.started_utc AS t "
      "FROM drillcal.frames f JOIN drillcal.sessions s ON s.uuid = f.session_uuid "
      "WHERE s.cell = $1 AND ($2 = '' OR s.workpiece = $2) AND ($3 = '' OR f.method = $3) "
      "ORDER BY s.uuid, f.result_id DESC) newest ORDER BY t, uuid";
  auto rows = db.Exec(
      sql, {cell, workpiece, method ? std::string(BaseMethodName(*method)) : std::string()});
  if (!rows) return rows.error();
  std::vector<LibraryFramePoint> out;
  for (int i = 0; i < rows->rows(); ++i) {
    LibraryFramePoint p;
    p.session_uuid = rows->Text(i, 0);
    p.started_utc = rows->Text(i, 1);
    p.cell = rows->Text(i, 2);
    p.workpiece = rows->Text(i, 3);
    p.operator_name = rows->Text(i, 4);
    p.result_id = std::stoll(rows->Text(i, 5));
    p.method = rows->Text(i, 6);
    p.verdict = rows->Text(i, 7);
    std::array<double, 6> v{};
    for (int k = 0; k < 6; ++k) v[static_cast<size_t>(k)] = Number(*rows, i, 8 + k).value_or(0);
    p.frame = XyzAbc::FromArray(v);
    std::array<double, 6> sd{};
    bool have = true;
    for (int k = 0; k < 6; ++k) {
      auto x = Number(*rows, i, 14 + k);
      have = have && x.has_value();
      sd[static_cast<size_t>(k)] = x.value_or(0);
    }
    if (have) p.sigma = sd;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace drillcal::plant
