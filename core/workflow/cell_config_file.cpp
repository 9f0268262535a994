#include "core/workflow/cell_config_file.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/workflow/json_positions.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace drillcal::workflow {
namespace {

constexpr int kMaxDepth = 64;                   // a cell file nests 4 levels
constexpr std::size_t kMaxListedProblems = 20;  // in a Result's message

// nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 5: what" -> "what".
std::string NlohmannReason(const std::string& what) {
  const auto col = what.find("column ");
  const auto colon = what.find(": ", col == std::string::npos ? 0 : col);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

void Check(std::string_view text, CellConfigFileReport* r) {
  auto& problems = r->problems;
  if (text.size() > kMaxCellConfigFileBytes) {
    problems.push_back({"",
                        Format(DRILLCAL_TEXT("the file has %zu bytes, more than a cell "
                                             "configuration can have (%zu): is it the right file?"),
                               text.size(), static_cast<std::size_t>(kMaxCellConfigFileBytes)),
                        0, 0});
    return;
  }
  JsonPositionIndex index;
  if (auto e = index.Scan(text, kMaxDepth)) {
    problems.push_back(
        {"", DRILLCAL_TEXT("JSON syntax error: ") + e->message, e->at.line, e->at.column});
    return;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // The scanner accepted it: what nlohmann refuses beyond that (invalid UTF-8 in a string).
    const JsonPosition at = JsonPositionOfOffset(text, e.byte > 0 ? e.byte - 1 : 0);
    problems.push_back(
        {"", DRILLCAL_TEXT("JSON syntax error: ") + NlohmannReason(e.what()), at.line, at.column});
    return;
  } catch (const std::exception& e) {
    problems.push_back({"", DRILLCAL_TEXT("JSON error: ") + NlohmannReason(e.what()), 0, 0});
    return;
  }
  const auto line_of = [&](const std::string& path) {
    auto at = index.Find(path);
    return at ? at->line : 0;
  };
  for (const auto& d : index.duplicates()) {
    problems.push_back({d.path,
                        Format(DRILLCAL_TEXT("this key appears twice in its object (lines %d and "
                                             "%d); only the last would be read: remove one"),
                               d.first.line, d.second.line),
                        d.second.line, 0});
  }
  std::vector<CellConfigProblem> found;
  auto config = DecodeCellConfig(j, CellConfigSource::kCellFile, &found);
  for (auto& p : found) {
    const int line = line_of(p.path);
    problems.push_back({std::move(p.path), std::move(p.message), line, 0});
  }
  std::stable_sort(problems.begin(), problems.end(),
                   [](const auto& a, const auto& b) { return a.line < b.line; });
  if (!problems.empty() || !config) return;
  LoadedCellConfig loaded;
  loaded.config = std::move(*config);
  loaded.path = r->file;
  loaded.cell_name = loaded.config.cell_name;
  loaded.limits_from_file = j.contains("limits");
  r->loaded = std::move(loaded);
}

Result<LoadedCellConfig> AsResult(CellConfigFileReport r) {
  if (r.ok()) return std::move(*r.loaded);
  ErrorCode code = ErrorCode::kInvalidArgument;
  const auto& first = r.problems.front();
  if (first.line == 0 && first.path.empty()) code = ErrorCode::kIo;
  for (const auto& p : r.problems) {
    if (p.column > 0 || p.message.find("missing: ") == 0 || p.message.find("must be a") == 0 ||
        p.message.find("unknown key") == 0)
      code = ErrorCode::kParse;
  }
  std::string text;
  const auto lines = r.Lines();
  for (std::size_t i = 0; i < lines.size() && i < kMaxListedProblems; ++i)
    text += (i ? "\n" : "") + lines[i];
  if (lines.size() > kMaxListedProblems)
    text += "\n" + Format(DRILLCAL_TEXT("... and %zu more problems (drillcal-cli cell-config "
                                        "check %s lists them all)"),
                          lines.size() - kMaxListedProblems, r.file.c_str());
  return MakeError(code, text);
}

}  // namespace

std::string CellConfigFileProblem::Describe(const std::string& file) const {
  const std::string where = path.empty() ? "" : path + ": ";
  if (line <= 0)
    return file + ": " + where + message + (path.empty() ? "" : DRILLCAL_TEXT(" (line unknown)"));
  std::string s = file + ":" + std::to_string(line);
  if (column > 0) s += ":" + std::to_string(column);
  return s + ": " + where + message;
}

std::vector<std::string> CellConfigFileReport::Lines() const {
  std::vector<std::string> out;
  for (const auto& p : problems) out.push_back(p.Describe(file));
  return out;
}

CellConfigFileReport CheckCellConfigText(std::string_view text, const std::string& source_name) {
  CellConfigFileReport r;
  r.file = source_name;
  try {
    Check(text, &r);
  } catch (const std::exception& e) {
    // Not expected (the readers above do not throw on any input); reported, never propagated.
    r.loaded.reset();
    r.problems.push_back({"", DRILLCAL_TEXT("could not be read: ") + std::string(e.what()), 0, 0});
  }
  return r;
}

CellConfigFileReport CheckCellConfigFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    CellConfigFileReport r;
    r.file = path;
    r.problems.push_back(
        {"", DRILLCAL_TEXT("cannot read the cell configuration file (does it exist?)"), 0, 0});
    return r;
  }
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof(buf)) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxCellConfigFileBytes) break;  // reported by the size rule
  }
  if (in.bad()) {
    CellConfigFileReport r;
    r.file = path;
    r.problems.push_back({"", DRILLCAL_TEXT("reading the cell configuration file failed"), 0, 0});
    return r;
  }
  return CheckCellConfigText(text, path);
}

Result<LoadedCellConfig> ParseCellConfig(std::string_view text, const std::string& source_name) {
  return AsResult(CheckCellConfigText(text, source_name));
}

Result<LoadedCellConfig> LoadCellConfigFile(const std::string& path) {
  return AsResult(CheckCellConfigFile(path));
}

std::string UseSettingsLimits(LoadedCellConfig* loaded, const BaseAcceptanceLimits& settings) {
  if (loaded->limits_from_file)
    return Format(DRILLCAL_TEXT("acceptance limits from the cell file %s (its `limits`; Settings > "
                                "Tolerances are not used for this cell)"),
                  loaded->path.c_str());
  loaded->config.limits = settings;
  return Format(DRILLCAL_TEXT("acceptance limits from Settings > Tolerances (the cell file %s has "
                              "no `limits`)"),
                loaded->path.c_str());
}

Status CheckCellName(const LoadedCellConfig& loaded, const std::string& session_cell_name) {
  const std::string file = Trim(loaded.cell_name), session = Trim(session_cell_name);
  if (file == session) return Ok{};
  return MakeError(ErrorCode::kInvalidArgument,
                   Format(DRILLCAL_TEXT("The cell configuration file %1$s is for cell '%2$s', but "
                                        "the session is started for cell '%3$s' (sessions are "
                                        "filed under the start page's cell name): enter '%2$s' on "
                                        "the start page, or correct cell_name in the file."),
                          loaded.path.c_str(), file.c_str(), session.c_str()));
}

}  // namespace drillcal::workflow
