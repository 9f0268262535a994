// docs/CELL_CONFIG.md against the parser's own key table: every key the parser knows has a row,
// every row is a key the parser knows, the required/default column says what the parser does, and
// the minimal example is a valid cell file that uses the settings' limits.
#include "core/workflow/cell_config.h"
#include "core/workflow/cell_config_file.h"
#include "tests/app/scenario_doc.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string ReadDoc() {
  std::ifstream f(std::string(DRILLCAL_SOURCE_DIR) + "/docs/CELL_CONFIG.md", std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The table rows "| `key` | cell | cell | ..." by key: their cells after the key.
std::map<std::string, std::vector<std::string>> Rows(const std::string& doc) {
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream in(doc);
  const std::regex key_cell("^\\| `([^`]+)` \\|(.*)$");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, key_cell)) continue;
    std::vector<std::string> cells;
    std::istringstream rest(m[2].str());
    for (std::string c; std::getline(rest, c, '|');) cells.push_back(c);
    REQUIRE_FALSE(rows.count(m[1].str()));  // one row per key
    rows[m[1].str()] = cells;
  }
  return rows;
}

}  // namespace

TEST_CASE("docs/CELL_CONFIG.md documents every key of the cell file, as the parser reads it") {
  const std::string doc = ReadDoc();
  REQUIRE_FALSE(doc.empty());
  const auto rows = Rows(doc);
  std::set<std::string> known;
  for (const auto& k : drillcal::workflow::CellConfigKeys()) {
    known.insert(k.path);
    INFO(k.path);
    const auto it = rows.find(k.path);
    REQUIRE(it != rows.end());
    REQUIRE(it->second.size() >= 3);  // meaning, required/default, where to get it
    const std::string& need = it->second[1];
    if (k.required_in_file) {
      CHECK(need.find("**required") != std::string::npos);
      CHECK(need.find("default") == std::string::npos);
    } else {
      CHECK(need.find("default") != std::string::npos);
    }
    CHECK(it->second[0].size() > 10);  // a meaning
    CHECK(it->second[2].size() > 5);   // where to get it
  }
  REQUIRE(known.size() > 60);
  // The keys of a pose object have their own rows; nothing else is documented that the parser
  // does not know.
  for (const char* k : {"x", "y", "z", "a", "b", "c"}) {
    CHECK(rows.count(k));
    known.insert(k);
  }
  for (const auto& [key, cells] : rows) {
    INFO(key);
    CHECK(known.count(key));
  }
}

TEST_CASE("docs/CELL_CONFIG.md's minimal example is a valid cell file using the settings' limits") {
  const auto blocks = drillcal::testing::JsonBlocks(ReadDoc());
  REQUIRE(blocks.size() == 1);
  const auto r = drillcal::workflow::CheckCellConfigText(blocks[0], "CELL_CONFIG.md");
  for (const auto& l : r.Lines()) FAIL_CHECK(l);
  REQUIRE(r.ok());
  CHECK_FALSE(r.loaded->limits_from_file);
  // Only required keys: removing any one of them is refused.
  const nlohmann::json j = nlohmann::json::parse(blocks[0]);
  for (auto it = j.begin(); it != j.end(); ++it) {
    nlohmann::json less = j;
    less.erase(it.key());
    INFO(it.key());
    CHECK_FALSE(drillcal::workflow::CheckCellConfigText(less.dump(), "x.json").ok());
  }
}
