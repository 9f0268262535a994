// JSON codec: geometry, holes, base detection and acceptance (see json_codec.h).
#include "core/session/json_codec.h"
#include "core/session/json_codec_util.h"

namespace drillcal {

using nlohmann::json;
using session::codec::CodecError;
using session::codec::Get;
using session::codec::GetOptional;
using session::codec::GetOr;
using session::codec::Vec;

void to_json(json& j, const XyzAbc& v) {
  j = {{"x", v.x}, {"y", v.y}, {"z", v.z}, {"a", v.a}, {"b", v.b}, {"c", v.c}};
}
void from_json(const json& j, XyzAbc& v) {
  Get(j, "x", v.x);
  Get(j, "y", v.y);
  Get(j, "z", v.z);
  Get(j, "a", v.a);
  Get(j, "b", v.b);
  Get(j, "c", v.c);
}

void to_json(json& j, const HoleRole& v) { j = HoleRoleName(v); }
void from_json(const json& j, HoleRole& v) {
  std::string s;
  session::codec::Decode(j, s);
  if (s == HoleRoleName(HoleRole::kFit)) {
    v = HoleRole::kFit;
  } else if (s == HoleRoleName(HoleRole::kCheck)) {
    v = HoleRole::kCheck;
  } else {
    throw CodecError("unknown hole role '" + s + "' (fit or check)");
  }
}

void to_json(json& j, const Hole& v) {
  j = {{"id", v.id}, {"p_mm", Vec(v.p_mm)}, {"weight", v.weight}, {"role", v.role}};
  if (v.normal) j["normal"] = Vec(*v.normal);
}
void from_json(const json& j, Hole& v) {
  Get(j, "id", v.id);
  Get(j, "p_mm", v.p_mm);
  GetOptional(j, "normal", v.normal);
  GetOr(j, "weight", v.weight);
  GetOr(j, "role", v.role);
}

void to_json(json& j, const BaseMethod& v) { j = BaseMethodName(v); }
void from_json(const json& j, BaseMethod& v) {
  std::string s;
  session::codec::Decode(j, s);
  auto m = ParseBaseMethod(s);
  if (!m) throw CodecError("unknown base detection method '" + s + "' (direct, lsq or two-hole)");
  v = *m;
}

namespace {
const char* LossName(RobustLoss l) {
  switch (l) {
    case RobustLoss::kNone:
      return "none";
    case RobustLoss::kHuber:
      return "huber";
    case RobustLoss::kCauchy:
      return "cauchy";
  }
  return "none";
}
}  // namespace

void to_json(json& j, const RobustLoss& v) { j = LossName(v); }
void from_json(const json& j, RobustLoss& v) {
  std::string s;
  session::codec::Decode(j, s);
  for (RobustLoss l : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy}) {
    if (s == LossName(l)) {
      v = l;
      return;
    }
  }
  throw CodecError("unknown robust loss '" + s + "' (none, huber or cauchy)");
}

void to_json(json& j, const BaseDetectionOptions& v) {
  j = {{"method", v.method},
       {"ceres_refine", v.ceres_refine},
       {"loss", v.loss},
       {"loss_scale_mm", v.loss_scale_mm},
       {"hole_sigma_mm", v.hole_sigma_mm},
       {"normal_sigma_deg", v.normal_sigma_deg},
       {"targets_nominal", session::codec::VecList(v.targets_nominal)},
       {"collinearity_warn", v.collinearity_warn},
       {"lever_arm_warn", v.lever_arm_warn}};
}
void from_json(const json& j, BaseDetectionOptions& v) {
  session::codec::RequireObject(j);
  GetOr(j, "method", v.method);
  GetOr(j, "ceres_refine", v.ceres_refine);
  GetOr(j, "loss", v.loss);
  GetOr(j, "loss_scale_mm", v.loss_scale_mm);
  GetOr(j, "hole_sigma_mm", v.hole_sigma_mm);
  GetOr(j, "normal_sigma_deg", v.normal_sigma_deg);
  GetOr(j, "targets_nominal", v.targets_nominal);
  GetOr(j, "collinearity_warn", v.collinearity_warn);
  GetOr(j, "lever_arm_warn", v.lever_arm_warn);
}

void to_json(json& j, const HoleResidual& v) {
  j = {{"id", v.id}, {"role", v.role}, {"d_mm", Vec(v.d_mm)}, {"norm_mm", v.norm_mm}};
}
void from_json(const json& j, HoleResidual& v) {
  Get(j, "id", v.id);
  Get(j, "role", v.role);
  Get(j, "d_mm", v.d_mm);
  Get(j, "norm_mm", v.norm_mm);
}

void to_json(json& j, const DistanceCheck& v) {
  j = {{"id_a", v.id_a},
       {"id_b", v.id_b},
       {"nominal_mm", v.nominal_mm},
       {"measured_mm", v.measured_mm},
       {"diff_mm", v.diff_mm}};
}
void from_json(const json& j, DistanceCheck& v) {
  Get(j, "id_a", v.id_a);
  Get(j, "id_b", v.id_b);
  Get(j, "nominal_mm", v.nominal_mm);
  Get(j, "measured_mm", v.measured_mm);
  Get(j, "diff_mm", v.diff_mm);
}

void to_json(json& j, const TargetError& v) {
  j = {{"p_nominal_mm", Vec(v.p_nominal_mm)},
       {"sigma_xyz_mm", Vec(v.sigma_xyz_mm)},
       {"sigma_norm_mm", v.sigma_norm_mm}};
}
void from_json(const json& j, TargetError& v) {
  Get(j, "p_nominal_mm", v.p_nominal_mm);
  Get(j, "sigma_xyz_mm", v.sigma_xyz_mm);
  Get(j, "sigma_norm_mm", v.sigma_norm_mm);
}

namespace {
struct RigidField {
  Rigid3 value = Rigid3::Identity();
};
void from_json(const json& j, RigidField& v) {
  auto r = session::RigidFromJson(j);
  if (!r) throw CodecError(r.error().message);
  v.value = *r;
}
struct Matrix6Field {
  Eigen::Matrix<double, 6, 6> value = Eigen::Matrix<double, 6, 6>::Zero();
};
void from_json(const json& j, Matrix6Field& v) {
  std::vector<std::vector<double>> rows;
  session::codec::Decode(j, rows);
  if (rows.size() != 6) throw CodecError("expected 6 rows of 6 numbers");
  for (int r = 0; r < 6; ++r) {
    if (rows[r].size() != 6) throw CodecError("expected 6 rows of 6 numbers");
    for (int c = 0; c < 6; ++c) v.value(r, c) = rows[r][c];
  }
}
}  // namespace

void to_json(json& j, const BaseDetectionSummary& v) {
  j = {{"method", v.method},
       {"actual_from_nominal", session::JsonFromRigid(v.actual_from_nominal)},
       {"fit_ids", v.fit_ids},
       {"residuals", v.residuals},
       {"check_residuals", v.check_residuals},
       {"rms_mm", v.rms_mm},
       {"max_mm", v.max_mm},
       {"check_rms_mm", v.check_rms_mm},
       {"check_max_mm", v.check_max_mm},
       {"distances", v.distances},
       {"warnings", v.warnings},
       {"target_errors", v.target_errors},
       {"ceres_iterations", v.ceres_iterations}};
  if (v.covariance) {
    json rows = json::array();
    for (int r = 0; r < 6; ++r) {
      json row = json::array();
      for (int c = 0; c < 6; ++c) row.push_back((*v.covariance)(r, c));
      rows.push_back(row);
    }
    j["covariance"] = rows;
  }
}
void from_json(const json& j, BaseDetectionSummary& v) {
  Get(j, "method", v.method);
  RigidField frame;
  Get(j, "actual_from_nominal", frame);
  v.actual_from_nominal = frame.value;
  Get(j, "fit_ids", v.fit_ids);
  Get(j, "residuals", v.residuals);
  Get(j, "check_residuals", v.check_residuals);
  Get(j, "rms_mm", v.rms_mm);
  Get(j, "max_mm", v.max_mm);
  Get(j, "check_rms_mm", v.check_rms_mm);
  Get(j, "check_max_mm", v.check_max_mm);
  Get(j, "distances", v.distances);
  Get(j, "warnings", v.warnings);
  GetOr(j, "target_errors", v.target_errors);
  GetOr(j, "ceres_iterations", v.ceres_iterations);
  std::optional<Matrix6Field> cov;
  GetOptional(j, "covariance", cov);
  v.covariance.reset();
  if (cov) v.covariance = cov->value;
}

void to_json(json& j, const Verdict& v) { j = VerdictName(v); }
void from_json(const json& j, Verdict& v) {
  std::string s;
  session::codec::Decode(j, s);
  for (Verdict x : {Verdict::kGreen, Verdict::kAmber, Verdict::kRed}) {
    if (s == VerdictName(x)) {
      v = x;
      return;
    }
  }
  throw CodecError("unknown verdict '" + s + "' (green, amber or red)");
}

void to_json(json& j, const Acceptance& v) { j = {{"verdict", v.verdict}, {"reasons", v.reasons}}; }
void from_json(const json& j, Acceptance& v) {
  Get(j, "verdict", v.verdict);
  Get(j, "reasons", v.reasons);
}

void to_json(json& j, const BaseAcceptanceLimits& v) {
  j = {{"rms_green_mm", v.rms_green_mm},
       {"rms_red_mm", v.rms_red_mm},
       {"max_green_mm", v.max_green_mm},
       {"max_red_mm", v.max_red_mm},
       {"distance_green_mm", v.distance_green_mm},
       {"distance_red_mm", v.distance_red_mm},
       {"target_sigma_green_mm", v.target_sigma_green_mm},
       {"target_sigma_red_mm", v.target_sigma_red_mm},
       {"plausible_translation_mm", v.plausible_translation_mm},
       {"plausible_rotation_deg", v.plausible_rotation_deg}};
}
void from_json(const json& j, BaseAcceptanceLimits& v) {
  session::codec::RequireObject(j);
  GetOr(j, "rms_green_mm", v.rms_green_mm);
  GetOr(j, "rms_red_mm", v.rms_red_mm);
  GetOr(j, "max_green_mm", v.max_green_mm);
  GetOr(j, "max_red_mm", v.max_red_mm);
  GetOr(j, "distance_green_mm", v.distance_green_mm);
  GetOr(j, "distance_red_mm", v.distance_red_mm);
  GetOr(j, "target_sigma_green_mm", v.target_sigma_green_mm);
  GetOr(j, "target_sigma_red_mm", v.target_sigma_red_mm);
  GetOr(j, "plausible_translation_mm", v.plausible_translation_mm);
  GetOr(j, "plausible_rotation_deg", v.plausible_rotation_deg);
}

}  // namespace drillcal

namespace drillcal::session {

nlohmann::json JsonFromVector2(const Eigen::Vector2d& v) { return codec::Vec(v); }
nlohmann::json JsonFromVector3(const Eigen::Vector3d& v) { return codec::Vec(v); }

Result<Eigen::Vector2d> Vector2FromJson(const nlohmann::json& j) {
  return codec::FromJsonVia<Eigen::Vector2d>(j);
}
Result<Eigen::Vector3d> Vector3FromJson(const nlohmann::json& j) {
  return codec::FromJsonVia<Eigen::Vector3d>(j);
}

nlohmann::json JsonFromRigid(const Rigid3& t) {
  nlohmann::json r = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    r.push_back(nlohmann::json::array({t.linear()(i, 0), t.linear()(i, 1), t.linear()(i, 2)}));
  }
  return {{"R", r},
          {"t_mm", codec::Vec(Eigen::Vector3d(t.translation()))},
          {"xyzabc", XyzAbcFromRigid(t)}};
}

Result<Rigid3> RigidFromJson(const nlohmann::json& j) {
  try {
    codec::RequireObject(j);
    if (!j.contains("R") && j.contains("xyzabc")) {
      XyzAbc p;
      codec::Get(j, "xyzabc", p);
      return RigidFromXyzAbc(p);
    }
    std::vector<Eigen::Vector3d> rows;
    codec::Get(j, "R", rows);
    if (rows.size() != 3) throw CodecError("'R' must have 3 rows");
    Eigen::Vector3d t;
    codec::Get(j, "t_mm", t);
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i) r.row(i) = rows[i].transpose();
    const double ortho = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (ortho > 1e-9 || r.determinant() < 0) {
      throw CodecError("'R' is not a rotation matrix (orthonormality error " +
                       std::to_string(ortho) + ")");
    }
    return MakeRigid(r, t);
  } catch (const std::exception& e) {
    return MakeError(ErrorCode::kParse, std::string("frame: ") + e.what());
  }
}

nlohmann::json JsonFromPixelHoles(const PixelHoles& holes) { return codec::PointMap(holes); }

Result<PixelHoles> PixelHolesFromJson(const nlohmann::json& j) {
  return codec::FromJsonVia<PixelHoles>(j);
}

}  // namespace drillcal::session
