// Paper section 4.2 (base detection): Tables 7-10 and the two compensation frames recomputed.
#include "core/basedetect/base_detection.h"
#include "core/calibration/calibration.h"
#include "core/common/format.h"
#include "core/model/measurement_model.h"
#include "core/paper/paper_data.h"
#include "core/paper/reproduction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace drillcal::paper {
namespace {

Eigen::Vector3d P(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// The head as the paper's Table 7 -> 8 conversion needs it: the pose is a camera-centred TCP whose
// tool X looks at the plate (KUKA #X); image right = base -X, image down = base -Z at A = -90.
HeadCalibration PaperHead(double px_per_mm, double beam_angle_deg, double zero_mm) {
  HeadCalibration c;
  c.approach_axis = ToolApproachAxis::kX;
  c.camera_mount_deg = 180.0;
  c.camera_rotation_deg = 0.0;
  c.spindle_in_visual_mm = {0, 0};
  c.px_per_mm = px_per_mm;
  c.image_centre_px = {kCentreOfView.u, kCentreOfView.v};
  c.laser_beam_angle_deg = beam_angle_deg;
  c.laser_reading_sign = -1.0;
  c.laser_zero_mm = zero_mm;
  c.safety_height_mm = 0.0;  // Table 8 puts the holes within 2 mm of the TCP
  return c;
}

HoleList Holes(const std::array<std::array<double, 3>, 3>& t) {
  HoleList h(3);
  for (int i = 0; i < 3; ++i) {
    h[i].id = "P" + std::to_string(i + 1);
    h[i].p_mm = P(t[i]);
  }
  return h;
}

std::vector<double> Six(const XyzAbc& f) { return {f.x, f.y, f.z, f.a, f.b, f.c}; }

double WorstMiss(const Rigid3& c) {
  double w = 0;
  for (int i = 0; i < 3; ++i) w = std::max(w, (c * P(kTable8[i]) - P(kTable10[i])).norm());
  return w;
}

}  // namespace

std::vector<ReproductionItem> ReproduceBaseDetection() {
  std::vector<ReproductionItem> out;
  const double theta_z = RadToDeg(std::asin(kBeamD / kBeamS));

  // 11. Table 7 -> Table 8 with the paper's stated calibration.
  {
    const HeadCalibration cal = PaperHead(kScale, theta_z, kLaserZero);
    std::vector<double> paper, ours;
    double worst = 0;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d p =
          HoleInBase({{kTable7Px[i].u, kTable7Px[i].v}, kTable7Laser[i], kTable7Pose[i]}, cal);
      for (int k = 0; k < 3; ++k) {
        paper.push_back(kTable8[i][k]);
        ours.push_back(p(k));
        worst = std::max(worst, std::abs(p(k) - kTable8[i][k]));
      }
    }
    ReproductionItem it{
        "Table 7 -> Table 8 with the stated calibration (50.11 px/mm, theta_z, s_z0 = -34.8): "
        "P1..P3 x,y,z (mm)",
        paper, ours};
    it.verdict = worst <= 0.011 ? ReproVerdict::kReproduced : ReproVerdict::kNotReproduced;
    it.reason = Format(
        "largest difference %.3f mm (threshold 0.011 mm: the 0.01 mm print plus rounding); "
        "computed with a camera-centred TCP looking along tool X, the image centre at (800, 600) "
        "and the surface at the TCP when the laser reads s_z0",
        worst);
    out.push_back(it);
  }

  // 12-14. What Table 8 was computed with: fit scale, depth slope and zero to Table 7 -> 8.
  double s_fit = 0, b_fit = 0, a_fit = 0, worst_fit = 0, slope_sigma = 0, slope_used = 0;
  {
    double num = 0, den = 0;
    std::vector<double> depth, reading;
    const Eigen::Matrix3d head_from_tool = ToolFromHeadRotation(ToolApproachAxis::kX).transpose();
    for (int i = 0; i < 3; ++i) {
      const Rigid3 pose = RigidFromXyzAbc(kTable7Pose[i]);
      const Eigen::Vector3d ph = head_from_tool * (pose.inverse() * P(kTable8[i]));
      const Eigen::Vector2d off(kTable7Px[i].u - kCentreOfView.u, kTable7Px[i].v - kCentreOfView.v);
      // head xy = -(px - c) / s  (mount 180)
      num += (-off).dot(ph.head<2>());
      den += ph.head<2>().squaredNorm();
      depth.push_back(ph.z());
      reading.push_back(kTable7Laser[i]);
    }
    s_fit = num / den;
    const double rm = (reading[0] + reading[1] + reading[2]) / 3,
                 dm = (depth[0] + depth[1] + depth[2]) / 3;
    double sxy = 0, sxx = 0;
    for (int i = 0; i < 3; ++i) {
      sxy += (reading[i] - rm) * (depth[i] - dm);
      sxx += (reading[i] - rm) * (reading[i] - rm);
    }
    b_fit = sxy / sxx;  // depth = a + b * reading (free slope, for the record)
    // Table 8 is printed to 0.01 mm and Table 7's readings to 0.1 mm: uniform rounding errors of
    // sigma 0.01 / sqrt(12) in depth and 0.1 / sqrt(12) in the reading (the latter through the
    // slope, errors in variables) leave the slope known only to sqrt(sd^2 + b^2 sr^2) / sqrt(Sxx),
    // so the zero is fitted with the paper's sin(theta_z).
    const double sd = 0.01 / std::sqrt(12.0), sr = 0.1 / std::sqrt(12.0);
    slope_sigma = std::sqrt(sd * sd + b_fit * b_fit * sr * sr) / std::sqrt(sxx);
    slope_used = kBeamD / kBeamS;
    a_fit = dm - slope_used * rm;
    // Residual of the fitted conversion in base coordinates.
    HeadCalibration fit = PaperHead(s_fit, theta_z, -a_fit / slope_used);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d p =
          HoleInBase({{kTable7Px[i].u, kTable7Px[i].v}, kTable7Laser[i], kTable7Pose[i]}, fit);
      worst_fit = std::max(worst_fit, (p - P(kTable8[i])).cwiseAbs().maxCoeff());
    }
    ReproductionItem scale{
        "Table 7 -> Table 8: pixel scale the conversion actually used (px/mm)", {kScale}, {s_fit}};
    scale.verdict =
        std::abs(s_fit - kScale) < 0.05 ? ReproVerdict::kReproduced : ReproVerdict::kNotReproduced;
    scale.reason = Format(
        "fitted to the six lateral offsets of Table 8 from the Table 7 poses; with it (and items "
        "below) Table 8 is "
        "reproduced to %.3f mm; the calibrated 50.11 px/mm is %.1f%% larger",
        worst_fit, (kScale / s_fit - 1) * 100);
    out.push_back(scale);
    ReproductionItem slope{"Table 7 -> Table 8: depth change per mm of laser reading (sin theta_z)",
                           {kBeamD / kBeamS},
                           {b_fit}};
    slope.verdict = std::abs(b_fit - kBeamD / kBeamS) < 2 * slope_sigma
                        ? ReproVerdict::kReproduced
                        : ReproVerdict::kNotReproduced;
    const double z = (b_fit - kBeamD / kBeamS) / slope_sigma;
    slope.reason =
        Format(
            "fitted along the tool axis over P1..P3: %.3f +/- %.3f (1 sigma of the printed "
            "rounding: Table 8 to 0.01 mm, Table 7's readings to 0.1 mm over a %.2f mm span); "
            "sin(theta_z) = %.4f lies %.2f sigma away (threshold 2)",
            b_fit, slope_sigma,
            *std::max_element(reading.begin(), reading.end()) -
                *std::min_element(reading.begin(), reading.end()),
            kBeamD / kBeamS, std::abs(z)) +
        (slope_sigma > 0.05 * kBeamD / kBeamS
             ? Format("; the tables pin the slope only to +/- %.0f %%, so this does not test it",
                      100 * slope_sigma / (kBeamD / kBeamS))
             : std::string());
    out.push_back(slope);
    ReproductionItem zero{"Table 7 -> Table 8: laser zero s_z0 the conversion actually used (mm)",
                          {kLaserZero},
                          {-a_fit / slope_used}};
    zero.verdict = std::abs(-a_fit / slope_used - kLaserZero) < 0.05 ? ReproVerdict::kReproduced
                                                                     : ReproVerdict::kNotReproduced;
    zero.reason = Format(
        "the reading at which a hole lies at the TCP depth, with the slope fixed to sin(theta_z); "
        "%.2f mm of depth "
        "differ from the stated s_z0",
        (kLaserZero + a_fit / slope_used) * slope_used);
    out.push_back(zero);
  }

  // 15. Table 9 -> Table 10 with the conversion of items 12-14 and the robot at the Table 7 poses.
  {
    HeadCalibration fit = PaperHead(s_fit, theta_z, -a_fit / slope_used);
    std::vector<double> paper, ours;
    double worst = 0;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d p =
          HoleInBase({{kTable9Px[i].u, kTable9Px[i].v}, kTable9Laser[i], kTable7Pose[i]}, fit);
      for (int k = 0; k < 3; ++k) {
        paper.push_back(kTable10[i][k]);
        ours.push_back(p(k));
        worst = std::max(worst, std::abs(p(k) - kTable10[i][k]));
      }
    }
    const Rigid3 truth = RigidFromXyzAbc(kTrueError);
    double moved = 0;
    for (int i = 0; i < 3; ++i)
      moved = std::max(moved, (truth * RigidFromXyzAbc(kTable7Pose[i]).translation() -
                               RigidFromXyzAbc(kTable7Pose[i]).translation())
                                  .norm());
    ReproductionItem it{
        "Table 9 -> Table 10 with that conversion and the robot back at the Table 7 poses: P1..P3 "
        "x,y,z (mm)",
        paper, ours};
    it.verdict = worst <= 0.02 ? ReproVerdict::kReproduced : ReproVerdict::kNotReproduced;
    it.reason = Format(
        "the text gives no poses for Table 9; with the Table 7 poses Table 10 follows to %.3f mm "
        "(threshold 0.02 mm); the text says the poses were repeated in a workpiece frame "
        "[12, -5, -12, -0.3, -0.05, -0.01], which would have moved the robot by %.1f mm",
        worst, moved);
    out.push_back(it);
  }

  // 16-17. Compensation frames from Tables 8 and 10.
  const HoleList nominal = Holes(kTable8), measured = Holes(kTable10);
  double dist_worst = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      dist_worst = std::max(dist_worst, std::abs((P(kTable8[i]) - P(kTable8[j])).norm() -
                                                 (P(kTable10[i]) - P(kTable10[j])).norm()));
    }
  }
  for (BaseMethod m : {BaseMethod::kDirect, BaseMethod::kLeastSquares}) {
    BaseDetectionOptions o;
    o.method = m;
    const auto s = DetectBase(nominal, measured, o);
    const XyzAbc paper_f = m == BaseMethod::kDirect ? kDirectResult : kLsqResult;
    const Rigid3 pc = RigidFromXyzAbc(paper_f);
    const double paper_miss = std::min(WorstMiss(pc), WorstMiss(pc.inverse()));
    ReproductionItem it{std::string("Tables 8, 10 -> compensation frame, ") +
                            (m == BaseMethod::kDirect ? "direct" : "least squares") +
                            " method: X, Y, Z (mm), A, B, C (deg)",
                        Six(paper_f), Six(XyzAbcFromRigid(s->actual_from_nominal))};
    // Reproduced when the paper's frame maps Table 8 onto Table 10 as well as ours does (within
    // 0.02 mm of our worst residual).
    const double threshold = s->max_mm + 0.02;
    it.verdict = paper_miss <= threshold ? ReproVerdict::kReproduced : ReproVerdict::kNotReproduced;
    it.reason = Format(
                    "threshold: the paper's frame within %.3f mm of Table 10 (our worst residual + "
                    "0.02 mm); ",
                    threshold) +
                Format(
                    "ours is actual_from_nominal (the paper's Tco is its inverse); the paper's "
                    "frame, applied "
                    "either way, maps Table 8 "
                    "%.1f mm or more away from Table 10, ours within %.3f mm; the tables violate "
                    "rigidity by "
                    "up to %.3f mm in "
                    "inter-hole distance, which over 30 mm baselines and a 3.1 m lever arm moves "
                    "X, Y, Z by "
                    "tens of mm",
                    paper_miss, s->max_mm, dist_worst);
    // A printed value that repeats another one's digits with the opposite sign (the lsq frame's
    // Z = -X) is noted as such, from the numbers.
    if (std::abs(paper_f.z + paper_f.x) < 5e-4 && std::abs(paper_f.x) > 1)
      it.reason += Format("; its printed Z = %.3f is -X (X = %.3f) to every printed digit",
                          paper_f.z, paper_f.x);
    out.push_back(it);
  }

  // 18. The stated installation error vs what Tables 8 and 10 show.
  {
    BaseDetectionOptions o;
    const auto s = DetectBase(nominal, measured, o);
    const Rigid3 truth = RigidFromXyzAbc(kTrueError);
    Eigen::Vector3d mean_shift = Eigen::Vector3d::Zero(), truth_shift = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      mean_shift += (P(kTable10[i]) - P(kTable8[i])) / 3.0;
      truth_shift += (truth * P(kTable8[i]) - P(kTable8[i])) / 3.0;
    }
    ReproductionItem it{
        "Tables 8, 10 -> the set workpiece offset [12, -5, -12, -0.3, -0.05, -0.01] (mm, deg)",
        Six(kTrueError), Six(XyzAbcFromRigid(s->actual_from_nominal))};
    // Reproduced when the set offset moves the three holes on average as the tables show, to
    // 0.05 mm (Tables 8 and 10 are printed to 0.01 mm; the holes' own scatter is ~0.2 mm).
    const double gap = (mean_shift - truth_shift).norm();
    it.verdict = gap <= 0.05 ? ReproVerdict::kReproduced : ReproVerdict::kNotReproduced;
    it.reason = Format(
                    "Table 10 - Table 8 is a mean shift of (%.2f, %.2f, %.2f) mm; the set "
                    "offset would shift these holes by ",
                    mean_shift.x(), mean_shift.y(), mean_shift.z()) +
                Format("(%.2f, %.2f, %.2f) mm: %.1f mm apart (threshold 0.05 mm)", truth_shift.x(),
                       truth_shift.y(), truth_shift.z(), gap);
    out.push_back(it);
  }
  return out;
}

}  // namespace drillcal::paper
