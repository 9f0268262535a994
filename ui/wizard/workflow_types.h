#pragma once

// Value types the workflow controller hands from its worker thread to the GUI thread (copied
// through queued signals), and their Qt metatype declarations.
#include "core/basedetect/acceptance.h"
#include "core/export/frame_writer.h"
#include "core/workflow/procedure.h"
#include "core/workflow/session_restore.h"

#include <QMetaType>
#include <QString>

#include <memory>
#include <set>
#include <vector>

namespace drillcal::ui {

// The steps the controller runs, one at a time.
enum class WorkflowStep { kPosition, kDirection, kLaser, kBase, kExport };

// "position calibration", "direction calibration", "laser calibration and zero", "base
// detection", "export".
QString WorkflowStepName(WorkflowStep step);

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

// Base detection as the operator chose it: all datum holes (three-hole methods) or the first two
// (two-hole method).
enum class BaseChoice { kThreeHole, kTwoHole };

// Base detection and, on the virtual cell, the comparison with its truth
// (workflow::SimulationReportJson as JSON text; empty on a real cell).
struct BaseOutcome {
  workflow::BaseStepResult result;
  BaseChoice choice = BaseChoice::kThreeHole;
  std::vector<Eigen::Vector3d> program_holes;  // nominal program holes (robot base, mm)
  HoleList nominal_holes;                      // nominal datum holes used (robot base, mm)
  Rigid3 base_from_workpiece_nominal = Rigid3::Identity();  // BASE_DATA[n] nominal
  int base_index = 1;                                       // BASE_DATA[n]
  QString truth_report_json;
};

// What "Write to robot" did: the verified write's outcome, or why it failed.
struct RobotWriteReport {
  bool ok = false;
  robot_export::RobotWriteOutcome outcome;
  QString message;  // the device's or the gate's sentence when !ok; a summary when ok
};

// A session the controller opened: its file and what was already stored in it.
struct SessionInfo {
  QString path;
  bool resumed = false;
  std::shared_ptr<const workflow::RestoredSession> restored;  // set when resumed
};

}  // namespace drillcal::ui

Q_DECLARE_METATYPE(drillcal::ui::WorkflowStep)
Q_DECLARE_METATYPE(drillcal::ui::MotionRequest)
Q_DECLARE_METATYPE(drillcal::ui::LaserAndZeroResult)
Q_DECLARE_METATYPE(drillcal::ui::BaseOutcome)
Q_DECLARE_METATYPE(drillcal::ui::RobotWriteReport)
Q_DECLARE_METATYPE(drillcal::ui::SessionInfo)
Q_DECLARE_METATYPE(drillcal::workflow::PositionStepResult)
Q_DECLARE_METATYPE(drillcal::workflow::DirectionStepResult)
