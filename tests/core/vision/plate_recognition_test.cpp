#include "core/vision/plate_recognition.h"

#include "core/calibration/calibration.h"
#include "core/vision/hole_detector.h"
#include "core/vision/render.h"

#include <catch2/catch.hpp>

#include <cmath>

namespace drillcal {
namespace {

// Image position of a plate point under image_from_plate (scale px/mm, rotation deg, origin px).
Eigen::Vector2d ToImage(const Eigen::Vector2d& p_mm, double scale, double rot_deg,
                        const Eigen::Vector2d& origin) {
  const double t = rot_deg * M_PI / 180;
  return origin + scale * Eigen::Vector2d(std::cos(t) * p_mm.x() - std::sin(t) * p_mm.y(),
                                          std::sin(t) * p_mm.x() + std::cos(t) * p_mm.y());
}

// Detected holes of a plate placement (radius from the plate diameters), ids in plate order.
std::vector<DetectedHole> Place(const PlateDefinition& plate, double scale, double rot_deg,
                                const Eigen::Vector2d& origin) {
  std::vector<DetectedHole> out;
  for (const PlateHole& h : plate.holes) {
    DetectedHole d;
    d.centre_px = ToImage(h.p_mm, scale, rot_deg, origin);
    d.radius_px = 0.5 * scale * (h.diameter_mm > 0 ? h.diameter_mm : plate.hole_diameter_mm);
    out.push_back(d);
  }
  return out;
}

}  // namespace

TEST_CASE("rendered paper plate: detect, identify with a rotation hint, feed the plate scale",
          "[plate]") {
  const PlateDefinition plate = PaperFiveHolePlate();
  const double scale = 20, rot = 17;  // 3 mm holes -> r = 30 px; 10 mm spacing -> 200 px
  const Eigen::Vector2d origin(330.4, 250.7);
  RenderSpec s;
  s.width = 680;
  s.height = 520;
  s.noise_sigma = 2;
  for (const PlateHole& h : plate.holes)
    s.holes.push_back({ToImage(h.p_mm, scale, rot, origin), 30, 30, 0, 40});
  auto img = RenderHoleImage(s);
  REQUIRE(img.ok());
  HoleDetectorOptions o;
  o.min_radius_px = 20;
  o.max_radius_px = 45;
  auto det = DetectHoles(*img, o);
  REQUIRE(det.ok());
  REQUIRE(det->holes.size() == 5);

  // Without a hint the 4-fold symmetric cross is ambiguous: an error that says so.
  auto amb = IdentifyPlateHoles(det->holes, plate);
  REQUIRE_FALSE(amb.ok());
  CHECK(amb.error().code == ErrorCode::kDegenerateGeometry);
  CHECK(amb.error().message.find("symmetric") != std::string::npos);
  CHECK(amb.error().message.find("4 assignments") != std::string::npos);

  PlateIdentificationOptions io;
  io.expected_rotation_deg = 10;
  auto id = IdentifyPlateHoles(det->holes, plate, io);
  REQUIRE(id.ok());
  REQUIRE(id->holes.size() == 5);
  for (const PlateHole& h : plate.holes) {
    CHECK((id->holes.at(h.id) - ToImage(h.p_mm, scale, rot, origin)).norm() < 0.02);
  }
  CHECK(id->px_per_mm == Approx(scale).margin(2e-4));
  CHECK(id->rotation_deg == Approx(rot).margin(0.01));
  CHECK((id->translation_px - origin).norm() < 0.02);
  CHECK(id->rms_px < 0.02);
  CHECK(id->missing_ids.empty());
  CHECK(id->extra_detections.empty());

  // The identified centres feed the plate-scale calibration.
  PlateScaleOptions so;
  so.plate = plate;
  auto sc = CalibratePlateScale(id->holes, so);
  REQUIRE(sc.ok());
  CHECK(sc->px_per_mm == Approx(scale).margin(2e-4));
}

TEST_CASE("identification tolerates extra blobs and missing holes and reports them", "[plate]") {
  const PlateDefinition plate = PaperFiveHolePlate();
  std::vector<DetectedHole> d = Place(plate, 48.0, -123.0, {800, 600});
  d.erase(d.begin() + 2);  // P3 not seen
  DetectedHole extra;      // a hole of the same size that is not on the plate
  extra.centre_px = {1200, 300};
  extra.radius_px = 72;
  d.insert(d.begin() + 1, extra);
  DetectedHole small;  // a small blob on the grid is not a plate hole (diameter)
  small.centre_px = ToImage({0, -10}, 48.0, -123.0, {800, 600});
  small.radius_px = 20;
  d.push_back(small);
  PlateIdentificationOptions io;
  io.expected_rotation_deg = -120;
  io.rotation_tolerance_deg = 20;
  auto id = IdentifyPlateHoles(d, plate, io);
  REQUIRE(id.ok());
  CHECK(id->holes.size() == 4);
  REQUIRE(id->missing_ids.size() == 1);
  CHECK(id->missing_ids[0] == "P3");
  CHECK(id->extra_detections.size() == 2);
  CHECK(id->detection_index.at("P1") == 0);
  CHECK(id->detection_index.at("P2") == 2);
  CHECK(id->rotation_deg == Approx(-123.0).margin(1e-6));
  CHECK_FALSE(id->warnings.empty());
  // Wrap-around of the rotation hint: -178 deg with a hint of 175 deg.
  auto w = IdentifyPlateHoles(Place(plate, 30, -178, {500, 500}), plate, [] {
    PlateIdentificationOptions o;
    o.expected_rotation_deg = 175;
    return o;
  }());
  REQUIRE(w.ok());
  CHECK(w->rotation_deg == Approx(-178).margin(1e-6));
  CHECK(w->holes.size() == 5);
}

TEST_CASE("distinct hole diameters identify a symmetric layout at any rotation without a hint",
          "[plate]") {
  PlateDefinition plate = PaperFiveHolePlate();
  plate.holes[4].diameter_mm = 4.5;  // P5 larger than the others (3 mm)
  for (double rot : {0.0, 63.0, 151.0, -97.0}) {
    std::vector<DetectedHole> d = Place(plate, 40, rot, {800, 600});
    std::swap(d[0], d[3]);  // detection order is arbitrary
    auto id = IdentifyPlateHoles(d, plate);
    REQUIRE(id.ok());
    CHECK(id->rotation_deg == Approx(rot).margin(1e-6));
    CHECK((id->holes.at("P5") - ToImage({10, 0}, 40, rot, {800, 600})).norm() < 1e-6);
    CHECK(id->equivalent_assignments == 1);
  }
}

TEST_CASE("plate identification errors", "[plate]") {
  const PlateDefinition plate = PaperFiveHolePlate();
  const std::vector<DetectedHole> d = Place(plate, 40, 0, {800, 600});
  auto few = IdentifyPlateHoles({d[0], d[1]}, plate);
  REQUIRE_FALSE(few.ok());
  CHECK(few.error().code == ErrorCode::kNotFound);
  PlateIdentificationOptions bad;
  bad.expected_rotation_deg = std::nan("");
  CHECK(IdentifyPlateHoles(d, plate, bad).error().code == ErrorCode::kInvalidArgument);
  bad = {};
  bad.min_matched = 1;
  CHECK_FALSE(IdentifyPlateHoles(d, plate, bad).ok());
  PlateDefinition one = plate;
  one.holes.resize(1);
  CHECK_FALSE(IdentifyPlateHoles(d, one).ok());
  // Holes of the wrong size for the plate: not found, and the message says why.
  std::vector<DetectedHole> big = d;
  for (auto& h : big) h.radius_px *= 2;
  PlateIdentificationOptions hint;
  hint.expected_rotation_deg = 0;
  auto wrong = IdentifyPlateHoles(big, plate, hint);
  REQUIRE_FALSE(wrong.ok());
  CHECK(wrong.error().message.find("diameter") != std::string::npos);
  // A scale hint that does not fit.
  hint.expected_px_per_mm = 80;
  CHECK_FALSE(IdentifyPlateHoles(d, plate, hint).ok());
  std::vector<DetectedHole> nan = d;
  nan[0].centre_px.x() = std::nan("");
  CHECK(IdentifyPlateHoles(nan, plate, hint).error().code == ErrorCode::kInvalidArgument);
}

}  // namespace drillcal
