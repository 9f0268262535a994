// JSON codec: every type round-trips bit-exactly through text, and bad JSON names the bad field.
#include "core/codec/json_codec.h"

#include "core/session/measurement_kinds.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

namespace drillcal::session {
namespace {

// Doubles that expose any loss of precision: thirds, tiny, huge, subnormal, negative zero.
struct Doubles {
  std::mt19937_64 rng{12345};
  int i = 0;
  double operator()() {
    static const double kSpecial[] = {
        1.0 / 3.0,           0.1 + 0.2, -2.0 / 7.0, 1e-300, 4.9e-324, -0.0, 1.7976931348623157e308,
        123456789.123456789, -1e-17};
    ++i;
    if (i % 4 == 0) return kSpecial[(i / 4) % 9];
    std::uniform_real_distribution<double> u(-1, 1);
    return u(rng) * std::pow(10.0, static_cast<int>(rng() % 9) - 4);
  }
  Eigen::Vector2d v2() { return {(*this)(), (*this)()}; }
  Eigen::Vector3d v3() { return {(*this)(), (*this)(), (*this)()}; }
};

template <typename T>
void RoundTrip(const T& value) {
  const nlohmann::json j = codec::ToJson(value);
  const std::string text = j.dump();
  auto back = codec::FromJson<T>(nlohmann::json::parse(text));
  INFO(text);
  REQUIRE(back.ok());
  CHECK(codec::ToJson(*back).dump() == text);
}

bool SameBits(double a, double b) {
  return std::signbit(a) == std::signbit(b) && (a == b || (std::isnan(a) && std::isnan(b)));
}

TEST_CASE("doubles survive JSON text bit-exactly", "[session][json]") {
  Doubles d;
  for (int k = 0; k < 2000; ++k) {
    const double x = d();
    const nlohmann::json j = x;
    const double y = nlohmann::json::parse(j.dump()).get<double>();
    REQUIRE(SameBits(x, y));
  }
}

TEST_CASE("every core type round-trips through JSON", "[session][json]") {
  Doubles d;
  for (int rep = 0; rep < 20; ++rep) {
    RoundTrip(XyzAbc{d(), d(), d(), d(), d(), d()});
    Hole h;
    h.id = "P" + std::to_string(rep);
    h.p_mm = d.v3();
    if (rep % 2) h.normal = d.v3().normalized();
    h.weight = std::abs(d()) + 0.5;
    h.role = rep % 3 ? HoleRole::kFit : HoleRole::kCheck;
    RoundTrip(h);
    BaseDetectionOptions o;
    o.method = static_cast<BaseMethod>(rep % 3);
    o.ceres_refine = rep % 2;
    o.loss = static_cast<RobustLoss>(rep % 3);
    o.loss_scale_mm = d();
    o.hole_sigma_mm = d();
    o.normal_sigma_deg = d();
    o.targets_nominal = {d.v3(), d.v3()};
    o.collinearity_warn = d();
    o.lever_arm_warn = d();
    RoundTrip(o);
    BaseDetectionSummary s;
    s.method = o.method;
    s.actual_from_nominal = RigidFromXyzAbc(XyzAbc{d(), d(), d(), d(), d(), d()});
    s.fit_ids = {"P1", "P2", "P3"};
    s.residuals = {HoleResidual{"P1", HoleRole::kFit, d.v3(), d()},
                   HoleResidual{"P2", HoleRole::kFit, d.v3(), d()}};
    s.check_residuals = {HoleResidual{"P4", HoleRole::kCheck, d.v3(), d()}};
    s.rms_mm = d();
    s.max_mm = d();
    s.check_rms_mm = d();
    s.check_max_mm = d();
    s.distances = {DistanceCheck{"P1", "P2", d(), d(), d()}};
    s.warnings = {"lever arm 23 (above 20)", "ünïcode ✓"};
    if (rep % 2) {
      Eigen::Matrix<double, 6, 6> c;
      for (int i = 0; i < 36; ++i) c(i / 6, i % 6) = d();
      s.covariance = c;
    }
    s.target_errors = {TargetError{d.v3(), d.v3(), d()}};
    s.ceres_iterations = rep;
    RoundTrip(s);
    Acceptance a;
    a.verdict = static_cast<Verdict>(rep % 3);
    a.reasons = {"one", "two"};
    RoundTrip(a);
    BaseAcceptanceLimits lim;
    lim.rms_green_mm = d();
    lim.plausible_rotation_deg = d();
    RoundTrip(lim);
    HeadCalibration cal;
    cal.approach_axis = rep % 2 ? ToolApproachAxis::kX : ToolApproachAxis::kZ;
    cal.px_per_mm = d();
    cal.image_centre_px = d.v2();
    cal.spindle_in_visual_mm = d.v2();
    cal.camera_mount_deg = d();
    cal.camera_rotation_deg = d();
    cal.laser_beam_angle_deg = d();
    cal.laser_reading_sign = rep % 2 ? 1.0 : -1.0;
    cal.laser_zero_mm = d();
    cal.safety_height_mm = d();
    cal.camera_standoff_mm = d();
    RoundTrip(cal);
    HoleObservation obs{d.v2(), d(), XyzAbc{d(), d(), d(), d(), d(), d()}};
    RoundTrip(obs);
    PlateDefinition plate;
    plate.name = "paper plate";
    plate.holes = {PlateHole{"P1", d.v2(), d()}, PlateHole{"P2", d.v2(), 0}};
    plate.hole_diameter_mm = d();
    plate.spindle_hole_mm = d.v2();
    plate.spacing_tolerance_mm = d();
    RoundTrip(plate);
    RoundTrip(PlateScaleOptions{plate, rep % 2 == 0});
    RoundTrip(PlateScaleSummary{d(), d(), {PairResidual{"P1", "P2", d(), d(), d()}}, d(), "msg"});
    RoundTrip(PositionCalibrationOptions{plate, d.v2(), d()});
    PositionCalibrationSummary pos;
    pos.spindle_in_visual_mm = d.v2();
    pos.equation1_mm = d.v2();
    pos.sigma_spindle_mm = d();
    pos.plate_rotation_deg = d();
    pos.hole_residuals_mm = {{"P1", d.v2()}, {"P5", d.v2()}};
    pos.rms_mm = d();
    pos.message = "ok";
    RoundTrip(pos);
    RoundTrip(DirectionMove{d.v2(),
                            Eigen::Vector3d(1.0 / 3.0, -1e-17, 0.01),
                            {{"P1", d.v2()}},
                            {{"P1", d.v2()}, {"P2", d.v2()}}});
    RoundTrip(DirectionCalibrationOptions{d(), d()});
    DirectionCalibrationSummary dir;
    dir.camera_rotation_deg = d();
    dir.sigma_rotation_deg = d();
    dir.scale_ratio = d();
    dir.residuals = {DirectionResidual{rep, "P3", d.v2(), d.v2(), d()}};
    dir.rms_mm = d();
    dir.max_length_error_mm = d();
    RoundTrip(dir);
    RoundTrip(LaserCalibrationOptions{d()});
    LaserCalibrationSummary las;
    las.slope = d();
    las.intercept_mm = d();
    las.beam_angle_deg = d();
    las.sigma_beam_angle_deg = d();
    las.reading_sign = -1;
    las.residuals_mm = {d(), d(), d()};
    las.rms_mm = d();
    RoundTrip(las);
    RoundTrip(LaserZeroSummary{d(), d(), d(), rep, d()});
    // Measurement payloads.
    RoundTrip(PlateCapture{XyzAbc{d(), d(), d(), d(), d(), d()}, {{"P1", d.v2()}}, plate});
    RoundTrip(DirectionCapture{
        rep, rep % 2 == 1, XyzAbc{d(), d(), d(), d(), d(), d()}, {{"P2", d.v2()}}});
    RoundTrip(LaserGaugeReading{d(), d()});
    RoundTrip(LaserZeroReading{d(), d()});
    RoundTrip(HeadCalibrationSnapshot{cal, "file.json"});
    RoundTrip(NominalHoles{{h, h}, "CAD rev C"});
    HoleCapture cap;
    cap.hole_id = "P2";
    cap.observation = obs;
    if (rep % 2) cap.normal = d.v3().normalized();
    RoundTrip(cap);
  }
}

TEST_CASE("rigid frames keep R and t exactly, XYZABC is informative", "[session][json]") {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> mm(-5000, 5000), deg(-180, 180), b(-90, 90);
  for (int k = 0; k < 200; ++k) {
    const Rigid3 t = RigidFromXyzAbc(XyzAbc{mm(rng), mm(rng), mm(rng), deg(rng), b(rng), deg(rng)});
    auto back = codec::RigidFromJson(nlohmann::json::parse(codec::JsonFromRigid(t).dump()));
    REQUIRE(back.ok());
    CHECK(back->matrix() == t.matrix());  // bit-exact
  }
  // Hand-written frames with only XYZABC are accepted.
  auto hand = codec::RigidFromJson(
      nlohmann::json::parse(R"({"xyzabc": {"x": 1, "y": 2, "z": 3, "a": 30, "b": 20, "c": 10}})"));
  REQUIRE(hand.ok());
  CHECK(hand->linear()(0, 0) == Approx(0.813798).margin(1e-6));
  // A matrix that is not a rotation is refused.
  nlohmann::json bad = codec::JsonFromRigid(Rigid3::Identity());
  bad["R"][0][0] = 1.001;
  auto refused = codec::RigidFromJson(bad);
  REQUIRE_FALSE(refused.ok());
  CHECK(refused.error().message.find("not a rotation matrix") != std::string::npos);
}

TEST_CASE("bad JSON is refused with the path of the bad field", "[session][json]") {
  BaseDetectionSummary s;
  s.residuals = {HoleResidual{"P1", HoleRole::kFit, Eigen::Vector3d(1, 2, 3), 3.7}};
  nlohmann::json j = codec::ToJson(s);

  SECTION("a NaN that was written as null") {
    j["residuals"][0]["d_mm"][1] =
        std::numeric_limits<double>::quiet_NaN();  // nlohmann writes null
    auto r = codec::FromJson<BaseDetectionSummary>(nlohmann::json::parse(j.dump()), "result 4");
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == ErrorCode::kParse);
    CHECK(r.error().message ==
          "result 4: 'residuals' > [0]: 'd_mm' > [1]: expected a number, got null (NaN or "
          "infinity when written?)");
  }
  SECTION("an integer beyond int, also one that a signed read would wrap") {
    // 18446744073709551615 read as -1 (found while writing tests/fuzz/session_payload, corpus
    // regress_unsigned_integer_wraps.json).
    for (const char* index : {"18446744073709551615", "9223372036854775808", "2147483648"}) {
      INFO(index);
      auto r = codec::FromJson<session::DirectionCapture>(nlohmann::json::parse(
          std::string(R"({"move_index": )") + index +
          R"(, "phase": "before", "base_from_tool": {"x": 0, "y": 0, "z": 0, "a": 0, "b": 0, "c": 0},
              "holes": {}})"));
      REQUIRE_FALSE(r.ok());
      CHECK(r.error().message.find("integer out of range") != std::string::npos);
    }
  }
  SECTION("a missing field") {
    j.erase("rms_mm");
    auto r = codec::FromJson<BaseDetectionSummary>(j);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("'rms_mm' is missing") != std::string::npos);
  }
  SECTION("a wrong type") {
    j["fit_ids"] = "P1,P2";
    auto r = codec::FromJson<BaseDetectionSummary>(j);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("'fit_ids': expected a list") != std::string::npos);
  }
  SECTION("an unknown enum name") {
    j["method"] = "magic";
    auto r = codec::FromJson<BaseDetectionSummary>(j);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("unknown base detection method 'magic'") != std::string::npos);
  }
  SECTION("a vector of the wrong length") {
    auto r = codec::FromJson<Hole>(nlohmann::json::parse(R"({"id": "P1", "p_mm": [1, 2]})"));
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("'p_mm': expected a list of 3 numbers") != std::string::npos);
  }
  SECTION("options are lenient: missing fields keep their defaults") {
    auto r =
        codec::FromJson<BaseDetectionOptions>(nlohmann::json::parse(R"({"method": "direct"})"));
    REQUIRE(r.ok());
    CHECK(r->method == BaseMethod::kDirect);
    CHECK(r->loss_scale_mm == BaseDetectionOptions{}.loss_scale_mm);
  }
  SECTION("not an object at all") {
    CHECK_FALSE(codec::FromJson<HeadCalibration>(nlohmann::json::array()).ok());
    CHECK_FALSE(codec::FromJson<XyzAbc>(nlohmann::json(3.0)).ok());
  }
}

}  // namespace
}  // namespace drillcal::session
