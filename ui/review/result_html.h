#pragma once

#include "core/session/session_types.h"

#include <QString>

namespace drillcal::ui::review {

// One stored result as rich text for the review: method, who and when, the verdict with its
// reasons, and the step's diagnostics as stored (base detection: compensation frame, per-hole
// residuals, RMS/max, inter-hole distances, 1-sigma uncertainty, predicted program-hole errors,
// warnings; calibration steps: their fitted parameters and residuals). Formats; computes nothing
// but square roots of stored variances.
QString ResultHtml(const session::ResultRecord& result);

// A verdict as a coloured HTML badge.
QString VerdictBadgeHtml(Verdict v);

}  // namespace drillcal::ui::review
