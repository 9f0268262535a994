// drillcal-cli against its README: no command is bad input (help on stderr, exit 2); every usage
// error is one stderr line naming the problem (exit 2); numeric options say "not a number";
// solve --targets derives the hole sigma from redundant residuals or asks for --sigma in one line.
#include "core/geometry/pose.h"
#include "tests/app/run_process.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using drillcal::testing::CountLines;
using drillcal::testing::RunProgram;
using drillcal::testing::TempFile;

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

const char* kNominal5 =
    "id,x,y,z\n"
    "P1,2000,-300,600\n"
    "P2,2600,-300,600\n"
    "P3,2000,150,640\n"
    "P4,2580,170,639\n"
    "P5,2300,-60,620\n";

// Measured = C * nominal plus a few hundredths of a millimetre of known scatter.
std::string Measured5(const drillcal::Rigid3& c) {
  const double nom[5][3] = {
      {2000, -300, 600}, {2600, -300, 600}, {2000, 150, 640}, {2580, 170, 639}, {2300, -60, 620}};
  const double noise[5][3] = {{0.012, -0.008, 0.004},
                              {-0.010, 0.015, -0.006},
                              {0.003, -0.011, 0.014},
                              {-0.007, 0.002, -0.012},
                              {0.009, 0.006, 0.001}};
  std::string s = "id,x,y,z\n";
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d p = c * Eigen::Vector3d(nom[i][0], nom[i][1], nom[i][2]) +
                              Eigen::Vector3d(noise[i][0], noise[i][1], noise[i][2]);
    char buf[200];
    std::snprintf(buf, sizeof(buf), "P%d,%.9f,%.9f,%.9f\n", i + 1, p.x(), p.y(), p.z());
    s += buf;
  }
  return s;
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

TEST_CASE("solve --targets derives the hole sigma from redundant residuals, or asks for --sigma") {
  const drillcal::Rigid3 truth =
      drillcal::RigidFromXyzAbc(drillcal::XyzAbc{1.2, -0.8, 0.5, 0.3, -0.1, 0.05});
  const std::string nominal = TempFile(kNominal5), measured = TempFile(Measured5(truth));
  const std::string targets = TempFile("x,y,z\n2100,-250,610\n2500,100,640\n");
  auto derived =
      RunProgram("drillcal-cli", {"solve", "--method", "lsq", "--nominal", nominal, "--measured",
                                  measured, "--targets", targets, "--json"});
  INFO(derived.err);
  REQUIRE(derived.exit_code == 0);
  const auto j = nlohmann::json::parse(derived.out);
  REQUIRE(j.contains("hole_sigma_mm"));
  // sigma = sqrt(sum |r|^2 / (3n - 6)) over the 5 residuals of the least-squares fit.
  double ss = 0;
  for (const auto& r : j["summary"]["residuals"]) ss += std::pow(r["norm_mm"].get<double>(), 2);
  const double sigma = j["hole_sigma_mm"].get<double>();
  CHECK(sigma == Approx(std::sqrt(ss / 9.0)).epsilon(1e-12));
  CHECK(sigma > 0.005);
  CHECK(sigma < 0.03);
  CHECK(j["hole_sigma_source"].get<std::string>().find("derived from the residuals") !=
        std::string::npos);
  REQUIRE(j["summary"]["target_errors"].size() == 2);

  // The same numbers as passing that sigma by hand.
  char given[64];
  std::snprintf(given, sizeof(given), "%.17g", sigma);
  auto manual =
      RunProgram("drillcal-cli", {"solve", "--method", "lsq", "--nominal", nominal, "--measured",
                                  measured, "--targets", targets, "--json", "--sigma", given});
  REQUIRE(manual.exit_code == 0);
  const auto m = nlohmann::json::parse(manual.out);
  CHECK(m["hole_sigma_source"] == "--sigma");
  for (int i = 0; i < 2; ++i) {
    CHECK(m["summary"]["target_errors"][i]["sigma_norm_mm"].get<double>() ==
          Approx(j["summary"]["target_errors"][i]["sigma_norm_mm"].get<double>()).epsilon(1e-9));
  }

  // The table says it was derived and how.
  auto table = RunProgram("drillcal-cli", {"solve", "--method", "direct", "--nominal", nominal,
                                           "--measured", measured, "--targets", targets});
  REQUIRE(table.exit_code == 0);
  CHECK(table.out.find("note: hole sigma ") != std::string::npos);
  CHECK(table.out.find("derived from the residuals of a least-squares fit of the 5 fit holes") !=
        std::string::npos);
  CHECK(table.out.find("predicted error at targets") != std::string::npos);

  // Three fit holes cannot give it: one line that says to pass --sigma.
  const std::string nominal3 = TempFile(
      "id,x,y,z,role\nP1,2000,-300,600,fit\nP2,2600,-300,600,fit\nP3,2000,150,640,fit\n"
      "P4,2580,170,639,check\nP5,2300,-60,620,check\n");
  ExpectOneLine({"solve", "--nominal", nominal3, "--measured", measured, "--targets", targets},
                "--targets needs --sigma MM");
  const auto r = RunProgram("drillcal-cli", {"solve", "--nominal", nominal3, "--measured", measured,
                                             "--targets", targets});
  CHECK(r.err.find("these files have 3; pass --sigma MM") != std::string::npos);
}
