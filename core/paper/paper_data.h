#pragma once

// The numbers printed in the reference paper (../shared/reference/000_2230f908a6950ee5.txt), copied
// exactly as printed, typos included. Pixel coordinates are In-Sight image coordinates (1600 x
// 1200).
#include "core/geometry/pose.h"

#include <array>

namespace drillcal::paper {

struct Px {
  double u, v;
};

// Table 1: plate holes P1..P5 (px).
inline constexpr std::array<Px, 5> kTable1 = {
    {{872.5, 594.5}, {437.25, 344.5}, {1120.5, 158.25}, {623.5, 1028.5}, {1307.25, 842}}};
// Section 4.1: 1 mm = 50.11 px from d15, d14, d13, d12 = 10 mm.
inline constexpr double kScale = 50.11;
inline constexpr double kHoleSpacingMm = 10.0;
// Table 2: plate holes in the camera frame moved to the centre of view (mm), 4 decimals.
inline constexpr std::array<Px, 5> kTable2 = {
    {{1.4468, -0.1098}, {-7.2392, 5.0988}, {6.396, -8.8157}, {-3.5223, 0.5513}, {10.1229, 4.8294}}};
// Equation 1 inputs and result (mm).
inline constexpr double kL1 = 185.0, kL2 = 109.0;
inline constexpr Px kSpindle = {-186.5838, 106.1815};
// Centre of view implied by Table 2 (half of the 1600 x 1200 In-Sight 5403 image).
inline constexpr Px kCentreOfView = {800.0, 600.0};

// Tables 3 and 4: P1..P3 before / after the move, positions 1 and 2 (px).
inline constexpr std::array<std::array<Px, 3>, 2> kTable3 = {
    {{{{947.25, 700.25}, {470.25, 686.75}, {959, 224.75}}},
     {{{1350.75, 878.25}, {847.75, 866.25}, {1365.5, 375.5}}}}};
inline constexpr std::array<std::array<Px, 3>, 2> kTable4 = {
    {{{{949.75, 915.5}, {473.5, 902.5}, {961.25, 439.25}}},
     {{{771.25, 875.25}, {268.75, 863.75}, {785.5, 372.5}}}}};
// Robot TCP poses before and after the move (section 4.1), positions 1 and 2.
inline const std::array<XyzAbc, 2> kDirBefore = {
    XyzAbc{1354.51, -2622.83, 1494.66, -90.08, -0.55, -1.57},
    XyzAbc{1545.86, -2665.15, 1461.93, -89.4, 0.3, -1.56}};
inline const std::array<XyzAbc, 2> kDirAfter = {
    XyzAbc{1354.68, -2622.78, 1499.15, -90.07, -0.55, -1.57},
    XyzAbc{1534.36, -2665.26, 1462.24, -89.4, 0.3, -1.56}};
// Pixel scales stated for positions 1 and 2.
inline constexpr std::array<double, 2> kDirScale = {47.741, 50.2792};
// Table 5: hole displacements (mm) and the robot displacement, positions 1 (+X) and 2 (+Y).
inline constexpr std::array<std::array<Px, 3>, 2> kTable5 = {
    {{{{0.0524, 4.5087}, {0.0576, 4.5191}, {0.0471, 4.493}}},
     {{{-11.5320, -0.0596}, {-11.5221, -0.0498}, {-11.5420, -0.0543}}}}};
inline constexpr std::array<double, 2> kTable5Move = {4.493, 11.5047};
inline constexpr double kTable5Bound = 0.06;  // "the error ... is less than 0.06 mm"

// Table 6: gauge heights (mm) and laser readings (mm).
inline constexpr std::array<double, 7> kGauge = {0, 20, 30, 40, 50, 60, 70};
inline constexpr std::array<double, 7> kReading = {-60.4,  -81.2,  -91.6, -102,
                                                   -112.4, -122.8, -133.2};
// theta_z = arcsin(10 / 10.4); s_z0 = -34.8 mm at d = 45 mm.
inline constexpr double kBeamD = 10.0, kBeamS = 10.4;
inline constexpr double kLaserZero = -34.8, kSafetyHeight = 45.0;

// Table 7: P1..P3 pixel, laser reading, robot pose.
inline constexpr std::array<Px, 3> kTable7Px = {
    {{855.5, 573.5}, {881.75, 585.00}, {889.5, 590.75}}};
inline constexpr std::array<double, 3> kTable7Laser = {-36.5, -36.3, -36.3};
inline const std::array<XyzAbc, 3> kTable7Pose = {
    XyzAbc{185.09, -2609.33, 1689.50, -89.99, 0.026, 0.0259},
    XyzAbc{215.49, -2609.37, 1689.62, -89.99, 0.021, 0.020},
    XyzAbc{185.57, -2609.41, 1659.88, -90.00, 0.021, 0.024}};
// Table 8: P1..P3 in robot base coordinates before the change (mm).
inline constexpr std::array<std::array<double, 3>, 3> kTable8 = {
    {{183.894, -2608.07, 1690.07}, {213.73, -2608.31, 1689.94}, {183.64, -2608.34, 1660.08}}};
// The manual workpiece frame set for the experiment.
inline const XyzAbc kTrueError{12, -5, -12, -0.3, -0.05, -0.01};
// Table 9: P1..P3 pixel and laser after the change.
inline constexpr std::array<Px, 3> kTable9Px = {
    {{620.75, 396.75}, {637.75, 396.5}, {648.25, 406.75}}};
inline constexpr std::array<double, 3> kTable9Laser = {-39.1, -39.2, -39.0};
// Table 10: P1..P3 in robot base coordinates after the change (mm).
inline constexpr std::array<std::array<double, 3>, 3> kTable10 = {
    {{189.10, -2605.55, 1694.05}, {219.124, -2605.49, 1694.18}, {188.82, -2605.72, 1664.03}}};
// Section 4.2: compensation matrices reported for the direct and the least-squares method.
inline const XyzAbc kDirectResult{13.70174, -6.99429, -12.833, -0.36, -0.08, -0.0188};
inline const XyzAbc kLsqResult{12.064, -6.9798, -12.064, -0.36082, -0.02936, -0.01886};

}  // namespace drillcal::paper
