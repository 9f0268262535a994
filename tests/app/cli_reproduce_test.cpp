// drillcal-cli reproduce-paper: JSON shape and docs/REPRODUCTION.md agreeing with the code.
#include "tests/app/run_process.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using drillcal::testing::ReadAll;
using drillcal::testing::RunProgram;

TEST_CASE("reproduce-paper --json is an array of {item, paper, ours, verdict, reason}") {
  const auto r = RunProgram("drillcal-cli", {"reproduce-paper", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j.is_array());
  CHECK(j.size() > 30);
  for (const auto& it : j) {
    for (const char* k : {"item", "paper", "ours", "verdict", "reason"}) CHECK(it.contains(k));
    const std::string v = it["verdict"];
    CHECK((v == "reproduced" || v == "typo" || v == "not_reproduced"));
    CHECK_FALSE(it["reason"].get<std::string>().empty());
  }
}

TEST_CASE("docs/REPRODUCTION.md is exactly what the command generates") {
  const std::string path = "/tmp/drillcal_repro_test.md";
  const auto r = RunProgram("drillcal-cli", {"reproduce-paper", "--markdown", path});
  REQUIRE(r.exit_code == 0);
  const std::string generated = ReadAll(path);
  const std::string committed = ReadAll(std::string(DRILLCAL_SOURCE_DIR) + "/docs/REPRODUCTION.md");
  INFO("regenerate with: build/bin/drillcal-cli reproduce-paper --markdown docs/REPRODUCTION.md");
  CHECK(generated == committed);
}
