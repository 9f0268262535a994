#pragma once

#include "core/sim/virtual_cell.h"
#include "core/workflow/procedure.h"

#include <nlohmann/json.hpp>

#include <string>

namespace drillcal::workflow {

// The simulate report: each calibrated parameter and each compensation frame next to the virtual
// cell's truth, with the error. JSON keys: steps [{name, estimated, truth, error, verdict}] and
// frames {method: {actual_from_nominal, truth, error_at_holes_mm, max_error_mm, ...}}.
nlohmann::json SimulationReportJson(const ProcedureRun& run, const CellConfig& cfg,
                                    const sim::VirtualCell& cell);

// The same as a readable table.
std::string SimulationReportText(const nlohmann::json& report);

}  // namespace drillcal::workflow
