// The whole procedure on the in-process virtual cell, scored against its hidden truth.
#include "core/workflow/procedure.h"

#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/session_recording.h"
#include "core/workflow/session_restore.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"
#include "core/workflow/simulation_report.h"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>

using namespace drillcal;
using namespace drillcal::workflow;

namespace {

struct Outcome {
  HeadCalibration truth, cal;
  double theta_sigma = 0;
  std::map<BaseMethod, double> worst_datum, worst_program, predicted_program;
  std::map<BaseMethod, Verdict> verdict;
  std::vector<double> hole_errors;
};

Outcome RunAll(const sim::VirtualCellConfig& vc) {
  sim::VirtualCell cell(vc);
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  REQUIRE(cfg.Validate().ok());
  SimCellIo io(cell);
  NullSink sink;
  auto pos = RunPositionCalibration(io, cfg, sink);
  if (!pos) FAIL(pos.error().message);
  auto dir = RunDirectionCalibration(io, cfg, *pos, sink);
  if (!dir) FAIL(dir.error().message);
  auto laser = RunLaserCalibration(io, cfg, sink);
  if (!laser) FAIL(laser.error().message);
  auto zero = RunLaserZero(io, cfg, sink);
  if (!zero) FAIL(zero.error().message);
  Outcome o;
  o.truth = cell.TrueHead();
  o.cal = AssembleHeadCalibration(cfg, *pos, *dir, *laser, *zero);
  o.theta_sigma = dir->summary.sigma_rotation_deg;
  auto base = RunBaseDetection(io, cfg, o.cal, sink);
  if (!base) FAIL(base.error().message);
  const Rigid3 c_true = cell.TrueActualFromNominal();
  const auto actual = cell.TrueDatumHolesInBase();
  for (size_t i = 0; i < base->holes.size(); ++i)
    o.hole_errors.push_back((base->holes[i].p_base - actual[i]).norm());
  for (const auto& [m, s] : base->frames) {
    for (const auto& h : cfg.datum_holes)
      o.worst_datum[m] =
          std::max(o.worst_datum[m], (s.actual_from_nominal * h.p_mm - c_true * h.p_mm).norm());
    for (size_t k = 0; k < cfg.program_holes.size(); ++k) {
      o.worst_program[m] = std::max(
          o.worst_program[m],
          (s.actual_from_nominal * cfg.program_holes[k] - c_true * cfg.program_holes[k]).norm());
      o.predicted_program[m] = std::max(o.predicted_program[m], s.target_errors[k].sigma_norm_mm);
    }
    o.verdict[m] = base->acceptance.at(m).verdict;
  }
  return o;
}

void CheckCalibration(const Outcome& o) {
  CHECK(o.cal.px_per_mm == Approx(o.truth.px_per_mm).epsilon(1e-4));
  CHECK((o.cal.spindle_in_visual_mm - o.truth.spindle_in_visual_mm).norm() < 0.03);
  CHECK(std::abs(o.cal.camera_rotation_deg - o.truth.camera_rotation_deg) <
        4 * o.theta_sigma + 1e-3);
  CHECK(o.cal.laser_beam_angle_deg == Approx(o.truth.laser_beam_angle_deg).margin(0.05));
  CHECK(o.cal.laser_zero_mm == Approx(o.truth.laser_zero_mm).margin(0.01));
  CHECK(o.cal.laser_reading_sign == o.truth.laser_reading_sign);
}

}  // namespace

TEST_CASE(
    "Full procedure on the default virtual cell recovers the head and the installation error") {
  const Outcome o = RunAll(sim::VirtualCellConfig::Default());
  CheckCalibration(o);
  for (double e : o.hole_errors) CHECK(e < 0.05);
  for (BaseMethod m : {BaseMethod::kDirect, BaseMethod::kLeastSquares}) {
    INFO(BaseMethodName(m));
    CHECK(o.worst_datum.at(m) < 0.05);
    CHECK(o.verdict.at(m) == Verdict::kGreen);
  }
  // The two-hole frame extrapolates one measured normal: its stated error must be honest.
  CHECK(o.worst_program.at(BaseMethod::kTwoHole) <
        3 * o.predicted_program.at(BaseMethod::kTwoHole));
  for (const auto& [m, e] : o.worst_datum)
    std::printf("%s: worst datum-hole error %.4f mm\n", BaseMethodName(m), e);
}

TEST_CASE("Full procedure with KUKA #X tool direction, another camera rotation and another error") {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.head.approach_axis = ToolApproachAxis::kX;
  vc.head.camera_rotation_deg = -1.2;
  vc.head.laser_beam_angle_deg = 68.0;
  vc.installation_error = {-4.0, 7.5, 3.0, 0.4, -0.1, 0.08};
  vc.noise.seed = 99;
  const Outcome o = RunAll(vc);
  CheckCalibration(o);
  CHECK(o.worst_datum.at(BaseMethod::kLeastSquares) < 0.05);
  CHECK(o.worst_datum.at(BaseMethod::kDirect) < 0.05);
}

TEST_CASE("A recorded session restores every step, the head calibration and the datum holes") {
  const std::string path = "/tmp/drillcal_restore_test_" + std::to_string(::getpid()) + ".drillcal";
  std::remove(path.c_str());
  sim::VirtualCell cell(sim::VirtualCellConfig::Default());
  const CellConfig cfg = CellConfigForVirtualCell(cell);
  session::SessionMetadata meta;
  meta.cell = cfg.cell_name;
  meta.workpiece = cfg.workpiece_name;
  meta.operator_name = "test";
  meta.device_config = {{"cell_config", CellConfigToJson(cfg)}};
  auto w = session::SessionWriter::Create(path, meta);
  REQUIRE(w.ok());
  SimCellIo io(cell);
  auto run = RunWholeProcedure(io, cfg, w->get(), "test");
  REQUIRE(run.ok());
  REQUIRE((*w)->Close().ok());

  auto reader = session::SessionReader::Open(path);
  REQUIRE(reader.ok());
  auto restored = RestoreSession(**reader);
  if (!restored) FAIL(restored.error().message);
  REQUIRE(restored->cell_config.has_value());
  CHECK(restored->cell_config->datum_holes.size() == cfg.datum_holes.size());
  REQUIRE(restored->position.has_value());
  CHECK(restored->position->scale.px_per_mm == run->position.scale.px_per_mm);
  CHECK_FALSE(restored->position->capture.image.empty());
  REQUIRE(restored->direction.has_value());
  CHECK(restored->direction->summary.camera_rotation_deg ==
        run->direction.summary.camera_rotation_deg);
  REQUIRE(restored->laser.has_value());
  CHECK(restored->laser->heights_mm == run->laser.heights_mm);
  REQUIRE(restored->zero.has_value());
  REQUIRE(restored->head.has_value());
  CHECK(restored->head->laser_zero_mm == run->head.laser_zero_mm);
  REQUIRE(restored->holes.size() == run->base.holes.size());
  for (size_t i = 0; i < restored->holes.size(); ++i) {
    CHECK((restored->holes[i].p_base - run->base.holes[i].p_base).norm() < 1e-9);
  }
  REQUIRE(restored->base.has_value());
  CHECK(restored->base->frames.size() == 3);
  REQUIRE(restored->resume.step.has_value());  // all steps but the export are done
  CHECK(*restored->resume.step == session::Step::kExport);
  std::remove(path.c_str());
}
