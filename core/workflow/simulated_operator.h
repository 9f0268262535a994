#pragma once

// The operator's part on a simulated cell (the virtual cell, the physical cell): the gauge placed
// or removed as asked, every confirmation given at once. `Cell` has PlaceGauge(optional<double>).
#include "core/common/result.h"
#include "core/workflow/cell_io.h"

#include <optional>

namespace drillcal::workflow {

template <class Cell>
Status AnswerAsSimulatedOperator(Cell& cell, const OperatorRequest& request) {
  switch (request.kind) {
    case OperatorRequest::Kind::kPlaceGauge:
      cell.PlaceGauge(request.gauge_height_mm);
      break;
    case OperatorRequest::Kind::kRemoveGauge:
      cell.PlaceGauge(std::nullopt);
      break;
    case OperatorRequest::Kind::kConfirm:
      break;
  }
  return Ok{};
}

}  // namespace drillcal::workflow
