#include "core/basedetect/acceptance.h"

#include "core/common/format.h"
#include "core/common/text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace drillcal {

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kGreen:
      return "green";
    case Verdict::kAmber:
      return "amber";
    case Verdict::kRed:
      return "red";
  }
  return "unknown";
}

void Acceptance::Raise(Verdict v, std::string reason) {
  if (static_cast<int>(v) > static_cast<int>(verdict)) {
    verdict = v;
    reasons.insert(reasons.begin(), std::move(reason));
  } else {
    reasons.push_back(std::move(reason));
  }
}

namespace {
// green below `g`, amber below `r`, red at or above `r`.
void Gate(Acceptance& acc, double value, double g, double r, const std::string& what_amber,
          const std::string& what_red) {
  if (!std::isfinite(value) || value >= r) {
    acc.Raise(Verdict::kRed, what_red);
  } else if (value >= g) {
    acc.Raise(Verdict::kAmber, what_amber);
  }
}
}  // namespace

Acceptance AcceptBaseDetection(const BaseDetectionSummary& s, const BaseAcceptanceLimits& l) {
  Acceptance acc;
  const bool exact_fit = s.method != BaseMethod::kLeastSquares || s.residuals.size() <= 3;
  if (!exact_fit) {
    Gate(
        acc, s.rms_mm, l.rms_green_mm, l.rms_red_mm,
        Format(DRILLCAL_TEXT("fit residual RMS %.3f mm is above %.3f mm: re-measure the holes with "
                             "the largest residuals"),
               s.rms_mm, l.rms_green_mm),
        Format(DRILLCAL_TEXT("fit residual RMS %.3f mm is above %.3f mm: the measurement or the "
                             "nominal data is wrong"),
               s.rms_mm, l.rms_red_mm));
  }
  const double worst = std::max(exact_fit ? 0.0 : s.max_mm, s.check_max_mm);
  if (worst > 0) {
    Gate(acc, worst, l.max_green_mm, l.max_red_mm,
         Format(DRILLCAL_TEXT("largest hole residual %.3f mm is above %.3f mm"), worst,
                l.max_green_mm),
         Format(DRILLCAL_TEXT("largest hole residual %.3f mm is above %.3f mm: a hole is "
                              "mis-measured or out of tolerance"),
                worst, l.max_red_mm));
  }
  for (const auto& d : s.distances) {
    const double a = std::abs(d.diff_mm);
    Gate(acc, a, l.distance_green_mm, l.distance_red_mm,
         Format(DRILLCAL_TEXT("distance %s-%s differs from nominal by %.3f mm (above %.3f mm)"),
                d.id_a.c_str(), d.id_b.c_str(), d.diff_mm, l.distance_green_mm),
         Format(DRILLCAL_TEXT("distance %s-%s differs from nominal by %.3f mm (above %.3f mm): one "
                              "of these holes is mis-measured"),
                d.id_a.c_str(), d.id_b.c_str(), d.diff_mm, l.distance_red_mm));
  }
  // One line for the program holes: the worst one, named by its number and position (the others
  // are in the result's table).
  if (!s.target_errors.empty()) {
    std::size_t worst_i = 0;
    for (std::size_t i = 1; i < s.target_errors.size(); ++i)
      if (s.target_errors[i].sigma_norm_mm > s.target_errors[worst_i].sigma_norm_mm) worst_i = i;
    const TargetError& w = s.target_errors[worst_i];
    std::size_t above = 0;
    for (const auto& t : s.target_errors)
      above += t.sigma_norm_mm > l.target_sigma_green_mm ? 1 : 0;
    const std::string others =
        above > 1 ? "; " + Format(DRILLCAL_TEXT("%zu of %zu program holes are above %.3f mm"),
                                  above, s.target_errors.size(), l.target_sigma_green_mm)
                  : std::string();
    Gate(
        acc, w.sigma_norm_mm, l.target_sigma_green_mm, l.target_sigma_red_mm,
        Format(DRILLCAL_TEXT("predicted error %.3f mm rms radial (95 %% within %.3f mm) at program "
                             "hole %zu (X %.1f Y %.1f Z %.1f), above %.3f mm"),
               w.sigma_norm_mm, w.radius95_mm, worst_i + 1, w.p_nominal_mm.x(), w.p_nominal_mm.y(),
               w.p_nominal_mm.z(), l.target_sigma_green_mm) +
            others,
        Format(DRILLCAL_TEXT("predicted error %.3f mm rms radial (95 %% within %.3f mm) at program "
                             "hole %zu (X %.1f Y %.1f Z %.1f), above %.3f mm: the datum holes do "
                             "not constrain the frame well enough there"),
               w.sigma_norm_mm, w.radius95_mm, worst_i + 1, w.p_nominal_mm.x(), w.p_nominal_mm.y(),
               w.p_nominal_mm.z(), l.target_sigma_red_mm) +
            others);
  }
  // The residuals against the budget (redundant fits only): residuals far larger than the budget
  // says mean a mis-measured hole or an understated input, and the predicted errors above are
  // then too small.
  if (s.residual_test && s.residual_test->dof > 0) {
    const ResidualTest& r = *s.residual_test;
    if (r.p_value < kResidualTestRedP) {
      acc.Raise(Verdict::kRed,
                Format(DRILLCAL_TEXT("the residuals are %.1fx the uncertainty budget's (chi-square "
                                     "%.1f on %d degrees of freedom, p = %.2g): a hole is "
                                     "mis-measured, or the budget understates an input (the "
                                     "robot's declared repeatability, a calibration)"),
                       std::sqrt(r.variance_factor), r.chi_square, r.dof, r.p_value) +
                    "; " + DRILLCAL_TEXT("the predicted errors do not hold"));
    } else if (r.p_value < kResidualTestAmberP) {
      acc.Raise(Verdict::kAmber,
                Format(DRILLCAL_TEXT("the residuals are %.1fx the uncertainty budget's (chi-square "
                                     "%.1f on %d degrees of freedom, p = %.2g): check the holes "
                                     "with the largest residuals and the robot's declared "
                                     "repeatability"),
                       std::sqrt(r.variance_factor), r.chi_square, r.dof, r.p_value));
    }
  }
  // The likeliest outlier: the fit hole whose own residual is least likely under the budget,
  // flagged when it stays unlikely across all fit holes (Bonferroni at 1 %).
  if (!s.residuals.empty()) {
    const auto worst = std::min_element(
        s.residuals.begin(), s.residuals.end(),
        [](const HoleResidual& a, const HoleResidual& b) { return a.p_value < b.p_value; });
    const double n = static_cast<double>(s.residuals.size());
    if (worst->normalised > 0 && worst->p_value * n < kResidualTestAmberP) {
      acc.Raise(Verdict::kAmber,
                Format(DRILLCAL_TEXT("hole %s is the likely outlier: its residual %.3f mm is %.1fx "
                                     "its predicted sigma (p = %.2g over %d fit holes): re-measure "
                                     "it, or exclude it and re-solve"),
                       worst->id.c_str(), worst->norm_mm, worst->normalised,
                       std::min(1.0, worst->p_value * n), static_cast<int>(n)));
    }
  }
  // The shift where the part is (its datum and program holes); a result stored before that was
  // kept: |t| of C, its shift at the robot-base origin.
  const double t = s.part_shift ? s.part_shift->mm : s.actual_from_nominal.translation().norm();
  const double rot = RotationAngleDeg(s.actual_from_nominal.linear());
  if (!(t <= l.plausible_translation_mm)) {
    acc.Raise(Verdict::kRed,
              s.part_shift
                  ? Format(DRILLCAL_TEXT("the frame shifts the part by %.1f mm at %s, beyond the "
                                         "plausible %.0f mm: check the nominal data and the "
                                         "fixture"),
                           t, s.part_shift->at.c_str(), l.plausible_translation_mm)
                  : Format(DRILLCAL_TEXT("the frame shifts the part by %.1f mm (at the robot-base "
                                         "origin), beyond the plausible %.0f mm: check the nominal "
                                         "data and the fixture"),
                           t, l.plausible_translation_mm));
  }
  if (rot > l.plausible_rotation_deg) {
    acc.Raise(Verdict::kRed, Format(DRILLCAL_TEXT("the frame turns the part by %.2f deg, beyond "
                                                  "the plausible %.1f deg: check the nominal data "
                                                  "and the fixture"),
                                    rot, l.plausible_rotation_deg));
  }
  if (exact_fit) {
    // Three holes (or the direct / two-hole construction) leave no redundancy for the frame: the
    // fit-hole residuals only show how the measured hole pattern differs from the nominal shape,
    // which the hole distances already gate.
    acc.reasons.push_back(
        s.method == BaseMethod::kLeastSquares
            ? DRILLCAL_TEXT("three fit holes leave no redundancy: their residuals show only the "
                            "shape error of the hole pattern (gated by the hole distances); only "
                            "check holes test the frame itself")
        : s.method == BaseMethod::kTwoHole
            ? DRILLCAL_TEXT("the two-hole frame is built from its holes: their residuals show "
                            "only the shape error of the hole pattern (gated by the hole "
                            "distances); only check holes test the frame itself")
            : DRILLCAL_TEXT("the direct frame is built from its holes: their residuals show only "
                            "the shape error of the hole pattern (gated by the hole distances); "
                            "only check holes test the frame itself"));
  }
  if (acc.verdict == Verdict::kGreen && acc.reasons.size() <= 1) {
    acc.reasons.insert(
        acc.reasons.begin(),
        DRILLCAL_TEXT("all residuals, hole distances and predicted errors are within "
                      "limits"));
  }
  return acc;
}

}  // namespace drillcal
