// Scenario JSON of the virtual cell (VirtualCellConfigFromJson): whole-number fields.
#include "core/sim/virtual_cell_config.h"

#include <catch2/catch.hpp>

#include <string>

using namespace drillcal;
using namespace drillcal::sim;
using nlohmann::json;

TEST_CASE("Scenario whole-number fields are range-checked, never cast out of range") {
  // Found by tests/fuzz/scenario_json (corpus regress_seed_out_of_range.json): a seed of 2e111
  // was cast to uint64_t (undefined behaviour); so were image sizes beyond int and negative seeds.
  const char* bad[] = {R"({"noise": {"seed": 2.02612e+111}})",
                       R"({"noise": {"seed": -1}})",
                       R"({"noise": {"seed": 1.5}})",
                       R"({"noise": {"seed": 18446744073709551616}})",
                       R"({"head": {"image_width": 1e10}})",
                       R"({"head": {"image_height": -3000000000}})",
                       R"({"head": {"image_width": 4294967296}})",
                       R"({"head": {"image_width": 1600.5}})"};
  for (const char* text : bad) {
    INFO(text);
    auto c = VirtualCellConfigFromJson(json::parse(text));
    REQUIRE_FALSE(c.ok());
    CHECK(c.error().code == ErrorCode::kParse);
  }
  auto big = VirtualCellConfigFromJson(json::parse(R"({"noise": {"seed": 18446744073709551615}})"));
  REQUIRE(big.ok());
  CHECK(big->noise.seed == 18446744073709551615ull);
  auto exact =
      VirtualCellConfigFromJson(json::parse(R"({"noise": {"seed": 9223372036854775809}})"));
  REQUIRE(exact.ok());
  CHECK(exact->noise.seed == 9223372036854775809ull);
  auto whole = VirtualCellConfigFromJson(json::parse(R"({"head": {"image_width": 2448.0}})"));
  REQUIRE(whole.ok());
  CHECK(whole->head.image_width == 2448);
}
