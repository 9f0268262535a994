// Paper section 4.1 (calibration): Tables 1-6 recomputed.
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

Eigen::Vector2d V(const Px& p) { return {p.u, p.v}; }

PixelHoles Table1() {
  PixelHoles h;
  for (int i = 0; i < 5; ++i) h["P" + std::to_string(i + 1)] = V(kTable1[i]);
  return h;
}

// Worst verdict of a tuple compared element-wise; collects the per-element reasons that are not
// "reproduced".
ReproVerdict CompareTuple(const std::vector<double>& paper, const std::vector<double>& ours,
                          int decimals, double tol, std::string* why) {
  ReproVerdict worst = ReproVerdict::kReproduced;
  for (size_t i = 0; i < paper.size(); ++i) {
    std::string w;
    const ReproVerdict v = ClassifyNumber(paper[i], ours[i], decimals, tol, &w);
    if (v != ReproVerdict::kReproduced && why) *why += (why->empty() ? "" : "; ") + w;
    if (static_cast<int>(v) > static_cast<int>(worst)) worst = v;
  }
  return worst;
}

}  // namespace

std::vector<ReproductionItem> ReproduceCalibration() {
  std::vector<ReproductionItem> out;
  const PixelHoles t1 = Table1();

  // 1. Pixel scale from Table 1.
  PlateScaleOptions so;
  so.plate = PaperFiveHolePlate();
  so.all_pairs = false;
  const auto s_p1 = CalibratePlateScale(t1, so);
  so.all_pairs = true;
  const auto s_all = CalibratePlateScale(t1, so);
  double lo = 1e9, hi = 0;
  for (const auto& p : s_p1->pairs) {
    lo = std::min(lo, p.measured_px / p.nominal_mm);
    hi = std::max(hi, p.measured_px / p.nominal_mm);
  }
  {
    ReproductionItem it{"Table 1 -> pixel scale from d12, d13, d14, d15 = 10 mm (px/mm)",
                        {kScale},
                        {s_p1->px_per_mm}};
    it.verdict = std::abs(kScale - s_p1->px_per_mm) <= 0.005 ? ReproVerdict::kReproduced
                                                             : ReproVerdict::kNotReproduced;
    it.reason = Format(
        "least squares over the four pairs with P1; single pairs give %.2f to %.2f px/mm (a %.3f "
        "mm spread "
        "over 10 mm, above the plate's +/-0.01 mm tolerance); over all 10 pairs: %.3f px/mm",
        lo, hi, (hi - lo) * 10.0 / s_p1->px_per_mm, s_all->px_per_mm);
    out.push_back(it);
  }

  // 2. Table 2: visual coordinates, origin at the centre of view, scale from Table 1.
  const Eigen::Vector2d centre(kCentreOfView.u, kCentreOfView.v);
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector2d v = VisualFromPixel(V(kTable1[i]), centre, s_p1->px_per_mm);
    const double paper_xy[2] = {kTable2[i].u, kTable2[i].v};
    for (int k = 0; k < 2; ++k) {
      ReproductionItem it{
          "Table 1 -> Table 2: P" + std::to_string(i + 1) + (k ? " y" : " x") + " (mm)",
          {paper_xy[k]},
          {v(k)}};
      std::string why;
      it.verdict = ClassifyNumber(paper_xy[k], v(k), 4, 1.5e-4, &why);
      it.reason = it.verdict == ReproVerdict::kReproduced
                      ? "(u - 800) / s, (v - 600) / s with the unrounded scale from item 1"
                      : why + " (from (u - 800) / s, (v - 600) / s)";
      out.push_back(it);
    }
  }

  // 3. Equation 1: spindle hole in visual coordinates.
  {
    PositionCalibrationOptions po;
    po.plate = PaperFiveHolePlate();
    po.px_per_mm = s_p1->px_per_mm;
    po.image_centre_px = centre;
    const auto pc = CalibratePosition(t1, po);
    // The closest variant of the printed formula: either direction sign, l1/l2 on either axis.
    const Eigen::Vector2d p1 = VisualFromPixel(t1.at("P1"), centre, po.px_per_mm);
    double best = 1e9;
    for (const std::string& a : {"P2", "P3", "P4", "P5"}) {
      for (const std::string& b : {"P2", "P3", "P4", "P5"}) {
        if (a == b) continue;
        for (double sa : {1.0, -1.0}) {
          for (double sb : {1.0, -1.0}) {
            const Eigen::Vector2d ua =
                (VisualFromPixel(t1.at(a), centre, po.px_per_mm) - p1).normalized();
            const Eigen::Vector2d ub =
                (VisualFromPixel(t1.at(b), centre, po.px_per_mm) - p1).normalized();
            const Eigen::Vector2d d = p1 + sa * kL1 * ua + sb * kL2 * ub;
            const double e = (d - Eigen::Vector2d(kSpindle.u, kSpindle.v)).norm();
            best = std::min(best, e);
          }
        }
      }
    }
    ReproductionItem it{
        "Equation 1 -> spindle hole (dx, dy) in visual coordinates (mm), l1 = 185, l2 = 109",
        {kSpindle.u, kSpindle.v},
        {pc->equation1_mm.x(), pc->equation1_mm.y()}};
    std::string why;
    it.verdict = CompareTuple(it.paper, it.ours, 4, 2e-3, &why);
    it.reason = Format(
        "OP1 + u(P1P4) l1 + u(P1P2) l2 as printed misses by %.3f mm; the closest of 48 sign/axis "
        "variants of the "
        "formula misses by %.3f mm; a least-squares fit of all five holes gives (%.3f, %.3f) +/- "
        "%.3f mm",
        (pc->equation1_mm - Eigen::Vector2d(kSpindle.u, kSpindle.v)).norm(), best,
        pc->spindle_in_visual_mm.x(), pc->spindle_in_visual_mm.y(), pc->sigma_spindle_mm);
    out.push_back(it);
  }

  // 4. Robot move lengths from the poses.
  {
    std::vector<double> ours;
    for (int k = 0; k < 2; ++k) {
      ours.push_back((Eigen::Vector3d(kDirAfter[k].x, kDirAfter[k].y, kDirAfter[k].z) -
                      Eigen::Vector3d(kDirBefore[k].x, kDirBefore[k].y, kDirBefore[k].z))
                         .norm());
    }
    ReproductionItem it{"Section 4.1 poses -> robot move lengths, positions 1 and 2 (mm)",
                        {kTable5Move[0], kTable5Move[1]},
                        ours};
    std::string why;
    it.verdict = CompareTuple(it.paper, it.ours, 4, 6e-4, &why);
    it.reason = it.verdict == ReproVerdict::kReproduced
                    ? "|t_after - t_before| of the printed TCP poses"
                    : why;
    out.push_back(it);
  }

  // 5. Direction of the moves in the tool frame (stated: +X for position 1, +Y for position 2).
  {
    std::vector<double> ours;
    double worst_deg = 0;
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d d = MoveInTool(kDirBefore[k], kDirAfter[k]).normalized();
      const Eigen::Vector3d stated = k == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      worst_deg = std::max(worst_deg, RadToDeg(std::acos(std::clamp(d.dot(stated), -1.0, 1.0))));
      for (int c = 0; c < 3; ++c) ours.push_back(d(c));
    }
    ReproductionItem it{
        "Section 4.1 poses -> move directions in the tool frame (unit vectors, positions 1 and 2)",
        {1, 0, 0, 0, 1, 0},
        ours};
    it.verdict = worst_deg < 5 ? ReproVerdict::kReproduced : ReproVerdict::kNotReproduced;
    auto axis_name = [](const Eigen::Vector3d& d) {
      int i = 0;
      d.cwiseAbs().maxCoeff(&i);
      return std::string(d(i) > 0 ? "+" : "-") + "XYZ"[i];
    };
    it.reason = "with KUKA's R = Rz(A) Ry(B) Rx(C) the printed poses move along tool " +
                axis_name(MoveInTool(kDirBefore[0], kDirAfter[0])) + " and " +
                axis_name(MoveInTool(kDirBefore[1], kDirAfter[1])) +
                Format(", not +X and +Y as stated (%.0f deg apart for position 2, threshold 5 deg)",
                       worst_deg);
    out.push_back(it);
  }

  // 6. Table 5 from Tables 3 and 4 with the stated scales.
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d d_px = V(kTable4[k][i]) - V(kTable3[k][i]);
      const Eigen::Vector2d d = d_px / kDirScale[k];
      const double paper_xy[2] = {kTable5[k][i].u, kTable5[k][i].v};
      for (int c = 0; c < 2; ++c) {
        ReproductionItem it{"Tables 3, 4 -> Table 5: position " + std::to_string(k + 1) + " P" +
                                std::to_string(i + 1) + (c ? " dy" : " dx") + " (mm)",
                            {paper_xy[c]},
                            {d(c)}};
        std::string why;
        it.verdict = ClassifyNumber(paper_xy[c], d(c), 4, 1.5e-4, &why);
        if (it.verdict == ReproVerdict::kReproduced) {
          it.reason = Format("(Table 4 - Table 3) / %.4f px/mm", kDirScale[k]);
        } else {
          const double implied_px = paper_xy[c] * kDirScale[k];
          it.reason = why + Format(
                                "; the paper's value is %.2f px at %.4f px/mm where the tables "
                                "give %.2f px, or the tables' px at an "
                                "implied %.3f px/mm",
                                implied_px, kDirScale[k], d_px(c), d_px(c) / paper_xy[c]);
          if (std::abs(std::abs(implied_px - d_px(c)) - 0.5) < 0.02) {
            it.verdict = ReproVerdict::kTypo;
            it.reason = why + Format(
                                  "; exactly 0.5 px (%.2f vs %.2f px): one coordinate in Table 3 "
                                  "or 4 is mistyped",
                                  implied_px, d_px(c));
          }
        }
        out.push_back(it);
      }
    }
  }

  // 7. Pixel scale at positions 1 and 2 from the relative positions of P1, P2, P3 (10 mm arms).
  {
    PlateDefinition three = PaperFiveHolePlate();
    three.holes.resize(3);  // P1 (0,0), P2 (-10,0), P3 (0,-10)
    for (int k = 0; k < 2; ++k) {
      PixelHoles before, after;
      for (int i = 0; i < 3; ++i) {
        before["P" + std::to_string(i + 1)] = V(kTable3[k][i]);
        after["P" + std::to_string(i + 1)] = V(kTable4[k][i]);
      }
      PlateScaleOptions o3;
      o3.plate = three;
      const auto sb = CalibratePlateScale(before, o3);
      const auto sa = CalibratePlateScale(after, o3);
      o3.all_pairs = false;
      const auto sb1 = CalibratePlateScale(before, o3);
      ReproductionItem it{"Tables 3, 4 -> pixel scale at position " + std::to_string(k + 1) +
                              " from P1, P2, P3 (px/mm)",
                          {kDirScale[k]},
                          {sb->px_per_mm}};
      std::string why;
      it.verdict =
          ClassifyNumber(kDirScale[k], sb->px_per_mm, k == 0 ? 3 : 4, k == 0 ? 6e-4 : 6e-5, &why);
      it.reason =
          Format(
              "all three pairs of Table 3: %.3f; of Table 4: %.3f; pairs with P1 only: %.3f px/mm",
              sb->px_per_mm, sa->px_per_mm, sb1->px_per_mm) +
          " (P2, P3 taken 10 mm from P1 as on the five-hole plate)";
      out.push_back(it);
    }
  }

  // 8. "error between the actual value and the theoretical value is less than 0.06 mm".
  {
    double worst_paper = 0, worst_ours = 0;
    for (int k = 0; k < 2; ++k) {
      for (int i = 0; i < 3; ++i) {
        worst_paper = std::max(worst_paper, std::abs(V(kTable5[k][i]).norm() - kTable5Move[k]));
        worst_ours = std::max(
            worst_ours, std::abs(((V(kTable4[k][i]) - V(kTable3[k][i])) / kDirScale[k]).norm() -
                                 kTable5Move[k]));
      }
    }
    ReproductionItem it{"Table 5 -> largest | |hole displacement| - robot move | (mm, bound)",
                        {kTable5Bound},
                        {worst_paper, worst_ours}};
    it.verdict = worst_paper < kTable5Bound && worst_ours < kTable5Bound
                     ? ReproVerdict::kReproduced
                     : ReproVerdict::kNotReproduced;
    it.reason = Format("from Table 5 as printed %.4f mm; recomputed from Tables 3, 4 %.4f mm",
                       worst_paper, worst_ours);
    out.push_back(it);
  }

  // 9. Camera rotation theta from Table 5 (stated moves +X, +Y; visual X = tool +Y, visual Y = tool
  // -X).
  {
    std::vector<DirectionMove> moves(2);
    std::vector<double> per_position;
    for (int k = 0; k < 2; ++k) {
      moves[k].move_in_tool_mm =
          k == 0 ? Eigen::Vector2d(kTable5Move[0], 0) : Eigen::Vector2d(0, kTable5Move[1]);
      for (int i = 0; i < 3; ++i) {
        moves[k].before["P" + std::to_string(i + 1)] = Eigen::Vector2d::Zero();
        moves[k].after["P" + std::to_string(i + 1)] = V(kTable5[k][i]);  // already mm: scale 1
      }
    }
    DirectionCalibrationOptions o;
    o.px_per_mm = 1.0;
    const auto both = CalibrateDirection(moves, o);
    const auto d1 = CalibrateDirection({moves[0]}, o);
    const auto d2 = CalibrateDirection({moves[1]}, o);
    ReproductionItem it{"Table 5 -> camera rotation theta (deg); paper: 'can be neglected'",
                        {},
                        {both->camera_rotation_deg, both->sigma_rotation_deg}};
    const bool negligible = std::abs(both->camera_rotation_deg) < 2 * both->sigma_rotation_deg;
    it.verdict = negligible ? ReproVerdict::kReproduced : ReproVerdict::kNotReproduced;
    it.reason = Format(
                    "least squares over both moves: theta = %.3f +/- %.3f deg; position 1 alone "
                    "%.3f deg, position 2 alone %.3f deg",
                    both->camera_rotation_deg, both->sigma_rotation_deg, d1->camera_rotation_deg,
                    d2->camera_rotation_deg) +
                Format(" (|theta| = %.1f sigma, threshold 2: %s",
                       std::abs(both->camera_rotation_deg) / both->sigma_rotation_deg,
                       negligible ? "not distinguishable from zero" : "significant") +
                (d1->camera_rotation_deg * d2->camera_rotation_deg < 0
                     ? "; the two positions alone give opposite signs)"
                     : ")");
    out.push_back(it);
  }

  // 10. Table 6 -> theta_z.
  {
    std::vector<double> h(kGauge.begin(), kGauge.end()), s(kReading.begin(), kReading.end());
    const auto lc = CalibrateLaser(h, s);
    const double paper = RadToDeg(std::asin(kBeamD / kBeamS));
    ReproductionItem it{"Table 6 -> laser beam angle theta_z = arcsin(10/10.4) (deg)",
                        {paper},
                        {lc->beam_angle_deg}};
    it.verdict = std::abs(paper - lc->beam_angle_deg) < 1e-3 ? ReproVerdict::kReproduced
                                                             : ReproVerdict::kNotReproduced;
    it.reason = Format(
        "least-squares slope over all seven gauges %.4f mm/mm, residual rms %.4f mm (the readings "
        "are exactly "
        "linear at their printed 0.1 mm resolution)",
        lc->slope, lc->rms_mm);
    out.push_back(it);
  }
  return out;
}

}  // namespace drillcal::paper
