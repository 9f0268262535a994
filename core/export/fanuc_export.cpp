#include "core/export/fanuc_export.h"

#include "core/export/export_text.h"

#include <array>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

namespace drillcal::robot_export {
namespace {

// PR element order 1..6 = X, Y, Z, W, P, R; W = KUKA C, P = KUKA B, R = KUKA A.
std::array<double, 6> Elements(const Rigid3& f) {
  const XyzAbc k = XyzAbcFromRigid(f);
  return {k.x, k.y, k.z, k.c, k.b, k.a};
}

XyzAbc FromElements(const std::array<double, 6>& e) {
  return XyzAbc{e[0], e[1], e[2], e[5], e[4], e[3]};
}

constexpr const char* kNames[6] = {"X", "Y", "Z", "W", "P", "R"};

std::string Element(int i, double v) {
  return FormatFixed(v, i < 3 ? kLinearDecimals : kAngleDecimals);
}

}  // namespace

Result<std::string> WriteFanuc(const ExportRequest& r) {
  const int k = r.base_index;
  const int n = r.EffectivePrIndex();
  const std::string pr = std::to_string(n);
  std::vector<std::string> mn;
  mn.push_back("! drillcal compensation export");
  mn.push_back(std::string("! UF") + std::to_string(k) +
               (r.nominal_base ? " = corrected base" : " = correction C, no base"));
  // The plain sentence, in remarks of at most 28 characters cut at blanks.
  {
    std::string line;
    std::istringstream words(ExportedFrameMeaning(r));
    for (std::string w; words >> w;) {
      if (!line.empty() && line.size() + 1 + w.size() > 28) {
        mn.push_back("! " + line);
        line.clear();
      }
      line += (line.empty() ? "" : " ") + w;
    }
    if (!line.empty()) mn.push_back("! " + line);
  }
  mn.push_back(std::string("! frame=") + text::ExportedFrameName(r));
  // TP remarks hold about 32 characters: the comment goes in pieces.
  for (std::size_t i = 0; i < r.comment.size(); i += 28) {
    std::string piece = r.comment.substr(i, 28);
    for (char& ch : piece) {
      if (ch == ';') ch = ',';
    }
    mn.push_back("! " + piece);
  }
  const auto c = Elements(r.actual_from_nominal);
  for (int i = 0; i < 6; ++i)
    mn.push_back(std::string("! C.") + kNames[i] + "=" + Element(i, c[i]));
  if (r.nominal_base) {
    const auto nb = Elements(*r.nominal_base);
    for (int i = 0; i < 6; ++i)
      mn.push_back(std::string("! N.") + kNames[i] + "=" + Element(i, nb[i]));
  }
  mn.push_back("PR[" + pr + ":" + r.EffectiveName() + "]=LPOS-LPOS");  // a Cartesian PR of zeros
  const auto e = Elements(r.ExportedFrame());
  for (int i = 0; i < 6; ++i)
    mn.push_back("PR[" + pr + "," + std::to_string(i + 1) + "]=" + Element(i, e[i]));
  mn.push_back("UFRAME[" + std::to_string(k) + "]=PR[" + pr + "]");
  std::string out;
  out += "/PROG  DC_UF" + std::to_string(k) + "\n";
  out += "/ATTR\n";
  out += "OWNER\t\t= MNEDITOR;\n";
  out += "COMMENT\t\t= \"drillcal UF" + std::to_string(k) + "\";\n";
  out += "PROG_SIZE\t= 0;\n";
  out += "FILE_NAME\t= ;\n";
  out += "VERSION\t\t= 0;\n";
  out += "LINE_COUNT\t= " + std::to_string(mn.size()) + ";\n";
  out += "MEMORY_SIZE\t= 0;\n";
  out += "PROTECT\t\t= READ_WRITE;\n";
  out +=
      "TCD:  STACK_SIZE\t= 0,\n      TASK_PRIORITY\t= 50,\n      TIME_SLICE\t= 0,\n      "
      "BUSY_LAMP_OFF\t= 0,\n"
      "      ABORT_REQUEST\t= 0,\n      PAUSE_REQUEST\t= 0;\n";
  out += "DEFAULT_GROUP\t= 1,*,*,*,*;\n";
  out += "CONTROL_CODE\t= 00000000 00000000;\n";
  out += "/MN\n";
  for (std::size_t i = 0; i < mn.size(); ++i) {
    std::string num = std::to_string(i + 1);
    out +=
        std::string(4 - std::min<std::size_t>(4, num.size()), ' ') + num + ":  " + mn[i] + " ;\n";
  }
  out += "/POS\n/END\n";
  return out;
}

Result<ParsedExport> ParseFanuc(const std::string& t) {
  static const std::regex kLine(R"re(^\s*\d+:\s*(.*?)\s*;\s*$)re");
  static const std::regex kElement(R"re(^PR\[\s*(\d+)\s*,\s*([1-6])\s*\]\s*=\s*(\S+)$)re",
                                   std::regex::icase);
  static const std::regex kZero(R"re(^PR\[\s*(\d+)\s*(?::([^\]]*))?\]\s*=\s*LPOS\s*-\s*LPOS$)re",
                                std::regex::icase);
  static const std::regex kUframe(
      R"re(^UFRAME\[\s*(\d+)\s*\]\s*=\s*PR\[\s*(\d+)\s*(?::[^\]]*)?\]$)re", std::regex::icase);
  static const std::regex kRemark(R"re(^!\s*([CN])\.([XYZWPR])=(\S+)$)re");
  ParsedExport p;
  p.format = ExportFormat::kFanuc;
  std::map<int, std::array<std::optional<double>, 6>> prs;
  std::map<int, std::string> comments;
  std::array<std::optional<double>, 6> corr, nom;
  int uframe = 0, uframe_pr = 0, uframe_line = 0;
  bool in_mn = false;
  const auto lines = text::SplitLines(t);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i + 1);
    const std::string raw = text::Trim(lines[i]);
    if (raw == "/MN") {
      in_mn = true;
      continue;
    }
    if (!raw.empty() && raw[0] == '/') {
      in_mn = false;
      continue;
    }
    if (!in_mn || raw.empty()) continue;
    std::smatch m;
    if (!std::regex_match(raw, m, kLine))
      return text::LineError(line_no, "not a TP line: '" + raw + "'");
    const std::string st = m[1].str();
    std::smatch s;
    // Register and frame numbers: (\d+) may be longer than an int (std::stoi would throw).
    const auto number = [&](int group) { return text::ParseIndex(s[group].str()); };
    const auto out_of_range = [&](int group) {
      return text::LineError(line_no, "the number " + s[group].str() + " is out of range");
    };
    if (std::regex_match(st, s, kElement)) {
      auto v = ParseNumber(s[3].str());
      if (!v) return text::LineError(line_no, "'" + s[3].str() + "' is not a number");
      if (!number(1)) return out_of_range(1);
      prs[*number(1)][*number(2) - 1] = v;  // ([1-6])
    } else if (std::regex_match(st, s, kZero)) {
      if (!number(1)) return out_of_range(1);
      prs[*number(1)];
      if (s[2].matched) comments[*number(1)] = s[2].str();
    } else if (std::regex_match(st, s, kUframe)) {
      if (uframe != 0) return text::LineError(line_no, "a second UFRAME assignment");
      if (!number(1)) return out_of_range(1);
      if (!number(2)) return out_of_range(2);
      uframe = *number(1);
      uframe_pr = *number(2);
      uframe_line = line_no;
    } else if (std::regex_match(st, s, kRemark)) {
      auto v = ParseNumber(s[3].str());
      if (!v) return text::LineError(line_no, "'" + s[3].str() + "' is not a number");
      const int idx = static_cast<int>(std::string("XYZWPR").find(s[2].str()[0]));
      (s[1].str() == "C" ? corr : nom)[idx] = v;
    }
  }
  if (uframe == 0) return MakeError(ErrorCode::kParse, "no UFRAME[k]=PR[n] line found");
  auto it = prs.find(uframe_pr);
  if (it == prs.end()) {
    return text::LineError(uframe_line, "UFRAME[" + std::to_string(uframe) + "] uses PR[" +
                                            std::to_string(uframe_pr) +
                                            "], which the program does not set");
  }
  std::array<double, 6> e{};
  for (int i = 0; i < 6; ++i) {
    if (!it->second[i]) {
      return MakeError(ErrorCode::kParse, "PR[" + std::to_string(uframe_pr) + "," +
                                              std::to_string(i + 1) + "] (" + kNames[i] +
                                              ") is not set");
    }
    e[i] = *it->second[i];
  }
  p.base_index = uframe;
  p.pr_index = uframe_pr;
  p.name = comments[uframe_pr];
  p.frame_values = FromElements(e);
  p.frame = RigidFromXyzAbc(p.frame_values);
  auto complete = [](const std::array<std::optional<double>, 6>& a) {
    for (const auto& v : a) {
      if (!v) return false;
    }
    return true;
  };
  auto values = [](const std::array<std::optional<double>, 6>& a) {
    return std::array<double, 6>{*a[0], *a[1], *a[2], *a[3], *a[4], *a[5]};
  };
  if (complete(corr)) p.actual_from_nominal = RigidFromXyzAbc(FromElements(values(corr)));
  if (complete(nom)) p.nominal_base = RigidFromXyzAbc(FromElements(values(nom)));
  return p;
}

}  // namespace drillcal::robot_export
