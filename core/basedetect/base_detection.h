#pragma once

#include "core/basedetect/hole.h"
#include "core/common/result.h"
#include "core/geometry/pose.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace drillcal {

// Base detection method (paper section 3).
enum class BaseMethod {
  kDirect,        // three holes, frames from P1, P1->P2 and the plane normal (equations 5-8)
  kLeastSquares,  // weighted rigid fit over N >= 3 holes, det R = +1
  kTwoHole,       // P1, P1->P2 and the measured surface normal at P1 (equations 9-10)
};

// "direct" / "lsq" / "two-hole", and back.
const char* BaseMethodName(BaseMethod method);
std::optional<BaseMethod> ParseBaseMethod(const std::string& name);

// One input of the uncertainty budget and its contribution to the covariance of the measured holes
// (docs/UNCERTAINTY.md): an input common to all holes (a calibration value) fills the off-diagonal
// blocks, a per-hole input (robot pose, laser reading, detector centre) only the hole's own block.
struct CovarianceContribution {
  std::string input;    // "robot position repeatability", ...
  std::string source;   // where its value came from, with the value
  Eigen::MatrixXd mm2;  // 3N x 3N, rows/columns (x, y, z) of each hole in HoleCovariance::ids
  bool common = false;  // shared by all holes (correlated), else independent per hole
};

// A smooth error field shared by the measured holes and the drill points: the robot's absolute
// position error, linearised over the part as d(x) = a + G (x - origin). Its input is G's nine
// components (independent, `sigma` each, mm per mm; column 3 l + k is G(k, l)). The error it puts
// on measured hole i is holes.block(3 i, 0, 3, 9) g; a drill commanded to x lands off by
// D(x) g = G (x - origin), D(x) = [(x - origin)_0 I, (x - origin)_1 I, (x - origin)_2 I]. The frame
// takes up the field's rigid part (and any constant a); a program hole keeps the rest.
struct CommonFieldContribution {
  std::string input;
  std::string source;
  Eigen::MatrixXd holes;  // 3N x 9, rows (x, y, z) of each hole in HoleCovariance::ids
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double sigma = 0;
  // D(x), 3 x 9.
  Eigen::Matrix<double, 3, 9> AtDrillPoint(const Eigen::Vector3d& x) const;
};

// Covariance of the measured hole positions (robot base, mm^2), as a sum of named contributions.
struct HoleCovariance {
  std::vector<std::string> ids;               // hole order of the rows, 3 rows per hole
  std::vector<CovarianceContribution> parts;  // their sum (with the fields') is the covariance
  std::vector<CommonFieldContribution> fields;
  // The measured holes' covariance: the parts plus sigma^2 holes holes' of every field.
  Eigen::MatrixXd Total() const;
  // Checks sizes (3 ids.size() square, every part), finiteness and symmetry; unique ids.
  Status Validate() const;
};

// Robust loss of the optional Ceres refinement.
enum class RobustLoss { kNone, kHuber, kCauchy };

struct BaseDetectionOptions {
  BaseMethod method = BaseMethod::kLeastSquares;  // which estimator
  bool ceres_refine = false;                      // lsq only: refine the closed form with Ceres
  RobustLoss loss = RobustLoss::kNone;  // lsq + ceres_refine: robust loss on per-hole residual
  double loss_scale_mm = 0.05;          // scale of the robust loss, mm (> 0)
  double hole_sigma_mm = 0.0;           // per-axis standard uncertainty of each measured hole, mm;
                                        // > 0 (or hole_covariance) enables the covariance
                                        // and target errors
  double normal_sigma_deg = 0.0;  // two-hole: standard uncertainty of the measured normal, deg
  // Its degrees of freedom when it was estimated (a plane fit's 6); 0: declared (known). The
  // program holes' 95 % radius widens by it (Welch-Satterthwaite over the budget's inputs, then
  // EstimatedScaleRadiusFactor), the 1-sigma values do not.
  double normal_dof = 0.0;
  // The full covariance of the measured holes from the uncertainty budget; when present it
  // replaces hole_sigma_mm (which then only describes a typed-in, independent per-axis value).
  std::optional<HoleCovariance> hole_covariance;
  std::vector<Eigen::Vector3d>
      targets_nominal;  // program holes (nominal, base mm) for error prediction
  // The part's declared form at the program holes: how far a program hole may lie from the rigid
  // body the frame fits to the datum holes (a bent skin inside a zone), 1 sigma per axis, mm; added
  // to every program hole's covariance (0: a rigid part).
  double target_form_sigma_mm = 0.0;
  double collinearity_warn =
      0.05;                      // warn when the 2nd/1st singular value of the fit holes is below
  double lever_arm_warn = 20.0;  // warn when |centroid| / rms spread of the fit holes is above
  // Checks the fields; the message names the bad one.
  Status Validate() const;
};

// Residual of one hole: measured - C * nominal, base coordinates, mm.
struct HoleResidual {
  std::string id;
  HoleRole role = HoleRole::kFit;
  Eigen::Vector3d d_mm = Eigen::Vector3d::Zero();
  double norm_mm = 0;
  // Against the budget (least squares with 4 or more fit holes and a budget; else 0 / 1): the
  // normalised residual sqrt(d' Cov(d)^-1 d / 3), about 1 for a hole measured as budgeted, and
  // P(chi2_3 >= d' Cov(d)^-1 d). The hole with the smallest p is the likely outlier.
  double normalised = 0;
  double p_value = 1;
};

// Measured vs nominal distance between two holes (independent of any fit).
struct DistanceCheck {
  std::string id_a, id_b;
  double nominal_mm = 0, measured_mm = 0, diff_mm = 0;  // diff = measured - nominal
};

// Predicted position error of a program hole after compensation (base axes, mm).
struct TargetError {
  Eigen::Vector3d p_nominal_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma_xyz_mm =
      Eigen::Vector3d::Zero();  // standard uncertainty per axis (1 sigma)
  double sigma_norm_mm = 0;     // sqrt(trace of the 3x3 covariance): rms radial error (holds ~61 %)
  double radius95_mm = 0;       // radius of the sphere holding 95 % of the 3D error distribution
  // Computed with the prediction, not stored with a result (a restored summary has zeros): the
  // 3x3 covariance itself and the radius holding 99 % (widened like radius95_mm).
  Eigen::Matrix3d cov_mm2 = Eigen::Matrix3d::Zero();
  double radius99_mm = 0;
};

// One line of the uncertainty budget at the worst program hole.
struct BudgetLine {
  std::string input, source;
  bool common = false;       // shared by all holes
  double sigma_norm_mm = 0;  // sqrt(trace) of this input's share of the error covariance there
  double share = 0;          // its fraction of the total variance (trace) there, 0..1
};

// The a-posteriori test of the fit against the budget (needs redundancy: dof > 0).
struct ResidualTest {
  double chi_square = 0;       // r' pinv(Cov(r)) r over the fit holes' residuals
  int dof = 0;                 // rank of Cov(r): 3 N - 6 for lsq
  double variance_factor = 0;  // chi_square / dof (expected 1)
  double p_value = 0;          // P(chi2_dof >= chi_square): small = residuals larger than budgeted
};

struct BaseDetectionSummary {
  BaseMethod method = BaseMethod::kLeastSquares;
  Rigid3 actual_from_nominal = Rigid3::Identity();  // p_actual = C * p_nominal, base coordinates
  std::vector<std::string> fit_ids;                 // holes that determined C
  std::vector<HoleResidual> residuals;              // fit holes
  std::vector<HoleResidual> check_residuals;  // check holes (and unused holes of direct/two-hole)
  double rms_mm = 0, max_mm = 0;              // over fit residual norms
  double check_rms_mm = 0, check_max_mm = 0;  // over check residual norms (0 when none)
  std::vector<DistanceCheck> distances;       // all pairs of measured holes
  std::vector<std::string> warnings;          // conditioning and plausibility, plain language
  // The largest displacement C makes at a datum hole or program hole (nominal), and where:
  // what the plausibility gate judges (absent in results stored before it existed).
  std::optional<PointShift> part_shift;
  // 6x6 covariance of [tx, ty, tz (mm), rx, ry, rz (deg)], where the perturbation is
  // C' = [exp(r) | t] * C in base coordinates; present when hole_sigma_mm > 0.
  std::optional<Eigen::Matrix<double, 6, 6>> covariance;
  std::vector<TargetError> target_errors;  // one per options.targets_nominal
  // Each budget input's share of the predicted error at the worst program hole (largest
  // sigma_norm_mm); present with hole_covariance (or the one typed-in hole_sigma_mm line).
  std::vector<BudgetLine> budget;
  int budget_target = -1;  // index into target_errors of that hole
  std::optional<ResidualTest> residual_test;
  int ceres_iterations = 0;  // lsq + ceres_refine only
  // Holes excluded from every fit by the technician, against this frame (not judged).
  std::vector<HoleResidual> excluded_residuals;
};

// The part's nominal datum holes ("datum hole H1") and program holes ("program hole 2", counted
// from 1): where the plausibility gates judge a correction's displacement.
std::vector<NamedPoint> PartPoints(const HoleList& datum,
                                   const std::vector<Eigen::Vector3d>& program);

// Compensation frame actual_from_nominal from nominal and measured holes, matched by id.
// direct: P1, P2, P3 are the first three nominal holes; two-hole: P1, P2 are the first two and
// P1 needs a normal in both lists. Other holes become check residuals for those two methods.
Result<BaseDetectionSummary> DetectBase(const HoleList& nominal, const HoleList& measured,
                                        const BaseDetectionOptions& options);

}  // namespace drillcal
