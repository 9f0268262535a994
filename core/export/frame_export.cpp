#include "core/export/frame_export.h"

#include "core/export/abb_export.h"
#include "core/export/export_text.h"
#include "core/export/fanuc_export.h"
#include "core/export/json_csv_export.h"
#include "core/export/kuka_export.h"
#include "drillcal/version.h"

#include <charconv>
#include <cmath>
#include <regex>

namespace drillcal::robot_export {
namespace {

Status CheckFrame(const Rigid3& t, const char* what) {
  if (!t.matrix().allFinite()) {
    return MakeError(ErrorCode::kInvalidArgument, std::string(what) + " has a non-finite value");
  }
  const Eigen::Matrix3d r = t.linear();
  const double ortho = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (ortho > 1e-9 || r.determinant() < 0) {
    return MakeError(ErrorCode::kInvalidArgument, std::string(what) + " is not a rigid transform");
  }
  if (t.translation().cwiseAbs().maxCoeff() > 1e6) {
    return MakeError(
        ErrorCode::kInvalidArgument,
        std::string(what) + " has a translation beyond 1 km; check the units (mm expected)");
  }
  return Ok{};
}

bool Printable(const std::string& s) {
  for (unsigned char c : s) {
    if (c < 0x20 || c == 0x7F) return false;
  }
  return true;
}

}  // namespace

const char* ExportFormatName(ExportFormat f) {
  switch (f) {
    case ExportFormat::kKuka:
      return "kuka";
    case ExportFormat::kAbb:
      return "abb";
    case ExportFormat::kFanuc:
      return "fanuc";
    case ExportFormat::kJson:
      return "json";
    case ExportFormat::kCsv:
      return "csv";
  }
  return "unknown";
}

std::optional<ExportFormat> ParseExportFormat(const std::string& name) {
  for (ExportFormat f : {ExportFormat::kKuka, ExportFormat::kAbb, ExportFormat::kFanuc,
                         ExportFormat::kJson, ExportFormat::kCsv}) {
    if (name == ExportFormatName(f)) return f;
  }
  return std::nullopt;
}

Rigid3 ExportRequest::ExportedFrame() const {
  return nominal_base ? Rigid3(actual_from_nominal * *nominal_base) : actual_from_nominal;
}

std::string ExportedFrameMeaning(const ExportRequest& request) {
  if (request.nominal_base) {
    return "corrected base = C * BASE_nominal (the programmed base moved by the correction C = "
           "actual_from_nominal)";
  }
  return "correction C = actual_from_nominal (not a base: the corrected base is C * "
         "BASE_nominal, and C alone is right only for a program written in robot base "
         "coordinates)";
}

std::string ExportRequest::EffectiveName() const {
  return name.empty() ? "drillcal_base" + std::to_string(base_index) : name;
}

Status ExportRequest::Validate(ExportFormat format) const {
  if (auto s = CheckFrame(actual_from_nominal, "the correction frame"); !s.ok()) return s;
  if (nominal_base) {
    if (auto s = CheckFrame(*nominal_base, "the nominal base"); !s.ok()) return s;
    if (auto s = CheckFrame(ExportedFrame(), "the corrected base"); !s.ok()) return s;
  }
  auto bad = [](const std::string& m) { return Status(MakeError(ErrorCode::kInvalidArgument, m)); };
  // 400: the session, run, method, result, verdict and predicted error of the frame fit with
  // room to spare (Fanuc writes it as 28-character remark lines).
  if (!Printable(comment) || comment.size() > 400)
    return bad("the comment must be one line of at most 400 characters");
  const std::string n = EffectiveName();
  if (!Printable(n)) return bad("the name must not contain control characters");
  switch (format) {
    case ExportFormat::kKuka:
      if (base_index < 1 || base_index > 32)
        return bad("KUKA base index must be 1..32 (BASE_DATA[32])");
      if (n.size() > 24 || n.find('"') != std::string::npos) {
        return bad(
            "KUKA base name must be at most 24 characters without quotes (BASE_NAME[32,24])");
      }
      break;
    case ExportFormat::kFanuc:
      if (base_index < 1 || base_index > 9) return bad("Fanuc user frame number must be 1..9");
      if (EffectivePrIndex() < 1 || EffectivePrIndex() > 999)
        return bad("Fanuc position register must be 1..999");
      if (n.size() > 16 || n.find_first_of(":]\";!") != std::string::npos) {
        return bad("Fanuc register comment must be at most 16 characters without : ] \" ; !");
      }
      break;
    case ExportFormat::kAbb: {
      static const std::regex kIdent("^[A-Za-z][A-Za-z0-9_]{0,31}$");
      if (!std::regex_match(n, kIdent)) {
        return bad(
            "ABB work object name must be a RAPID identifier (a letter, then letters, digits or _, "
            "at most 32)");
      }
      break;
    }
    case ExportFormat::kJson:
    case ExportFormat::kCsv:
      if (base_index < 0) return bad("the base index must not be negative");
      break;
  }
  return Ok{};
}

Result<std::string> WriteExport(ExportFormat format, const ExportRequest& request) {
  if (auto s = request.Validate(format); !s.ok()) return s.error();
  switch (format) {
    case ExportFormat::kKuka:
      return WriteKuka(request);
    case ExportFormat::kAbb:
      return WriteAbb(request);
    case ExportFormat::kFanuc:
      return WriteFanuc(request);
    case ExportFormat::kJson:
      return WriteJsonExport(request);
    case ExportFormat::kCsv:
      return WriteCsvExport(request);
  }
  return MakeError(ErrorCode::kInternal, "unknown export format");
}

Result<ParsedExport> ParseExport(ExportFormat format, const std::string& text) {
  switch (format) {
    case ExportFormat::kKuka:
      return ParseKuka(text);
    case ExportFormat::kAbb:
      return ParseAbb(text);
    case ExportFormat::kFanuc:
      return ParseFanuc(text);
    case ExportFormat::kJson:
      return ParseJsonExport(text);
    case ExportFormat::kCsv:
      return ParseCsvExport(text);
  }
  return MakeError(ErrorCode::kInternal, "unknown export format");
}

std::string FormatFixed(double value, int decimals) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), value, std::chars_format::fixed, decimals);
  std::string s(buf, res.ptr);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // no "-0.000"
  return s;
}

std::optional<double> ParseNumber(const std::string& text) {
  const std::string t = text::Trim(text);
  if (t.empty()) return std::nullopt;
  const char* first = t.data();
  const char* last = t.data() + t.size();
  if (*first == '+') ++first;
  double v = 0;
  auto res = std::from_chars(first, last, v, std::chars_format::general);
  if (res.ec != std::errc() || res.ptr != last || !std::isfinite(v)) return std::nullopt;
  return v;
}

namespace text {

std::optional<int> ParseIndex(const std::string& digits) {
  int v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || v < 0)
    return std::nullopt;
  return v;
}

std::vector<std::string> SplitLines(const std::string& t) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : t) {
    if (c == '\n') {
      if (!cur.empty() && cur.back() == '\r') cur.pop_back();
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) {
    if (cur.back() == '\r') cur.pop_back();
    out.push_back(cur);
  }
  return out;
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string Upper(std::string s) {
  for (auto& c : s) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return s;
}

std::string ShortestDouble(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

Error LineError(int line, const std::string& message) {
  return MakeError(ErrorCode::kParse, "line " + std::to_string(line) + ": " + message);
}

std::string Banner(const char* system) {
  return std::string("drillcal ") + kVersion + " compensation export for " + system;
}

}  // namespace text
}  // namespace drillcal::robot_export
