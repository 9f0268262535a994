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
  // The virtual cell's modelled time (VirtualCell::ClockS).
  double CellTimeS() override { return cell_.ClockS(); }
  const char* CellClockKind() const override { return "modelled"; }
  int moves() const { return moves_; }

 private:
  sim::VirtualCell& cell_;
  int moves_ = 0;
};

// Another CellIo that drives a virtual cell (the protocol clients talking to a VirtualCellHost's
// simulators) on that cell's clock: every call is passed on to `io`, CellTimeS() is the cell's
// modelled time.
class VirtualClockCellIo : public CellIo {
 public:
  VirtualClockCellIo(CellIo& io, const sim::VirtualCell& cell) : io_(io), cell_(cell) {}
  Result<XyzAbc> ReadPose() override { return io_.ReadPose(); }
  Status MoveTo(const XyzAbc& target, const std::string& why) override {
    return io_.MoveTo(target, why);
  }
  Result<cv::Mat> GrabImage() override { return io_.GrabImage(); }
  Result<double> ReadLaserMm() override { return io_.ReadLaserMm(); }
  Status AskOperator(const OperatorRequest& request) override { return io_.AskOperator(request); }
  void ShowGuidance(const LiveGuidance& guidance) override { io_.ShowGuidance(guidance); }
  double CellTimeS() override { return cell_.ClockS(); }
  const char* CellClockKind() const override { return "modelled"; }

 private:
  CellIo& io_;
  const sim::VirtualCell& cell_;
};

}  // namespace drillcal::workflow
