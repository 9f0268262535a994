#pragma once

// The JSON form of the core types: one field table per struct, one name table per enum (see
// json_fields.h for what a table means, json_codec.h for the conventions). Keys are the member
// names; Required fields are measured or computed data, Optional ones keep their default when a
// file omits them (options, limits, fields added later). Every translation unit that reads or
// writes these types includes this header, so each type has one JSON form everywhere.

#include "core/basedetect/acceptance.h"
#include "core/basedetect/base_detection.h"
#include "core/basedetect/hole.h"
#include "core/calibration/calibration.h"
#include "core/calibration/plate.h"
#include "core/codec/json_fields.h"
#include "core/geometry/pose.h"
#include "core/model/measurement_model.h"

#include <array>
#include <tuple>
#include <utility>

namespace drillcal::codec {

// ---- enums (names from the types' own Name functions: one spelling) ----
template <>
struct NamesOf<HoleRole> {
  static constexpr const char* what = "hole role";
  static inline const std::array<std::pair<HoleRole, const char*>, 2> names = {
      {{HoleRole::kFit, HoleRoleName(HoleRole::kFit)},
       {HoleRole::kCheck, HoleRoleName(HoleRole::kCheck)}}};
};
template <>
struct NamesOf<BaseMethod> {
  static constexpr const char* what = "base detection method";
  static inline const std::array<std::pair<BaseMethod, const char*>, 3> names = {
      {{BaseMethod::kDirect, BaseMethodName(BaseMethod::kDirect)},
       {BaseMethod::kLeastSquares, BaseMethodName(BaseMethod::kLeastSquares)},
       {BaseMethod::kTwoHole, BaseMethodName(BaseMethod::kTwoHole)}}};
};
template <>
struct NamesOf<RobustLoss> {
  static constexpr const char* what = "robust loss";
  static constexpr std::array<std::pair<RobustLoss, const char*>, 3> names = {
      {{RobustLoss::kNone, "none"},
       {RobustLoss::kHuber, "huber"},
       {RobustLoss::kCauchy, "cauchy"}}};
};
template <>
struct NamesOf<Verdict> {
  static constexpr const char* what = "verdict";
  static inline const std::array<std::pair<Verdict, const char*>, 3> names = {
      {{Verdict::kGreen, VerdictName(Verdict::kGreen)},
       {Verdict::kAmber, VerdictName(Verdict::kAmber)},
       {Verdict::kRed, VerdictName(Verdict::kRed)}}};
};
template <>
struct NamesOf<ToolApproachAxis> {
  static constexpr const char* what = "tool approach axis";
  static inline const std::array<std::pair<ToolApproachAxis, const char*>, 2> names = {
      {{ToolApproachAxis::kZ, ToolApproachAxisName(ToolApproachAxis::kZ)},
       {ToolApproachAxis::kX, ToolApproachAxisName(ToolApproachAxis::kX)}}};
};

// ---- geometry and holes ----
template <>
struct FieldsOf<XyzAbc> {
  using T = XyzAbc;
  static constexpr auto fields =
      std::make_tuple(Required("x", &T::x), Required("y", &T::y), Required("z", &T::z),
                      Required("a", &T::a), Required("b", &T::b), Required("c", &T::c));
};
template <>
struct FieldsOf<Hole> {
  using T = Hole;
  static constexpr auto fields = std::make_tuple(
      Required("id", &T::id), Required("p_mm", &T::p_mm), Optional("normal", &T::normal),
      Optional("weight", &T::weight), Optional("role", &T::role));
};

// ---- base detection ----
template <>
struct FieldsOf<CovarianceContribution> {
  using T = CovarianceContribution;
  static constexpr auto fields =
      std::make_tuple(Required("input", &T::input), Optional("source", &T::source),
                      Required("mm2", &T::mm2), Optional("common", &T::common));
};
template <>
struct FieldsOf<CommonFieldContribution> {
  using T = CommonFieldContribution;
  static constexpr auto fields = std::make_tuple(
      Required("input", &T::input), Optional("source", &T::source), Required("holes", &T::holes),
      Required("origin", &T::origin), Required("sigma", &T::sigma));
};
template <>
struct FieldsOf<HoleCovariance> {
  using T = HoleCovariance;
  static constexpr auto fields = std::make_tuple(
      Required("ids", &T::ids), Required("parts", &T::parts), Optional("fields", &T::fields));
};
template <>
struct FieldsOf<BaseDetectionOptions> {
  using T = BaseDetectionOptions;
  static constexpr auto fields = std::make_tuple(
      Optional("method", &T::method), Optional("ceres_refine", &T::ceres_refine),
      Optional("loss", &T::loss), Optional("loss_scale_mm", &T::loss_scale_mm),
      Optional("hole_sigma_mm", &T::hole_sigma_mm),
      Optional("normal_sigma_deg", &T::normal_sigma_deg), Optional("normal_dof", &T::normal_dof),
      Optional("targets_nominal", &T::targets_nominal),
      Optional("target_form_sigma_mm", &T::target_form_sigma_mm),
      Optional("collinearity_warn", &T::collinearity_warn),
      Optional("lever_arm_warn", &T::lever_arm_warn),
      Optional("hole_covariance", &T::hole_covariance));
};
template <>
struct FieldsOf<HoleResidual> {
  using T = HoleResidual;
  static constexpr auto fields =
      std::make_tuple(Required("id", &T::id), Required("role", &T::role),
                      Required("d_mm", &T::d_mm), Required("norm_mm", &T::norm_mm),
                      Optional("normalised", &T::normalised), Optional("p_value", &T::p_value));
};
template <>
struct FieldsOf<DistanceCheck> {
  using T = DistanceCheck;
  static constexpr auto fields =
      std::make_tuple(Required("id_a", &T::id_a), Required("id_b", &T::id_b),
                      Required("nominal_mm", &T::nominal_mm),
                      Required("measured_mm", &T::measured_mm), Required("diff_mm", &T::diff_mm));
};
template <>
struct FieldsOf<TargetError> {
  using T = TargetError;
  static constexpr auto fields = std::make_tuple(
      Required("p_nominal_mm", &T::p_nominal_mm), Required("sigma_xyz_mm", &T::sigma_xyz_mm),
      Required("sigma_norm_mm", &T::sigma_norm_mm), Optional("radius95_mm", &T::radius95_mm));
};
template <>
struct FieldsOf<BudgetLine> {
  using T = BudgetLine;
  static constexpr auto fields = std::make_tuple(
      Required("input", &T::input), Optional("source", &T::source), Optional("common", &T::common),
      Required("sigma_norm_mm", &T::sigma_norm_mm), Required("share", &T::share));
};
template <>
struct FieldsOf<ResidualTest> {
  using T = ResidualTest;
  static constexpr auto fields = std::make_tuple(
      Required("chi_square", &T::chi_square), Required("dof", &T::dof),
      Required("variance_factor", &T::variance_factor), Required("p_value", &T::p_value));
};
// One schema for a base-detection result everywhere: session files, `solve --json`,
// `session show --json` and the JSON export (docs/SESSIONS.md, "Base-detection result").
template <>
struct FieldsOf<PointShift> {
  using T = PointShift;
  static constexpr auto fields = std::make_tuple(Required("mm", &T::mm), Required("at", &T::at));
};
template <>
struct FieldsOf<BaseDetectionSummary> {
  using T = BaseDetectionSummary;
  static constexpr auto fields = std::make_tuple(
      Required("method", &T::method), Required("actual_from_nominal", &T::actual_from_nominal),
      Required("fit_ids", &T::fit_ids), Required("residuals", &T::residuals),
      Required("check_residuals", &T::check_residuals), Required("rms_mm", &T::rms_mm),
      Required("max_mm", &T::max_mm), Required("check_rms_mm", &T::check_rms_mm),
      Required("check_max_mm", &T::check_max_mm), Required("distances", &T::distances),
      Required("warnings", &T::warnings), Optional("covariance", &T::covariance),
      Optional("target_errors", &T::target_errors),
      Optional("ceres_iterations", &T::ceres_iterations), Optional("budget", &T::budget),
      Optional("budget_target", &T::budget_target), Optional("residual_test", &T::residual_test),
      Optional("part_shift", &T::part_shift),
      Optional("excluded_residuals", &T::excluded_residuals));
};
template <>
struct FieldsOf<Acceptance> {
  using T = Acceptance;
  static constexpr auto fields =
      std::make_tuple(Required("verdict", &T::verdict), Required("reasons", &T::reasons));
};
template <>
struct FieldsOf<BaseAcceptanceLimits> {
  using T = BaseAcceptanceLimits;
  static constexpr auto fields = std::make_tuple(
      Optional("rms_green_mm", &T::rms_green_mm), Optional("rms_red_mm", &T::rms_red_mm),
      Optional("max_green_mm", &T::max_green_mm), Optional("max_red_mm", &T::max_red_mm),
      Optional("distance_green_mm", &T::distance_green_mm),
      Optional("distance_red_mm", &T::distance_red_mm),
      Optional("target_sigma_green_mm", &T::target_sigma_green_mm),
      Optional("target_sigma_red_mm", &T::target_sigma_red_mm),
      Optional("plausible_translation_mm", &T::plausible_translation_mm),
      Optional("plausible_rotation_deg", &T::plausible_rotation_deg));
};

// ---- measuring head ----
template <>
struct FieldsOf<HeadUncertainty> {
  using T = HeadUncertainty;
  static constexpr auto fields =
      std::make_tuple(Optional("px_per_mm", &T::px_per_mm), Optional("spindle_mm", &T::spindle_mm),
                      Optional("camera_rotation_deg", &T::camera_rotation_deg),
                      Optional("laser_beam_angle_deg", &T::laser_beam_angle_deg),
                      Optional("laser_zero_mm", &T::laser_zero_mm),
                      Optional("laser_reading_mm", &T::laser_reading_mm),
                      Optional("laser_zero_tilt_mm", &T::laser_zero_tilt_mm));
};
template <>
struct FieldsOf<HeadCalibration> {
  using T = HeadCalibration;
  // A stored calibration is data: every field is required, except the approach axis that files
  // from before it existed do not have (they all used +Z).
  static constexpr auto fields = std::make_tuple(
      Optional("approach_axis", &T::approach_axis), Required("px_per_mm", &T::px_per_mm),
      Required("image_centre_px", &T::image_centre_px),
      Required("spindle_in_visual_mm", &T::spindle_in_visual_mm),
      Required("camera_mount_deg", &T::camera_mount_deg),
      Required("camera_rotation_deg", &T::camera_rotation_deg),
      Required("laser_beam_angle_deg", &T::laser_beam_angle_deg),
      Required("laser_reading_sign", &T::laser_reading_sign),
      Required("laser_zero_mm", &T::laser_zero_mm),
      Required("safety_height_mm", &T::safety_height_mm),
      Required("camera_standoff_mm", &T::camera_standoff_mm),
      Optional("uncertainty", &T::uncertainty));
};
template <>
struct FieldsOf<HoleObservation> {
  using T = HoleObservation;
  static constexpr auto fields =
      std::make_tuple(Required("pixel", &T::pixel), Required("laser_mm", &T::laser_mm),
                      Required("base_from_tool", &T::base_from_tool));
};

// ---- calibration plate and calibration steps ----
template <>
struct FieldsOf<PlateHole> {
  using T = PlateHole;
  static constexpr auto fields = std::make_tuple(Required("id", &T::id), Required("p_mm", &T::p_mm),
                                                 Optional("diameter_mm", &T::diameter_mm));
};
template <>
struct FieldsOf<PlateDefinition> {
  using T = PlateDefinition;
  static constexpr auto fields =
      std::make_tuple(Required("name", &T::name), Required("holes", &T::holes),
                      Optional("hole_diameter_mm", &T::hole_diameter_mm),
                      Required("spindle_hole_mm", &T::spindle_hole_mm),
                      Optional("spacing_tolerance_mm", &T::spacing_tolerance_mm));
};
template <>
struct FieldsOf<PlateScaleOptions> {
  using T = PlateScaleOptions;
  static constexpr auto fields =
      std::make_tuple(Required("plate", &T::plate), Optional("all_pairs", &T::all_pairs));
};
template <>
struct FieldsOf<PairResidual> {
  using T = PairResidual;
  static constexpr auto fields = std::make_tuple(
      Required("id_a", &T::id_a), Required("id_b", &T::id_b),
      Required("nominal_mm", &T::nominal_mm), Required("measured_px", &T::measured_px),
      Required("residual_px", &T::residual_px));
};
template <>
struct FieldsOf<PlateScaleSummary> {
  using T = PlateScaleSummary;
  static constexpr auto fields = std::make_tuple(
      Required("px_per_mm", &T::px_per_mm), Required("sigma_px_per_mm", &T::sigma_px_per_mm),
      Required("pairs", &T::pairs), Required("rms_px", &T::rms_px),
      Optional("message", &T::message));
};
template <>
struct FieldsOf<PositionCalibrationOptions> {
  using T = PositionCalibrationOptions;
  static constexpr auto fields = std::make_tuple(Required("plate", &T::plate),
                                                 Optional("image_centre_px", &T::image_centre_px),
                                                 Optional("px_per_mm", &T::px_per_mm));
};
template <>
struct FieldsOf<PositionCalibrationSummary> {
  using T = PositionCalibrationSummary;
  static constexpr auto fields =
      std::make_tuple(Required("spindle_in_visual_mm", &T::spindle_in_visual_mm),
                      Required("equation1_mm", &T::equation1_mm),
                      Required("sigma_spindle_mm", &T::sigma_spindle_mm),
                      Required("plate_rotation_deg", &T::plate_rotation_deg),
                      Required("hole_residuals_mm", &T::hole_residuals_mm),
                      Required("rms_mm", &T::rms_mm), Optional("message", &T::message));
};
template <>
struct FieldsOf<DirectionMove> {
  using T = DirectionMove;
  static constexpr auto fields =
      std::make_tuple(Required("move_in_tool_mm", &T::move_in_tool_mm),
                      Optional("turn_in_head_deg", &T::turn_in_head_deg),
                      Required("before", &T::before), Required("after", &T::after));
};
template <>
struct FieldsOf<DirectionCalibrationOptions> {
  using T = DirectionCalibrationOptions;
  static constexpr auto fields = std::make_tuple(
      Optional("px_per_mm", &T::px_per_mm), Optional("camera_mount_deg", &T::camera_mount_deg),
      Optional("image_centre_px", &T::image_centre_px),
      Optional("spindle_in_visual_mm", &T::spindle_in_visual_mm),
      Optional("surface_depth_mm", &T::surface_depth_mm),
      Optional("robot_sigma_mm", &T::robot_sigma_mm),
      Optional("robot_orientation_sigma_deg", &T::robot_orientation_sigma_deg));
};
template <>
struct FieldsOf<DirectionResidual> {
  using T = DirectionResidual;
  static constexpr auto fields = std::make_tuple(
      Required("move_index", &T::move_index), Required("id", &T::id),
      Required("measured_mm", &T::measured_mm), Required("residual_mm", &T::residual_mm),
      Required("length_error_mm", &T::length_error_mm));
};
template <>
struct FieldsOf<DirectionCalibrationSummary> {
  using T = DirectionCalibrationSummary;
  static constexpr auto fields = std::make_tuple(
      Required("camera_rotation_deg", &T::camera_rotation_deg),
      Required("sigma_rotation_deg", &T::sigma_rotation_deg),
      Required("scale_ratio", &T::scale_ratio), Required("residuals", &T::residuals),
      Required("rms_mm", &T::rms_mm), Required("max_length_error_mm", &T::max_length_error_mm),
      Optional("sigma_within_mm", &T::sigma_within_mm),
      Optional("sigma_move_mm", &T::sigma_move_mm),
      Optional("sigma_rotation_robot_deg", &T::sigma_rotation_robot_deg),
      Optional("message", &T::message));
};
template <>
struct FieldsOf<LaserCalibrationOptions> {
  using T = LaserCalibrationOptions;
  static constexpr auto fields = std::make_tuple(Optional("min_abs_slope", &T::min_abs_slope));
};
template <>
struct FieldsOf<LaserCalibrationSummary> {
  using T = LaserCalibrationSummary;
  static constexpr auto fields = std::make_tuple(
      Required("slope", &T::slope), Required("intercept_mm", &T::intercept_mm),
      Required("beam_angle_deg", &T::beam_angle_deg),
      Required("sigma_beam_angle_deg", &T::sigma_beam_angle_deg),
      Required("reading_sign", &T::reading_sign), Required("residuals_mm", &T::residuals_mm),
      Required("rms_mm", &T::rms_mm), Optional("message", &T::message));
};
template <>
struct FieldsOf<LaserZeroSummary> {
  using T = LaserZeroSummary;
  static constexpr auto fields =
      std::make_tuple(Required("s_z0_mm", &T::s_z0_mm), Required("sigma_mm", &T::sigma_mm),
                      Required("sigma_mean_mm", &T::sigma_mean_mm), Required("count", &T::count),
                      Required("safety_height_mm", &T::safety_height_mm));
};

}  // namespace drillcal::codec
