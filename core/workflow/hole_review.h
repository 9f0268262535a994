#pragma once

// Step 4's datum holes as the technician reviews a base run: each hole's residual against the
// frame over what its uncertainty budget predicts, most suspect first, with the reason a hole is
// flagged. What the base page's hole table, `session show` and the tests read. Plain C++.
#include "core/workflow/calibration_session.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace drillcal::workflow {

// A hole is flagged when its residual uses more than its whole 3-sigma envelope.
inline constexpr double kHoleEnvelopeSigma = 3.0;

struct HoleReview {
  std::string id;
  HoleRole role = HoleRole::kFit;  // as planned in the cell configuration
  bool excluded = false;           // left out of every frame by the technician
  std::string exclusion_reason;
  std::int64_t measurement_id = 0;  // the observation in use (0: not stored)
  bool remeasured = false;          // it supersedes an earlier observation
  bool has_residual = false;        // false: the method leaves none (e.g. an exact fit)
  double residual_mm = 0;           // |measured - frame * nominal|
  // Predicted standard uncertainty of that residual, mm per axis (RMS of the three axes): the
  // least-squares residual covariance when the frame has one (4 or more fit holes), else the
  // hole's own budget covariance (then the normalised residual of a fit hole is a lower bound).
  double sigma_mm = 0;
  double normalised = 0;      // sqrt(d' C^-1 d / 3): about 1 for a hole measured as budgeted
  double envelope_share = 0;  // normalised / 3: the share of its 3-sigma envelope it uses
  double p_value = 1;         // P(chi2_3 >= d' C^-1 d)
  bool flagged = false;
  std::string reason;  // why it is flagged, in words; empty when not
};

// The method whose residuals the review reads: least squares when solved, else direct, else
// two-hole; nullopt when the run has no frame.
std::optional<BaseMethod> ReviewMethod(const BaseRun& run);

// Every measured datum hole of `run` against its ReviewMethod frame, excluded holes against it
// too; sorted by normalised residual, largest first (holes without a residual last).
std::vector<HoleReview> ReviewHoles(const BaseRun& run);

// What a re-solve changed, in one paragraph the base page shows beside the two frames: "Run 2 (P3
// excluded from the fit by A. Meyer: burr) against run 1, least squares: the frame moves the 12
// program holes by up to 0.0123 mm (mean 0.0080 mm); fit RMS 0.0150 -> 0.0042 mm; predicted error
// 0.0209 -> 0.0231 mm rms radial; verdict AMBER -> GREEN."
std::string CompareRuns(const BaseRun& before, const BaseRun& after);

}  // namespace drillcal::workflow
