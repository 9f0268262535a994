#pragma once

#include "core/session/session_writer.h"
#include "core/workflow/procedure.h"

#include <map>
#include <string>
#include <vector>

namespace drillcal::workflow {

// A MeasurementSink that commits every raw measurement to a session file the moment it is taken,
// and remembers the ids per step (the inputs of the step's result).
class SessionSink : public MeasurementSink {
 public:
  explicit SessionSink(session::SessionWriter& writer) : writer_(writer) {}
  Result<std::int64_t> Record(session::Step step, const std::string& kind,
                              const nlohmann::json& payload, const cv::Mat& image) override;
  const std::vector<std::int64_t>& ids(session::Step step) { return ids_[step]; }
  // Measurements stored before this sink existed (a resumed step's) count as inputs of `step`,
  // ahead of the new ones; an id already listed is not added twice.
  void Adopt(session::Step step, const std::vector<std::int64_t>& ids);

 private:
  session::SessionWriter& writer_;
  std::map<session::Step, std::vector<std::int64_t>> ids_;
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
Status StoreBase(session::SessionWriter& w, SessionSink& sink, const BaseStepResult& r,
                 const std::string& who, std::map<BaseMethod, std::int64_t>* result_ids = nullptr,
                 const DerivedBase* derived = nullptr);

}  // namespace drillcal::workflow
