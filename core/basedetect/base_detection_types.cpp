// The base-detection types' own methods: names of methods and hole roles, the hole covariance's
// total and field, and the validation of the covariance and the options (the estimator is in
// base_detection.cpp).
#include "core/basedetect/base_detection.h"

#include <cmath>
#include <set>
#include <string>

namespace drillcal {

const char* HoleRoleName(HoleRole role) { return role == HoleRole::kCheck ? "check" : "fit"; }

const char* BaseMethodName(BaseMethod method) {
  switch (method) {
    case BaseMethod::kDirect:
      return "direct";
    case BaseMethod::kLeastSquares:
      return "lsq";
    case BaseMethod::kTwoHole:
      return "two-hole";
  }
  return "unknown";
}

std::optional<BaseMethod> ParseBaseMethod(const std::string& name) {
  if (name == "direct") return BaseMethod::kDirect;
  if (name == "lsq") return BaseMethod::kLeastSquares;
  if (name == "two-hole") return BaseMethod::kTwoHole;
  return std::nullopt;
}

Eigen::MatrixXd HoleCovariance::Total() const {
  const Eigen::Index n = 3 * static_cast<Eigen::Index>(ids.size());
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, n);
  for (const auto& p : parts) {
    if (p.mm2.rows() == n && p.mm2.cols() == n) t += p.mm2;
  }
  for (const auto& f : fields) {
    if (f.holes.rows() == n && f.holes.cols() == 9)
      t += f.sigma * f.sigma * f.holes * f.holes.transpose();
  }
  return t;
}

Eigen::Matrix<double, 3, 9> CommonFieldContribution::AtDrillPoint(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d d = x - origin;
  Eigen::Matrix<double, 3, 9> out;
  for (int l = 0; l < 3; ++l) out.block<3, 3>(0, 3 * l) = d(l) * Eigen::Matrix3d::Identity();
  return out;
}

Status HoleCovariance::Validate() const {
  auto bad = [](const std::string& m) {
    return Status(MakeError(ErrorCode::kInvalidArgument, "hole covariance: " + m));
  };
  if (ids.empty()) return bad("it lists no holes");
  for (size_t i = 0; i < ids.size(); ++i) {
    for (size_t j = i + 1; j < ids.size(); ++j) {
      if (ids[i] == ids[j]) return bad("hole '" + ids[i] + "' is listed twice");
    }
  }
  if (parts.empty() && fields.empty()) return bad("it has no contributions");
  for (const auto& f : fields) {
    const std::string what = "'" + f.input + "'";
    if (f.holes.rows() != 3 * static_cast<Eigen::Index>(ids.size()) || f.holes.cols() != 9)
      return bad(what + " is " + std::to_string(f.holes.rows()) + " x " +
                 std::to_string(f.holes.cols()) + ", expected " + std::to_string(3 * ids.size()) +
                 " x 9 (3 rows per hole, one column per gradient component)");
    if (!f.holes.allFinite() || !f.origin.allFinite()) return bad(what + " has a non-finite entry");
    if (!(std::isfinite(f.sigma) && f.sigma >= 0)) return bad(what + " has a bad sigma");
  }
  const Eigen::Index n = 3 * static_cast<Eigen::Index>(ids.size());
  for (const auto& p : parts) {
    const std::string what = "'" + p.input + "'";
    if (p.mm2.rows() != n || p.mm2.cols() != n)
      return bad(what + " is " + std::to_string(p.mm2.rows()) + " x " +
                 std::to_string(p.mm2.cols()) + ", expected " + std::to_string(n) + " x " +
                 std::to_string(n) + " (3 rows per hole)");
    if (!p.mm2.allFinite()) return bad(what + " has a non-finite entry");
    const double scale = std::max(1e-30, p.mm2.cwiseAbs().maxCoeff());
    if ((p.mm2 - p.mm2.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
      return bad(what + " is not symmetric");
    for (Eigen::Index i = 0; i < n; ++i) {
      if (p.mm2(i, i) < 0) return bad(what + " has a negative variance");
    }
  }
  return Ok{};
}

Status BaseDetectionOptions::Validate() const {
  auto bad = [](const std::string& m) { return Status(MakeError(ErrorCode::kInvalidArgument, m)); };
  if (!(std::isfinite(loss_scale_mm) && loss_scale_mm > 0))
    return bad("loss_scale_mm must be a positive number of millimetres");
  if (!(std::isfinite(hole_sigma_mm) && hole_sigma_mm >= 0))
    return bad("hole_sigma_mm must be zero or a positive number of millimetres");
  if (!(std::isfinite(normal_sigma_deg) && normal_sigma_deg >= 0))
    return bad("normal_sigma_deg must be zero or positive");
  if (!(std::isfinite(normal_dof) && normal_dof >= 0))
    return bad("normal_dof must be zero (a declared normal sigma) or positive");
  if (!(std::isfinite(target_form_sigma_mm) && target_form_sigma_mm >= 0))
    return bad("target_form_sigma_mm must be zero or a positive number of millimetres");
  if (!(std::isfinite(collinearity_warn) && collinearity_warn > 0 && collinearity_warn < 1))
    return bad("collinearity_warn must be in (0, 1)");
  if (!(std::isfinite(lever_arm_warn) && lever_arm_warn > 0))
    return bad("lever_arm_warn must be positive");
  for (const auto& t : targets_nominal) {
    if (!t.allFinite()) return bad("a target point has a non-finite coordinate");
  }
  if (hole_covariance) {
    if (auto v = hole_covariance->Validate(); !v) return v;
  }
  if (loss != RobustLoss::kNone && !ceres_refine)
    return bad("a robust loss needs ceres_refine = true");
  if (ceres_refine && method != BaseMethod::kLeastSquares)
    return bad("Ceres refinement applies to the lsq method only");
  return Ok{};
}

}  // namespace drillcal
