// drillcal-cli reproduce-paper: the paper's recomputable numbers next to ours, with verdicts.
#include "app/cli/cli_io.h"
#include "app/cli/command.h"
#include "core/paper/reproduction.h"

#include <cstdio>
#include <fstream>
#include <iostream>

namespace drillcal::cli {
namespace {

struct Args {
  bool json = false;
  std::string markdown;
};

std::string Join(const std::vector<double>& v) {
  if (v.empty()) return "-";
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.6g", v[i]);
    s += (i ? ", " : "") + std::string(buf);
  }
  return s;
}

int Run(const Args& a) {
  const auto items = paper::ReproducePaper();
  if (!a.markdown.empty()) {
    std::ofstream f(a.markdown, std::ios::binary);
    f << paper::ReproductionMarkdown(items);
    if (!f) return ReportError(MakeError(ErrorCode::kIo, a.markdown + ": cannot write the file"));
  }
  if (a.json) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& it : items) {
      nlohmann::json j;
      j["item"] = it.item;
      j["paper"] = it.paper.empty()       ? nlohmann::json(nullptr)
                   : it.paper.size() == 1 ? nlohmann::json(it.paper[0])
                                          : nlohmann::json(it.paper);
      j["ours"] = it.ours.size() == 1 ? nlohmann::json(it.ours[0]) : nlohmann::json(it.ours);
      j["verdict"] = paper::ReproVerdictName(it.verdict);
      j["reason"] = it.reason;
      arr.push_back(j);
    }
    PrintJson(arr);
    return kExitOk;
  }
  int n = 0;
  for (const auto& it : items) {
    std::printf("%2d. %s\n    paper: %s\n    ours:  %s\n    %s: %s\n\n", ++n, it.item.c_str(),
                Join(it.paper).c_str(), Join(it.ours).c_str(), paper::ReproVerdictName(it.verdict),
                it.reason.c_str());
  }
  return kExitOk;
}

void Setup(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "reproduce-paper", "Recompute every number of the paper from its own tables, with verdicts");
  sub->add_flag("--json", args->json, "print a JSON array of {item, paper, ours, verdict, reason}");
  sub->add_option("--markdown", args->markdown,
                  "also write the table as Markdown (docs/REPRODUCTION.md)");
  sub->callback([args, &exit_code] { exit_code = Run(*args); });
}

const bool kRegistered = RegisterCommand(20, &Setup);

}  // namespace
}  // namespace drillcal::cli
