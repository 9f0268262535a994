#include "core/workflow/sim_cell_io.h"

#include "core/workflow/simulated_operator.h"

namespace drillcal::workflow {

Status SimCellIo::MoveTo(const XyzAbc& target, const std::string& why) {
  ++moves_;
  return cell_.MoveTo(target);
}

Result<double> SimCellIo::ReadLaserMm() {
  const sim::SimLaserReading r = cell_.ReadLaser();
  switch (r.status) {
    case sim::SimLaserReading::Status::kOk:
      return r.mm;
    case sim::SimLaserReading::Status::kOutOfRange:
      return MakeError(ErrorCode::kDevice,
                       "laser: the surface is out of the measuring range; move closer to the part");
    case sim::SimLaserReading::Status::kNoSurface:
      return MakeError(ErrorCode::kDevice,
                       "laser: no surface under the beam; check that the spot falls on the part");
  }
  return MakeError(ErrorCode::kInternal, "laser: unknown status");
}

Status SimCellIo::AskOperator(const OperatorRequest& request) {
  return AnswerAsSimulatedOperator(cell_, request);
}

}  // namespace drillcal::workflow
