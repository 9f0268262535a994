#pragma once

#include "core/sim/virtual_cell.h"
#include "core/workflow/cell_io.h"

namespace drillcal::workflow {

// CellIo straight on a VirtualCell in the same process (no protocol): for tests and benchmarks.
// The operator's hands are the cell's: gauge requests are carried out at once.
class SimCellIo : public CellIo {
 public:
  explicit SimCellIo(sim::VirtualCell& cell) : cell_(cell) {}
  Result<XyzAbc> ReadPose() override { return cell_.ReportedPose(); }
  Status MoveTo(const XyzAbc& target, const std::string& why) override;
  Result<cv::Mat> GrabImage() override { return cell_.GrabImage(); }
  Result<double> ReadLaserMm() override;
  Status AskOperator(const OperatorRequest& request) override;
  int moves() const { return moves_; }

 private:
  sim::VirtualCell& cell_;
  int moves_ = 0;
};

}  // namespace drillcal::workflow
