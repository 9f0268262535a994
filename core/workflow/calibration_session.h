#pragma once

// The state of ONE calibration session (3D Slicer's "Logic" object): the results of steps 1-4 as
// they were measured or restored, the step order, what re-running a step makes out of date, every
// base-detection run, and which of their frames may be exported or written to a robot. A new
// session starts from a new, empty object: nothing of an earlier session can be shown, exported or
// written (the object is the mechanism, not fields cleared by hand). Plain C++, no Qt.
#include "core/basedetect/acceptance.h"
#include "core/common/result.h"
#include "core/export/frame_writer.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/procedure.h"
#include "core/workflow/session_restore.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::workflow {

// Base detection as the operator chose it: all datum holes (three-hole methods: direct and least
// squares) or the first two (two-hole method).
enum class BaseChoice { kThreeHole, kTwoHole };
// "three-hole", "two-hole".
const char* BaseChoiceName(BaseChoice choice);
// The frame a choice exports by default: least squares (three-hole) or two-hole.
BaseMethod PrimaryMethod(BaseChoice choice);

// One base-detection run of the session, as stored.
struct BaseRun {
  int number = 0;  // 1, 2, ... in the order of the runs of this session
  BaseChoice choice = BaseChoice::kThreeHole;
  BaseStepResult result;
  HoleList nominal_holes;                      // the datum holes of this run (robot base, mm)
  std::vector<Eigen::Vector3d> program_holes;  // nominal program holes (robot base, mm)
  Rigid3 base_from_workpiece_nominal = Rigid3::Identity();  // BASE_DATA[n] nominal
  int base_index = 1;                                       // BASE_DATA[n]
  std::string stored_utc;                                   // when it was stored (ISO 8601)
  std::map<BaseMethod, std::int64_t> result_ids;            // session result id per method
  bool outdated = false;  // the head calibration changed after this run: not exportable
  // A re-solve of an earlier run (a datum hole re-measured, excluded or included again): the run
  // it was made from (0: measured as a whole) and what changed ("P2 re-measured: burr on the
  // edge"). Excluded holes are in result.excluded.
  int derived_from = 0;
  std::string change;
  // A run of one compensation zone (issue 15 item 6): its index into cfg().zones and its name
  // (-1 and empty: the whole part). Its holes, program holes, base index and nominal base are the
  // zone's (ZoneConfig).
  int zone = -1;
  std::string zone_name;
};

// How a base run came about, when it is a re-solve of another one.
struct BaseRunOrigin {
  int derived_from = 0;
  std::string change;
  int zone = -1;  // the zone of the run (-1: the whole part)
};

// Names one frame of the session: a method's result of one run.
struct FrameRef {
  int run = 0;
  BaseMethod method = BaseMethod::kLeastSquares;
  bool operator==(const FrameRef& o) const { return run == o.run && method == o.method; }
};

// A frame that may be exported: solved, stored in this session's file, not out of date.
struct ExportCandidate {
  FrameRef ref;
  BaseChoice choice = BaseChoice::kThreeHole;
  std::string session_path;  // the session file that stores it
  std::int64_t result_id = 0;
  std::string stored_utc;
  Acceptance acceptance;  // the frame's own verdict (base-detection gate)
  Rigid3 actual_from_nominal = Rigid3::Identity();
  Rigid3 base_from_workpiece_nominal = Rigid3::Identity();
  int base_index = 1;
  std::string zone;  // the compensation zone the frame is of (empty: the whole part)
  std::vector<NamedPoint> part_points;  // where the plausibility gate judges the correction
  // The frame's predicted error at the program holes, labelled as everywhere else ("predicted
  // error at the 12 program holes up to 0.0209 mm rms radial, 95 % within 0.0348 mm"); empty
  // when the frame has no program holes.
  std::string predicted;
  // "run 2, least squares (three-hole), zone 'mid', stored 2026-12-17T10:31:02Z, result 17, verdict
  // GREEN" and, when known, "; predicted error ...".
  std::string Describe() const;
};

class CalibrationSession {
 public:
  // A new session in `path` measured with `cfg` (the limits in `cfg` are those in use).
  CalibrationSession(std::string path, CellConfig cfg);
  // A resumed session: what `restored` holds (the cell configuration it was run with, else
  // `fallback`).
  static CalibrationSession Resumed(std::string path, const RestoredSession& restored,
                                    const CellConfig& fallback);

  const std::string& path() const { return path_; }
  const CellConfig& cfg() const { return cfg_; }
  // The acceptance limits this session uses (also stored with every result).
  const BaseAcceptanceLimits& limits() const { return cfg_.limits; }

  const std::optional<PositionStepResult>& position() const { return position_; }
  const std::optional<DirectionStepResult>& direction() const { return direction_; }
  const std::optional<LaserStepResult>& laser() const { return laser_; }
  const std::optional<LaserZeroStepResult>& zero() const { return zero_; }
  const std::vector<BaseRun>& base_runs() const { return runs_; }

  // Step order: Ok when `step` can run now, else what has to be done first.
  Status CanRun(session::Step step) const;

  // A completed step. Re-running a calibration step makes what depended on it out of date:
  // position -> direction and every base run; direction or laser -> every base run.
  void SetPosition(PositionStepResult r);
  void SetDirection(DirectionStepResult r);
  void SetLaser(LaserStepResult laser, LaserZeroStepResult zero);

  // The head calibration base detection uses: assembled from steps 1-3 of this session, or the
  // one a resumed session stored; nullopt when steps 1-3 are not complete.
  std::optional<HeadCalibration> Head() const;
  // Steps 1-3 of this session with `run`'s result, as one whole procedure (what the virtual cell's
  // truth report compares); nullopt when steps 1-3 were not all measured in this session.
  std::optional<ProcedureRun> ProcedureRunOf(const BaseRun& run) const;
  // The cell configuration of a base-detection run with `choice` (two-hole: the first two
  // datum holes).
  CellConfig BaseConfig(BaseChoice choice) const;
  // The cell configuration base run `run` was measured and is re-solved with: BaseConfig of its
  // choice, or its zone's (ZoneConfig; the whole cell's when the zone is gone from cfg()).
  CellConfig RunConfig(const BaseRun& run) const;
  // The newest exportable run of each zone of cfg() (in the zones' order), nullptr for a zone
  // without one: what "write every zone" exports. Empty without zones.
  std::vector<const BaseRun*> NewestZoneRuns() const;

  // A resumed, interrupted step 4: the datum holes it had measured (with their measurement ids)
  // and the ids of the head calibration and nominal holes stored with them. The next base run keeps
  // them while the head calibration is the one they were measured with; re-running step 1, 2 or 3
  // or storing a base run drops them.
  const std::vector<DatumMeasurement>& kept_holes() const { return kept_holes_; }
  const std::vector<std::int64_t>& kept_input_ids() const { return kept_input_ids_; }
  // Why kept holes were dropped on resuming (empty when none were or they are kept).
  const std::string& kept_holes_note() const { return kept_holes_note_; }
  // What the operator is told on resuming: "Datum holes P1, P2 were measured before the
  // interruption and are kept; measuring continues with P3, P4.", the note, or empty.
  std::string KeptHolesSummary() const;

  // Adds a stored base-detection run (result ids from StoreBase) and returns it.
  const BaseRun& AddBaseRun(BaseChoice choice, BaseStepResult result,
                            std::map<BaseMethod, std::int64_t> result_ids, std::string stored_utc,
                            BaseRunOrigin origin = {});
  // Run `number` (1, 2, ...), or nullptr.
  const BaseRun* Run(int number) const;

  // Every frame that may be exported, newest run first.
  std::vector<ExportCandidate> ExportCandidates() const;
  // `ref` when it is exportable (stored in this session, not out of date).
  std::optional<ExportCandidate> Candidate(const FrameRef& ref) const;
  // The default frame to export: the best verdict, then least squares over direct over
  // two-hole, then the newest run.
  std::optional<ExportCandidate> DefaultExport() const;

  // The robot write of frame `ref`, asked for by a screen that shows session `session_path`:
  // refused (kRefused, "Nothing was written: ...") unless that is this session's file and `ref`
  // one of its export candidates, whatever the screen shows. The request carries the frame, its
  // verdict and description, this session's plausibility limits, `gate_override` and `who`.
  Result<robot_export::RobotWriteRequest> RobotWriteRequestFor(
      const std::string& session_path, const FrameRef& ref,
      const std::optional<robot_export::Override>& gate_override, const std::string& who) const;

 private:
  void MarkRunsOutdated();
  void DropKeptHoles();

  std::string path_;
  CellConfig cfg_;
  std::optional<PositionStepResult> position_;
  std::optional<DirectionStepResult> direction_;
  std::optional<LaserStepResult> laser_;
  std::optional<LaserZeroStepResult> zero_;
  std::optional<HeadCalibration> restored_head_;  // a resumed session's stored head calibration
  std::vector<BaseRun> runs_;
  std::vector<DatumMeasurement> kept_holes_;
  std::vector<std::int64_t> kept_input_ids_;
  std::string kept_holes_note_;
};

}  // namespace drillcal::workflow
