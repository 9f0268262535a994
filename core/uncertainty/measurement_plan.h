#pragma once

// The measurement plan's predicted error at the program holes, before anything is measured
// (docs/UNCERTAINTY.md, "Plan for the tolerance"): the holes measured (which are fit holes, which
// check holes) and how often each is captured from an independent approach move, through the same
// budget (PropagateHoleBudget) and the same frame propagation (DetectBase's covariance) a measured
// run uses, at predicted captures of the nominal holes. Repeats reduce only the random inputs of
// a capture (detector, laser reading, robot position and orientation repeatability: variance / K);
// the calibration, the robot's absolute accuracy and the datum tolerance are common to the
// captures and stay.

#include "core/basedetect/base_detection.h"
#include "core/common/result.h"
#include "core/uncertainty/hole_budget.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace drillcal {

// The part's tolerance at the program holes when a cell declares none, mm (+/-, radial).
inline constexpr double kDefaultProgramHoleToleranceMm = 0.1;
// A plan meets the tolerance when every program hole is within it with this probability.
inline constexpr double kPlanConfidence = 0.99;
inline constexpr int kJointDraws = 20000;

// True for the budget inputs repeated captures average down (independent from capture to
// capture): detector, laser reading, robot position and orientation repeatability.
bool ReducedByRepeats(const std::string& budget_input);

struct PlanInput {
  HoleList datum;  // nominal datum holes with the plan's roles (fit / check); others left out
  // One predicted capture per datum hole, in `datum` order (ids equal; repeats are ignored, the
  // plan's repeat count sets them).
  std::vector<BudgetHole> captures;
  std::vector<Eigen::Vector3d> program;  // nominal program holes, base mm
  HeadCalibration head;
  RobotUncertainty robot;
  NominalUncertainty nominal;
  BaseMethod method = BaseMethod::kLeastSquares;
  double normal_sigma_deg = 0;  // two-hole: the measured normal's expected sigma and its dof
  double normal_dof = 0;
  double tolerance_mm = kDefaultProgramHoleToleranceMm;  // radial, at every program hole
  double program_form_sigma_mm = 0;  // the part's form at the program holes, 1 sigma per axis
};

struct PlanPrediction {
  int repeats = 1;  // captures per hole, each from an independent approach move
  std::vector<std::string> fit_ids, check_ids;
  std::vector<TargetError> program;  // per program hole (sigma, u, r95, r99, covariance)
  int worst = -1;                    // index of the largest u
  double worst_sigma_norm_mm = 0;    // u there (rms radial)
  double worst_radius95_mm = 0;      // the largest 95 % / 99 % radius over the program holes
  double worst_radius99_mm = 0;
  // Share of the variance at the worst program hole from the inputs repeats reduce (0..1).
  double random_share = 0;
  // P(every program hole within the tolerance), bounded from both sides by the per-hole Gaussian
  // probabilities: at least 1 - sum P(|e_h| > tol) (union bound), at most min_h P(|e_h| <= tol).
  double p_within_low = 0, p_within_high = 0;
  // The same probability of the joint Gaussian: the program holes' errors are the one frame
  // error's (e_h = dt + dr x t_h), drawn kJointDraws times from the frame's covariance with a fixed
  // seed. Absent when an error field (the robot's absolute gradient) adds a drill-point part the
  // frame does not carry; the union bound judges then.
  std::optional<double> p_within;
  double tolerance_mm = 0;
  // P(every program hole within the tolerance) >= kPlanConfidence: p_within, else p_within_low.
  bool meets_tolerance = false;
  std::vector<BudgetLine> budget;  // shares at the worst program hole
  int captures = 0;                // hole captures the plan takes (holes x repeats)
};

// The plan's prediction with `repeats` (>= 1) captures per hole. Error when the input is
// inconsistent (captures not matching the holes, too few fit holes for the method, ...).
Result<PlanPrediction> PredictPlan(const PlanInput& input, int repeats);

}  // namespace drillcal
