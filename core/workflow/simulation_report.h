#pragma once

#include "core/sim/virtual_cell.h"
#include "core/workflow/procedure.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

namespace drillcal::workflow {

// Everything one run of the whole procedure produced.
struct ProcedureRun {
  PositionStepResult position;
  DirectionStepResult direction;
  LaserStepResult laser;
  LaserZeroStepResult zero;
  HeadCalibration head;
  BaseStepResult base;
};

// Hooks called after each step (e.g. to store it in a session); a failing hook stops the run.
struct ProcedureHooks {
  std::function<Status(const PositionStepResult&)> position;
  std::function<Status(const DirectionStepResult&)> direction;
  std::function<Status(const LaserStepResult&)> laser;
  std::function<Status(const LaserZeroStepResult&)> zero;
  std::function<Status(const BaseStepResult&)> base;
  std::function<void(const std::string&)> progress;  // one line per step started
};

// Runs position, direction and laser calibration, laser zero and base detection in order.
Result<ProcedureRun> RunWholeProcedure(CellIo& io, const CellConfig& cfg, MeasurementSink& sink,
                                       const ProcedureHooks& hooks = {});

// The simulate report: each calibrated parameter and each compensation frame next to the virtual
// cell's truth, with the error. JSON keys: steps [{name, estimated, truth, error, verdict}] and
// frames {method: {actual_from_nominal, truth, error_at_holes_mm, max_error_mm, ...}}.
nlohmann::json SimulationReportJson(const ProcedureRun& run, const CellConfig& cfg,
                                    const sim::VirtualCell& cell);

// The same as a readable table.
std::string SimulationReportText(const nlohmann::json& report);

}  // namespace drillcal::workflow
