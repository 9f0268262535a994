// drillcal-cli export-quality: the per-hole CSV and the session result JSON of a session file
// (docs/SESSIONS.md, "Quality exports").
#include "app/cli/cli_io.h"
#include "app/cli/command.h"
#include "core/quality/quality_export.h"

#include <cstdio>
#include <memory>
#include <string>

namespace drillcal::cli {
namespace {

struct QualityArgs {
  std::string file, csv, json;
};

int RunExportQuality(const QualityArgs& a) {
  if (a.csv.empty() && a.json.empty()) {
    PrintError("export-quality: give --csv FILE and/or --json FILE");
    return kExitBadInput;
  }
  auto contents = session::SessionReader::ReadAll(a.file);
  if (!contents) {
    // A damaged, foreign or missing session is bad input: nothing is written.
    PrintError(contents.error().message);
    return kExitBadInput;
  }
  std::string csv_text, json_text;
  if (!a.csv.empty()) {
    auto csv = quality::QualityCsv(*contents);
    if (!csv) {
      PrintError(csv.error().message);
      return kExitBadInput;
    }
    csv_text = *csv;
  }
  if (!a.json.empty()) {
    auto doc = quality::SessionResultJson(*contents);
    if (!doc) {
      PrintError(doc.error().message);
      return kExitBadInput;
    }
    // Text that is not UTF-8 (typed into an old file) is written as U+FFFD, not refused.
    json_text = doc->dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  }
  if (!a.csv.empty()) {
    if (auto s = quality::WriteFileAtomically(a.csv, csv_text); !s) return ReportError(s.error());
    std::printf("wrote %s\n", a.csv.c_str());
  }
  if (!a.json.empty()) {
    if (auto s = quality::WriteFileAtomically(a.json, json_text); !s) return ReportError(s.error());
    std::printf("wrote %s\n", a.json.c_str());
  }
  return kExitOk;
}

void Setup(CLI::App& app, int& exit_code) {
  auto q = std::make_shared<QualityArgs>();
  CLI::App* cmd =
      app.add_subcommand("export-quality",
                         "Per-hole CSV for SPC tools and the session result as one JSON document "
                         "(docs/session-result.schema.json)");
  cmd->add_option("SESSION", q->file, "session file")->required();
  cmd->add_option("--csv", q->csv, "write the per-hole CSV to this file");
  cmd->add_option("--json", q->json, "write the session result JSON to this file");
  cmd->callback([q, &exit_code] { exit_code = RunExportQuality(*q); });
}

const bool kRegistered = RegisterCommand(72, &Setup);

}  // namespace
}  // namespace drillcal::cli
