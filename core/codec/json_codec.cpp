// JSON codec of the core types (json_codec.h): the to_json/from_json pair of every type is made
// from its table in json_tables.h; below, the helpers for vectors, frames and pixel holes.
#include "core/codec/json_codec.h"

#include "core/codec/json_codec_util.h"
#include "core/codec/json_tables.h"

namespace drillcal {

DRILLCAL_JSON_FIELDS_CODEC(XyzAbc)
DRILLCAL_JSON_FIELDS_CODEC(HoleRole)
DRILLCAL_JSON_FIELDS_CODEC(Hole)
DRILLCAL_JSON_FIELDS_CODEC(BaseMethod)
DRILLCAL_JSON_FIELDS_CODEC(RobustLoss)
DRILLCAL_JSON_FIELDS_CODEC(BaseDetectionOptions)
DRILLCAL_JSON_FIELDS_CODEC(HoleResidual)
DRILLCAL_JSON_FIELDS_CODEC(DistanceCheck)
DRILLCAL_JSON_FIELDS_CODEC(TargetError)
DRILLCAL_JSON_FIELDS_CODEC(BudgetLine)
DRILLCAL_JSON_FIELDS_CODEC(ResidualTest)
DRILLCAL_JSON_FIELDS_CODEC(CovarianceContribution)
DRILLCAL_JSON_FIELDS_CODEC(CommonFieldContribution)
DRILLCAL_JSON_FIELDS_CODEC(HoleCovariance)
DRILLCAL_JSON_FIELDS_CODEC(BaseDetectionSummary)
DRILLCAL_JSON_FIELDS_CODEC(Verdict)
DRILLCAL_JSON_FIELDS_CODEC(Acceptance)
DRILLCAL_JSON_FIELDS_CODEC(BaseAcceptanceLimits)
DRILLCAL_JSON_FIELDS_CODEC(HeadCalibration)
DRILLCAL_JSON_FIELDS_CODEC(HeadUncertainty)
DRILLCAL_JSON_FIELDS_CODEC(HoleObservation)
DRILLCAL_JSON_FIELDS_CODEC(PlateHole)
DRILLCAL_JSON_FIELDS_CODEC(PlateDefinition)
DRILLCAL_JSON_FIELDS_CODEC(PlateScaleOptions)
DRILLCAL_JSON_FIELDS_CODEC(PairResidual)
DRILLCAL_JSON_FIELDS_CODEC(PlateScaleSummary)
DRILLCAL_JSON_FIELDS_CODEC(PositionCalibrationOptions)
DRILLCAL_JSON_FIELDS_CODEC(PositionCalibrationSummary)
DRILLCAL_JSON_FIELDS_CODEC(DirectionMove)
DRILLCAL_JSON_FIELDS_CODEC(DirectionCalibrationOptions)
DRILLCAL_JSON_FIELDS_CODEC(DirectionResidual)
DRILLCAL_JSON_FIELDS_CODEC(DirectionCalibrationSummary)
DRILLCAL_JSON_FIELDS_CODEC(LaserCalibrationOptions)
DRILLCAL_JSON_FIELDS_CODEC(LaserCalibrationSummary)
DRILLCAL_JSON_FIELDS_CODEC(LaserZeroSummary)

}  // namespace drillcal

namespace drillcal::codec {

nlohmann::json JsonFromVector2(const Eigen::Vector2d& v) { return codec::detail::Vec(v); }
nlohmann::json JsonFromVector3(const Eigen::Vector3d& v) { return codec::detail::Vec(v); }

Result<Eigen::Vector2d> Vector2FromJson(const nlohmann::json& j) {
  return codec::detail::FromJsonVia<Eigen::Vector2d>(j);
}
Result<Eigen::Vector3d> Vector3FromJson(const nlohmann::json& j) {
  return codec::detail::FromJsonVia<Eigen::Vector3d>(j);
}

nlohmann::json JsonFromRigid(const Rigid3& t) {
  nlohmann::json r = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    r.push_back(nlohmann::json::array({t.linear()(i, 0), t.linear()(i, 1), t.linear()(i, 2)}));
  }
  return {{"R", r},
          {"t_mm", codec::detail::Vec(Eigen::Vector3d(t.translation()))},
          {"xyzabc", XyzAbcFromRigid(t)}};
}

Result<Rigid3> RigidFromJson(const nlohmann::json& j) {
  try {
    codec::detail::RequireObject(j);
    if (!j.contains("R") && j.contains("xyzabc")) {
      XyzAbc p;
      codec::detail::Get(j, "xyzabc", p);
      return RigidFromXyzAbc(p);
    }
    std::vector<Eigen::Vector3d> rows;
    codec::detail::Get(j, "R", rows);
    if (rows.size() != 3) throw codec::detail::CodecError("'R' must have 3 rows");
    Eigen::Vector3d t;
    codec::detail::Get(j, "t_mm", t);
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i) r.row(i) = rows[i].transpose();
    const double ortho = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (ortho > 1e-9 || r.determinant() < 0) {
      throw codec::detail::CodecError("'R' is not a rotation matrix (orthonormality error " +
                                      std::to_string(ortho) + ")");
    }
    return MakeRigid(r, t);
  } catch (const std::exception& e) {
    return MakeError(ErrorCode::kParse, std::string("frame: ") + e.what());
  }
}

nlohmann::json JsonFromPixelHoles(const PixelHoles& holes) {
  return codec::detail::PointMap(holes);
}

Result<PixelHoles> PixelHolesFromJson(const nlohmann::json& j) {
  return codec::detail::FromJsonVia<PixelHoles>(j);
}

}  // namespace drillcal::codec
