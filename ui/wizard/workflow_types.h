#pragma once

// Value types the workflow controller hands from its worker thread to the GUI thread (copied
// through queued signals), and their Qt metatype declarations.
#include "core/basedetect/acceptance.h"
#include "core/export/frame_writer.h"
#include "core/workflow/calibration_session.h"
#include "core/workflow/hole_review.h"
#include "core/workflow/procedure.h"
#include "core/workflow/session_restore.h"
#include "core/workflow/step_attempt.h"
#include "core/workflow/zone_write.h"
#include "ui/device_status_bar.h"

#include <QMetaType>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>
#include <set>
#include <vector>

namespace drillcal::ui {

// The controller runs one session::Step at a time (laser calibration runs laser zero too).
// Its name in sentences, from the step table (session::InfoOf): "position calibration", ...,
// "laser calibration and zero" (the operator's step 3), "base detection", "export".
QString WorkflowStepName(session::Step step);

// A motion the worker wants to make, shown to the operator before the robot moves.
struct MotionRequest {
  std::vector<XyzAbc> targets;  // TCP targets base_from_tool (mm, deg), visited in order
  XyzAbc start;                 // TCP pose when the motion was proposed
  double velocity_mm_s = 0;     // path velocity
  double largest_step_mm = 0;   // longest straight segment, mm
  QString why;                  // what the move is for
  bool virtual_cell = false;    // the robot is the virtual cell's simulator
};

// The operator's answer to a MotionRequest.
struct MotionAnswer {
  bool move = false;  // "Move" (false: "Cancel")
  bool confirm_rest_of_step =
      false;  // virtual cell only: confirm the remaining motions of the step
};

// Laser calibration and laser zero, run together as step 3.
struct LaserAndZeroResult {
  workflow::LaserStepResult laser;
  workflow::LaserZeroStepResult zero;
};

// Base detection as the operator chose it (workflow::BaseChoice: three-hole or two-hole).
using BaseChoice = workflow::BaseChoice;

// One base-detection run of the session and, on the virtual cell, the comparison with its truth
// (workflow::SimulationReportJson as JSON text; empty on a real cell).
// One compensation zone's newest run, as the base page draws it beside the others.
struct ZoneOutcome {
  QString name;
  int base_index = 0;
  bool current = false;  // the zone of the outcome it is part of
  HoleList nominal;      // its datum holes (robot base, mm)
  HoleList measured;     // where they were measured (robot base, mm; roles from nominal)
  // The zone overview: its datum holes (the cell's zone, in measuring order), whether it has a
  // current run, that run's number and, of the zone's method, the frame's verdict and its predicted
  // error at the zone's program holes (worst rms radial and worst 95 % radius, mm).
  QStringList datum_ids;
  bool measured_now = false;
  int run = 0;
  BaseMethod method = BaseMethod::kLeastSquares;
  std::optional<Acceptance> verdict;
  int program_holes = 0;
  std::optional<double> worst_sigma_mm, worst_radius95_mm;
};

struct BaseOutcome {
  int run = 0;  // workflow::BaseRun::number in its session
  // A run of one compensation zone: its name (empty: the whole part) and every zone's newest run
  // so far (in the zones' order).
  QString zone;
  std::vector<ZoneOutcome> zones;
  workflow::BaseStepResult result;
  BaseChoice choice = BaseChoice::kThreeHole;
  std::vector<Eigen::Vector3d> program_holes;  // nominal program holes (robot base, mm)
  HoleList nominal_holes;                      // nominal datum holes used (robot base, mm)
  Rigid3 base_from_workpiece_nominal = Rigid3::Identity();  // BASE_DATA[n] nominal
  int base_index = 1;                                       // BASE_DATA[n]
  QString stored_utc;                                       // when the run was stored
  QString truth_report_json;
  // Its datum holes, most suspect first (workflow::ReviewHoles).
  std::vector<workflow::HoleReview> review;
  // A re-solve (a hole re-measured, excluded or included): what changed, the run it was made from
  // and that run's result, shown side by side, and the comparison in words (CompareRuns).
  QString change;
  int before_run = 0;
  std::optional<workflow::BaseStepResult> before;
  QString comparison;
};

// A technician's change to a stored base run from the base page.
struct HoleEdit {
  enum class Kind { kRemeasure, kExclude, kInclude };
  Kind kind = Kind::kRemeasure;
  int run = 0;
  QString hole;
  QString why;
  // Exclude and include: the engineer who signed it (auth::AuditName); empty for a re-measure
  // (the session's operator).
  QString by;
};

// What the open session holds, as the worker's workflow::CalibrationSession sees it: which
// calibration results are current, which base runs are out of date, and the frames that may be
// exported (only frames stored in this session's file).
struct SessionSnapshot {
  QString path;  // the session file (empty: no session open)
  bool position = false, direction = false, laser = false;  // steps 1-3 have a current result
  std::vector<int> outdated_runs;                   // base runs the head calibration outdated
  std::vector<workflow::ExportCandidate> frames;    // exportable frames, newest run first
  std::optional<workflow::FrameRef> default_frame;  // best verdict, then least squares
  // Steps 1-3 current: the cell configuration and head calibration step 4 will use (the base
  // page's plan is predicted from them, no file is read in the GUI thread).
  std::optional<workflow::CellConfig> plan_config;
  std::optional<HeadCalibration> plan_head;
  // Every planned step is completed (the export saved or written): the session may be finished.
  bool complete = false;
};

// "Write to robot" as the GUI asks for it: which stored frame of which session. The worker
// writes only a frame of ITS open session, rebuilt from its own state.
struct RobotWriteOrder {
  QString session_path;
  workflow::FrameRef frame;
  std::optional<robot_export::Override> gate_override;  // an engineer's override of the gate
};

// What "Write to robot" did: the verified write's outcome, or why it failed.
struct RobotWriteReport {
  bool ok = false;
  bool gate_refused = false;  // the plausibility gate refused (an engineer may override)
  bool cancelled = false;     // the operator cancelled in the confirmation
  workflow::FrameRef frame;
  Acceptance verdict;  // the export verdict (the frame's combined with the gate's)
  robot_export::RobotWriteOutcome outcome;
  QString message;  // the device's or the gate's sentence when !ok; a summary when ok
};

// "Write every zone" as the GUI asks for it: the newest frame of every zone of the session shown.
struct ZoneWriteOrder {
  QString session_path;
  std::optional<robot_export::Override> gate_override;  // an engineer's override of the gate
};

// What "Write every zone" did: per zone its base, the value before, the value written and the
// read-back (when written), and the overall outcome.
struct ZoneWriteReport {
  bool ok = false;
  bool gate_refused = false;
  bool cancelled = false;
  QString target;                              // the controller written to
  std::vector<workflow::ZoneWriteLine> zones;  // every zone, in the zones' order
  QString
      message;  // why it stopped (names the zone that failed and the zones written) or a summary
};

// Where the robot is after a step stopped part-way, against where the step started.
using RobotPosition = workflow::RobotAwayFromStart;

// One check of the Test devices page (and of the pre-flight at session start).
struct DeviceCheck {
  DeviceKind kind = DeviceKind::kRobot;
  QString label;  // the device ("KUKA controller 127.0.0.1:7000")
  QString what;   // what was read ("$BASE = robot base")
  QString value;  // what it got, or the error
  bool ok = false;
  bool blocking = false;  // a failure that keeps a session from starting
  QString advice;         // what to do when it is not ok
};
struct DeviceTestReport {
  QString error;  // the cell could not be connected at all (then no checks)
  std::vector<DeviceCheck> checks;
};

// A session the controller opened: its file and what was already stored in it.
struct SessionInfo {
  QString path;
  bool resumed = false;
  std::shared_ptr<const workflow::RestoredSession> restored;  // set when resumed
  std::optional<BaseOutcome> base;  // a resumed session's stored base detection (its run 1)
  // The pre-flight's notes (checks that failed without keeping the session from starting, e.g.
  // "BASE_DATA[1] ... far from the nominal base"), each with what to check.
  QStringList notes;
  // A resumed step 4: which datum holes it keeps (CalibrationSession::KeptHolesSummary), or empty.
  QString kept_holes;
};

// The outcome shown for a stored base-detection run.
BaseOutcome OutcomeOf(const workflow::BaseRun& run);

// A shift check of the measuring head as the start page shows it.
struct HeadCheckReport {
  QString error;  // it did not run or stopped (then nothing else is set)
  bool judged = false;
  bool drift = false;
  QString summary;    // the check's one-line verdict
  QStringList lines;  // one sentence per quantity, with its numbers and limit
  QString path;       // the head-check session file
};

}  // namespace drillcal::ui

Q_DECLARE_METATYPE(drillcal::session::Step)
Q_DECLARE_METATYPE(drillcal::ui::HoleEdit)
Q_DECLARE_METATYPE(drillcal::ui::MotionRequest)
Q_DECLARE_METATYPE(drillcal::ui::LaserAndZeroResult)
Q_DECLARE_METATYPE(drillcal::ui::BaseOutcome)
Q_DECLARE_METATYPE(drillcal::ui::RobotWriteReport)
Q_DECLARE_METATYPE(drillcal::ui::ZoneWriteReport)
Q_DECLARE_METATYPE(drillcal::ui::SessionSnapshot)
Q_DECLARE_METATYPE(drillcal::ui::RobotPosition)
Q_DECLARE_METATYPE(drillcal::ui::DeviceTestReport)
Q_DECLARE_METATYPE(drillcal::ui::SessionInfo)
Q_DECLARE_METATYPE(drillcal::workflow::PositionStepResult)
Q_DECLARE_METATYPE(drillcal::workflow::DirectionStepResult)
