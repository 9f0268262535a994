// The one JSON layer (core/codec): every core type survives ToJson -> FromJson with random values,
// compared member by member with the members listed HERE (not from the codec's tables), so a member
// the table forgets fails; and strict reading names the path of what is wrong.
#include "core/codec/json_codec.h"
#include "core/codec/json_tables.h"
#include "core/session/measurement_kinds.h"

#include <catch2/catch.hpp>

#include <random>
#include <string>

using namespace drillcal;

namespace {

struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed) {}
  double D() { return std::uniform_real_distribution<double>(-1e3, 1e3)(g); }
  int I() { return std::uniform_int_distribution<int>(-100000, 100000)(g); }
  bool B() { return (g() & 1) != 0; }
  std::string S() { return "id" + std::to_string(g() % 100000); }
  Eigen::Vector2d V2() { return {D(), D()}; }
  Eigen::Vector3d V3() { return {D(), D(), D()}; }
  template <class E, std::size_t N>
  E Pick(const std::array<E, N>& values) {
    return values[g() % N];
  }
  std::vector<std::string> Strings() {
    std::vector<std::string> v(g() % 4);
    for (auto& s : v) s = S();
    return v;
  }
  PixelHoles Points() {
    PixelHoles m;
    for (std::size_t i = 0, n = g() % 4; i < n; ++i) m[S()] = V2();
    return m;
  }
  XyzAbc Pose() { return {D(), D(), D(), D() / 10, D() / 10, D() / 10}; }
};

// Member-by-member comparison (exact: doubles are written with round-trip precision).
#define SAME(member) CHECK(a.member == b.member)
#define SAME_V(member) CHECK((a.member - b.member).cwiseAbs().maxCoeff() == 0.0)

void Same(const XyzAbc& a, const XyzAbc& b) {
  SAME(x);
  SAME(y);
  SAME(z);
  SAME(a);
  SAME(b);
  SAME(c);
}
void Same(const Hole& a, const Hole& b) {
  SAME(id);
  SAME_V(p_mm);
  SAME(weight);
  SAME(role);
  REQUIRE(a.normal.has_value() == b.normal.has_value());
  if (a.normal) CHECK(*a.normal == *b.normal);
}
void Same(const BaseDetectionOptions& a, const BaseDetectionOptions& b) {
  SAME(method);
  SAME(ceres_refine);
  SAME(loss);
  SAME(loss_scale_mm);
  SAME(hole_sigma_mm);
  SAME(normal_sigma_deg);
  SAME(targets_nominal);
  SAME(collinearity_warn);
  SAME(lever_arm_warn);
  REQUIRE(a.hole_covariance.has_value() == b.hole_covariance.has_value());
  if (a.hole_covariance) {
    CHECK(a.hole_covariance->ids == b.hole_covariance->ids);
    REQUIRE(a.hole_covariance->parts.size() == b.hole_covariance->parts.size());
    for (std::size_t i = 0; i < a.hole_covariance->parts.size(); ++i) {
      const auto& pa = a.hole_covariance->parts[i];
      const auto& pb = b.hole_covariance->parts[i];
      CHECK(pa.input == pb.input);
      CHECK(pa.source == pb.source);
      CHECK(pa.common == pb.common);
      CHECK(pa.mm2 == pb.mm2);
    }
  }
}
void Same(const HoleResidual& a, const HoleResidual& b) {
  SAME(id);
  SAME(role);
  SAME_V(d_mm);
  SAME(norm_mm);
  SAME(normalised);
  SAME(p_value);
}
void Same(const DistanceCheck& a, const DistanceCheck& b) {
  SAME(id_a);
  SAME(id_b);
  SAME(nominal_mm);
  SAME(measured_mm);
  SAME(diff_mm);
}
void Same(const TargetError& a, const TargetError& b) {
  SAME_V(p_nominal_mm);
  SAME_V(sigma_xyz_mm);
  SAME(sigma_norm_mm);
  SAME(radius95_mm);
}
void Same(const BudgetLine& a, const BudgetLine& b) {
  SAME(input);
  SAME(source);
  SAME(common);
  SAME(sigma_norm_mm);
  SAME(share);
}
void Same(const PlateHole& a, const PlateHole& b);
void Same(const PairResidual& a, const PairResidual& b);
void Same(const DirectionResidual& a, const DirectionResidual& b);
void Same(const Hole& a, const Hole& b);
template <class T>
void SameList(const std::vector<T>& a, const std::vector<T>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) Same(a[i], b[i]);
}
void Same(const BaseDetectionSummary& a, const BaseDetectionSummary& b) {
  SAME(method);
  SAME(fit_ids);
  SAME(rms_mm);
  SAME(max_mm);
  SAME(check_rms_mm);
  SAME(check_max_mm);
  SAME(warnings);
  SAME(ceres_iterations);
  CHECK((a.actual_from_nominal.matrix() - b.actual_from_nominal.matrix()).cwiseAbs().maxCoeff() <
        1e-12);
  SameList(a.residuals, b.residuals);
  SameList(a.check_residuals, b.check_residuals);
  SameList(a.distances, b.distances);
  SameList(a.target_errors, b.target_errors);
  REQUIRE(a.covariance.has_value() == b.covariance.has_value());
  if (a.covariance) CHECK(*a.covariance == *b.covariance);
  SameList(a.budget, b.budget);
  SAME(budget_target);
  REQUIRE(a.residual_test.has_value() == b.residual_test.has_value());
  if (a.residual_test) {
    CHECK(a.residual_test->chi_square == b.residual_test->chi_square);
    CHECK(a.residual_test->dof == b.residual_test->dof);
    CHECK(a.residual_test->variance_factor == b.residual_test->variance_factor);
    CHECK(a.residual_test->p_value == b.residual_test->p_value);
  }
  REQUIRE(a.part_shift.has_value() == b.part_shift.has_value());
  if (a.part_shift) {
    CHECK(a.part_shift->mm == b.part_shift->mm);
    CHECK(a.part_shift->at == b.part_shift->at);
  }
}
void Same(const Acceptance& a, const Acceptance& b) {
  SAME(verdict);
  SAME(reasons);
}
void Same(const BaseAcceptanceLimits& a, const BaseAcceptanceLimits& b) {
  SAME(rms_green_mm);
  SAME(rms_red_mm);
  SAME(max_green_mm);
  SAME(max_red_mm);
  SAME(distance_green_mm);
  SAME(distance_red_mm);
  SAME(target_sigma_green_mm);
  SAME(target_sigma_red_mm);
  SAME(plausible_translation_mm);
  SAME(plausible_rotation_deg);
}
void Same(const HeadCalibration& a, const HeadCalibration& b) {
  SAME(approach_axis);
  SAME(px_per_mm);
  SAME_V(image_centre_px);
  SAME_V(spindle_in_visual_mm);
  SAME(camera_mount_deg);
  SAME(camera_rotation_deg);
  SAME(laser_beam_angle_deg);
  SAME(laser_reading_sign);
  SAME(laser_zero_mm);
  SAME(safety_height_mm);
  SAME(camera_standoff_mm);
  SAME(uncertainty.px_per_mm);
  SAME(uncertainty.spindle_mm);
  SAME(uncertainty.camera_rotation_deg);
  SAME(uncertainty.laser_beam_angle_deg);
  SAME(uncertainty.laser_zero_mm);
  SAME(uncertainty.laser_reading_mm);
}
void Same(const HoleObservation& a, const HoleObservation& b) {
  SAME_V(pixel);
  SAME(laser_mm);
  Same(a.base_from_tool, b.base_from_tool);
}
void Same(const PlateHole& a, const PlateHole& b) {
  SAME(id);
  SAME_V(p_mm);
  SAME(diameter_mm);
}
void Same(const PlateDefinition& a, const PlateDefinition& b) {
  SAME(name);
  SAME(hole_diameter_mm);
  SAME_V(spindle_hole_mm);
  SAME(spacing_tolerance_mm);
  SameList(a.holes, b.holes);
}
void Same(const PlateScaleOptions& a, const PlateScaleOptions& b) {
  SAME(all_pairs);
  Same(a.plate, b.plate);
}
void Same(const PairResidual& a, const PairResidual& b) {
  SAME(id_a);
  SAME(id_b);
  SAME(nominal_mm);
  SAME(measured_px);
  SAME(residual_px);
}
void Same(const PlateScaleSummary& a, const PlateScaleSummary& b) {
  SAME(px_per_mm);
  SAME(sigma_px_per_mm);
  SAME(rms_px);
  SAME(message);
  SameList(a.pairs, b.pairs);
}
void Same(const PositionCalibrationOptions& a, const PositionCalibrationOptions& b) {
  SAME_V(image_centre_px);
  SAME(px_per_mm);
  Same(a.plate, b.plate);
}
void Same(const PositionCalibrationSummary& a, const PositionCalibrationSummary& b) {
  SAME_V(spindle_in_visual_mm);
  SAME_V(equation1_mm);
  SAME(sigma_spindle_mm);
  SAME(plate_rotation_deg);
  SAME(hole_residuals_mm);
  SAME(rms_mm);
  SAME(message);
}
void Same(const DirectionMove& a, const DirectionMove& b) {
  SAME_V(move_in_tool_mm);
  SAME_V(turn_in_head_deg);
  SAME(before);
  SAME(after);
}
void Same(const DirectionCalibrationOptions& a, const DirectionCalibrationOptions& b) {
  SAME(px_per_mm);
  SAME(camera_mount_deg);
  SAME_V(image_centre_px);
  SAME_V(spindle_in_visual_mm);
  SAME(surface_depth_mm);
  SAME(robot_sigma_mm);
  SAME(robot_orientation_sigma_deg);
}
void Same(const DirectionResidual& a, const DirectionResidual& b) {
  SAME(move_index);
  SAME(id);
  SAME_V(measured_mm);
  SAME_V(residual_mm);
  SAME(length_error_mm);
}
void Same(const DirectionCalibrationSummary& a, const DirectionCalibrationSummary& b) {
  SAME(camera_rotation_deg);
  SAME(sigma_rotation_deg);
  SAME(scale_ratio);
  SAME(rms_mm);
  SAME(max_length_error_mm);
  SAME(sigma_within_mm);
  SAME(sigma_move_mm);
  SAME(sigma_rotation_robot_deg);
  SAME(message);
  SameList(a.residuals, b.residuals);
}
void Same(const LaserCalibrationOptions& a, const LaserCalibrationOptions& b) {
  SAME(min_abs_slope);
}
void Same(const LaserCalibrationSummary& a, const LaserCalibrationSummary& b) {
  SAME(slope);
  SAME(intercept_mm);
  SAME(beam_angle_deg);
  SAME(sigma_beam_angle_deg);
  SAME(reading_sign);
  SAME(residuals_mm);
  SAME(rms_mm);
  SAME(message);
}
void Same(const LaserZeroSummary& a, const LaserZeroSummary& b) {
  SAME(s_z0_mm);
  SAME(sigma_mm);
  SAME(sigma_mean_mm);
  SAME(count);
  SAME(safety_height_mm);
}
void Same(const session::PlateCapture& a, const session::PlateCapture& b) {
  SAME(holes);
  Same(a.base_from_tool, b.base_from_tool);
  Same(a.plate, b.plate);
}
void Same(const session::DirectionCapture& a, const session::DirectionCapture& b) {
  SAME(move_index);
  SAME(after);
  SAME(holes);
  Same(a.base_from_tool, b.base_from_tool);
}
void Same(const session::LaserGaugeReading& a, const session::LaserGaugeReading& b) {
  SAME(gauge_height_mm);
  SAME(reading_mm);
}
void Same(const session::LaserZeroReading& a, const session::LaserZeroReading& b) {
  SAME(reading_mm);
  SAME(safety_height_mm);
}
void Same(const session::HeadCalibrationSnapshot& a, const session::HeadCalibrationSnapshot& b) {
  SAME(source);
  Same(a.calibration, b.calibration);
}
void Same(const session::NominalHoles& a, const session::NominalHoles& b) {
  SAME(source);
  SameList(a.holes, b.holes);
}
void Same(const session::HoleCapture& a, const session::HoleCapture& b) {
  SAME(hole_id);
  Same(a.observation, b.observation);
  REQUIRE(a.normal.has_value() == b.normal.has_value());
  if (a.normal) CHECK(*a.normal == *b.normal);
  SAME(pixel_sigma_px);
  SAME(laser_sigma_mm);
}

// Random values for every member (listed here, independently of the tables).
Hole RandomHole(Rng& r) {
  Hole h{r.S(), r.V3(), std::nullopt, r.D(), r.Pick(std::array{HoleRole::kFit, HoleRole::kCheck})};
  if (r.B()) h.normal = r.V3().normalized();
  return h;
}
HoleResidual RandomResidual(Rng& r) {
  return {r.S(), r.Pick(std::array{HoleRole::kFit, HoleRole::kCheck}), r.V3(), r.D(), r.D(), r.D()};
}
PlateDefinition RandomPlate(Rng& r) {
  PlateDefinition p;
  p.name = r.S();
  for (std::size_t i = 0, n = r.g() % 4; i < n; ++i) p.holes.push_back({r.S(), r.V2(), r.D()});
  p.hole_diameter_mm = r.D();
  p.spindle_hole_mm = r.V2();
  p.spacing_tolerance_mm = r.D();
  return p;
}
HeadCalibration RandomHead(Rng& r) {
  HeadCalibration h;
  h.approach_axis = r.Pick(std::array{ToolApproachAxis::kZ, ToolApproachAxis::kX});
  h.px_per_mm = r.D();
  h.image_centre_px = r.V2();
  h.spindle_in_visual_mm = r.V2();
  h.camera_mount_deg = r.D();
  h.camera_rotation_deg = r.D();
  h.laser_beam_angle_deg = r.D();
  h.laser_reading_sign = r.D();
  h.laser_zero_mm = r.D();
  h.safety_height_mm = r.D();
  h.camera_standoff_mm = r.D();
  h.uncertainty = {r.D(), r.D(), r.D(), r.D(), r.D(), r.D()};
  return h;
}
HoleObservation RandomObservation(Rng& r) { return {r.V2(), r.D(), r.Pose()}; }

template <class T>
void RoundTrip(const T& value) {
  const nlohmann::json j = codec::ToJson(value);
  auto back = codec::FromJson<T>(j);
  if (!back) FAIL(back.error().message << "\n" << j.dump());
  Same(value, *back);
}

}  // namespace

TEST_CASE("Every core type and measurement kind survives a round trip, member by member") {
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    Rng r(seed);
    CAPTURE(seed);
    RoundTrip(r.Pose());
    RoundTrip(RandomHole(r));
    BaseDetectionOptions o;
    o.method =
        r.Pick(std::array{BaseMethod::kDirect, BaseMethod::kLeastSquares, BaseMethod::kTwoHole});
    o.ceres_refine = r.B();
    o.loss = r.Pick(std::array{RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy});
    o.loss_scale_mm = r.D();
    o.hole_sigma_mm = r.D();
    o.normal_sigma_deg = r.D();
    o.targets_nominal = {r.V3(), r.V3()};
    o.collinearity_warn = r.D();
    o.lever_arm_warn = r.D();
    if (r.B()) {
      HoleCovariance hc;
      hc.ids = {r.S(), r.S()};
      hc.parts = {{r.S(), r.S(), Eigen::MatrixXd::Random(6, 6), r.B()},
                  {r.S(), r.S(), Eigen::MatrixXd::Random(6, 6), r.B()}};
      o.hole_covariance = hc;
    }
    RoundTrip(o);
    BaseDetectionSummary s;
    s.method = o.method;
    s.actual_from_nominal = RigidFromXyzAbc({r.D(), r.D(), r.D(), 10, -20, 30});
    s.fit_ids = r.Strings();
    s.residuals = {RandomResidual(r), RandomResidual(r)};
    s.check_residuals = {RandomResidual(r)};
    s.rms_mm = r.D();
    s.max_mm = r.D();
    s.check_rms_mm = r.D();
    s.check_max_mm = r.D();
    s.distances = {{r.S(), r.S(), r.D(), r.D(), r.D()}};
    s.warnings = r.Strings();
    if (r.B()) s.covariance = Eigen::Matrix<double, 6, 6>::Random();
    s.target_errors = {{r.V3(), r.V3(), r.D(), r.D()}};
    s.budget = {{r.S(), r.S(), r.B(), r.D(), r.D()}};
    s.budget_target = r.I();
    if (r.B()) s.residual_test = ResidualTest{r.D(), r.I(), r.D(), r.D()};
    if (r.B()) s.part_shift = PointShift{r.D(), r.S()};
    s.ceres_iterations = r.I();
    RoundTrip(s);
    RoundTrip(Acceptance{r.Pick(std::array{Verdict::kGreen, Verdict::kAmber, Verdict::kRed}),
                         r.Strings()});
    RoundTrip(
        BaseAcceptanceLimits{r.D(), r.D(), r.D(), r.D(), r.D(), r.D(), r.D(), r.D(), r.D(), r.D()});
    RoundTrip(RandomHead(r));
    RoundTrip(RandomObservation(r));
    RoundTrip(RandomPlate(r));
    RoundTrip(PlateScaleOptions{RandomPlate(r), r.B()});
    RoundTrip(PlateScaleSummary{r.D(), r.D(), {{r.S(), r.S(), r.D(), r.D(), r.D()}}, r.D(), r.S()});
    PositionCalibrationOptions po;
    po.plate = RandomPlate(r);
    po.image_centre_px = r.V2();
    po.px_per_mm = r.D();
    RoundTrip(po);
    PositionCalibrationSummary ps;
    ps.spindle_in_visual_mm = r.V2();
    ps.equation1_mm = r.V2();
    ps.sigma_spindle_mm = r.D();
    ps.plate_rotation_deg = r.D();
    ps.hole_residuals_mm = r.Points();
    ps.rms_mm = r.D();
    ps.message = r.S();
    RoundTrip(ps);
    RoundTrip(DirectionMove{r.V2(), r.V3(), r.Points(), r.Points()});
    DirectionCalibrationOptions dopt;
    dopt.px_per_mm = r.D();
    dopt.camera_mount_deg = r.D();
    dopt.image_centre_px = r.V2();
    dopt.spindle_in_visual_mm = r.V2();
    dopt.surface_depth_mm = r.D();
    dopt.robot_sigma_mm = r.D();
    dopt.robot_orientation_sigma_deg = r.D();
    RoundTrip(dopt);
    DirectionCalibrationSummary ds;
    ds.camera_rotation_deg = r.D();
    ds.sigma_rotation_deg = r.D();
    ds.scale_ratio = r.D();
    ds.residuals = {{r.I(), r.S(), r.V2(), r.V2(), r.D()}};
    ds.rms_mm = r.D();
    ds.max_length_error_mm = r.D();
    ds.sigma_within_mm = r.D();
    ds.sigma_move_mm = r.D();
    ds.sigma_rotation_robot_deg = r.D();
    ds.message = r.S();
    RoundTrip(ds);
    LaserCalibrationOptions lo;
    lo.min_abs_slope = r.D();
    RoundTrip(lo);
    LaserCalibrationSummary ls;
    ls.slope = r.D();
    ls.intercept_mm = r.D();
    ls.beam_angle_deg = r.D();
    ls.sigma_beam_angle_deg = r.D();
    ls.reading_sign = r.D();
    ls.residuals_mm = {r.D(), r.D()};
    ls.rms_mm = r.D();
    ls.message = r.S();
    RoundTrip(ls);
    RoundTrip(LaserZeroSummary{r.D(), r.D(), r.D(), r.I(), r.D()});
    RoundTrip(session::PlateCapture{r.Pose(), r.Points(), RandomPlate(r)});
    RoundTrip(session::DirectionCapture{r.I(), r.B(), r.Pose(), r.Points()});
    RoundTrip(session::LaserGaugeReading{r.D(), r.D()});
    RoundTrip(session::LaserZeroReading{r.D(), r.D()});
    RoundTrip(session::HeadCalibrationSnapshot{RandomHead(r), r.S()});
    RoundTrip(session::NominalHoles{{RandomHole(r), RandomHole(r)}, r.S()});
    session::HoleCapture hc{r.S(), RandomObservation(r), std::nullopt, r.D(), r.D()};
    if (r.B()) hc.normal = r.V3();
    RoundTrip(hc);
  }
}

TEST_CASE("Strict reading names the path of an unknown key, a wrong type or a missing field") {
  nlohmann::json j = codec::ToJson(BaseAcceptanceLimits{});
  SECTION("an unknown key is refused in strict mode and ignored in lenient mode") {
    j["rms_gren_mm"] = 0.02;  // a typo
    auto strict = codec::FromJson<BaseAcceptanceLimits>(j, "limits", codec::UnknownKeys::kReject);
    REQUIRE_FALSE(strict.ok());
    CHECK_THAT(strict.error().message, Catch::Contains("limits: unknown key 'rms_gren_mm'"));
    CHECK_THAT(strict.error().message, Catch::Contains("rms_green_mm"));  // what is known
    CHECK(codec::FromJson<BaseAcceptanceLimits>(j, "limits").ok());
  }
  SECTION("an unknown key deep inside is named with its path") {
    Rng rng(3);
    nlohmann::json holes =
        codec::ToJson(session::NominalHoles{{RandomHole(rng), RandomHole(rng)}, "cad"});
    holes["holes"][1]["normall"] = {0, 0, 1};
    auto r = codec::FromJson<session::NominalHoles>(holes, "nominal", codec::UnknownKeys::kReject);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error().message, Catch::Contains("'holes' > [1]: unknown key 'normall'"));
  }
  SECTION("a wrong type and a missing required field") {
    j["max_red_mm"] = "0.25";
    auto r = codec::FromJson<BaseAcceptanceLimits>(j, "limits");
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error().message, Catch::Contains("'max_red_mm': expected a number, got string"));
    nlohmann::json z = codec::ToJson(LaserZeroSummary{});
    z.erase("count");
    auto m = codec::FromJson<LaserZeroSummary>(z, "zero");
    REQUIRE_FALSE(m.ok());
    CHECK_THAT(m.error().message, Catch::Contains("'count' is missing"));
  }
  SECTION("an unknown enum name lists the known ones") {
    nlohmann::json o = codec::ToJson(BaseDetectionOptions{});
    o["loss"] = "l2";
    auto r = codec::FromJson<BaseDetectionOptions>(o, "options");
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error().message,
               Catch::Contains("'loss': unknown robust loss 'l2' (none, huber, cauchy)"));
  }
}
