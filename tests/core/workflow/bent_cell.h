#pragma once

// The independent cell's 3 m part bent by `sag_mm` (bench/zone_scene.h) with its three zones: what
// the zone tests measure.
#include "core/workflow/zones.h"

#include "bench/bench_scenes.h"
#include "bench/zone_scene.h"
#include <catch2/catch.hpp>

#include <optional>

namespace drillcal::workflow {

// The long part on a low-noise perspective cell (RP 0.02 mm), bowed 0.4 mm over its 3 m.
struct BentCell {
  sim::VirtualCellConfig scene;
  std::optional<physcell::PhysicalCell> cell;
  CellConfig cfg;
  explicit BentCell(double sag_mm, std::uint64_t seed = 4711) {
    scene = bench::LongPartScene(sim::VirtualCellConfig::Default());
    scene.head.camera_standoff_mm = 250;
    scene.noise.seed = seed;
    PhysicalEffects e;
    e.bending.sag_mm = sag_mm;
    e.bending.length_mm = bench::kLongPartLengthMm;
    e.bending.direction_deg = 45;
    auto pc = PhysicalCellConfigFromScene(scene, e);
    REQUIRE(pc.ok());
    cell.emplace(*pc);
    cfg = CellConfigForScene(scene, cell->TaughtPlatePose());
    cfg.zones = bench::LongPartZones();
  }
};

}  // namespace drillcal::workflow
