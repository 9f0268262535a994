// Cell configuration file (docs/CELL_CONFIG.md; File > Open cell, drillcal-cli cell-config check):
// CheckCellConfigText / ParseCellConfig on any bytes, as LoadCellConfigFile reads a file.
// Invariants: never throws; a report is ok exactly when it has no problem; problems are sorted by
// line and each has a message; an accepted file written back with CellConfigToJson is accepted
// again and gives the same JSON.

#include "core/workflow/cell_config_file.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace drillcal;
  using namespace drillcal::workflow;
  const std::string_view text = fuzz::AsView(data, size);
  const CellConfigFileReport report = CheckCellConfigText(text, "fuzz.json");
  FUZZ_CHECK(report.ok() == report.problems.empty());
  for (size_t i = 0; i < report.problems.size(); ++i) {
    FUZZ_CHECK(!report.problems[i].message.empty());
    FUZZ_CHECK(report.problems[i].line >= 0 && report.problems[i].column >= 0);
    if (i > 0) FUZZ_CHECK(report.problems[i - 1].line <= report.problems[i].line);
  }
  auto r = ParseCellConfig(text, "fuzz.json");
  FUZZ_CHECK(r.ok() == report.ok());
  if (!r.ok()) {
    FUZZ_CHECK(!r.error().message.empty());
    return 0;
  }
  FUZZ_CHECK(r->config.Validate().ok());
  FUZZ_CHECK(CheckCellConfig(r->config).empty());
  const nlohmann::json j1 = CellConfigToJson(r->config);
  const std::string written = j1.dump(2);
  auto again = ParseCellConfig(written, "again.json");
  if (!again.ok())
    std::fprintf(stderr, "re-read: %s\n%s\n", again.error().message.c_str(), written.c_str());
  FUZZ_CHECK(again.ok());
  const nlohmann::json j2 = CellConfigToJson(again->config);
  if (j1 != j2) std::fprintf(stderr, "%s\n%s\n", j1.dump().c_str(), j2.dump().c_str());
  FUZZ_CHECK(j1 == j2);
  FUZZ_CHECK(again->cell_name == r->cell_name);
  return 0;
}
