#include "core/io/hole_csv.h"

#include "core/io/csv.h"

#include <cmath>

namespace drillcal {
namespace {

Error RowError(const std::string& source, int line, const std::string& what) {
  return MakeError(ErrorCode::kParse, source + ": line " + std::to_string(line) + ": " + what);
}

Result<HoleCsv> FromTable(const CsvTable& t, const std::string& source) {
  const int cid = t.Column("id"), cx = t.Column("x"), cy = t.Column("y"), cz = t.Column("z");
  const int cnx = t.Column("nx"), cny = t.Column("ny"), cnz = t.Column("nz");
  const int cw = t.Column("weight"), crole = t.Column("role");
  for (const auto& [col, name] : {std::pair{cid, "id"}, {cx, "x"}, {cy, "y"}, {cz, "z"}}) {
    if (col < 0)
      return MakeError(ErrorCode::kParse, source + ": the header has no '" + std::string(name) +
                                              "' column (need id,x,y,z)");
  }
  const int normals = (cnx >= 0) + (cny >= 0) + (cnz >= 0);
  if (normals != 0 && normals != 3)
    return MakeError(ErrorCode::kParse,
                     source + ": the header has only some of nx,ny,nz; give all three");
  if (t.rows.empty())
    return MakeError(ErrorCode::kParse, source + ": the file has a header but no hole rows");
  HoleCsv out;
  out.source = source;
  for (const auto& row : t.rows) {
    auto field = [&](int col) -> std::string {
      return col >= 0 && col < static_cast<int>(row.fields.size()) ? row.fields[col] : "";
    };
    if (static_cast<int>(row.fields.size()) > static_cast<int>(t.header.size())) {
      return RowError(source, row.line, "has more fields than the header");
    }
    Hole h;
    h.id = field(cid);
    if (h.id.empty()) return RowError(source, row.line, "empty id");
    if (out.line_of_id.count(h.id)) {
      return RowError(source, row.line,
                      "duplicate id '" + h.id + "' (first on line " +
                          std::to_string(out.line_of_id[h.id]) + ")");
    }
    const char* axes[3] = {"x", "y", "z"};
    const int cols[3] = {cx, cy, cz};
    for (int k = 0; k < 3; ++k) {
      const std::string f = field(cols[k]);
      auto v = ParseFiniteDouble(f);
      if (!v)
        return RowError(source, row.line,
                        "id '" + h.id + "': " + axes[k] + " = '" + f + "' is not a finite number");
      h.p_mm(k) = *v;
    }
    if (normals == 3) {
      const std::string fx = field(cnx), fy = field(cny), fz = field(cnz);
      if (!(fx.empty() && fy.empty() && fz.empty())) {
        auto a = ParseFiniteDouble(fx), b = ParseFiniteDouble(fy), c = ParseFiniteDouble(fz);
        if (!a || !b || !c)
          return RowError(source, row.line,
                          "id '" + h.id + "': the normal nx,ny,nz is incomplete or not numeric");
        const Eigen::Vector3d n(*a, *b, *c);
        if (std::abs(n.norm() - 1.0) > 1e-3) {
          return RowError(source, row.line,
                          "id '" + h.id + "': the normal has length " + std::to_string(n.norm()) +
                              "; give a unit vector");
        }
        h.normal = n.normalized();
      }
    }
    if (cw >= 0 && !field(cw).empty()) {
      auto w = ParseFiniteDouble(field(cw));
      if (!w || *w <= 0)
        return RowError(source, row.line,
                        "id '" + h.id + "': weight '" + field(cw) + "' is not a positive number");
      h.weight = *w;
    }
    if (crole >= 0 && !field(crole).empty()) {
      const std::string r = field(crole);
      if (r == "fit") {
        h.role = HoleRole::kFit;
      } else if (r == "check") {
        h.role = HoleRole::kCheck;
      } else {
        return RowError(source, row.line,
                        "id '" + h.id + "': role '" + r + "' is neither 'fit' nor 'check'");
      }
    }
    out.line_of_id[h.id] = row.line;
    out.holes.push_back(h);
  }
  return out;
}

}  // namespace

Result<HoleCsv> ParseHoleCsv(const std::string& text, const std::string& source) {
  auto t = ParseCsv(text, source);
  if (!t) return t.error();
  return FromTable(*t, source);
}

Result<HoleCsv> ReadHoleCsv(const std::string& path) {
  auto t = ReadCsvFile(path);
  if (!t) return t.error();
  return FromTable(*t, path);
}

Result<std::vector<Eigen::Vector3d>> ReadTargetCsv(const std::string& path) {
  auto t = ReadCsvFile(path);
  if (!t) return t.error();
  const int cx = t->Column("x"), cy = t->Column("y"), cz = t->Column("z");
  if (cx < 0 || cy < 0 || cz < 0)
    return MakeError(ErrorCode::kParse, path + ": the header needs x,y,z columns");
  if (t->rows.empty())
    return MakeError(ErrorCode::kParse, path + ": the file has a header but no target rows");
  std::vector<Eigen::Vector3d> out;
  for (const auto& row : t->rows) {
    Eigen::Vector3d p;
    const int cols[3] = {cx, cy, cz};
    for (int k = 0; k < 3; ++k) {
      const std::string f =
          cols[k] < static_cast<int>(row.fields.size()) ? row.fields[cols[k]] : "";
      auto v = ParseFiniteDouble(f);
      if (!v) return RowError(path, row.line, "'" + f + "' is not a finite number");
      p(k) = *v;
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace drillcal
