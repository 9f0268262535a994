// drillcal-cli solve: end-to-end through the binary, including every bad-input path (exit 2).
#include "core/codec/json_codec.h"
#include "core/geometry/pose.h"
#include "tests/app/run_process.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <random>

using drillcal::testing::RunProgram;
using drillcal::testing::TempFile;

namespace {
const char* kNominal =
    "id,x,y,z,nx,ny,nz,role\n"
    "P1,183.894,-2608.07,1690.07,0,1,0,fit\n"
    "P2,213.73,-2608.31,1689.94,,,,fit\n"
    "P3,183.64,-2608.34,1660.08,,,,fit\n"
    "P4,250.0,-2608.20,1600.00,,,,check\n";

// Measured = truth * nominal, written with full precision.
std::string Measured(const drillcal::Rigid3& c) {
  const double nom[4][3] = {{183.894, -2608.07, 1690.07},
                            {213.73, -2608.31, 1689.94},
                            {183.64, -2608.34, 1660.08},
                            {250.0, -2608.20, 1600.00}};
  const Eigen::Vector3d n = c.linear() * Eigen::Vector3d(0, 1, 0);
  std::string s = "id,x,y,z,nx,ny,nz\n";
  for (int i = 3; i >= 0; --i) {  // reversed order: rows are matched by id
    const Eigen::Vector3d p = c * Eigen::Vector3d(nom[i][0], nom[i][1], nom[i][2]);
    char buf[300];
    if (i == 0) {
      std::snprintf(buf, sizeof(buf), "P%d,%.12f,%.12f,%.12f,%.15f,%.15f,%.15f\n", i + 1, p.x(),
                    p.y(), p.z(), n.x(), n.y(), n.z());
    } else {
      std::snprintf(buf, sizeof(buf), "P%d,%.12f,%.12f,%.12f,,,\n", i + 1, p.x(), p.y(), p.z());
    }
    s += buf;
  }
  return s;
}

void ExpectBadInput(const std::vector<std::string>& args, const std::string& says) {
  const auto r = RunProgram("drillcal-cli", args);
  INFO("stderr: " << r.err << " stdout: " << r.out);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find(says) != std::string::npos);
  CHECK(r.out.find("actual_from_nominal") == std::string::npos);  // no frame printed
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);       // one line
}
}  // namespace

TEST_CASE("solve --json recovers the truth with every method and prints the documented keys") {
  const drillcal::XyzAbc truth{12, -5, -12, -0.3, -0.05, -0.01};
  const std::string nominal = TempFile(kNominal),
                    measured = TempFile(Measured(drillcal::RigidFromXyzAbc(truth)));
  const std::string targets = TempFile("x,y,z\n300,-2608,1650\n0,-2608,1200\n");
  for (const std::string method : {"direct", "lsq", "two-hole"}) {
    const auto r =
        RunProgram("drillcal-cli", {"solve", "--method", method, "--nominal", nominal, "--measured",
                                    measured, "--json", "--sigma", "0.02", "--targets", targets});
    INFO(method << " stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    const auto all = nlohmann::json::parse(r.out);
    // The session files' schema: the summary decodes as a BaseDetectionSummary.
    REQUIRE(drillcal::codec::FromJson<drillcal::BaseDetectionSummary>(all["summary"]).ok());
    CHECK(all["method"] == method);
    CHECK(all["options"]["hole_sigma_mm"].get<double>() == 0.02);
    CHECK(all["verdict"].is_string());
    const auto& j = all["summary"];
    const auto& f = j["actual_from_nominal"]["xyzabc"];
    CHECK(f["x"].get<double>() == Approx(12).margin(1e-6));
    CHECK(f["y"].get<double>() == Approx(-5).margin(1e-6));
    CHECK(f["z"].get<double>() == Approx(-12).margin(1e-6));
    CHECK(f["a"].get<double>() == Approx(-0.3).margin(1e-8));
    CHECK(f["b"].get<double>() == Approx(-0.05).margin(1e-8));
    CHECK(f["c"].get<double>() == Approx(-0.01).margin(1e-8));
    CHECK(j["actual_from_nominal"]["R"].size() == 3);
    CHECK(j["actual_from_nominal"]["t_mm"].size() == 3);
    CHECK(j["rms_mm"].get<double>() < 1e-6);
    CHECK(j["max_mm"].get<double>() < 1e-6);
    CHECK(j["warnings"].is_array());
    CHECK(j["covariance"].size() == 6);
    CHECK(j["target_errors"].size() == 2);
    for (const auto& r0 : j["residuals"]) {
      for (const char* k : {"id", "role", "d_mm", "norm_mm"}) CHECK(r0.contains(k));
    }
    // P4 is a check hole in every method.
    bool p4_check = false;
    for (const auto& c : j["check_residuals"]) p4_check |= c["id"] == "P4";
    CHECK(p4_check);
  }
  const auto table =
      RunProgram("drillcal-cli", {"solve", "--nominal", nominal, "--measured", measured});
  CHECK(table.exit_code == 0);
  CHECK(table.out.find("verdict:") != std::string::npos);
}

TEST_CASE("solve: every bad input exits 2 with one line naming the file, line and problem") {
  const std::string nominal = TempFile(kNominal);
  const std::string good = TempFile(Measured(drillcal::Rigid3::Identity()));
  ExpectBadInput({"solve", "--nominal", "/nonexistent/n.csv", "--measured", good},
                 "/nonexistent/n.csv: cannot open");
  const std::string empty = TempFile("");
  ExpectBadInput({"solve", "--nominal", empty, "--measured", good}, "empty");
  const std::string header_only = TempFile("id,x,y,z\n");
  ExpectBadInput({"solve", "--nominal", header_only, "--measured", good}, "no hole rows");
  const std::string no_z = TempFile("id,x,y\nP1,1,2\n");
  ExpectBadInput({"solve", "--nominal", no_z, "--measured", good}, "no 'z' column");
  const std::string text = TempFile("id,x,y,z\nP1,1,abc,3\nP2,4,5,6\nP3,7,8,9\n");
  ExpectBadInput({"solve", "--nominal", text, "--measured", good},
                 ": line 2: id 'P1': y = 'abc' is not a finite number");
  const std::string nan = TempFile("id,x,y,z\nP1,1,2,3\nP2,nan,5,6\nP3,7,8,9\n");
  ExpectBadInput({"solve", "--nominal", nan, "--measured", good}, "line 3: id 'P2': x = 'nan'");
  const std::string inf = TempFile("id,x,y,z\nP1,1,2,3\nP2,4,5,6\nP3,7,8,1e999\n");
  ExpectBadInput({"solve", "--nominal", inf, "--measured", good}, "line 4");
  const std::string dup = TempFile("id,x,y,z\nP1,1,2,3\nP1,4,5,6\nP3,7,8,9\n");
  ExpectBadInput({"solve", "--nominal", dup, "--measured", good},
                 "line 3: duplicate id 'P1' (first on line 2)");
  const std::string other = TempFile("id,x,y,z\nP1,1,2,3\nP2,4,5,6\nP9,7,8,9\nP4,1,1,1\n");
  ExpectBadInput({"solve", "--nominal", nominal, "--measured", other},
                 ": line 4: measured hole 'P9' has no nominal hole");
  const std::string two = TempFile("id,x,y,z\nP1,1,2,3\nP2,4,5,6\n");
  ExpectBadInput({"solve", "--method", "lsq", "--nominal", two, "--measured", two},
                 "at least three");
  const std::string col = TempFile("id,x,y,z\nP1,0,0,0\nP2,10,0,0\nP3,20,0,0\n");
  ExpectBadInput({"solve", "--method", "direct", "--nominal", col, "--measured", col}, "collinear");
  const std::string same = TempFile("id,x,y,z\nP1,0,0,0\nP2,0,0,0\nP3,20,5,0\n");
  ExpectBadInput({"solve", "--method", "direct", "--nominal", same, "--measured", same},
                 "coincide");
  const std::string no_normal = TempFile("id,x,y,z\nP1,0,0,0\nP2,10,0,0\nP3,0,10,0\n");
  ExpectBadInput({"solve", "--method", "two-hole", "--nominal", no_normal, "--measured", no_normal},
                 "surface normal");
  const std::string bad_normal = TempFile("id,x,y,z,nx,ny,nz\nP1,0,0,0,0,2,0\nP2,10,0,0,,,\n");
  ExpectBadInput(
      {"solve", "--method", "two-hole", "--nominal", bad_normal, "--measured", bad_normal},
      "unit vector");
  const std::string bin = TempFile(std::string("id,x\0\x01\x02", 7));
  ExpectBadInput({"solve", "--nominal", bin, "--measured", good}, "binary");
  ExpectBadInput(
      {"solve", "--nominal", nominal, "--measured", good, "--targets", nominal, "--method", "lsq"},
      "--sigma");
  // Usage errors are bad input too.
  CHECK(RunProgram("drillcal-cli",
                   {"solve", "--method", "magic", "--nominal", nominal, "--measured", good})
            .exit_code == 2);
  CHECK(RunProgram("drillcal-cli", {"solve"}).exit_code == 2);
}

TEST_CASE("drillcal-cli --version prints the product version") {
  const auto r = RunProgram("drillcal-cli", {"--version"});
  CHECK(r.exit_code == 0);
  CHECK(r.out.rfind("drillcal-cli ", 0) == 0);
}
