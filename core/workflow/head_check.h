#pragma once

// The shift check of the measuring head (issue 15 item 5, docs/UNCERTAINTY.md "Head check"): a
// plate capture at the taught plate pose and the laser zero readings, measured through the same
// procedure steps as steps 1 and 3b (RunPositionCalibration, RunLaserZero), compared with the
// calibration in use. Every quantity is judged against a limit from the two sigmas that were
// measured (the calibration's and the check's own), never a typed-in number. Each check is stored
// as a session file of its own kind in the sessions folder (docs/SESSIONS.md "Head checks") and
// trended per cell with a control chart (core/uncertainty/control_chart.h).
#include "core/common/result.h"
#include "core/session/session_library.h"
#include "core/uncertainty/control_chart.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/cell_io.h"
#include "core/workflow/procedure.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace drillcal::workflow {

// A one-dimensional drift is beyond its limit when |d| > k * sqrt(s_cal^2 + s_check^2): k = 3
// (0.27 % false alarms for a Gaussian difference). The spindle offset is a 2D vector with the same
// per-axis sigma on both axes: its radial drift is judged at the radius that a 2D Gaussian exceeds
// as rarely, sqrt(-2 ln 0.0027) = 3.44 sigma.
inline constexpr double kHeadCheckK = 3.0;
inline constexpr double kHeadCheckRadialK = 3.44;

// The device_config key that marks a session file as a head check, and its value.
inline constexpr const char* kSessionKindKey = "session_kind";
inline constexpr const char* kHeadCheckKind = "head_check";

// The calibration the check compares with: the head calibration in use and what its step 1 saw of
// the plate at the taught plate pose.
struct HeadCheckReference {
  HeadCalibration head;  // values and their uncertainty (HeadUncertainty)
  // Step 1's plate rotation in the view and its standard uncertainty (the plate fit and the
  // robot's turn about the approach axis at that pose): the camera rotation is checked through it.
  double plate_rotation_deg = 0;
  double plate_rotation_sigma_deg = 0;
  std::string session_path, session_uuid;  // where the calibration is stored (empty: not stored)
  // When the calibration measured each quantity (ISO 8601 UTC, empty: not known): step 1 (pixel
  // scale, spindle offset), step 2 (camera rotation), step 3b (laser zero).
  std::string position_utc, direction_utc, laser_zero_utc;
};

// The reference of a calibration measured now (times empty).
HeadCheckReference HeadCheckReferenceOf(const CellConfig& cfg, const PositionStepResult& pos,
                                        const HeadCalibration& head);
// The calibration stored in session `path` (its steps 1-3b restored; `fallback` when it stores no
// cell configuration). kNotFound when it holds no complete head calibration; kInvalidArgument for
// a head-check file.
Result<HeadCheckReference> HeadCheckReferenceFromSession(const std::string& path,
                                                         const CellConfig& fallback);
// The newest session in `folder` of cell `cell` (exact name) that holds steps 1-3b (not a head
// check): the calibration in use when none is named. kNotFound when there is none.
Result<std::string> NewestCalibrationSession(const std::string& folder, const std::string& cell);

// The standard uncertainty (deg) of a plate rotation measured by step 1: the plate fit's (hole
// residuals over the holes' spread about their centroid) with the robot's declared turn about the
// approach axis at the pose.
double PlateRotationSigmaDeg(const CellConfig& cfg, const PositionCalibrationSummary& pos);

// What the check measured.
struct HeadCheckMeasurement {
  PositionStepResult position;  // the plate capture at the taught plate pose
  LaserZeroStepResult zero;     // the laser zero readings there
  double duration_s = 0;        // on the cell's clock (clock: "modelled" or "wall")
  std::string clock;
};
// Steps 1 and 3b's measuring part (RunPositionCalibration, RunLaserZero) through `io`; the raw
// measurements go to `sink` as steps 1 and 3b record them.
Result<HeadCheckMeasurement> MeasureHeadCheck(CellIo& io, const CellConfig& cfg,
                                              MeasurementSink& sink);

enum class DriftVerdict { kWithin, kDrift, kNotJudged };
// "within", "drift", "not judged"; and back.
const char* DriftVerdictName(DriftVerdict v);

// One quantity of the check against the calibration.
struct QuantityDrift {
  std::string quantity;                 // kQuantity* below
  std::string unit;                     // "px/mm", "mm", "deg"
  double calibrated = 0, measured = 0;  // spindle offset: the radius |offset|
  double drift = 0;                     // measured - calibrated (spindle: radial |d|)
  Eigen::Vector2d drift_xy = Eigen::Vector2d::Zero();  // spindle offset only, visual mm
  double sigma_calibration = 0, sigma_check = 0;       // standard uncertainties, same unit
  double k = kHeadCheckK;
  double limit = 0;  // k * sqrt(sigma_calibration^2 + sigma_check^2)
  DriftVerdict verdict = DriftVerdict::kNotJudged;
  std::string reason;  // one sentence with the numbers
};
inline constexpr const char* kQuantityPixelScale = "px_per_mm";
inline constexpr const char* kQuantitySpindle = "spindle_offset";
inline constexpr const char* kQuantityCameraRotation = "camera_rotation";
inline constexpr const char* kQuantityLaserZero = "laser_zero";

struct HeadCheckResult {
  std::vector<QuantityDrift> quantities;  // pixel scale, spindle offset, camera rotation, s_z0
  DriftVerdict verdict = DriftVerdict::kNotJudged;  // drift if any, within if all are
  std::string summary;  // "head check: drift of camera rotation (...)" / "... within the limits"
  // The measured values the trend charts (per cell): pixel scale, spindle offset (visual mm),
  // plate rotation in the view, laser zero.
  double px_per_mm = 0;
  Eigen::Vector2d spindle_mm = Eigen::Vector2d::Zero();
  double plate_rotation_deg = 0;
  double laser_zero_mm = 0;
  double duration_s = 0;
  std::string clock;
  // The calibration compared with.
  std::string reference_path, reference_uuid;
  const QuantityDrift* Find(const std::string& quantity) const;
};
// Compares `m` with `ref`. A quantity whose sigmas are not both known (a calibration stored before
// the budget) or whose values are not finite is not judged (reason says which); no limit is made
// up for it.
HeadCheckResult CompareHeadCheck(const HeadCheckReference& ref, const HeadCheckMeasurement& m,
                                 const CellConfig& cfg);

// The JSON forms (core/codec field tables, in head_check.cpp).
void to_json(nlohmann::json& j, const DriftVerdict& v);
void from_json(const nlohmann::json& j, DriftVerdict& v);
void to_json(nlohmann::json& j, const QuantityDrift& v);
void from_json(const nlohmann::json& j, QuantityDrift& v);
void to_json(nlohmann::json& j, const HeadCheckResult& v);
void from_json(const nlohmann::json& j, HeadCheckResult& v);
nlohmann::json HeadCheckResultToJson(const HeadCheckResult& r);
Result<HeadCheckResult> HeadCheckResultFromJson(const nlohmann::json& j);

// Where a head check is stored and by whom.
struct HeadCheckRequest {
  std::string folder;  // the sessions folder (created when missing)
  std::string cell;    // the cell's name, as its calibration sessions are filed
  std::string operator_name = "operator";
  nlohmann::json device_config = nlohmann::json::object();  // what the session records of the cell
};
struct HeadCheckRun {
  std::string path;  // the head-check session file
  HeadCheckMeasurement measurement;
  HeadCheckResult result;
};
// Measures the check through `io` into a new head-check session file in request.folder and stores
// the comparison with `ref` (an audit entry with details {"head_check": ...}). A check that fails
// half way (a device, the plate not recognised) keeps its file with what it measured and an audit
// entry saying why; the error names the file.
Result<HeadCheckRun> RunHeadCheck(CellIo& io, const CellConfig& cfg, const HeadCheckReference& ref,
                                  const HeadCheckRequest& request);

// One stored head check as read back.
struct StoredHeadCheck {
  std::string path, cell, operator_name;
  std::string checked_utc;  // when its verdict was stored (else when the file was created)
  bool complete = false;    // false: the check did not finish (error says why)
  std::string error;
  HeadCheckResult result;  // when complete
};
// True for the device_config of a head-check session file.
bool IsHeadCheckSession(const nlohmann::json& device_config);
// The head checks of cell `cell` (exact name; empty: of every cell) in `folder` (not its
// sub-folders), oldest first.
// Files that are not head checks are skipped; a head check that cannot be read is listed as not
// complete with the reason. kIo when `folder` is not a folder.
Result<std::vector<StoredHeadCheck>> ListHeadChecks(const std::string& folder,
                                                    const std::string& cell);

// Marks the head checks among `rows` (a ListSessions listing of `folder`): kind "head check",
// verdict green (within its limits) / amber (not judged) / red (drifted) or none (did not finish),
// summary the check's one-line result or why it did not finish. Rows of other sessions unchanged.
void AnnotateHeadChecks(const std::string& folder, std::vector<session::SessionListing>* rows);

// The trend of a cell's head checks: one control chart per measured value over the complete
// checks (oldest first).
struct HeadCheckSeries {
  std::string key;    // "px_per_mm", "spindle_x_mm", "spindle_y_mm", "plate_rotation_deg",
                      // "laser_zero_mm"
  std::string title;  // "pixel scale (px/mm)"
  ControlChart chart;
};
struct HeadCheckTrend {
  std::vector<StoredHeadCheck> checks;      // the complete checks: the charts' points
  std::vector<StoredHeadCheck> incomplete;  // listed, not charted
  std::vector<HeadCheckSeries> series;
};
Result<HeadCheckTrend> TrendOfHeadChecks(const std::vector<StoredHeadCheck>& stored);

}  // namespace drillcal::workflow
