// The virtual cell's cell configuration: its workspace box holds every pose the whole procedure
// commands (and where the robot starts), its clearance is consistent, and it passes every rule of
// a cell file, also for a displaced and tilted scenario.
#include "core/sim/virtual_cell.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"
#include "core/workflow/simulation_report.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

// SimCellIo that records every commanded target.
class RecordingIo : public SimCellIo {
 public:
  using SimCellIo::SimCellIo;
  Status MoveTo(const XyzAbc& target, const std::string& why) override {
    targets.push_back(target);
    return SimCellIo::MoveTo(target, why);
  }
  std::vector<XyzAbc> targets;
};

void RunAndCheck(const sim::VirtualCellConfig& vc) {
  sim::VirtualCell cell(vc);
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  for (const auto& p : CheckCellConfig(cfg)) FAIL_CHECK(p.path << ": " << p.message);
  CHECK(cfg.HasWorkspaceBox());
  CHECK(cfg.clearance_height_mm >= cfg.safety_height_mm + kMinClearanceMarginMm);
  const XyzAbc start = cell.ReportedPose();
  CHECK(cfg.InWorkspace({start.x, start.y, start.z}));
  RecordingIo io(cell);
  auto run = RunWholeProcedure(io, cfg);
  if (!run) FAIL(run.error().message);
  REQUIRE(io.targets.size() > 20);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const XyzAbc& t : io.targets) {
    const Eigen::Vector3d p(t.x, t.y, t.z);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    INFO(t.x << " " << t.y << " " << t.z);
    CHECK(cfg.InWorkspace(p));
  }
  // The box is not much larger than what the procedure needs (at most the 400 mm head margin
  // and the part beyond the poses on each side).
  for (int k = 0; k < 3; ++k) {
    INFO("axis " << k << ": poses " << lo[k] << ".." << hi[k] << ", box " << cfg.workspace_min_mm[k]
                 << ".." << cfg.workspace_max_mm[k]);
    CHECK(lo[k] - cfg.workspace_min_mm[k] < 800.0);
    CHECK(cfg.workspace_max_mm[k] - hi[k] < 800.0);
  }
}

}  // namespace

TEST_CASE("the default virtual cell's workspace box holds every commanded pose") {
  RunAndCheck(sim::VirtualCellConfig::Default());
}

TEST_CASE("a displaced part and a KUKA #X tool: the box follows the virtual cell's geometry") {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.head.approach_axis = ToolApproachAxis::kX;
  vc.nominal_base = {1200.0, -700.0, 300.0, 30.0, 178.0, 0.0};
  vc.noise.seed = 7;
  RunAndCheck(vc);
}
