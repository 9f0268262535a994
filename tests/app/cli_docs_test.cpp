// docs/SCENARIO.md against the scenario parser: every key the parser knows is documented, the
// complete example holds every key with the embedded default's values, and every example parses.
// (That drillcal-cli accepts the examples is checked in cli_simulate_test.cpp.)
#include "core/sim/virtual_cell_config.h"
#include "tests/app/scenario_doc.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <set>
#include <string>

namespace {

// "head.px_per_mm", "datum_holes[].id", ... for every key of a scenario object.
void Keys(const nlohmann::json& j, const std::string& prefix, std::set<std::string>* out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
      out->insert(key);
      Keys(it.value(), key, out);
    }
  } else if (j.is_array()) {
    for (const auto& e : j) {
      if (e.is_object()) Keys(e, prefix + "[]", out);
    }
  }
}

std::string LastName(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

}  // namespace

TEST_CASE("docs/SCENARIO.md documents every scenario key and its example is the default") {
  const std::string doc = drillcal::testing::ReadScenarioDoc();
  REQUIRE_FALSE(doc.empty());
  const auto blocks = drillcal::testing::JsonBlocks(doc);
  REQUIRE(blocks.size() >= 2);

  std::set<std::string> known;
  Keys(drillcal::sim::VirtualCellConfigToJson(drillcal::sim::VirtualCellConfig::Default()), "",
       &known);
  REQUIRE(known.size() > 30);
  for (const auto& key : known) {
    INFO(key);
    // Each key has a table row "| `key` |", a group of keys its own section "## `key`".
    const std::string name = LastName(key);
    CHECK((doc.find("| `" + name + "` |") != std::string::npos ||
           doc.find("## `" + name + "`") != std::string::npos));
  }

  // The first block is the complete example: every key, and the default values.
  const nlohmann::json complete = nlohmann::json::parse(blocks[0]);
  std::set<std::string> in_example;
  Keys(complete, "", &in_example);
  CHECK(in_example == known);
  auto parsed = drillcal::sim::VirtualCellConfigFromJson(complete);
  INFO((parsed.ok() ? "" : parsed.error().message));
  REQUIRE(parsed.ok());
  CHECK(drillcal::sim::VirtualCellConfigToJson(*parsed) ==
        drillcal::sim::VirtualCellConfigToJson(drillcal::sim::VirtualCellConfig::Default()));

  for (const auto& b : blocks) {
    INFO(b);
    auto c = drillcal::sim::VirtualCellConfigFromJson(nlohmann::json::parse(b));
    CHECK(c.ok());
  }
}
