#pragma once

#include "core/basedetect/acceptance.h"
#include "core/basedetect/base_detection.h"
#include "core/calibration/calibration.h"
#include "core/model/measurement_model.h"
#include "core/uncertainty/hole_budget.h"
#include "core/uncertainty/measurement_plan.h"
#include "core/vision/hole_detector.h"
#include "core/vision/plate_recognition.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/cell_io.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::workflow {

// One camera frame with the pose it was taken at and what the detector found in it.
struct Capture {
  XyzAbc base_from_tool;
  cv::Mat image;
  HoleDetectionSummary detection;
};

// Step 1: position calibration (pixel scale and spindle position in visual coordinates).
struct PositionStepResult {
  Capture capture;
  PlateIdentification identification;
  PlateScaleSummary scale;
  PositionCalibrationSummary position;
  Acceptance acceptance;
};
Result<PositionStepResult> RunPositionCalibration(CellIo& io, const CellConfig& cfg,
                                                  MeasurementSink& sink);

// Step 2: direction calibration (camera rotation theta); needs step 1.
struct DirectionStepResult {
  std::vector<DirectionMove> moves;  // the plate moves, then the spindle-hole sighting
  bool sighting_used = false;
  DirectionCalibrationSummary summary;     // all moves together
  DirectionCalibrationSummary plate_only;  // the paper's method: short plate moves only
  Acceptance acceptance;
};
Result<DirectionStepResult> RunDirectionCalibration(CellIo& io, const CellConfig& cfg,
                                                    const PositionStepResult& pos,
                                                    MeasurementSink& sink);

// Step 3: laser beam angle from the gauge series.
struct LaserStepResult {
  std::vector<double> heights_mm, readings_mm;
  LaserCalibrationSummary summary;
  Acceptance acceptance;
};
Result<LaserStepResult> RunLaserCalibration(CellIo& io, const CellConfig& cfg,
                                            MeasurementSink& sink);

// Step 3b: laser zero at the safety height over the plate.
struct LaserZeroStepResult {
  std::vector<double> readings_mm;
  LaserZeroSummary summary;
  Acceptance acceptance;
};
Result<LaserZeroStepResult> RunLaserZero(CellIo& io, const CellConfig& cfg, MeasurementSink& sink);

// The head calibration assembled from steps 1-3b.
HeadCalibration AssembleHeadCalibration(const CellConfig& cfg, const PositionStepResult& pos,
                                        const DirectionStepResult& dir,
                                        const LaserStepResult& laser,
                                        const LaserZeroStepResult& zero);

// The standard uncertainties of that calibration (the budget's common inputs): each step's own
// sigma, combined with the robot's declared scatter at the poses the step measured from.
HeadUncertainty AssembleHeadUncertainty(const CellConfig& cfg, const PositionStepResult& pos,
                                        const DirectionStepResult& dir,
                                        const LaserStepResult& laser,
                                        const LaserZeroStepResult& zero);

// Step 4: a further capture of a datum hole from an independent approach move (repeats_per_hole
// > 1: the robot lifts to the clearance height and comes down again to the centred pose), stored
// as its own hole observation (HoleCapture::repeat_of the hole's first capture).
struct DatumRepeat {
  HoleObservation observation;
  double pixel_sigma_px = 0;
  double laser_sigma_mm = 0;
  std::int64_t measurement_id = 0;  // its stored hole observation (0: not stored)
};

// Step 4: one datum hole measured (search, centring, final capture, laser).
struct DatumMeasurement {
  std::string id;
  HoleObservation observation;  // final pixel, averaged laser reading, robot pose
  Eigen::Vector3d p_base = Eigen::Vector3d::Zero();  // HoleInBase(observation)
  std::optional<Eigen::Vector3d> normal;  // measured surface normal (P1 of the two-hole method)
  double normal_sigma_deg = 0;            // its 1-sigma uncertainty from the laser plane fit
  double laser_sigma_mm = 0;              // standard uncertainty of the averaged laser reading
  DetectedHole detected;
  cv::Mat image;
  int search_positions = 0;  // images taken before the hole was found
  int centring_moves = 0;
  std::int64_t measurement_id = 0;  // its stored hole observation (0: not stored)
  std::int64_t supersedes = 0;      // a re-measurement: the observation it replaces
  // The further captures of this hole (repeats_per_hole - 1 of them); with any, p_base is the
  // mean of HoleInBase over the first capture (observation) and these, and the budget gives
  // that mean's covariance (the random inputs / K).
  std::vector<DatumRepeat> repeats;
};
// The measured datum holes as holes (id, p_base, measured normal; the role of the same id in
// `nominal`, else Hole's default): what the solver and the 3D view take.
HoleList MeasuredHoles(const std::vector<DatumMeasurement>& holes, const HoleList& nominal = {});
// Where a datum hole's captures put it: HoleInBase of its observation, or the mean over it and
// its repeats.
Eigen::Vector3d DatumHoleInBase(const DatumMeasurement& d, const HeadCalibration& cal);
// MeasureDatumHole reaches the hole through the clearance height (and `via`, the cell's via poses
// for the first hole after the plate); search, centring and normal probes then move at the
// measuring height.
// Where the procedure expects a datum hole, from the holes measured so far (translation from one,
// rigid fit from three).
Eigen::Vector3d PredictHole(const Hole& nominal, const CellConfig& cfg,
                            const std::vector<DatumMeasurement>& done);
// `supersedes`: the stored observation this one replaces (a re-measurement; 0: none) and why.
Result<DatumMeasurement> MeasureDatumHole(CellIo& io, const CellConfig& cfg,
                                          const HeadCalibration& cal, const Hole& nominal,
                                          const Eigen::Vector3d& expected_base, bool measure_normal,
                                          MeasurementSink& sink,
                                          const std::vector<XyzAbc>& via = {},
                                          std::int64_t supersedes = 0, const std::string& why = {});

// Step 4 complete: every datum hole, then the compensation frame by each method.
struct BaseStepResult {
  HeadCalibration head;
  std::vector<DatumMeasurement> holes;
  std::map<BaseMethod, BaseDetectionSummary> frames;
  std::map<BaseMethod, Acceptance> acceptance;
  std::map<BaseMethod, std::string> errors;  // a method that could not run, and why
  // What each frame was solved with (the hole and normal uncertainties actually used) and judged
  // by: stored with every result, so a re-solve of the stored session gives the same verdict.
  std::map<BaseMethod, BaseDetectionOptions> options;
  BaseAcceptanceLimits limits;
  std::string budget_note;  // why the budget could not be used (empty when it was)
  // Datum holes the technician excluded (id -> reason): measured and kept in `holes`, used by no
  // frame; each frame's excluded_residuals says where they lie against it.
  std::map<std::string, std::string> excluded;
};
// From this many fit holes on, step 4's least-squares frame uses the robust (Huber) loss.
inline constexpr int kRobustFitMinHoles = 5;
// Solves every method from measured holes (also used to re-solve a stored session), leaving out
// the holes in result->excluded.
void SolveAllMethods(const CellConfig& cfg, BaseStepResult* result);
// `measured` (a resumed step 4): datum holes of cfg already measured and stored with this head
// calibration; they are used as they are (not measured again) and `sink` gets their progress. With
// any, the head calibration and nominal holes are not recorded again (the stored ones are theirs).
Result<BaseStepResult> RunBaseDetection(CellIo& io, const CellConfig& cfg,
                                        const HeadCalibration& cal, MeasurementSink& sink,
                                        const std::vector<DatumMeasurement>& measured = {});

// The measurement plan of step 4 before it is measured (docs/UNCERTAINTY.md, "Plan for the
// tolerance"): the predicted error at the program holes for the cell's datum holes and roles with
// `repeats` captures per hole, through the budget with `cal` (the head calibration step 4 will
// use) and the cell's declared robot; against cfg.program_hole_tolerance_mm. The captures are
// predicted at each nominal hole's measuring pose (hole in the image centre, the laser at the
// safety height), the detector at `pixel_sigma_px` per axis.
inline constexpr double kPlanPixelSigmaPx = 0.05;
Result<PlanPrediction> PredictBasePlan(const CellConfig& cfg, const HeadCalibration& cal,
                                       int repeats, BaseMethod method = BaseMethod::kLeastSquares,
                                       double pixel_sigma_px = kPlanPixelSigmaPx);
// The plan and its two options: one repeat more, and each check hole made a fit hole (one
// prediction per check hole, then all of them together when there are several).
struct BasePlanOptions {
  PlanPrediction chosen;
  std::optional<PlanPrediction> one_more_repeat;
  struct MoreHoles {
    std::vector<std::string> added;  // check holes made fit holes
    PlanPrediction prediction;
  };
  std::vector<MoreHoles> more_holes;
  // The smallest repeats (up to kMaxRepeatsPerHole) with which the chosen holes meet the
  // tolerance (0: none does).
  int repeats_to_meet = 0;
};
Result<BasePlanOptions> PredictBasePlanOptions(const CellConfig& cfg, const HeadCalibration& cal,
                                               int repeats,
                                               BaseMethod method = BaseMethod::kLeastSquares);

// Everything one run of the whole procedure produced (SessionRunner::RunAll).
struct ProcedureRun {
  PositionStepResult position;
  DirectionStepResult direction;
  LaserStepResult laser;
  LaserZeroStepResult zero;
  HeadCalibration head;
  BaseStepResult base;  // the whole part's (empty with zones)
  // A cell with compensation zones: each zone's step 4, in the zones' order.
  struct Zone {
    int index = 0;
    std::string name;
    BaseStepResult base;
  };
  std::vector<Zone> zones;
};

// The measuring pose for a point on the part: camera axis through `p_base`, approach along
// `approach_base` (into the part), the surface at the safety height, head X along `x_hint_base`.
XyzAbc MeasurePose(const Eigen::Vector3d& p_base, const Eigen::Vector3d& approach_base,
                   const Eigen::Vector3d& x_hint_base, const HeadCalibration& cal);

// What a move to the taught plate pose is for, in the words every screen uses: "<what>: to the
// taught plate pose (spindle axis over the plate's spindle centre hole, pressure foot at the 45 mm
// safety height above the plate)".
std::string TaughtPlatePoseWhy(const std::string& what, const CellConfig& cfg);

// A pose moved by `d_head` (mm) in the head frame of `pose`.
XyzAbc OffsetInHead(const XyzAbc& pose, const Eigen::Vector3d& d_head, ToolApproachAxis axis);

}  // namespace drillcal::workflow
