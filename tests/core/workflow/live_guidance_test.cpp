// The live view's guidance (CellIo::ShowGuidance): before every image of steps 2 and 4 the
// procedure says where it expects the spindle and its next target; on the virtual cell those
// predictions land on the holes the images show.
#include "core/workflow/live_guidance.h"

#include "core/sim/virtual_cell.h"
#include "core/vision/hole_detector.h"
#include "core/workflow/procedure.h"
#include "core/workflow/sim_cell_io.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

struct GuidedImage {
  LiveGuidance guidance;
  bool guided = false;
  cv::Mat image;
};

// The virtual cell, recording which guidance was in force when each image was grabbed.
class GuidanceRecorder : public SimCellIo {
 public:
  using SimCellIo::SimCellIo;
  void ShowGuidance(const LiveGuidance& g) override {
    current_ = g;
    guided_ = true;
  }
  Result<cv::Mat> GrabImage() override {
    auto img = SimCellIo::GrabImage();
    if (img) images.push_back(GuidedImage{current_, guided_, img->clone()});
    return img;
  }
  void Clear() {
    images.clear();
    guided_ = false;
    current_ = LiveGuidance{};
  }
  std::vector<GuidedImage> images;

 private:
  LiveGuidance current_;
  bool guided_ = false;
};

// Distance from `p` to the nearest hole detected in `image`, px (infinity: none found).
double NearestDetected(const cv::Mat& image, const HoleDetectorOptions& o,
                       const Eigen::Vector2d& p) {
  auto det = DetectHoles(image, o);
  double best = std::numeric_limits<double>::infinity();
  if (!det) return best;
  for (const auto& h : det->holes) best = std::min(best, (h.centre_px - p).norm());
  return best;
}

bool Has(const std::string& label, const std::string& part) {
  return label.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("Steps 2 and 4 tell the live view where the spindle and the next target are") {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.noise.seed = 11;
  sim::VirtualCell cell(vc);
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  GuidanceRecorder io(cell);
  NullSink sink;
  auto pos = RunPositionCalibration(io, cfg, sink);
  REQUIRE(pos.ok());
  io.Clear();
  auto dir = RunDirectionCalibration(io, cfg, *pos, sink);
  REQUIRE(dir.ok());
  const HeadCalibration truth = cell.TrueHead();
  const Eigen::Vector2d spindle_true =
      PixelFromVisual(truth.spindle_in_visual_mm, truth.image_centre_px, truth.px_per_mm);

  // Step 2: every image had guidance; the plate hole it expected is in the image where expected.
  REQUIRE(!io.images.empty());
  double worst_plate = 0, worst_spindle = 0;
  int sighting = 0;
  for (const GuidedImage& g : io.images) {
    REQUIRE(g.guided);
    REQUIRE(g.guidance.spindle_px);
    REQUIRE(g.guidance.target_px);
    CHECK(g.guidance.target_radius_px > 0);
    worst_spindle = std::max(worst_spindle, (*g.guidance.spindle_px - spindle_true).norm());
    HoleDetectorOptions o = cfg.detector;
    if (Has(g.guidance.target_label, "spindle hole")) {
      ++sighting;
      const double r = 0.5 * cfg.spindle_hole_diameter_mm * pos->scale.px_per_mm;
      o.min_radius_px = 0.7 * r;
      o.max_radius_px = 1.3 * r;
    }
    worst_plate = std::max(worst_plate, NearestDetected(g.image, o, *g.guidance.target_px));
  }
  CHECK(sighting == (cfg.spindle_hole_sighting ? 1 : 0));
  std::printf(
      "step 2: %zu images, worst expected-to-detected %.2f px, spindle mark %.2f px "
      "from the truth\n",
      io.images.size(), worst_plate, worst_spindle);
  // Before the first move theta is unknown (the nominal mount is used): a few pixels; the sighting
  // is predicted from step 1's spindle position and theta.
  CHECK(worst_plate < 8.0);
  CHECK(worst_spindle < 2.0);  // step 1's spindle position: 0.03 mm at 50 px/mm

  // Step 4: every capture has guidance naming its datum hole; centred and repeated captures
  // expect the hole where the camera finds it (within the calibration's accuracy).
  auto laser = RunLaserCalibration(io, cfg, sink);
  REQUIRE(laser.ok());
  auto zero = RunLaserZero(io, cfg, sink);
  REQUIRE(zero.ok());
  const HeadCalibration cal = AssembleHeadCalibration(cfg, *pos, *dir, *laser, *zero);
  io.Clear();
  auto base = RunBaseDetection(io, cfg, cal, sink);
  REQUIRE(base.ok());
  HoleDetectorOptions det = cfg.detector;
  const double r_px = 0.5 * cfg.datum_hole_diameter_mm * cal.px_per_mm;
  det.min_radius_px = 0.65 * r_px;
  det.max_radius_px = 1.35 * r_px;
  double worst_centred = 0, worst_search = 0;
  int centred = 0;
  std::vector<std::string> named;
  for (const GuidedImage& g : io.images) {
    REQUIRE(g.guided);
    REQUIRE(g.guidance.target_px);
    CHECK(g.guidance.target_radius_px == Approx(r_px));
    CHECK((*g.guidance.spindle_px - SpindlePixel(cal)).norm() < 1e-9);
    const double d = NearestDetected(g.image, det, *g.guidance.target_px);
    if (Has(g.guidance.target_label, "centred") || Has(g.guidance.target_label, "capture")) {
      ++centred;
      worst_centred = std::max(worst_centred, d);
      // Centring puts the hole on the image centre.
      CHECK((*g.guidance.target_px - cal.image_centre_px).norm() < 1e-6);
    } else if (std::isfinite(d)) {
      worst_search = std::max(worst_search, d);
    }
    const std::string id = g.guidance.target_label.substr(0, g.guidance.target_label.find(' '));
    if (std::find(named.begin(), named.end(), id) == named.end()) named.push_back(id);
    // From the fourth hole on, the rigid fit of the first three predicts where it is.
    if (named.size() >= 4) CHECK(d < 3.0);
  }
  for (const Hole& h : cfg.datum_holes) CHECK(std::count(named.begin(), named.end(), h.id) == 1);
  std::printf("step 4: %zu images, %d centred: worst %.2f px; first captures: worst %.2f px\n",
              io.images.size(), centred, worst_centred, worst_search);
  CHECK(centred >= 1);
  CHECK(worst_centred < 3.0);  // within 0.06 mm of where the calibration says
}

TEST_CASE("Live guidance geometry: a head move shifts the image against it") {
  // Mount 90 deg: visual (x, y) is head (-y, x), so head +X is the image's -y; after the head moves
  // 2 mm along +X a hole fixed in the cell is 2 mm further along -X of the head: 100 px lower.
  const Eigen::Vector2d before(800, 600);
  const Eigen::Vector2d after = PixelAfterHeadMove(before, Eigen::Vector2d(2, 0), 50.0, 90.0, 0.0);
  CHECK(after.x() == Approx(800).margin(1e-9));
  CHECK(after.y() == Approx(700).margin(1e-9));
  const Eigen::Vector2d none = PixelAfterHeadMove(before, Eigen::Vector2d(0, 0), 50.0, 90.0, 0.3);
  CHECK((none - before).norm() < 1e-12);
  std::string id;
  Eigen::Vector2d px;
  CHECK_FALSE(NearestHole({}, before, &id, &px));
  CHECK(NearestHole({{"P1", {10, 10}}, {"P2", {790, 610}}}, before, &id, &px));
  CHECK(id == "P2");
}
