// drillcal-cli device commands: a numeric option given text says it is not a number.
#include "tests/app/run_process.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using drillcal::testing::CountLines;
using drillcal::testing::RunProgram;

TEST_CASE(
    "device commands: a numeric option given text says it is not a number (one line, exit 2)") {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"sim", "serve", "--kuka-port", "abc"},
        std::vector<std::string>{"robot", "get", "$POS_ACT", "--kuka", "127.0.0.1:1",
                                 "--timeout-ms", "soon"},
        std::vector<std::string>{"robot", "move", "--to", "0,0,0,0,0,0", "--kuka", "127.0.0.1:1",
                                 "--velocity", "fast"},
        std::vector<std::string>{"laser", "read", "--keyence", "127.0.0.1:1", "--sensor", "one"},
        std::vector<std::string>{"laser", "read", "--keyence", "127.0.0.1:1", "--baud", "quick"}}) {
    const auto r = RunProgram("drillcal-cli", args);
    INFO(args[0] << " " << args[1] << " " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(CountLines(r.err) == 1);
    CHECK(r.err.find("is not a") != std::string::npos);
    CHECK(r.err.find("range") == std::string::npos);
  }
  const auto port = RunProgram("drillcal-cli", {"sim", "serve", "--kuka-port", "abc"});
  CHECK(port.err.find("--kuka-port: 'abc' is not a whole number") != std::string::npos);
  const auto high = RunProgram("drillcal-cli", {"sim", "serve", "--kuka-port", "70000"});
  CHECK(high.exit_code == 2);
  CHECK(high.err.find("--kuka-port: 70000 is outside 0..65535") != std::string::npos);
}
