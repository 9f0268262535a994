#include "core/workflow/step_acceptance.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/geometry/rotation.h"
#include "core/uncertainty/hole_budget.h"

#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace drillcal::workflow {

namespace {
// The two-sided normal quantile that keeps the family-wise false-alarm rate of `m` tests at
// `alpha` (Bonferroni).
double FamilyWiseK(double alpha, int m) {
  const boost::math::normal unit;
  return boost::math::quantile(unit, 1.0 - alpha / (2.0 * std::max(m, 1)));
}
}  // namespace

double RobotSigmaAtLeverMm(double rp_mm, double orientation_deg, double lever_mm) {
  return std::hypot(std::max(rp_mm, 0.0) / kRpPerSigma,
                    DegToRad(std::max(orientation_deg, 0.0)) * std::max(lever_mm, 0.0));
}

StepGates GatesFor(std::optional<double> declared_rp_mm, double orientation_deg, double lever_mm,
                   int moves, int laser_samples) {
  StepGates g;
  if (!declared_rp_mm || !(*declared_rp_mm > 0)) {
    g.basis =
        DRILLCAL_TEXT("the paper's fixed limit (the cell declares no robot_repeatability_mm)");
    return g;
  }
  // One axis of the robot's position scatter (ISO 9283 RP is the 3D radius holding ~99.7 %).
  const double sigma_r = *declared_rp_mm / kRpPerSigma;
  // A move's length error is the difference of two poses' errors along it, each the robot's
  // position and turn scatter at the holes: sqrt(2) times it. All holes of one move share it, so
  // the family is the moves: amber at 1 %, red at 0.1 % of good steps.
  const double sigma_len =
      std::sqrt(2.0) * RobotSigmaAtLeverMm(*declared_rp_mm, orientation_deg, lever_mm);
  g.direction_amber_mm = FamilyWiseK(0.01, moves) * sigma_len;
  g.direction_red_mm = FamilyWiseK(0.001, moves) * sigma_len;
  // The zero scatter enters every datum hole's depth as sigma / sqrt(laser_samples): amber when
  // that exceeds half the robot's per-axis sigma (the laser then adds over 12 % to the depth
  // error), red when it exceeds the robot's sigma (the laser dominates it).
  const double root_n = std::sqrt(static_cast<double>(std::max(laser_samples, 1)));
  g.zero_amber_mm = 0.5 * sigma_r * root_n;
  g.zero_red_mm = sigma_r * root_n;
  g.basis =
      Format(DRILLCAL_TEXT("from the declared robot repeatability RP %.3f mm"), *declared_rp_mm);
  return g;
}

Acceptance AcceptPosition(const PlateIdentification& id, const PlateScaleSummary& scale,
                          const PositionCalibrationSummary& pos, size_t plate_holes) {
  Acceptance a;
  const size_t found = id.holes.size();
  if (found < 3) {
    a.Raise(
        Verdict::kRed,
        Format(
            DRILLCAL_TEXT(
                "only %zu of %zu plate holes were identified: clean the plate and check the light"),
            found, plate_holes));
  } else if (found < plate_holes) {
    a.Raise(Verdict::kAmber,
            Format(DRILLCAL_TEXT("%zu of %zu plate holes identified (missing: %s)"), found,
                   plate_holes, id.missing_ids.empty() ? "?" : id.missing_ids.front().c_str()));
  }
  // Plate holes are made to +/-0.01 mm: residuals above that mean a bad detection or a dirty hole.
  if (pos.rms_mm > 0.02) {
    a.Raise(Verdict::kRed,
            Format(DRILLCAL_TEXT("plate holes deviate from the plate drawing by %.4f mm rms "
                                 "(limit 0.02 mm): wrong plate or dirt in a hole"),
                   pos.rms_mm));
  } else if (pos.rms_mm > 0.01) {
    a.Raise(Verdict::kAmber,
            Format(DRILLCAL_TEXT("plate holes deviate from the drawing by %.4f mm rms (above "
                                 "the 0.01 mm plate tolerance)"),
                   pos.rms_mm));
  }
  const double rel = scale.px_per_mm > 0 ? scale.sigma_px_per_mm / scale.px_per_mm : 1.0;
  if (rel > 1e-3) {
    a.Raise(
        Verdict::kRed,
        Format(DRILLCAL_TEXT("the pixel scale is uncertain by %.3f%% (limit 0.1%%)"), rel * 100));
  } else if (rel > 2e-4) {
    a.Raise(Verdict::kAmber,
            Format(DRILLCAL_TEXT("the pixel scale is uncertain by %.3f%%"), rel * 100));
  }
  // 0.02 mm at the spindle is 40 % of a 0.05 mm hole budget.
  if (pos.sigma_spindle_mm > 0.05) {
    a.Raise(Verdict::kRed,
            Format(DRILLCAL_TEXT("the spindle position is uncertain by %.3f mm (limit 0.05 mm)"),
                   pos.sigma_spindle_mm));
  } else if (pos.sigma_spindle_mm > 0.02) {
    a.Raise(Verdict::kAmber, Format(DRILLCAL_TEXT("the spindle position is uncertain by %.3f mm"),
                                    pos.sigma_spindle_mm));
  }
  if (a.verdict == Verdict::kGreen) {
    a.reasons.insert(
        a.reasons.begin(),
        Format(DRILLCAL_TEXT("all %zu plate holes identified; scale %.3f px/mm, "
                             "spindle at (%.3f, %.3f) mm +/- %.4f mm from the image fit"),
               found, scale.px_per_mm, pos.spindle_in_visual_mm.x(), pos.spindle_in_visual_mm.y(),
               pos.sigma_spindle_mm));
  }
  return a;
}

Acceptance AcceptDirection(const DirectionCalibrationSummary& s, bool sighting_used,
                           const StepGates& g) {
  Acceptance a;
  // Every 0.01 deg of camera rotation error moves each measured hole by ~0.04 mm (spindle ~215 mm
  // away): amber above 0.01 deg, red above 0.03 deg, unless the robot's declared scatter alone
  // explains that much (then 1.5x and 3x what it explains: more means the moves scatter more than
  // the robot should; the budget carries the rest).
  const double robot = s.sigma_rotation_robot_deg;
  const double amber_deg = std::max(0.01, 1.5 * robot), red_deg = std::max(0.03, 3.0 * robot);
  const std::string explained =
      robot > 0
          ? Format(DRILLCAL_TEXT(" (the robot's declared repeatability alone gives %.4f deg)"),
                   robot)
          : "";
  if (s.sigma_rotation_deg > red_deg) {
    a.Raise(Verdict::kRed,
            Format(DRILLCAL_TEXT("the camera rotation is uncertain by %.3f deg (limit %.3f deg)"),
                   s.sigma_rotation_deg, red_deg) +
                explained + ": " + DRILLCAL_TEXT("use longer moves or the spindle-hole sighting"));
  } else if (s.sigma_rotation_deg > amber_deg) {
    a.Raise(Verdict::kAmber,
            Format(DRILLCAL_TEXT("the camera rotation is uncertain by %.3f deg (amber above %.3f "
                                 "deg)"),
                   s.sigma_rotation_deg, amber_deg) +
                explained);
  }
  if (std::abs(s.scale_ratio - 1.0) > 0.01) {
    a.Raise(Verdict::kRed,
            Format(DRILLCAL_TEXT("image displacements are %.2f%% off the robot moves: the pixel "
                                 "scale or the plate definition is wrong"),
                   (s.scale_ratio - 1) * 100));
  } else if (std::abs(s.scale_ratio - 1.0) > 0.002) {
    a.Raise(Verdict::kAmber,
            Format(DRILLCAL_TEXT("image displacements are %.2f%% off the robot moves"),
                   (s.scale_ratio - 1) * 100));
  }
  // The paper accepts displacement errors below 0.06 mm; with a declared RP the limits follow
  // from the robot's scatter at the two poses of a move (GatesFor).
  if (s.max_length_error_mm > g.direction_red_mm) {
    a.Raise(Verdict::kRed,
            Format(DRILLCAL_TEXT(
                       "a hole moved %.3f mm more or less than the robot (limit %.3f mm, %s): the "
                       "robot scatters more than declared, or a hole was mis-detected"),
                   s.max_length_error_mm, g.direction_red_mm, g.basis.c_str()));
  } else if (g.direction_amber_mm > 0 && s.max_length_error_mm > g.direction_amber_mm) {
    a.Raise(
        Verdict::kAmber,
        Format(DRILLCAL_TEXT(
                   "a hole moved %.3f mm more or less than the robot (amber above %.3f mm, %s)"),
               s.max_length_error_mm, g.direction_amber_mm, g.basis.c_str()));
  }
  if (!sighting_used)
    a.reasons.push_back(
        DRILLCAL_TEXT("without the spindle-hole sighting the angle rests on short moves only"));
  if (a.verdict == Verdict::kGreen) {
    a.reasons.insert(
        a.reasons.begin(),
        Format(DRILLCAL_TEXT("camera rotation %.4f +/- %.4f deg; moves match the image to %.2f%%"),
               s.camera_rotation_deg, s.sigma_rotation_deg, (s.scale_ratio - 1) * 100));
  }
  return a;
}

Acceptance AcceptLaser(const LaserCalibrationSummary& s) {
  Acceptance a;
  if (s.rms_mm > 0.05) {
    a.Raise(Verdict::kRed,
            Format(DRILLCAL_TEXT("laser readings scatter %.3f mm around the fitted line (limit "
                                 "0.05 mm): check the gauge blocks and the spot"),
                   s.rms_mm));
  } else if (s.rms_mm > 0.01) {
    a.Raise(
        Verdict::kAmber,
        Format(DRILLCAL_TEXT("laser readings scatter %.3f mm around the fitted line"), s.rms_mm));
  }
  if (s.beam_angle_deg < 45) {
    a.Raise(Verdict::kRed,
            Format(DRILLCAL_TEXT("a beam angle of %.1f deg is implausibly flat for this mounting"),
                   s.beam_angle_deg));
  }
  if (s.residuals_mm.size() < 3)
    a.Raise(Verdict::kAmber, DRILLCAL_TEXT("only two gauge heights: the fit cannot be checked"));
  if (a.verdict == Verdict::kGreen) {
    a.reasons.insert(
        a.reasons.begin(),
        Format(DRILLCAL_TEXT("beam angle %.3f +/- %.3f deg from %zu gauges, residual %.4f mm rms"),
               s.beam_angle_deg, s.sigma_beam_angle_deg, s.residuals_mm.size(), s.rms_mm));
  }
  return a;
}

Acceptance AcceptLaserZero(const LaserZeroSummary& s, const StepGates& g) {
  Acceptance a;
  if (s.sigma_mm > g.zero_red_mm) {
    a.Raise(Verdict::kRed,
            Format(DRILLCAL_TEXT("the laser readings at the safety height scatter %.3f mm (limit "
                                 "%.3f mm, %s): the robot or the part is moving, or the spot "
                                 "is on a bad surface"),
                   s.sigma_mm, g.zero_red_mm, g.basis.c_str()));
  } else if (s.sigma_mm > g.zero_amber_mm) {
    a.Raise(
        Verdict::kAmber,
        Format(DRILLCAL_TEXT(
                   "the laser readings at the safety height scatter %.3f mm (amber above %.3f mm, "
                   "%s)"),
               s.sigma_mm, g.zero_amber_mm, g.basis.c_str()));
  }
  if (a.verdict == Verdict::kGreen) {
    a.reasons.insert(a.reasons.begin(),
                     Format(DRILLCAL_TEXT("s_z0 = %.4f mm +/- %.4f mm from %d readings"), s.s_z0_mm,
                            s.sigma_mean_mm, s.count));
  }
  return a;
}

}  // namespace drillcal::workflow
