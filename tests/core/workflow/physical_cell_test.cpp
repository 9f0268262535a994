// The independent physical cell (core/physcell) against the virtual cell (core/sim) and the whole
// procedure: with no imperfection the two forward models, written separately, must see the same
// (laser readings, hole images); with a real cell's imperfections the procedure still runs and its
// frame lands the drill near the true holes.
#include "core/sim/virtual_cell.h"
#include "core/vision/hole_detector.h"
#include "core/workflow/physical_cell_io.h"
#include "core/workflow/session_runner.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace drillcal;

namespace {

sim::VirtualCellConfig QuietPerspectiveScene() {
  sim::VirtualCellConfig c = sim::VirtualCellConfig::Default();
  c.head.camera_standoff_mm = 250;
  c.noise.robot_repeatability_mm = 0;
  c.noise.robot_orientation_deg = 0;
  c.noise.laser_noise_mm = 0;
  c.noise.image_noise_grey = 0;
  c.noise.illumination_gradient = 0;
  return c;
}

}  // namespace

TEST_CASE("a perfect physical cell and the virtual cell see the same laser readings and holes") {
  const sim::VirtualCellConfig scene = QuietPerspectiveScene();
  auto pc = workflow::PhysicalCellConfigFromScene(scene, {});
  REQUIRE(pc);
  physcell::PhysicalCell phys(*pc);
  sim::VirtualCell virt(scene);
  // The same taught pose (no robot error, no teach error: both put the cutter in the hole).
  const XyzAbc taught = phys.TaughtPlatePose(), v_taught = virt.PlateCalibrationPose();
  CHECK(CompareFrames(RigidFromXyzAbc(taught), RigidFromXyzAbc(v_taught)).translation_mm < 1e-6);
  CHECK(CompareFrames(RigidFromXyzAbc(taught), RigidFromXyzAbc(v_taught)).rotation_deg < 1e-6);
  HoleDetectorOptions det;
  det.min_radius_px = 10;
  det.max_radius_px = 200;
  det.polarity = HolePolarity::kDark;
  // At the plate pose, raised by 20 mm, and moved in the plane: the readings and the holes agree.
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, -20), Eigen::Vector3d(3, -2, 0)}) {
    Rigid3 t = RigidFromXyzAbc(taught);
    t.translation() += t.linear() * d;
    const XyzAbc pose = XyzAbcFromRigid(t);
    REQUIRE(phys.MoveTo(pose));
    REQUIRE(virt.MoveTo(pose));
    auto lp = phys.ReadLaserMm();
    const sim::SimLaserReading lv = virt.ReadLaser();
    REQUIRE(lp);
    REQUIRE(lv.status == sim::SimLaserReading::Status::kOk);
    CHECK(std::abs(*lp - lv.mm) < 1e-9);
    auto ip = phys.GrabImage(), iv = virt.GrabImage();
    REQUIRE(ip);
    REQUIRE(iv);
    auto hp = DetectHoles(*ip, det), hv = DetectHoles(*iv, det);
    REQUIRE(hp);
    REQUIRE(hv);
    REQUIRE(hp->holes.size() == 5);
    REQUIRE(hv->holes.size() == hp->holes.size());
    for (size_t i = 0; i < hp->holes.size(); ++i)
      CHECK((hp->holes[i].centre_px - hv->holes[i].centre_px).norm() < 0.05);
  }
}

TEST_CASE("the procedure on the physical cell: perfect and with a real cell's imperfections") {
  sim::VirtualCellConfig scene = QuietPerspectiveScene();
  scene.noise.robot_repeatability_mm = 0.02;
  scene.noise.laser_noise_mm = 0.005;
  scene.noise.image_noise_grey = 2;
  scene.noise.seed = 31;
  workflow::PhysicalEffects real;
  real.k1 = -0.45;
  real.k2 = 0.8;
  real.p1 = 1.5e-4;
  real.sensor_tilt_x_deg = 0.3;
  real.optical_axis_tilt_deg = 0.3;
  real.plate_tolerance_mm = 0.01;
  real.part_tolerance_mm = 0.05;
  real.delta_t_k = 4;
  real.abs_position_mm = 0.5;
  real.abs_orientation_deg = 0.02;
  real.teach_sigma_mm = 0.02;
  for (const auto& [name, effects, limit_mm] :
       {std::tuple{"perfect", workflow::PhysicalEffects{}, 0.06},
        std::tuple{"imperfect", real, 0.4}}) {
    INFO(name);
    auto pc = workflow::PhysicalCellConfigFromScene(scene, effects);
    REQUIRE(pc);
    physcell::PhysicalCell cell(*pc);
    const workflow::CellConfig cfg = workflow::CellConfigForScene(scene, cell.TaughtPlatePose());
    workflow::PhysicalCellIo io(cell);
    auto run = workflow::RunWholeProcedure(io, cfg);
    REQUIRE(run);
    const auto truth = cell.TrueProgramHolesInBase();
    for (BaseMethod m : {BaseMethod::kDirect, BaseMethod::kLeastSquares}) {
      INFO(BaseMethodName(m));
      REQUIRE(run->base.frames.count(m));
      double worst = 0;
      for (size_t h = 0; h < truth.size(); ++h) {
        const Eigen::Vector3d drill =
            cell.DrillPoint(run->base.frames.at(m).actual_from_nominal * cfg.program_holes[h]);
        worst = std::max(worst, (drill - truth[h]).norm());
      }
      CHECK(worst < limit_mm);
    }
  }
}

TEST_CASE("a warm part: the declared temperature's scaling takes the expansion out of the frame") {
  // An aluminium part 15 K above its CAD temperature grows by 0.35 mm per metre. The frame is
  // scored where a drill lands on the physical cell (which expands the part on its own), with the
  // temperature declared in the cell file and without.
  sim::VirtualCellConfig scene = QuietPerspectiveScene();
  scene.noise.robot_repeatability_mm = 0.02;
  scene.noise.laser_noise_mm = 0.005;
  scene.noise.image_noise_grey = 2;
  scene.noise.seed = 77;
  workflow::PhysicalEffects warm;
  warm.delta_t_k = 15;
  auto pc = workflow::PhysicalCellConfigFromScene(scene, warm);
  REQUIRE(pc);
  physcell::PhysicalCell cell(*pc);
  workflow::CellConfig cfg = workflow::CellConfigForScene(scene, cell.TaughtPlatePose());
  workflow::PhysicalCellIo io(cell);
  auto run = workflow::RunWholeProcedure(io, cfg);
  REQUIRE(run);
  CHECK(run->base.options.at(BaseMethod::kLeastSquares).targets_nominal == cfg.program_holes);
  workflow::BaseStepResult declared = run->base;
  workflow::DeclareEffects(warm, &cfg);
  CHECK(cfg.ThermalScale() == Approx(1 + 15 * 23.1e-6).epsilon(1e-12));
  workflow::SolveAllMethods(cfg, &declared);
  const auto truth = cell.TrueProgramHolesInBase();
  auto worst = [&](const workflow::BaseStepResult& b) {
    const auto& o = b.options.at(BaseMethod::kLeastSquares);
    double w = 0;
    for (size_t h = 0; h < truth.size(); ++h) {
      const Eigen::Vector3d drill = cell.DrillPoint(
          b.frames.at(BaseMethod::kLeastSquares).actual_from_nominal * o.targets_nominal[h]);
      w = std::max(w, (drill - truth[h]).norm());
    }
    return w;
  };
  const double without = worst(run->base), with = worst(declared);
  INFO("worst program hole: undeclared " << without << " mm, declared " << with << " mm");
  CHECK(without > 0.1);  // the expansion, seen over the program holes' spread
  CHECK(with < 0.06);    // the quiet cell's own error
  CHECK(with < 0.5 * without);
}

TEST_CASE("the physical description refuses a scene it cannot describe") {
  sim::VirtualCellConfig scene = sim::VirtualCellConfig::Default();  // telecentric
  auto p = workflow::PhysicalCellConfigFromScene(scene, {});
  REQUIRE_FALSE(p);
  CHECK(p.error().message.find("perspective lens") != std::string::npos);
  scene.head.camera_standoff_mm = 250;
  scene.head.approach_axis = ToolApproachAxis::kX;
  CHECK_FALSE(workflow::PhysicalCellConfigFromScene(scene, {}));
}
