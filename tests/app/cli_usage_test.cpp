// drillcal-cli against its README: no command is bad input (help on stderr, exit 2); every usage
// error is one stderr line naming the problem (exit 2); numeric options say "not a number".
#include "tests/app/run_process.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using drillcal::testing::CountLines;
using drillcal::testing::RunProgram;

namespace {

void ExpectOneLine(const std::vector<std::string>& args, const std::string& says) {
  const auto r = RunProgram("drillcal-cli", args);
  std::string cmd;
  for (const auto& a : args) cmd += a + " ";
  INFO("drillcal-cli " << cmd << "\nstdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(CountLines(r.err) == 1);
  CHECK(r.err.rfind("drillcal-cli: ", 0) == 0);
  CHECK(r.err.find(says) != std::string::npos);
  CHECK(r.err.find("Run with --help") == std::string::npos);
}

}  // namespace

TEST_CASE("drillcal-cli without a command prints the help on stderr and exits 2") {
  const auto r = RunProgram("drillcal-cli", {});
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.rfind("drillcal-cli: no command given\n", 0) == 0);
  CHECK(r.err.find("solve") != std::string::npos);
  CHECK(r.err.find("session") != std::string::npos);
  const auto help = RunProgram("drillcal-cli", {"--help"});
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("solve") != std::string::npos);
  const auto sub_help = RunProgram("drillcal-cli", {"solve", "--help"});
  CHECK(sub_help.exit_code == 0);
  CHECK(sub_help.out.find("--targets") != std::string::npos);
}

TEST_CASE("usage errors are one stderr line naming the problem, exit 2") {
  ExpectOneLine({"frobnicate"}, "frobnicate");
  ExpectOneLine({"solve"}, "solve: --nominal is required");
  ExpectOneLine({"solve", "--nominal", "n.csv", "--measured", "m.csv", "--method", "magic"},
                "--method");
  ExpectOneLine({"session"}, "session: A subcommand is required");
  ExpectOneLine({"session", "check"}, "session check: FILE is required");
  ExpectOneLine({"session", "resolve", "x.drillcal"}, "--method is required");
  ExpectOneLine({"export", "--format", "kuka", "--frame", "0,0,0,0,0,0", "--bogus"}, "--bogus");
  ExpectOneLine({"detect", "a.png", "--polarity", "grey"}, "--polarity");
}

TEST_CASE("a numeric option given text says it is not a number") {
  ExpectOneLine({"solve", "--nominal", "n.csv", "--measured", "m.csv", "--sigma", "abc"},
                "--sigma: 'abc' is not a number");
  ExpectOneLine({"solve", "--nominal", "n.csv", "--measured", "m.csv", "--loss-scale", "1mm"},
                "--loss-scale: '1mm' is not a number");
  ExpectOneLine({"export", "--format", "kuka", "--frame", "0,0,0,0,0,0", "--base-index", "abc"},
                "--base-index: 'abc' is not a whole number");
  ExpectOneLine({"export", "--format", "kuka", "--frame", "0,0,0,0,0,0", "--base-index", "2.5"},
                "--base-index: '2.5' is not a whole number");
  ExpectOneLine({"export", "--format", "kuka", "--frame", "0,0,0,0,0,0", "--max-rotation", "x"},
                "--max-rotation: 'x' is not a number");
  ExpectOneLine({"export", "--format", "kuka", "--frame", "0,0,0,0,0,0", "--result", "first"},
                "--result: 'first' is not a whole number");
  ExpectOneLine({"session", "resolve", "x.drillcal", "--method", "lsq", "--sigma", "much"},
                "--sigma: 'much' is not a number");
  ExpectOneLine({"session", "resolve", "x.drillcal", "--method", "lsq", "--sigma", "-0.1"},
                "--sigma: -0.1 is below 0 mm");
  ExpectOneLine({"detect", "a.png", "--min-radius", "big"}, "--min-radius: 'big' is not a number");
}
