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
  // Whether HoleCentreCramerRaoBound's model (additive Gaussian noise on the linear image) holds;
  // false for clipped, gamma-encoded, JPEG-compressed or ringed holes: the CRB columns show "-".
  bool crb_applies = true;
  std::string crb_note;  // why not, when it does not apply
  bool issue14 = false;  // one of the real-image conditions of issue 14
};

// The benchmark sets (docs/VISION.md, "Benchmark"): clean, hard, small, tilted, empty, then the
// real-image conditions of issue 14 (crisp saturated, blur 0.2, gamma, JPEG q 75 and 50, specular
// highlights, chamfer/burr rings, text beside the holes, anamorphic half-height frames);
// `plates` images per set (the empty set has plates / 2, at least 2), all 1600x1200.
std::vector<BenchSet> MakeBenchSets(int plates, uint64_t seed);

}  // namespace drillcal::bench
