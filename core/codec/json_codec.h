#pragma once

// JSON (nlohmann) form of the core types, shared by sessions, the CLI and the GUI.
// Keys are the C++ member names (units as in the headers: mm, deg, px); doubles are written
// with the shortest text that reads back to the same bits, so a round trip is exact. Vectors
// are arrays ([x, y, z]), Rigid3 is {"R": 3x3 rows, "t_mm": [x, y, z], "xyzabc": {...}} (the
// XYZABC copy is for people; R and t are authoritative), enums are their names ("lsq", "check").
// Decoding is strict for measured and computed data (a missing or non-numeric field is an error
// naming it) and lenient for Options (a missing field keeps its default); unknown keys are an
// error for files people write (UnknownKeys::kReject), ignored in session payloads.
// Each type's fields are named once, in its table in json_tables.h (json_fields.h: the layer).
// Use codec::FromJson<T>() to decode: the raw from_json overloads throw.

#include "core/basedetect/acceptance.h"
#include "core/basedetect/base_detection.h"
#include "core/basedetect/hole.h"
#include "core/calibration/calibration.h"
#include "core/calibration/plate.h"
#include "core/codec/json_fields.h"
#include "core/common/result.h"
#include "core/geometry/pose.h"
#include "core/model/measurement_model.h"

#include <nlohmann/json.hpp>

#include <string>

namespace drillcal {

#define DRILLCAL_JSON_CODEC(Type)                 \
  void to_json(nlohmann::json& j, const Type& v); \
  void from_json(const nlohmann::json& j, Type& v);

// Geometry and holes.
DRILLCAL_JSON_CODEC(XyzAbc)
DRILLCAL_JSON_CODEC(HoleRole)
DRILLCAL_JSON_CODEC(Hole)
// Base detection.
DRILLCAL_JSON_CODEC(BaseMethod)
DRILLCAL_JSON_CODEC(RobustLoss)
DRILLCAL_JSON_CODEC(BaseDetectionOptions)
DRILLCAL_JSON_CODEC(HoleResidual)
DRILLCAL_JSON_CODEC(DistanceCheck)
DRILLCAL_JSON_CODEC(TargetError)
DRILLCAL_JSON_CODEC(BudgetLine)
DRILLCAL_JSON_CODEC(ResidualTest)
DRILLCAL_JSON_CODEC(CovarianceContribution)
DRILLCAL_JSON_CODEC(CommonFieldContribution)
DRILLCAL_JSON_CODEC(HoleCovariance)
DRILLCAL_JSON_CODEC(BaseDetectionSummary)
DRILLCAL_JSON_CODEC(Verdict)
DRILLCAL_JSON_CODEC(Acceptance)
DRILLCAL_JSON_CODEC(BaseAcceptanceLimits)
// Measuring head model.
DRILLCAL_JSON_CODEC(HeadCalibration)
DRILLCAL_JSON_CODEC(HeadUncertainty)
DRILLCAL_JSON_CODEC(HoleObservation)
// Calibration plate and calibration steps.
DRILLCAL_JSON_CODEC(PlateHole)
DRILLCAL_JSON_CODEC(PlateDefinition)
DRILLCAL_JSON_CODEC(PlateScaleOptions)
DRILLCAL_JSON_CODEC(PairResidual)
DRILLCAL_JSON_CODEC(PlateScaleSummary)
DRILLCAL_JSON_CODEC(PositionCalibrationOptions)
DRILLCAL_JSON_CODEC(PositionCalibrationSummary)
DRILLCAL_JSON_CODEC(DirectionMove)
DRILLCAL_JSON_CODEC(DirectionCalibrationOptions)
DRILLCAL_JSON_CODEC(DirectionResidual)
DRILLCAL_JSON_CODEC(DirectionCalibrationSummary)
DRILLCAL_JSON_CODEC(LaserCalibrationOptions)
DRILLCAL_JSON_CODEC(LaserCalibrationSummary)
DRILLCAL_JSON_CODEC(LaserZeroSummary)

#undef DRILLCAL_JSON_CODEC

}  // namespace drillcal

namespace drillcal::codec {

// [x, y] / [x, y, z] and back (strict: exactly 2 / 3 finite numbers).
nlohmann::json JsonFromVector2(const Eigen::Vector2d& v);
nlohmann::json JsonFromVector3(const Eigen::Vector3d& v);
Result<Eigen::Vector2d> Vector2FromJson(const nlohmann::json& j);
Result<Eigen::Vector3d> Vector3FromJson(const nlohmann::json& j);

// Rigid3 target_from_source as {"R", "t_mm", "xyzabc"}; decoding checks R is a rotation (1e-9).
// A JSON object with only "xyzabc" (hand-written) is accepted too.
nlohmann::json JsonFromRigid(const Rigid3& t);
Result<Rigid3> RigidFromJson(const nlohmann::json& j);

// Pixel hole centres {"P1": [u, v], ...} and back.
nlohmann::json JsonFromPixelHoles(const PixelHoles& holes);
Result<PixelHoles> PixelHolesFromJson(const nlohmann::json& j);

// Decodes any type above; the error (kParse) names the offending field ("residuals[1].d_mm").
template <typename T>
Result<T> FromJson(const nlohmann::json& j, const std::string& what = "JSON value",
                   UnknownKeys unknown = UnknownKeys::kIgnore) {
  detail::UnknownKeysScope scope(unknown);
  try {
    T out{};
    from_json(j, out);
    return out;
  } catch (const std::exception& e) {
    return MakeError(ErrorCode::kParse, what + ": " + e.what());
  }
}

// Encodes any type above.
template <typename T>
nlohmann::json ToJson(const T& value) {
  nlohmann::json j;
  to_json(j, value);
  return j;
}

}  // namespace drillcal::codec
