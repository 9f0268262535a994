// ParseCellConfig on ~2000 seeded random mutations of the template: never an exception or a crash,
// always either a configuration without problems or problems that each name the file.
#include "core/sim/virtual_cell.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/cell_config_file.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <random>
#include <string>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

const char* kTokens[] = {"[",       "]",      "{",        "}",        "\"",
                         ",",       ":",      "1e999",    "NaN",      "-",
                         "null",    "\\u",    "\\ud800",  "true",     "0.5",
                         "-0",      "1e-400", "\"p_mm\"", "\xff\xfe", "\t",
                         "\n",      "[[[[[",  "]]]]]",    "{\"x\":",  "9999999999999999999999999",
                         "\"\": 1,"};

std::string Mutate(std::string s, std::mt19937_64& rng) {
  const auto pick = [&](std::size_t n) {
    return n == 0 ? std::size_t{0} : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  const int edits = 1 + static_cast<int>(pick(4));
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = pick(s.size() + 1);
    switch (pick(8)) {
      case 0:  // flip a byte
        if (!s.empty()) s[pick(s.size())] = static_cast<char>(pick(256));
        break;
      case 1:  // delete a range
        s.erase(at, pick(40));
        break;
      case 2:  // insert a token
        s.insert(at, kTokens[pick(sizeof(kTokens) / sizeof(kTokens[0]))]);
        break;
      case 3:  // duplicate a range
        s.insert(at, s.substr(pick(s.size() + 1), pick(200)));
        break;
      case 4:  // truncate
        s.resize(at);
        break;
      case 5: {  // replace a digit with another
        const auto d = s.find_first_of("0123456789", at);
        if (d != std::string::npos) s[d] = static_cast<char>('0' + pick(10));
        break;
      }
      case 6:  // deep nesting
        s.insert(at, std::string(pick(300), pick(2) ? '[' : '{'));
        break;
      default: {  // a number made huge or negative
        const auto d = s.find_first_of("0123456789", at);
        if (d != std::string::npos) s.insert(d, pick(2) ? "-" : "99999999");
        break;
      }
    }
  }
  return s;
}

}  // namespace

TEST_CASE("ParseCellConfig is safe on 2000 random mutations of the template") {
  const sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  const std::string tpl = CellConfigToJson(CellConfigForVirtualCell(cell)).dump(2);
  std::mt19937_64 rng(20261217);
  int ok = 0, refused = 0;
  for (int i = 0; i < 2000; ++i) {
    const std::string text = Mutate(tpl, rng);
    CellConfigFileReport r;
    REQUIRE_NOTHROW(r = CheckCellConfigText(text, "fuzz.json"));
    if (r.ok()) {
      ++ok;
      CHECK(r.problems.empty());
      CHECK(r.loaded->config.Validate().ok());
      CHECK(CheckCellConfig(r.loaded->config).empty());
    } else {
      ++refused;
      REQUIRE_FALSE(r.problems.empty());
      for (const auto& line : r.Lines()) {
        CHECK(line.rfind("fuzz.json", 0) == 0);
        CHECK(line.size() > 12);
      }
    }
    Result<LoadedCellConfig> p = MakeError(ErrorCode::kInternal, "");
    REQUIRE_NOTHROW(p = ParseCellConfig(text, "fuzz.json"));
    CHECK(p.ok() == r.ok());
    if (!p.ok()) CHECK_FALSE(p.error().message.empty());
  }
  std::printf("cell config fuzz: %d accepted, %d refused\n", ok, refused);
  CHECK(refused > 1000);
}
