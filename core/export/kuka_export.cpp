#include "core/export/kuka_export.h"

#include "core/export/export_text.h"

#include <array>
#include <map>
#include <regex>

namespace drillcal::robot_export {
namespace {

using text::LineError;

constexpr const char* kMeta = ";drillcal:";

}  // namespace

std::string FormatKukaFrame(const XyzAbc& f, int decimals) {
  const int ad = std::max(decimals, kAngleDecimals);
  return "{X " + FormatFixed(f.x, decimals) + ",Y " + FormatFixed(f.y, decimals) + ",Z " +
         FormatFixed(f.z, decimals) + ",A " + FormatFixed(f.a, ad) + ",B " + FormatFixed(f.b, ad) +
         ",C " + FormatFixed(f.c, ad) + "}";
}

Result<XyzAbc> ParseKukaFrame(const std::string& value) {
  std::string v = text::Trim(value);
  if (v.size() < 2 || v.front() != '{' || v.back() != '}') {
    return MakeError(ErrorCode::kParse,
                     "a KRL FRAME value must be enclosed in { }: '" + value + "'");
  }
  v = v.substr(1, v.size() - 2);
  // Optional structure type prefix written by the controller: "FRAME:".
  if (const auto colon = v.find(':'); colon != std::string::npos) {
    if (text::Upper(text::Trim(v.substr(0, colon))) != "FRAME") {
      return MakeError(ErrorCode::kParse,
                       "expected a FRAME value, got '" + text::Trim(v.substr(0, colon)) + "'");
    }
    v = v.substr(colon + 1);
  }
  std::array<std::optional<double>, 6> got;
  static const std::string kKeys = "XYZABC";
  std::size_t start = 0;
  while (start <= v.size()) {
    const std::size_t comma = v.find(',', start);
    const std::string item =
        text::Trim(v.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    const auto space = item.find_first_of(" \t");
    const std::string key = text::Upper(item.substr(0, space));
    const auto k = key.size() == 1 ? kKeys.find(key[0]) : std::string::npos;
    if (k == std::string::npos)
      return MakeError(ErrorCode::kParse, "unknown FRAME component '" + item + "'");
    if (got[k]) return MakeError(ErrorCode::kParse, "FRAME component " + key + " appears twice");
    auto num = space == std::string::npos ? std::nullopt : ParseNumber(item.substr(space + 1));
    if (!num)
      return MakeError(ErrorCode::kParse,
                       "FRAME component " + key + " has no valid number: '" + item + "'");
    got[k] = num;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (std::size_t k = 0; k < 6; ++k) {
    if (!got[k])
      return MakeError(ErrorCode::kParse,
                       std::string("FRAME component ") + kKeys[k] + " is missing");
  }
  return XyzAbc{*got[0], *got[1], *got[2], *got[3], *got[4], *got[5]};
}

Result<std::vector<KukaBase>> ParseKukaBases(const std::string& t) {
  static const std::regex kData(R"re(^BASE_DATA\[\s*(\d+)\s*\]\s*=\s*(\{[^}]*\})\s*(;.*)?$)re",
                                std::regex::icase);
  static const std::regex kName(R"re(^BASE_NAME\[\s*(\d+)\s*,\s*\]\s*=\s*"([^"]*)"\s*(;.*)?$)re",
                                std::regex::icase);
  std::vector<KukaBase> out;
  std::map<int, std::string> names;
  const auto lines = text::SplitLines(t);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i + 1);
    const std::string line = text::Trim(lines[i]);
    std::smatch m;
    if (std::regex_match(line, m, kData)) {
      auto frame = ParseKukaFrame(m[2].str());
      if (!frame) return LineError(line_no, frame.error().message);
      const auto parsed_index = text::ParseIndex(m[1].str());
      if (!parsed_index)
        return LineError(line_no, "the base index " + m[1].str() + " is out of range");
      const int index = *parsed_index;
      bool seen = false;
      for (const auto& b : out) {
        if (b.index != index) continue;
        seen = true;
        if (b.frame.ToArray() != frame->ToArray()) {
          return LineError(line_no, "BASE_DATA[" + m[1].str() +
                                        "] is assigned a different value than on line " +
                                        std::to_string(b.line));
        }
      }
      if (!seen) out.push_back(KukaBase{index, *frame, "", line_no});
    } else if (std::regex_match(line, m, kName)) {
      const auto index = text::ParseIndex(m[1].str());
      if (!index) return LineError(line_no, "the base index " + m[1].str() + " is out of range");
      names[*index] = m[2].str();
    } else if (text::Upper(line).rfind("BASE_DATA", 0) == 0 ||
               text::Upper(line).rfind("BASE_NAME", 0) == 0) {
      return LineError(line_no, "malformed line: '" + line + "'");
    }
  }
  for (auto& b : out) {
    if (auto it = names.find(b.index); it != names.end()) b.name = it->second;
  }
  return out;
}

Result<std::string> WriteKuka(const ExportRequest& r) {
  const int n = r.base_index;
  const std::string idx = std::to_string(n);
  const std::string frame = FormatKukaFrame(XyzAbcFromRigid(r.ExportedFrame()));
  std::string out;
  out += "; " + text::Banner("KUKA KRC ($config.dat and KRL)") + "\n";
  out +=
      "; p_actual = C * p_nominal, robot base coordinates; X Y Z mm, A B C deg, R = Rz(A) Ry(B) "
      "Rx(C)\n";
  out += std::string("; BASE_DATA[") + idx + "] below: " + ExportedFrameMeaning(r) + "\n";
  if (!r.comment.empty()) out += "; " + r.comment + "\n";
  out += std::string(kMeta) + "frame=" + text::ExportedFrameName(r) + "\n";
  out += std::string(kMeta) +
         "correction=" + FormatKukaFrame(XyzAbcFromRigid(r.actual_from_nominal)) + "\n";
  if (r.nominal_base)
    out += std::string(kMeta) +
           "nominal_base=" + FormatKukaFrame(XyzAbcFromRigid(*r.nominal_base)) + "\n";
  out +=
      "; --- $config.dat (KRC:\\R1\\System\\$config.dat, BASE section): replace the lines of "
      "base " +
      idx + " ---\n";
  out += "BASE_DATA[" + idx + "]=" + frame + "\n";
  out += "BASE_NAME[" + idx + ",]=\"" + r.EffectiveName() + "\"\n";
  out += "; --- KRL snippet (alternative: set and select the base in a program) ---\n";
  out += std::string(";FOLD drillcal: ") +
         (r.nominal_base ? "corrected base " : "correction C (not a corrected base) as base ") +
         idx + " \"" + r.EffectiveName() + "\"\n";
  out += "BASE_DATA[" + idx + "]=" + frame + "\n";
  out += "$BASE=BASE_DATA[" + idx + "]\n";
  out += ";ENDFOLD\n";
  return out;
}

Result<ParsedExport> ParseKuka(const std::string& t) {
  auto bases = ParseKukaBases(t);
  if (!bases) return bases.error();
  if (bases->empty()) return MakeError(ErrorCode::kParse, "no BASE_DATA[n]={...} line found");
  if (bases->size() > 1) {
    return MakeError(
        ErrorCode::kParse,
        "the text sets " + std::to_string(bases->size()) +
            " different bases; an export holds one (use ParseKukaBases for $config.dat)");
  }
  ParsedExport p;
  p.format = ExportFormat::kKuka;
  p.base_index = bases->front().index;
  p.name = bases->front().name;
  p.frame_values = bases->front().frame;
  p.frame = RigidFromXyzAbc(p.frame_values);
  static const std::regex kSelect(R"re(^\$BASE\s*=\s*BASE_DATA\[\s*(\d+)\s*\]\s*(;.*)?$)re",
                                  std::regex::icase);
  const auto lines = text::SplitLines(t);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i + 1);
    const std::string line = text::Trim(lines[i]);
    std::smatch m;
    if (std::regex_match(line, m, kSelect) && text::ParseIndex(m[1].str()) != p.base_index) {
      return LineError(line_no, "$BASE selects BASE_DATA[" + m[1].str() +
                                    "], but the text sets BASE_DATA[" +
                                    std::to_string(p.base_index) + "]");
    }
    if (line.rfind(kMeta, 0) != 0) continue;
    const std::string rest = line.substr(std::string(kMeta).size());
    const auto eq = rest.find('=');
    const std::string key = rest.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : rest.substr(eq + 1);
    if (key == "correction" || key == "nominal_base") {
      auto f = ParseKukaFrame(value);
      if (!f) return LineError(line_no, f.error().message);
      (key == "correction" ? p.actual_from_nominal : p.nominal_base) = RigidFromXyzAbc(*f);
    }
  }
  return p;
}

}  // namespace drillcal::robot_export
