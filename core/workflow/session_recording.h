#pragma once

#include "core/session/session_writer.h"
#include "core/workflow/procedure.h"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::workflow {

// The cycle time of one step as stored with it: an audit entry written when the step completes,
// details {"cycle_time": StepTime}. Seconds on the clock `clock` ("modelled": the virtual cell's
// model of its moves, images and laser readings; "wall": measured, steady clock).
struct HoleTime {
  std::string id;                   // datum hole
  std::int64_t measurement_id = 0;  // its stored hole observation
  double duration_s = 0;            // from the previous hole's observation (or the step start)
};
struct StepTime {
  std::string clock = "wall";
  double started_s = 0, completed_s = 0;  // the step's start and completion on that clock
  double duration_s = 0;                  // completed_s - started_s
  std::vector<HoleTime> holes;            // base detection: the datum holes measured in this run
  double after_last_hole_s = 0;  // base detection: from the last hole's observation to completion
};

// What a session stores about its cycle time: the newest StepTime of every step (a step measured
// again replaces the older one); sessions stored before cycle times have none ("not recorded").
struct SessionTimes {
  std::map<session::Step, StepTime> steps;
  double total_s = 0;  // sum of the steps' durations
  std::string clock;   // the steps' clock, "mixed" when they differ, empty without any step
};
SessionTimes StoredSessionTimes(const std::vector<session::AuditRecord>& audit);

// A MeasurementSink that commits every raw measurement to a session file the moment it is taken,
// and remembers the ids per step (the inputs of the step's result). Every measurement's payload
// gets "cell_time_s", the cell clock when it was recorded (UseClock; default the wall clock), and
// the sink notes when each step starts (the writer's step markers), so Store* can record the
// step's cycle time (StepTime) when it completes.
class SessionSink : public MeasurementSink {
 public:
  explicit SessionSink(session::SessionWriter& writer);
  SessionSink(const SessionSink&) = delete;
  SessionSink& operator=(const SessionSink&) = delete;
  Result<std::int64_t> Record(session::Step step, const std::string& kind,
                              const nlohmann::json& payload, const cv::Mat& image) override;
  // Set before the first step is started: steps started on another clock are not timed.
  void UseClock(std::function<double()> now_s, std::string kind) override;
  const std::vector<std::int64_t>& ids(session::Step step) { return ids_[step]; }
  // Measurements stored before this sink existed (a resumed step's) count as inputs of `step`,
  // ahead of the new ones; an id already listed is not added twice.
  void Adopt(session::Step step, const std::vector<std::int64_t>& ids);
  // The time of `step` from its start marker to now, with the datum holes recorded since (nullopt
  // when the start was not seen by this sink or was on another clock).
  std::optional<StepTime> StepTimeSoFar(session::Step step);
  // Stores StepTimeSoFar(step) as the step's cycle time (nothing when there is none).
  Status StoreStepTime(session::Step step, const std::string& who);

 private:
  struct HoleStamp {
    std::string id;
    std::int64_t measurement_id = 0;
    double t_s = 0;
  };
  void StepStarted(session::Step step);

  session::SessionWriter& writer_;
  std::map<session::Step, std::vector<std::int64_t>> ids_;
  // Told by the writer when a step starts (held weakly there: gone with this sink).
  std::shared_ptr<const session::SessionWriter::StepObserver> step_observer_;
  std::function<double()> now_s_;
  std::string clock_ = "wall";
  int clock_generation_ = 0;  // UseClock calls so far
  struct Started {
    double t_s = 0;
    int clock_generation = 0;
  };
  std::map<session::Step, Started> started_;
  std::map<session::Step, std::vector<HoleStamp>> holes_;
};

// Stores a step's computed results (with options, acceptance and input ids) and marks it completed.
// StoreBase stores the primary frame last (least squares, else direct, else two-hole): the newest
// result is the session's verdict. `result_ids` (optional) receives the stored result id of every
// method's frame.
Status StorePosition(session::SessionWriter& w, SessionSink& sink, const PositionStepResult& r,
                     const std::string& who);
Status StoreDirection(session::SessionWriter& w, SessionSink& sink, const DirectionStepResult& r,
                      const std::string& who);
Status StoreLaser(session::SessionWriter& w, SessionSink& sink, const LaserStepResult& r,
                  const std::string& who);
Status StoreLaserZero(session::SessionWriter& w, SessionSink& sink, const LaserZeroStepResult& r,
                      const std::string& who);
// A base run re-solved from an earlier one: its inputs (instead of the sink's), the result it
// derives from and what changed (stored in each result's options with result.excluded).
struct DerivedBase {
  std::vector<std::int64_t> inputs;
  std::int64_t derived_from = 0;
  std::string change;
};
// A base run of one compensation zone (issue 15 item 6): stored in each result's options as
// {"zone": {"index", "name", "base_index"}}; `inputs` (when not empty) instead of the sink's (the
// zone's own holes, not the other zones'); the step is marked completed (and its cycle time stored)
// only with the last zone.
struct StoredZone {
  int index = 0;  // into the cell configuration's zones
  std::string name;
  int base_index = 1;
  std::vector<std::int64_t> inputs;
  bool last = true;
};
Status StoreBase(session::SessionWriter& w, SessionSink& sink, const BaseStepResult& r,
                 const std::string& who, std::map<BaseMethod, std::int64_t>* result_ids = nullptr,
                 const DerivedBase* derived = nullptr, const StoredZone* zone = nullptr);
// The zone a stored base-detection result belongs to (its options' "zone"), nullopt for a
// whole-part result; kParse naming `of` when the entry is malformed.
Result<std::optional<StoredZone>> StoredZoneOf(const nlohmann::json& options,
                                               const std::string& of);

}  // namespace drillcal::workflow
