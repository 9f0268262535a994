// Hole CSV (drillcal-cli solve --nominal/--measured): ParseHoleCsv on any bytes.
// Invariants: a parsed file has at least one hole, unique non-empty ids with their line, finite
// positions, unit normals, positive weights; writing the holes back as CSV (all columns, ids
// quoted) and parsing that gives the same holes.

#include "core/io/hole_csv.h"
#include "tests/fuzz/fuzz_util.h"

#include <cstdio>
#include <set>

namespace {

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// The id is not in the first column: a first field starting with '#' is a comment line.
std::string WriteCsv(const drillcal::HoleList& holes) {
  std::string out = "x,y,z,id,nx,ny,nz,weight,role\n";
  for (const auto& h : holes) {
    out +=
        Num(h.p_mm.x()) + "," + Num(h.p_mm.y()) + "," + Num(h.p_mm.z()) + "," + Quote(h.id) + ",";
    if (h.normal)
      out += Num(h.normal->x()) + "," + Num(h.normal->y()) + "," + Num(h.normal->z());
    else
      out += ",,";
    out += "," + Num(h.weight) + "," + drillcal::HoleRoleName(h.role) + "\n";
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace drillcal;
  const std::string text(fuzz::AsView(data, size));
  auto r = ParseHoleCsv(text, "fuzz.csv");
  if (!r.ok()) {
    FUZZ_CHECK(r.error().code == ErrorCode::kParse);
    FUZZ_CHECK(!r.error().message.empty());
    return 0;
  }
  const HoleList& holes = r->holes;
  FUZZ_CHECK(!holes.empty());
  FUZZ_CHECK(r->line_of_id.size() == holes.size());
  std::set<std::string> ids;
  for (const auto& h : holes) {
    FUZZ_CHECK(!h.id.empty() && ids.insert(h.id).second);
    FUZZ_CHECK(r->line_of_id.count(h.id) && r->line_of_id.at(h.id) >= 2);
    FUZZ_CHECK(h.p_mm.allFinite());
    if (h.normal) FUZZ_CHECK(h.normal->allFinite() && std::abs(h.normal->norm() - 1.0) < 1e-9);
    FUZZ_CHECK(std::isfinite(h.weight) && h.weight > 0);
  }
  const std::string again_text = WriteCsv(holes);
  auto again = ParseHoleCsv(again_text, "again.csv");
  if (!again.ok()) {
    std::fprintf(stderr, "re-written CSV does not parse: %s\n%s\n", again.error().message.c_str(),
                 again_text.c_str());
  }
  FUZZ_CHECK(again.ok());
  FUZZ_CHECK(again->holes.size() == holes.size());
  for (size_t i = 0; i < holes.size(); ++i) {
    const Hole &a = holes[i], &b = again->holes[i];
    FUZZ_CHECK(a.id == b.id);
    FUZZ_CHECK(a.p_mm == b.p_mm);
    FUZZ_CHECK(a.normal.has_value() == b.normal.has_value());
    if (a.normal) FUZZ_CHECK((*a.normal - *b.normal).norm() < 1e-12);
    FUZZ_CHECK(a.weight == b.weight);
    FUZZ_CHECK(a.role == b.role);
  }
  return 0;
}
