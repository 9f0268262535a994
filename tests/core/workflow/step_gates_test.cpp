#include "core/workflow/step_acceptance.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace drillcal;
using namespace drillcal::workflow;

TEST_CASE("Step gates: the paper's fixed limits when the cell declares no repeatability") {
  const StepGates g = GatesFor(std::nullopt, 0.002, 220, 4, 8);
  CHECK(g.direction_red_mm == 0.06);
  CHECK(g.direction_amber_mm == 0);
  CHECK(g.zero_amber_mm == 0.01);
  CHECK(g.zero_red_mm == 0.05);
  CHECK(g.basis.find("declares no") != std::string::npos);
}

TEST_CASE("Step gates follow from the declared robot repeatability") {
  // RP 0.08 mm (a KR 500): sigma 0.08 / 3.616 per axis; a move's length error sqrt(2) sigma.
  // Two-sided normal quantiles of 1 - alpha / (2 * 4 moves), from a table: alpha 1 % -> 3.0233,
  // 0.1 % -> 3.6623.
  const double sigma = 0.08 / 3.616, len = std::sqrt(2.0) * sigma;
  const StepGates g = GatesFor(0.08, 0, 0, 4, 8);
  CHECK(g.direction_amber_mm == Approx(3.0233 * len).epsilon(1e-4));
  CHECK(g.direction_red_mm == Approx(3.6623 * len).epsilon(1e-4));
  CHECK(g.direction_red_mm > 0.06);  // the paper's limit would fail a KR 500 by design
  // Laser zero: the averaged reading's sigma (one reading's / sqrt(8)) against the robot's.
  CHECK(g.zero_amber_mm == Approx(0.5 * sigma * std::sqrt(8.0)).epsilon(1e-12));
  CHECK(g.zero_red_mm == Approx(sigma * std::sqrt(8.0)).epsilon(1e-12));
  // The head's orientation scatter (0.005 deg, holes 220 mm from the TCP) adds its turn at both
  // poses: sqrt(2 (sigma^2 + (0.005 deg x 220 mm)^2)).
  const double turn = 0.005 * M_PI / 180 * 220;
  CHECK(GatesFor(0.08, 0.005, 220, 4, 8).direction_red_mm ==
        Approx(3.6623 * std::sqrt(2 * (sigma * sigma + turn * turn))).epsilon(1e-4));
  // More moves, wider limits (the same family-wise rate).
  CHECK(GatesFor(0.08, 0, 0, 8, 8).direction_red_mm > g.direction_red_mm);

  DirectionCalibrationSummary d;
  d.sigma_rotation_deg = 0.001;
  d.max_length_error_mm = 0.07;  // red by the paper, within a KR 500's scatter
  CHECK(AcceptDirection(d, true).verdict == Verdict::kRed);
  CHECK(AcceptDirection(d, true, g).verdict == Verdict::kGreen);
  d.max_length_error_mm = 0.10;
  const Acceptance amber = AcceptDirection(d, true, g);
  CHECK(amber.verdict == Verdict::kAmber);
  CHECK(amber.reasons.front().find("RP 0.080 mm") != std::string::npos);
  d.max_length_error_mm = 0.13;
  CHECK(AcceptDirection(d, true, g).verdict == Verdict::kRed);

  // The camera rotation's own gate: 0.01 / 0.03 deg, or 1.5x / 3x what the declared robot alone
  // explains when that is more (a KR 500's sighting gives ~0.01 deg by itself).
  DirectionCalibrationSummary rot;
  rot.sigma_rotation_deg = 0.012;
  CHECK(AcceptDirection(rot, true).verdict == Verdict::kAmber);
  rot.sigma_rotation_robot_deg = 0.010;
  CHECK(AcceptDirection(rot, true).verdict == Verdict::kGreen);
  rot.sigma_rotation_deg = 0.020;
  const Acceptance more = AcceptDirection(rot, true);
  CHECK(more.verdict == Verdict::kAmber);
  CHECK(more.reasons.front().find("alone gives 0.0100 deg") != std::string::npos);
  rot.sigma_rotation_deg = 0.031;
  CHECK(AcceptDirection(rot, true).verdict == Verdict::kRed);

  LaserZeroSummary z;
  z.sigma_mm = 0.02;  // the KR-500-like scenario's laser noise
  CHECK(AcceptLaserZero(z).verdict == Verdict::kAmber);
  CHECK(AcceptLaserZero(z, g).verdict == Verdict::kGreen);
  z.sigma_mm = 0.07;
  CHECK(AcceptLaserZero(z, g).verdict == Verdict::kRed);
}
