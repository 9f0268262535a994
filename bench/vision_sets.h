#pragma once

#include "core/vision/hole_detector.h"
#include "core/vision/render.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace drillcal::bench {

// One benchmark image: its render spec and which of its holes are complete (to be found); the
// others are distractors cut by the image border (to be rejected).
struct BenchImage {
  RenderSpec spec;
  std::vector<bool> complete;  // per spec.holes entry
};

// A named, seeded set of images and the detector options an operator would use for it.
struct BenchSet {
  std::string name;
  std::string description;
  std::vector<BenchImage> images;
  HoleDetectorOptions options;  // radius range for the set; everything else default
};

// The benchmark sets (docs/VISION.md, "Benchmark"): clean, hard, small, tilted, empty;
// `plates` images per set (the empty set has plates / 2, at least 2), all 1600x1200.
std::vector<BenchSet> MakeBenchSets(int plates, uint64_t seed);

}  // namespace drillcal::bench
