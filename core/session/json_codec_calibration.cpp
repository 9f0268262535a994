// JSON codec: measuring head model, calibration plate and calibration steps (see json_codec.h).
#include "core/session/json_codec.h"
#include "core/session/json_codec_util.h"

namespace drillcal {

using nlohmann::json;
using session::codec::Get;
using session::codec::GetOr;
using session::codec::PointMap;
using session::codec::Vec;

void to_json(json& j, const HeadCalibration& v) {
  j = {{"approach_axis", ToolApproachAxisName(v.approach_axis)},
       {"px_per_mm", v.px_per_mm},
       {"image_centre_px", Vec(v.image_centre_px)},
       {"spindle_in_visual_mm", Vec(v.spindle_in_visual_mm)},
       {"camera_mount_deg", v.camera_mount_deg},
       {"camera_rotation_deg", v.camera_rotation_deg},
       {"laser_beam_angle_deg", v.laser_beam_angle_deg},
       {"laser_reading_sign", v.laser_reading_sign},
       {"laser_zero_mm", v.laser_zero_mm},
       {"safety_height_mm", v.safety_height_mm},
       {"camera_standoff_mm", v.camera_standoff_mm}};
}
void from_json(const json& j, HeadCalibration& v) {
  // A stored calibration is data: every field is required, except the approach axis that files
  // from before it existed do not have (they all used +Z).
  std::string axis = ToolApproachAxisName(ToolApproachAxis::kZ);
  GetOr(j, "approach_axis", axis);
  auto parsed = ParseToolApproachAxis(axis);
  if (!parsed) throw session::codec::CodecError("'approach_axis' must be \"z\" or \"x\"");
  v.approach_axis = *parsed;
  Get(j, "px_per_mm", v.px_per_mm);
  Get(j, "image_centre_px", v.image_centre_px);
  Get(j, "spindle_in_visual_mm", v.spindle_in_visual_mm);
  Get(j, "camera_mount_deg", v.camera_mount_deg);
  Get(j, "camera_rotation_deg", v.camera_rotation_deg);
  Get(j, "laser_beam_angle_deg", v.laser_beam_angle_deg);
  Get(j, "laser_reading_sign", v.laser_reading_sign);
  Get(j, "laser_zero_mm", v.laser_zero_mm);
  Get(j, "safety_height_mm", v.safety_height_mm);
  Get(j, "camera_standoff_mm", v.camera_standoff_mm);
}

void to_json(json& j, const HoleObservation& v) {
  j = {{"pixel", Vec(v.pixel)}, {"laser_mm", v.laser_mm}, {"base_from_tool", v.base_from_tool}};
}
void from_json(const json& j, HoleObservation& v) {
  Get(j, "pixel", v.pixel);
  Get(j, "laser_mm", v.laser_mm);
  Get(j, "base_from_tool", v.base_from_tool);
}

void to_json(json& j, const PlateHole& v) {
  j = {{"id", v.id}, {"p_mm", Vec(v.p_mm)}, {"diameter_mm", v.diameter_mm}};
}
void from_json(const json& j, PlateHole& v) {
  Get(j, "id", v.id);
  Get(j, "p_mm", v.p_mm);
  GetOr(j, "diameter_mm", v.diameter_mm);
}

void to_json(json& j, const PlateDefinition& v) {
  j = {{"name", v.name},
       {"holes", v.holes},
       {"hole_diameter_mm", v.hole_diameter_mm},
       {"spindle_hole_mm", Vec(v.spindle_hole_mm)},
       {"spacing_tolerance_mm", v.spacing_tolerance_mm}};
}
void from_json(const json& j, PlateDefinition& v) {
  Get(j, "name", v.name);
  Get(j, "holes", v.holes);
  Get(j, "spindle_hole_mm", v.spindle_hole_mm);
  GetOr(j, "hole_diameter_mm", v.hole_diameter_mm);
  GetOr(j, "spacing_tolerance_mm", v.spacing_tolerance_mm);
}

void to_json(json& j, const PlateScaleOptions& v) {
  j = {{"plate", v.plate}, {"all_pairs", v.all_pairs}};
}
void from_json(const json& j, PlateScaleOptions& v) {
  Get(j, "plate", v.plate);
  GetOr(j, "all_pairs", v.all_pairs);
}

void to_json(json& j, const PairResidual& v) {
  j = {{"id_a", v.id_a},
       {"id_b", v.id_b},
       {"nominal_mm", v.nominal_mm},
       {"measured_px", v.measured_px},
       {"residual_px", v.residual_px}};
}
void from_json(const json& j, PairResidual& v) {
  Get(j, "id_a", v.id_a);
  Get(j, "id_b", v.id_b);
  Get(j, "nominal_mm", v.nominal_mm);
  Get(j, "measured_px", v.measured_px);
  Get(j, "residual_px", v.residual_px);
}

void to_json(json& j, const PlateScaleSummary& v) {
  j = {{"px_per_mm", v.px_per_mm},
       {"sigma_px_per_mm", v.sigma_px_per_mm},
       {"pairs", v.pairs},
       {"rms_px", v.rms_px},
       {"message", v.message}};
}
void from_json(const json& j, PlateScaleSummary& v) {
  Get(j, "px_per_mm", v.px_per_mm);
  Get(j, "sigma_px_per_mm", v.sigma_px_per_mm);
  Get(j, "pairs", v.pairs);
  Get(j, "rms_px", v.rms_px);
  GetOr(j, "message", v.message);
}

void to_json(json& j, const PositionCalibrationOptions& v) {
  j = {{"plate", v.plate}, {"image_centre_px", Vec(v.image_centre_px)}, {"px_per_mm", v.px_per_mm}};
}
void from_json(const json& j, PositionCalibrationOptions& v) {
  Get(j, "plate", v.plate);
  GetOr(j, "image_centre_px", v.image_centre_px);
  GetOr(j, "px_per_mm", v.px_per_mm);
}

void to_json(json& j, const PositionCalibrationSummary& v) {
  j = {{"spindle_in_visual_mm", Vec(v.spindle_in_visual_mm)},
       {"equation1_mm", Vec(v.equation1_mm)},
       {"sigma_spindle_mm", v.sigma_spindle_mm},
       {"plate_rotation_deg", v.plate_rotation_deg},
       {"hole_residuals_mm", PointMap(v.hole_residuals_mm)},
       {"rms_mm", v.rms_mm},
       {"message", v.message}};
}
void from_json(const json& j, PositionCalibrationSummary& v) {
  Get(j, "spindle_in_visual_mm", v.spindle_in_visual_mm);
  Get(j, "equation1_mm", v.equation1_mm);
  Get(j, "sigma_spindle_mm", v.sigma_spindle_mm);
  Get(j, "plate_rotation_deg", v.plate_rotation_deg);
  Get(j, "hole_residuals_mm", v.hole_residuals_mm);
  Get(j, "rms_mm", v.rms_mm);
  GetOr(j, "message", v.message);
}

void to_json(json& j, const DirectionMove& v) {
  j = {{"move_in_tool_mm", Vec(v.move_in_tool_mm)},
       {"before", PointMap(v.before)},
       {"after", PointMap(v.after)}};
}
void from_json(const json& j, DirectionMove& v) {
  Get(j, "move_in_tool_mm", v.move_in_tool_mm);
  Get(j, "before", v.before);
  Get(j, "after", v.after);
}

void to_json(json& j, const DirectionCalibrationOptions& v) {
  j = {{"px_per_mm", v.px_per_mm}, {"camera_mount_deg", v.camera_mount_deg}};
}
void from_json(const json& j, DirectionCalibrationOptions& v) {
  session::codec::RequireObject(j);
  GetOr(j, "px_per_mm", v.px_per_mm);
  GetOr(j, "camera_mount_deg", v.camera_mount_deg);
}

void to_json(json& j, const DirectionResidual& v) {
  j = {{"move_index", v.move_index},
       {"id", v.id},
       {"measured_mm", Vec(v.measured_mm)},
       {"residual_mm", Vec(v.residual_mm)},
       {"length_error_mm", v.length_error_mm}};
}
void from_json(const json& j, DirectionResidual& v) {
  Get(j, "move_index", v.move_index);
  Get(j, "id", v.id);
  Get(j, "measured_mm", v.measured_mm);
  Get(j, "residual_mm", v.residual_mm);
  Get(j, "length_error_mm", v.length_error_mm);
}

void to_json(json& j, const DirectionCalibrationSummary& v) {
  j = {{"camera_rotation_deg", v.camera_rotation_deg},
       {"sigma_rotation_deg", v.sigma_rotation_deg},
       {"scale_ratio", v.scale_ratio},
       {"residuals", v.residuals},
       {"rms_mm", v.rms_mm},
       {"max_length_error_mm", v.max_length_error_mm},
       {"message", v.message}};
}
void from_json(const json& j, DirectionCalibrationSummary& v) {
  Get(j, "camera_rotation_deg", v.camera_rotation_deg);
  Get(j, "sigma_rotation_deg", v.sigma_rotation_deg);
  Get(j, "scale_ratio", v.scale_ratio);
  Get(j, "residuals", v.residuals);
  Get(j, "rms_mm", v.rms_mm);
  Get(j, "max_length_error_mm", v.max_length_error_mm);
  GetOr(j, "message", v.message);
}

void to_json(json& j, const LaserCalibrationOptions& v) {
  j = {{"min_abs_slope", v.min_abs_slope}};
}
void from_json(const json& j, LaserCalibrationOptions& v) {
  session::codec::RequireObject(j);
  GetOr(j, "min_abs_slope", v.min_abs_slope);
}

void to_json(json& j, const LaserCalibrationSummary& v) {
  j = {{"slope", v.slope},
       {"intercept_mm", v.intercept_mm},
       {"beam_angle_deg", v.beam_angle_deg},
       {"sigma_beam_angle_deg", v.sigma_beam_angle_deg},
       {"reading_sign", v.reading_sign},
       {"residuals_mm", v.residuals_mm},
       {"rms_mm", v.rms_mm},
       {"message", v.message}};
}
void from_json(const json& j, LaserCalibrationSummary& v) {
  Get(j, "slope", v.slope);
  Get(j, "intercept_mm", v.intercept_mm);
  Get(j, "beam_angle_deg", v.beam_angle_deg);
  Get(j, "sigma_beam_angle_deg", v.sigma_beam_angle_deg);
  Get(j, "reading_sign", v.reading_sign);
  Get(j, "residuals_mm", v.residuals_mm);
  Get(j, "rms_mm", v.rms_mm);
  GetOr(j, "message", v.message);
}

void to_json(json& j, const LaserZeroSummary& v) {
  j = {{"s_z0_mm", v.s_z0_mm},
       {"sigma_mm", v.sigma_mm},
       {"sigma_mean_mm", v.sigma_mean_mm},
       {"count", v.count},
       {"safety_height_mm", v.safety_height_mm}};
}
void from_json(const json& j, LaserZeroSummary& v) {
  Get(j, "s_z0_mm", v.s_z0_mm);
  Get(j, "sigma_mm", v.sigma_mm);
  Get(j, "sigma_mean_mm", v.sigma_mean_mm);
  Get(j, "count", v.count);
  Get(j, "safety_height_mm", v.safety_height_mm);
}

}  // namespace drillcal
