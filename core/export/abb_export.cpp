#include "core/export/abb_export.h"

#include "core/export/export_text.h"

#include <cmath>
#include <memory>
#include <regex>
#include <vector>

namespace drillcal::robot_export {
namespace {

constexpr const char* kMeta = "! drillcal:";

// A RAPID aggregate literal: number, TRUE/FALSE, "string" or [item, ...].
struct Node {
  enum Kind { kNumber, kBool, kString, kList } kind = kNumber;
  double number = 0;
  bool flag = false;
  std::string str;
  std::vector<Node> items;
};

class AggregateParser {
 public:
  explicit AggregateParser(const std::string& s) : s_(s) {}
  Result<Node> ParseAll() {
    auto n = ParseValue();
    if (!n) return n;
    Skip();
    if (pos_ != s_.size()) return Fail("unexpected text after the value");
    return n;
  }

 private:
  void Skip() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\r' || s_[pos_] == '\n'))
      ++pos_;
  }
  Error Fail(const std::string& what) const {
    return MakeError(ErrorCode::kParse, what + " at character " + std::to_string(pos_ + 1));
  }
  Result<Node> ParseValue() {
    if (++depth_ > 16) return Fail("nesting too deep");
    Skip();
    if (pos_ >= s_.size()) return Fail("value missing");
    Node n;
    const char c = s_[pos_];
    if (c == '[') {
      n.kind = Node::kList;
      ++pos_;
      Skip();
      if (pos_ < s_.size() && s_[pos_] == ']') {
        ++pos_;
      } else {
        while (true) {
          auto item = ParseValue();
          if (!item) return item;
          n.items.push_back(std::move(*item));
          Skip();
          if (pos_ < s_.size() && s_[pos_] == ',') {
            ++pos_;
            continue;
          }
          if (pos_ < s_.size() && s_[pos_] == ']') {
            ++pos_;
            break;
          }
          return Fail("expected , or ]");
        }
      }
    } else if (c == '"') {
      n.kind = Node::kString;
      const auto end = s_.find('"', pos_ + 1);
      if (end == std::string::npos) return Fail("unterminated string");
      n.str = s_.substr(pos_ + 1, end - pos_ - 1);
      pos_ = end + 1;
    } else {
      const auto end = s_.find_first_of(",] \t", pos_);
      const std::string word =
          s_.substr(pos_, end == std::string::npos ? std::string::npos : end - pos_);
      pos_ += word.size();
      const std::string up = text::Upper(word);
      if (up == "TRUE" || up == "FALSE") {
        n.kind = Node::kBool;
        n.flag = up == "TRUE";
      } else {
        auto v = ParseNumber(word);
        if (!v) return Fail("'" + word + "' is not a number");
        n.number = *v;
      }
    }
    --depth_;
    return n;
  }
  const std::string& s_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

Result<std::vector<double>> Numbers(const Node& n, std::size_t count, const char* what) {
  if (n.kind != Node::kList || n.items.size() != count) {
    return MakeError(ErrorCode::kParse, std::string(what) + " must be a list of " +
                                            std::to_string(count) + " numbers");
  }
  std::vector<double> out;
  for (const auto& i : n.items) {
    if (i.kind != Node::kNumber)
      return MakeError(ErrorCode::kParse, std::string(what) + " must hold numbers");
    out.push_back(i.number);
  }
  return out;
}

Result<Rigid3> PoseFromNode(const Node& n, const char* what) {
  if (n.kind != Node::kList || n.items.size() != 2) {
    return MakeError(ErrorCode::kParse,
                     std::string(what) + " must be a pose [[x,y,z],[q1,q2,q3,q4]]");
  }
  auto t = Numbers(n.items[0], 3, what);
  if (!t) return t.error();
  auto q = Numbers(n.items[1], 4, what);
  if (!q) return q.error();
  const double norm =
      std::sqrt((*q)[0] * (*q)[0] + (*q)[1] * (*q)[1] + (*q)[2] * (*q)[2] + (*q)[3] * (*q)[3]);
  if (std::abs(norm - 1.0) > 1e-6) {
    return MakeError(ErrorCode::kParse,
                     std::string(what) + ": the quaternion is not normalised (norm " +
                         FormatFixed(norm, 9) + "); RAPID requires a unit quaternion");
  }
  const QuatWxyz quat{(*q)[0], (*q)[1], (*q)[2], (*q)[3]};
  return MakeRigid(RotationFromAbbQuaternion(quat), Eigen::Vector3d((*t)[0], (*t)[1], (*t)[2]));
}

}  // namespace

std::string FormatRapidPose(const Rigid3& f) {
  const Eigen::Vector3d t = f.translation();
  const QuatWxyz q = AbbQuaternionFromRotation(f.linear());
  const int d = kQuaternionDecimals;
  return "[[" + FormatFixed(t.x(), kLinearDecimals) + "," + FormatFixed(t.y(), kLinearDecimals) +
         "," + FormatFixed(t.z(), kLinearDecimals) + "],[" + FormatFixed(q.w, d) + "," +
         FormatFixed(q.x, d) + "," + FormatFixed(q.y, d) + "," + FormatFixed(q.z, d) + "]]";
}

Result<Rigid3> ParseRapidPose(const std::string& value) {
  auto node = AggregateParser(value).ParseAll();
  if (!node) return node.error();
  return PoseFromNode(*node, "pose");
}

Result<std::string> WriteAbb(const ExportRequest& r) {
  std::string out;
  out += "! " + text::Banner("ABB RAPID (wobjdata)") + "\n";
  out +=
      "! p_actual = C * p_nominal, robot base coordinates; x y z mm; quaternion [q1,q2,q3,q4] "
      "scalar first\n";
  out += "! uframe below: " + ExportedFrameMeaning(r) + "\n";
  out += "! oframe = identity\n";
  if (!r.comment.empty()) out += "! " + r.comment + "\n";
  out += std::string(kMeta) + "frame=" + text::ExportedFrameName(r) + "\n";
  out += std::string(kMeta) + "correction=" + FormatRapidPose(r.actual_from_nominal) + "\n";
  if (r.nominal_base)
    out += std::string(kMeta) + "nominal_base=" + FormatRapidPose(*r.nominal_base) + "\n";
  out += "PERS wobjdata " + r.EffectiveName() + ":=[FALSE,TRUE,\"\"," +
         FormatRapidPose(r.ExportedFrame()) + ",[[0,0,0],[1,0,0,0]]];\n";
  return out;
}

Result<ParsedExport> ParseAbb(const std::string& t) {
  static const std::regex kDecl(
      R"(^(?:(?:LOCAL|TASK)\s+)?(?:PERS|CONST|VAR)\s+wobjdata\s+([A-Za-z][A-Za-z0-9_]*)\s*:=\s*(.*);\s*(!.*)?$)",
      std::regex::icase);
  ParsedExport p;
  p.format = ExportFormat::kAbb;
  bool found = false;
  const auto lines = text::SplitLines(t);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int line_no = static_cast<int>(i + 1);
    const std::string line = text::Trim(lines[i]);
    std::smatch m;
    if (line.rfind(kMeta, 0) == 0) {
      const std::string rest = line.substr(std::string(kMeta).size());
      const auto eq = rest.find('=');
      const std::string key = rest.substr(0, eq);
      if (key == "correction" || key == "nominal_base") {
        auto pose = ParseRapidPose(eq == std::string::npos ? "" : rest.substr(eq + 1));
        if (!pose) return text::LineError(line_no, pose.error().message);
        (key == "correction" ? p.actual_from_nominal : p.nominal_base) = *pose;
      }
      continue;
    }
    if (found || !std::regex_match(line, m, kDecl)) continue;
    found = true;
    p.name = m[1].str();
    auto node = AggregateParser(m[2].str()).ParseAll();
    if (!node) return text::LineError(line_no, node.error().message);
    const Node& w = *node;
    if (w.kind != Node::kList || w.items.size() != 5 || w.items[0].kind != Node::kBool ||
        w.items[1].kind != Node::kBool || w.items[2].kind != Node::kString) {
      return text::LineError(line_no, "wobjdata must be [robhold,ufprog,\"ufmec\",uframe,oframe]");
    }
    if (w.items[0].flag) {
      return text::LineError(
          line_no, "robhold is TRUE: a work object held by the robot is not a base frame");
    }
    if (!w.items[2].str.empty()) {
      return text::LineError(line_no, "the work object moves with mechanical unit '" +
                                          w.items[2].str + "'; only fixed work objects are read");
    }
    auto uframe = PoseFromNode(w.items[3], "uframe");
    if (!uframe) return text::LineError(line_no, uframe.error().message);
    auto oframe = PoseFromNode(w.items[4], "oframe");
    if (!oframe) return text::LineError(line_no, oframe.error().message);
    p.frame = *uframe * *oframe;
    p.frame_values = XyzAbcFromRigid(p.frame);
  }
  if (!found)
    return MakeError(ErrorCode::kParse, "no 'PERS wobjdata <name>:=[...];' declaration found");
  return p;
}

}  // namespace drillcal::robot_export
