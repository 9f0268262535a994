// End-to-end tests of `drillcal-cli detect` (the program is run as a child process).
#include "core/vision/render.h"
#include "tests/app/run_process.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>

namespace drillcal {
namespace {

std::string WriteImage(const RenderSpec& s, const std::string& name) {
  auto img = RenderHoleImage(s);
  REQUIRE(img.ok());
  const std::string path = "/tmp/drillcal_detect_" + std::to_string(getpid()) + "_" + name;
  REQUIRE(cv::imwrite(path, *img));
  return path;
}

}  // namespace

TEST_CASE("detect --json reports every hole in pixels with sigma and elapsed time", "[cli]") {
  RenderSpec s;
  s.width = 300;
  s.height = 200;
  s.noise_sigma = 2;
  s.holes.push_back({{80.25, 90.5}, 22, 22, 0, 40});
  s.holes.push_back({{210.75, 110.125}, 18, 18, 0, 40});
  const std::string png = WriteImage(s, "two.png");
  auto r = testing::RunProgram(
      "drillcal-cli", {"detect", png, "--min-radius", "10", "--max-radius", "40", "--json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["holes"].size() == 2);
  CHECK(j["holes"][0]["x"].get<double>() == Approx(80.25).margin(0.02));
  CHECK(j["holes"][0]["y"].get<double>() == Approx(90.5).margin(0.02));
  CHECK(j["holes"][0]["r"].get<double>() == Approx(22).margin(0.1));
  CHECK(j["holes"][1]["x"].get<double>() == Approx(210.75).margin(0.02));
  CHECK(j["holes"][0]["sigma"].get<double>() > 0);
  CHECK(j["holes"][0]["score"].get<double>() > 0.9);
  CHECK(j["elapsed_ms"].get<double>() >= 0);
  // ROI and polarity.
  auto roi = testing::RunProgram(
      "drillcal-cli", {"detect", png, "--roi", "150,40,140,140", "--polarity", "dark", "--json"});
  REQUIRE(roi.exit_code == 0);
  const auto jr = nlohmann::json::parse(roi.out);
  REQUIRE(jr["holes"].size() == 1);
  CHECK(jr["holes"][0]["x"].get<double>() == Approx(210.75).margin(0.02));
  auto bright =
      testing::RunProgram("drillcal-cli", {"detect", png, "--polarity", "bright", "--json"});
  REQUIRE(bright.exit_code == 0);
  CHECK(nlohmann::json::parse(bright.out)["holes"].empty());
  // Text output.
  auto text = testing::RunProgram("drillcal-cli", {"detect", png});
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("2 hole(s) found") != std::string::npos);
  std::remove(png.c_str());
}

TEST_CASE("detect prints an empty list for no hole and exits 2 on bad files and options", "[cli]") {
  RenderSpec s;
  s.width = 200;
  s.height = 150;
  s.noise_sigma = 3;
  const std::string empty = WriteImage(s, "empty.png");
  auto r = testing::RunProgram("drillcal-cli", {"detect", empty, "--json"});
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["holes"].empty());

  const std::string text = testing::TempFile("this is not an image\n", ".png");
  auto bad = testing::RunProgram("drillcal-cli", {"detect", text});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("not an image") != std::string::npos);
  auto missing = testing::RunProgram("drillcal-cli", {"detect", "/nonexistent/plate.png"});
  CHECK(missing.exit_code == 2);
  CHECK(missing.err.find("no such file") != std::string::npos);
  auto roi = testing::RunProgram("drillcal-cli", {"detect", empty, "--roi", "150,100,100,100"});
  CHECK(roi.exit_code == 2);
  CHECK(roi.err.find("region of interest") != std::string::npos);
  auto roi_syntax = testing::RunProgram("drillcal-cli", {"detect", empty, "--roi", "1,2,3"});
  CHECK(roi_syntax.exit_code == 2);
  auto radius = testing::RunProgram("drillcal-cli",
                                    {"detect", empty, "--min-radius", "50", "--max-radius", "10"});
  CHECK(radius.exit_code == 2);
  auto pol = testing::RunProgram("drillcal-cli", {"detect", empty, "--polarity", "grey"});
  CHECK(pol.exit_code == 2);
  std::remove(empty.c_str());
  std::remove(text.c_str());
}

TEST_CASE("detect on an anamorphic frame: half-height holes need --min-axis-ratio", "[cli]") {
  // A frame squeezed to half its height (interlaced or anamorphic capture): round holes are
  // ellipses of axis ratio 0.5, just outside the default 0.5 once blur widens the minor axis less
  // than the major; --min-axis-ratio 0.4 admits them, --circle refuses to bend them.
  RenderSpec s;
  s.width = 320;
  s.height = 120;
  s.noise_sigma = 2;
  s.holes.push_back({{80.4, 60.2}, 24, 11, 0, 40});
  s.holes.push_back({{230.6, 58.7}, 24, 11, 0, 40});
  const std::string png = WriteImage(s, "anamorphic.png");
  auto def = testing::RunProgram("drillcal-cli", {"detect", png, "--json"});
  REQUIRE(def.exit_code == 0);
  CHECK(nlohmann::json::parse(def.out)["holes"].empty());
  auto r =
      testing::RunProgram("drillcal-cli", {"detect", png, "--min-axis-ratio", "0.4", "--json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["holes"].size() == 2);
  for (const RenderHole& t : s.holes) {
    double best = 1e9;
    for (const auto& h : j["holes"])
      best = std::min(best, std::hypot(h["x"].get<double>() - t.centre_px.x(),
                                       h["y"].get<double>() - t.centre_px.y()));
    CHECK(best < 0.05);
  }
  // Out of range and malformed values are refused by name.
  auto bad = testing::RunProgram("drillcal-cli", {"detect", png, "--min-axis-ratio", "1.5"});
  CHECK(bad.exit_code != 0);
  CHECK(bad.err.find("min-axis-ratio") != std::string::npos);
  auto nan = testing::RunProgram("drillcal-cli", {"detect", png, "--max-model-error", "nan"});
  CHECK(nan.exit_code != 0);
  // The other detector options are accepted.
  auto all = testing::RunProgram("drillcal-cli",
                                 {"detect", png, "--min-axis-ratio", "0.4", "--min-contrast", "20",
                                  "--max-model-error", "0.06", "--json"});
  REQUIRE(all.exit_code == 0);
  CHECK(nlohmann::json::parse(all.out)["holes"].size() == 2);
  std::remove(png.c_str());
}

}  // namespace drillcal
