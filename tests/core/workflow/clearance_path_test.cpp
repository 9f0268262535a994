// The path between measuring places: up, (via poses,) level across at the clearance height, down.
#include "core/geometry/pose.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/cell_config.h"
#include "core/workflow/procedure_util.h"
#include "core/workflow/session_recording.h"
#include "core/workflow/sim_cell_io.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

CellConfig Cfg() {
  sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  return CellConfigForVirtualCell(cell);
}

// Height of a pose's TCP along "up" (away from the surface) of a downward-pointing head.
double Up(const CellConfig& cfg, const XyzAbc& p) {
  const Eigen::Vector3d lifted = [&] {
    const XyzAbc q = OffsetInHead(p, Eigen::Vector3d(0, 0, -1), cfg.approach_axis);
    return Eigen::Vector3d(q.x - p.x, q.y - p.y, q.z - p.z);
  }();
  return lifted.dot(Eigen::Vector3d(p.x, p.y, p.z));
}

}  // namespace

TEST_CASE("clearance path: a move across between places of different heights is level") {
  const CellConfig cfg = Cfg();
  const XyzAbc low = cfg.plate_calibration_pose;
  // 214.6 mm across and 80 mm higher (the laser calibration's start after the spindle sighting).
  XyzAbc high = OffsetInHead(low, Eigen::Vector3d(214.6, 0, -80), cfg.approach_axis);
  const double lift = cfg.clearance_height_mm - cfg.safety_height_mm;
  for (const auto& [from, to] : {std::pair{low, high}, std::pair{high, low}}) {
    const std::vector<XyzAbc> path = detail::ClearancePath(from, to, cfg, {});
    REQUIRE(path.size() == 3);
    // Up, then across at one height, then down onto the target.
    CHECK(Up(cfg, path[0]) == Approx(Up(cfg, path[1])).margin(1e-6));
    CHECK(Up(cfg, path[0]) == Approx(std::max(Up(cfg, from), Up(cfg, to)) + lift).margin(1e-6));
    CHECK(path[2].x == Approx(to.x).margin(1e-9));
    CHECK(path[2].z == Approx(to.z).margin(1e-9));
    // The first leg and the last run along the tool axis (no diagonal plunge).
    for (const auto& [a, b] : {std::pair{from, path[0]}, std::pair{path[1], path[2]}}) {
      const double along = std::abs(Up(cfg, b) - Up(cfg, a));
      const double d = std::hypot(b.x - a.x, b.y - a.y, b.z - a.z);
      CHECK(d == Approx(along).margin(1e-6));
    }
  }
}

TEST_CASE(
    "clearance path: short moves and moves along the tool axis go straight, via poses are kept") {
  const CellConfig cfg = Cfg();
  const XyzAbc p = cfg.plate_calibration_pose;
  const XyzAbc near = OffsetInHead(p, Eigen::Vector3d(10, 5, 0), cfg.approach_axis);
  CHECK(detail::ClearancePath(p, near, cfg, {}).size() == 1);
  const XyzAbc above = OffsetInHead(p, Eigen::Vector3d(0, 0, -300), cfg.approach_axis);
  CHECK(detail::ClearancePath(p, above, cfg, {}).size() == 1);
  const XyzAbc far = OffsetInHead(p, Eigen::Vector3d(400, 0, 0), cfg.approach_axis);
  XyzAbc via = OffsetInHead(p, Eigen::Vector3d(200, 0, -150), cfg.approach_axis);
  const auto path = detail::ClearancePath(p, far, cfg, {via});
  REQUIRE(path.size() == 4);
  CHECK(path[1].x == via.x);
  CHECK(path[1].z == via.z);
}

namespace {

// The technician confirms "gauge placed" without placing it the first `forget` times.
class ForgetfulOperator : public SimCellIo {
 public:
  ForgetfulOperator(sim::VirtualCell& cell, int forget) : SimCellIo(cell), forget_(forget) {}
  Status AskOperator(const OperatorRequest& r) override {
    asked.push_back(r.instruction);
    if (r.kind == OperatorRequest::Kind::kPlaceGauge && r.gauge_height_mm > 0 && forget_ > 0) {
      --forget_;
      return Ok{};
    }
    return SimCellIo::AskOperator(r);
  }
  std::vector<std::string> asked;

 private:
  int forget_;
};

}  // namespace

TEST_CASE("laser calibration notices a gauge block that is not under the spot") {
  sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  NullSink sink;
  {
    // Forgotten once: asked again with the reason, then the step goes on and fits as always.
    ForgetfulOperator io(cell, 1);
    auto r = RunLaserCalibration(io, cfg, sink);
    REQUIRE(r.ok());
    bool retried = false;
    for (const auto& a : io.asked)
      retried = retried || a.find("does not seem to be under the laser spot") != std::string::npos;
    CHECK(retried);
    CHECK(r->heights_mm == cfg.gauge_heights_mm);
    CHECK(r->summary.rms_mm < 0.01);
  }
  {
    // Never placed: refused with the gauge, the readings and what to check.
    sim::VirtualCell cell2(sim::VirtualCellConfig::Default());
    ForgetfulOperator io(cell2, 100);
    auto r = RunLaserCalibration(io, CellConfigForVirtualCell(cell2), sink);
    REQUIRE_FALSE(r.ok());
    INFO(r.error().message);
    CHECK(r.error().message.find("gauge 10 mm") != std::string::npos);
    CHECK(r.error().message.find("lies flat under the laser spot") != std::string::npos);
  }
}
