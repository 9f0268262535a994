#pragma once

// Runs the steps of ONE calibration session and records them (3D Slicer's Logic, the part that
// acts): checks the step order (CalibrationSession::CanRun), marks the step started in the session
// file, measures through a CellIo, stores the result with the options and limits it was computed
// with, marks the step completed, then updates the CalibrationSession (what the step makes out of
// date). The GUI worker, `drillcal-cli simulate` and the tests all run steps through this object,
// so a session stores the same events, options and limits whichever front end ran it.
#include "core/common/result.h"
#include "core/session/session_writer.h"
#include "core/workflow/calibration_session.h"
#include "core/workflow/cell_io.h"
#include "core/workflow/head_check_gate.h"
#include "core/workflow/procedure.h"
#include "core/workflow/session_recording.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace drillcal::workflow {

class SessionRunner {
 public:
  // Steps of `state` recorded into `writer` by `who`. Without a writer (nullptr) the steps are
  // measured and kept in `state` only (`simulate` without --save).
  SessionRunner(CalibrationSession& state, session::SessionWriter* writer, std::string who);

  CalibrationSession& state() { return state_; }
  const std::string& who() const { return who_; }
  // Where raw measurements go: the session file (ids kept per step), or nowhere without a writer.
  MeasurementSink& sink();

  // Each step: Ok (the result, also held by state()) or why it did not run / failed. A step that
  // fails leaves the session file with its started event and the measurements it took, and
  // `state()` unchanged. `measurements` (optional) sees every raw measurement on its way to sink()
  // (the GUI shows the datum holes from it); it must pass them on to sink().
  Result<PositionStepResult> RunPosition(CellIo& io, MeasurementSink* measurements = nullptr);
  Result<DirectionStepResult> RunDirection(CellIo& io, MeasurementSink* measurements = nullptr);
  // Laser calibration, then laser zero (two session steps, one operator step).
  Status RunLaser(CellIo& io, MeasurementSink* measurements = nullptr);
  // `repeats_per_hole` > 0: that many captures per datum hole instead of the cell file's (the
  // plan panel's choice; audited with the cell file's value); 0: the cell file's.
  Result<BaseRun> RunBase(CellIo& io, BaseChoice choice, MeasurementSink* measurements = nullptr,
                          int repeats_per_hole = 0);
  // Step 4 of a cell with compensation zones (cfg().zones; issue 15 item 6): every zone's datum
  // holes measured in the zones' order (RunZonedBaseDetection), then each zone's frames stored as
  // its own base run (its result options name the zone; its inputs are its own holes), the step
  // completed with the last zone. Past the same gate as RunBase; on a fault nothing is stored (the
  // measurements taken stay in the file) and the state is unchanged. Returns the zones' runs.
  Result<std::vector<BaseRun>> RunZones(CellIo& io, MeasurementSink* measurements = nullptr,
                                        int repeats_per_hole = 0);
  // RunBase starts only past the head-check gate (GateBaseDetection); an engineer's override
  // (audited) lets the following runs start although a head check refuses them.
  void OverrideHeadCheck(std::optional<HeadCheckOverride> o) { head_override_ = std::move(o); }
  // True when the last RunBase was refused by the head-check gate (an engineer may override).
  bool head_check_refused() const { return head_check_refused_; }

  // Re-solves of a stored base run (the technician's recovery in step 4). Each stores a new run
  // derived from run `run` - its frames by every method, the observations it used as inputs, the
  // change in each result's options - audits who did it and why, and returns it; on any refusal
  // or failure nothing is stored and the session is unchanged. `why` is required.
  // Datum hole `id` measured again (the robot drives back to it through the clearance height; the
  // old observation stays stored, superseded by the new one).
  Result<BaseRun> RemeasureHole(CellIo& io, int run, const std::string& id, const std::string& why,
                                MeasurementSink* measurements = nullptr);
  // Fit hole `id` left out of every frame (check holes are never in the fit; at least three fit
  // holes must stay for the three-hole methods, the two-hole method needs both of its holes).
  // `by`: who signed the change (the engineer's auth::AuditName; the new run's author and the
  // audit entry's who); empty: who().
  Result<BaseRun> ExcludeHole(int run, const std::string& id, const std::string& why,
                              const std::string& by = {});
  // An excluded hole back in the fit (`by` as ExcludeHole).
  Result<BaseRun> IncludeHole(int run, const std::string& id, const std::string& why,
                              const std::string& by = {});

  // Steps 1-4 in order, the base detection with all datum holes (zone by zone when the cell has
  // zones: ProcedureRun::zones); `progress` gets one line per step started ("1/5 position
  // calibration").
  Result<ProcedureRun> RunAll(CellIo& io,
                              const std::function<void(const std::string&)>& progress = {});

  // Checks the order of `step` and records that it starts.
  Status Begin(session::Step step);

 private:
  // Checks the plan's repeats, the step order and the head-check gate, marks step 4 started and
  // returns the head calibration it uses and `cfg` with the repeats applied (audited).
  Result<HeadCalibration> BeginBase(CellConfig& cfg, int repeats_per_hole);
  // Run `run` when it may be re-solved (stored in this session, not out of date).
  Result<const BaseRun*> Editable(int run, const std::string& id, const std::string& why) const;
  // Solves `r` (holes and exclusions set) with run `from`'s configuration and stores it.
  // `by`: the author (empty: who_).
  Result<BaseRun> StoreDerived(const BaseRun& from, BaseStepResult r, const std::string& change,
                               const std::string& by = {});

  CalibrationSession& state_;
  session::SessionWriter* writer_;
  std::string who_;
  std::unique_ptr<SessionSink> session_sink_;
  NullSink null_sink_;
  std::optional<HeadCheckOverride> head_override_;
  bool head_check_refused_ = false;
};

// A whole new session measured with `cfg` (SessionRunner::RunAll), recorded into `writer` by
// `who` when a writer is given, else only measured.
Result<ProcedureRun> RunWholeProcedure(
    CellIo& io, const CellConfig& cfg, session::SessionWriter* writer = nullptr,
    const std::string& who = "operator",
    const std::function<void(const std::string&)>& progress = {});

}  // namespace drillcal::workflow
