#pragma once

#include "core/basedetect/base_detection.h"

#include <string>
#include <vector>

namespace drillcal {

// Traffic-light verdict of a step's result.
enum class Verdict { kGreen, kAmber, kRed };

// "green" / "amber" / "red".
const char* VerdictName(Verdict v);

// A verdict with the sentences that explain it (worst first).
struct Acceptance {
  Verdict verdict = Verdict::kGreen;
  std::vector<std::string> reasons;
  // Worsens the verdict to at least `v` and records why.
  void Raise(Verdict v, std::string reason);
};

// Limits of the base-detection acceptance gate (mm, deg).
struct BaseAcceptanceLimits {
  double rms_green_mm = 0.05, rms_red_mm = 0.15;            // fit residual RMS
  double max_green_mm = 0.08, max_red_mm = 0.25;            // largest fit or check residual
  double distance_green_mm = 0.05, distance_red_mm = 0.15;  // |measured - nominal| hole distance
  double target_sigma_green_mm = 0.05, target_sigma_red_mm = 0.15;  // predicted 1-sigma at targets
  double plausible_translation_mm = 50.0;                           // |t| of C beyond this: red
  double plausible_rotation_deg = 2.0;  // rotation of C beyond this: red
};

// The residual test of a redundant fit against its uncertainty budget: amber below this p value
// (1 in 100 good measurements is flagged), red below the second (1 in 10 000).
inline constexpr double kResidualTestAmberP = 0.01;
inline constexpr double kResidualTestRedP = 1e-4;

// Green/amber/red of a base detection with plain-language reasons.
Acceptance AcceptBaseDetection(const BaseDetectionSummary& s,
                               const BaseAcceptanceLimits& limits = {});

}  // namespace drillcal
