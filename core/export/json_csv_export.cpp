#include "core/export/json_csv_export.h"

#include "core/codec/json_codec.h"
#include "core/export/export_text.h"
#include "drillcal/version.h"

#include <climits>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>

namespace drillcal::robot_export {
namespace {

constexpr const char* kFormat = "drillcal-frame-export";
constexpr int kFormatVersion = 1;
constexpr const char* kCsvHeader =
    "frame,base_index,name,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg,qw,qx,qy,qz";

nlohmann::json FrameJson(const Rigid3& f) {
  nlohmann::json j = codec::JsonFromRigid(f);  // R, t_mm (authoritative), xyzabc
  const QuatWxyz q = AbbQuaternionFromRotation(f.linear());
  j["quaternion_wxyz"] = {q.w, q.x, q.y, q.z};
  return j;
}

// Exact frame from R and t; checks the XYZABC copy agrees so that a hand edit of only one is
// caught.
Result<Rigid3> FrameFromJson(const nlohmann::json& j, const std::string& what) {
  auto f = codec::RigidFromJson(j);
  if (!f) return MakeError(ErrorCode::kParse, what + ": " + f.error().message);
  if (j.contains("R") && j.contains("xyzabc")) {
    auto p = codec::FromJson<XyzAbc>(j["xyzabc"], what + " xyzabc");
    if (!p) return p.error();
    const FrameDifference d = CompareFrames(*f, RigidFromXyzAbc(*p));
    if (d.translation_mm > 1e-6 || d.rotation_deg > 1e-6) {
      return MakeError(ErrorCode::kParse,
                       what + ": 'xyzabc' and 'R'/'t_mm' disagree (edited by hand?)");
    }
  }
  return *f;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

Result<std::vector<std::string>> CsvSplit(const std::string& line, int line_no) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (quoted) return text::LineError(line_no, "unterminated quoted field");
  out.push_back(cur);
  return out;
}

std::string CsvRow(const char* frame, const ExportRequest& r, const Rigid3& f) {
  const XyzAbc p = XyzAbcFromRigid(f);
  const QuatWxyz q = AbbQuaternionFromRotation(f.linear());
  std::string row =
      std::string(frame) + "," + std::to_string(r.base_index) + "," + CsvField(r.EffectiveName());
  for (double v : {p.x, p.y, p.z, p.a, p.b, p.c, q.w, q.x, q.y, q.z})
    row += "," + text::ShortestDouble(v + 0.0);
  return row + "\n";
}

}  // namespace

Result<std::string> WriteJsonExport(const ExportRequest& r) {
  nlohmann::json j = {
      {"format", kFormat},
      {"format_version", kFormatVersion},
      {"software_version", kVersion},
      {"convention",
       "p_actual = C * p_nominal in robot base coordinates; XYZABC = KUKA (R = Rz(A) Ry(B) Rx(C)), "
       "mm and deg; quaternion scalar first; R and t_mm are authoritative"},
      {"base_index", r.base_index},
      {"pr_index", r.EffectivePrIndex()},
      {"name", r.EffectiveName()},
      {"comment", r.comment},
      {"exported_frame", text::ExportedFrameName(r)},
      {"exported_frame_meaning", ExportedFrameMeaning(r)},
      {"actual_from_nominal", FrameJson(r.actual_from_nominal)}};
  if (r.nominal_base) {
    j["nominal_base"] = FrameJson(*r.nominal_base);
    j["corrected_base"] = FrameJson(r.ExportedFrame());
  }
  return j.dump(2) + "\n";
}

namespace {
// An integer JSON value that get<int>() returns unchanged (4294967297 would wrap to 1).
bool IntegerFits(const nlohmann::json& v) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX);
  return v.is_number_integer() && v.get<std::int64_t>() >= INT_MIN &&
         v.get<std::int64_t>() <= INT_MAX;
}
}  // namespace

Result<ParsedExport> ParseJsonExport(const std::string& t) {
  const nlohmann::json j = nlohmann::json::parse(t, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return MakeError(ErrorCode::kParse, "not a JSON object");
  // j.value("format", "") would throw for a "format" that is not a string.
  const auto format = j.find("format");
  if (format == j.end() || !format->is_string() || format->get<std::string>() != kFormat) {
    return MakeError(
        ErrorCode::kParse,
        std::string("not a drillcal frame export (\"format\" is not \"") + kFormat + "\")");
  }
  if (!j.contains("format_version") || !IntegerFits(j["format_version"]) ||
      j["format_version"].get<int>() > kFormatVersion) {
    return MakeError(ErrorCode::kUnsupported,
                     "frame export format_version is missing or newer than this build reads");
  }
  ParsedExport p;
  p.format = ExportFormat::kJson;
  if (!j.contains("actual_from_nominal"))
    return MakeError(ErrorCode::kParse, "'actual_from_nominal' is missing");
  auto c = FrameFromJson(j["actual_from_nominal"], "actual_from_nominal");
  if (!c) return c.error();
  p.actual_from_nominal = *c;
  if (j.contains("nominal_base")) {
    auto n = FrameFromJson(j["nominal_base"], "nominal_base");
    if (!n) return n.error();
    p.nominal_base = *n;
    if (!j.contains("corrected_base"))
      return MakeError(ErrorCode::kParse, "'corrected_base' is missing");
    auto cb = FrameFromJson(j["corrected_base"], "corrected_base");
    if (!cb) return cb.error();
    p.frame = *cb;
  } else {
    p.frame = *c;
  }
  p.frame_values = XyzAbcFromRigid(p.frame);
  for (const char* key : {"base_index", "pr_index"}) {
    if (!j.contains(key) || !j[key].is_number_integer()) continue;
    if (!IntegerFits(j[key]))
      return MakeError(ErrorCode::kParse, std::string("'") + key + "' is out of range");
    (std::string(key) == "base_index" ? p.base_index : p.pr_index) = j[key].get<int>();
  }
  if (j.contains("name") && j["name"].is_string()) p.name = j["name"].get<std::string>();
  return p;
}

Result<std::string> WriteCsvExport(const ExportRequest& r) {
  std::string out = "# " + ExportedFrameMeaning(r) + "\n";
  if (!r.comment.empty()) out += "# " + r.comment + "\n";
  out += std::string(kCsvHeader) + "\n";
  out += CsvRow("actual_from_nominal", r, r.actual_from_nominal);
  if (r.nominal_base) {
    out += CsvRow("nominal_base", r, *r.nominal_base);
    out += CsvRow("corrected_base", r, r.ExportedFrame());
  }
  return out;
}

Result<ParsedExport> ParseCsvExport(const std::string& t) {
  const auto lines = text::SplitLines(t);
  std::size_t header = 0;  // comment lines ("# ...") may precede the header
  while (header < lines.size() && !lines[header].empty() && lines[header][0] == '#') ++header;
  if (header >= lines.size() || text::Trim(lines[header]) != kCsvHeader) {
    return MakeError(ErrorCode::kParse, "line " + std::to_string(header + 1) +
                                            ": expected the header '" + kCsvHeader + "'");
  }
  ParsedExport p;
  p.format = ExportFormat::kCsv;
  std::optional<Rigid3> corrected;
  XyzAbc correction_values;
  for (std::size_t i = header + 1; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i + 1);
    if (text::Trim(lines[i]).empty()) continue;
    auto f = CsvSplit(lines[i], line_no);
    if (!f) return f.error();
    if (f->size() != 13)
      return text::LineError(line_no, "expected 13 fields, got " + std::to_string(f->size()));
    double v[10];
    for (int k = 0; k < 10; ++k) {
      auto n = ParseNumber((*f)[3 + k]);
      if (!n)
        return text::LineError(
            line_no, "field " + std::to_string(4 + k) + " '" + (*f)[3 + k] + "' is not a number");
      v[k] = *n;
    }
    const Rigid3 frame = RigidFromXyzAbc(XyzAbc{v[0], v[1], v[2], v[3], v[4], v[5]});
    const double qn = std::sqrt(v[6] * v[6] + v[7] * v[7] + v[8] * v[8] + v[9] * v[9]);
    if (std::abs(qn - 1) > 1e-9 ||
        RotationAngleDeg(frame.linear().transpose() *
                         RotationFromAbbQuaternion(QuatWxyz{v[6], v[7], v[8], v[9]})) > 1e-6) {
      return text::LineError(line_no, "the quaternion does not match A, B, C (edited by hand?)");
    }
    auto index = ParseNumber((*f)[1]);
    if (!index || *index != std::floor(*index))
      return text::LineError(line_no, "base_index is not an integer");
    if (*index < 0 || *index > INT_MAX)  // the cast below would be undefined
      return text::LineError(line_no, "base_index is out of range");
    p.base_index = static_cast<int>(*index);
    p.name = (*f)[2];
    const std::string& which = (*f)[0];
    if (which == "actual_from_nominal") {
      p.actual_from_nominal = frame;
      correction_values = XyzAbc{v[0], v[1], v[2], v[3], v[4], v[5]};
    } else if (which == "nominal_base") {
      p.nominal_base = frame;
    } else if (which == "corrected_base") {
      corrected = frame;
      p.frame_values = XyzAbc{v[0], v[1], v[2], v[3], v[4], v[5]};
    } else {
      return text::LineError(line_no, "unknown frame '" + which + "'");
    }
  }
  if (!p.actual_from_nominal) return MakeError(ErrorCode::kParse, "no actual_from_nominal row");
  if (p.nominal_base.has_value() != corrected.has_value()) {
    return MakeError(ErrorCode::kParse, "nominal_base and corrected_base rows come together");
  }
  p.frame = corrected ? *corrected : *p.actual_from_nominal;
  if (!corrected) p.frame_values = correction_values;
  return p;
}

}  // namespace drillcal::robot_export
