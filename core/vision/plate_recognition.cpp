#include "core/vision/plate_recognition.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <set>

namespace drillcal {
namespace {

constexpr int kMaxDetections = 100;

std::string Fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

double WrapDeg(double a) {
  a = std::fmod(a, 360.0);
  if (a <= -180) a += 360;
  if (a > 180) a -= 360;
  return a;
}

using Cx = std::complex<double>;
Cx ToCx(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

// One hypothesis: plate hole i -> detection index (or -1), and image_from_plate w = a z + b.
struct Assignment {
  std::vector<int> det;
  Cx a, b;
  int count = 0;
  double rms = 0;
  double diameter_rms = 0;  // RMS relative diameter error of the matched holes
};

}  // namespace

Status PlateIdentificationOptions::Validate() const {
  auto finite_pos = [](double v) { return std::isfinite(v) && v > 0; };
  if (expected_rotation_deg && !std::isfinite(*expected_rotation_deg)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "plate identification: the expected rotation is not finite");
  }
  if (!(finite_pos(rotation_tolerance_deg) && rotation_tolerance_deg <= 180)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "plate identification: rotation tolerance must be in (0, 180] degrees");
  }
  if (expected_px_per_mm && !finite_pos(*expected_px_per_mm)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "plate identification: the expected scale must be a positive number of px/mm");
  }
  if (!(finite_pos(scale_tolerance) && finite_pos(min_px_per_mm) && finite_pos(max_px_per_mm) &&
        min_px_per_mm < max_px_per_mm)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "plate identification: scale limits must be positive with min < max");
  }
  if (!finite_pos(max_residual_px) ||
      !(std::isfinite(diameter_tolerance) && diameter_tolerance > 0)) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "plate identification: residual and diameter tolerances must be positive");
  }
  if (min_matched < 2)
    return MakeError(ErrorCode::kInvalidArgument,
                     "plate identification: at least two holes must be matched");
  return Ok{};
}

Result<PlateIdentification> IdentifyPlateHoles(const std::vector<DetectedHole>& detected,
                                               const PlateDefinition& plate,
                                               const PlateIdentificationOptions& options) {
  if (Status st = options.Validate(); !st) return st.error();
  if (Status st = plate.Validate(); !st) return st.error();
  const int n = static_cast<int>(plate.holes.size()), m = static_cast<int>(detected.size());
  const int need = std::min(options.min_matched, n);
  if (m < need) {
    return MakeError(ErrorCode::kNotFound,
                     "plate identification: " + std::to_string(m) + " hole(s) detected, at least " +
                         std::to_string(need) + " of the plate's " + std::to_string(n) +
                         " are needed; check the lighting, focus and the detector's radius range");
  }
  if (m > kMaxDetections) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "plate identification: " + std::to_string(m) +
                         " detections are too many to match (at most " +
                         std::to_string(kMaxDetections) + "); narrow the ROI or the radius range");
  }
  for (const DetectedHole& h : detected) {
    if (!h.centre_px.allFinite() || !std::isfinite(h.radius_px)) {
      return MakeError(ErrorCode::kInvalidArgument,
                       "plate identification: a detected hole has a non-finite centre or radius");
    }
  }
  std::vector<Cx> z(n), w(m);
  std::vector<double> diam(n);
  for (int i = 0; i < n; ++i) {
    z[i] = ToCx(plate.holes[i].p_mm);
    diam[i] = plate.holes[i].diameter_mm > 0 ? plate.holes[i].diameter_mm : plate.hole_diameter_mm;
  }
  for (int k = 0; k < m; ++k) w[k] = ToCx(detected[k].centre_px);

  auto scale_ok = [&](double s) {
    if (options.expected_px_per_mm)
      return std::abs(s / *options.expected_px_per_mm - 1.0) <= options.scale_tolerance;
    return s >= options.min_px_per_mm && s <= options.max_px_per_mm;
  };
  auto rotation_ok = [&](double deg) {
    return !options.expected_rotation_deg ||
           std::abs(WrapDeg(deg - *options.expected_rotation_deg)) <=
               options.rotation_tolerance_deg;
  };
  auto diameter_err = [&](int i, int k, double s) {
    return (2.0 * detected[k].radius_px / s - diam[i]) / diam[i];
  };
  auto diameter_ok = [&](int i, int k, double s) {
    return !options.use_diameters || std::abs(diameter_err(i, k, s)) <= options.diameter_tolerance;
  };
  // Matches every plate hole to the nearest compatible detection under w = a z + b.
  auto assign = [&](Cx a, Cx b) {
    Assignment as;
    as.a = a;
    as.b = b;
    as.det.assign(n, -1);
    std::vector<double> best(m, std::numeric_limits<double>::infinity());
    std::vector<int> owner(m, -1);
    for (int i = 0; i < n; ++i) {
      const Cx pred = a * z[i] + b;
      int kbest = -1;
      double dbest = options.max_residual_px;
      for (int k = 0; k < m; ++k) {
        const double dist = std::abs(w[k] - pred);
        if (dist <= dbest && diameter_ok(i, k, std::abs(a))) {
          dbest = dist;
          kbest = k;
        }
      }
      if (kbest < 0) continue;
      if (owner[kbest] >= 0) {  // two plate holes claim one detection: keep the closer
        if (dbest >= best[kbest]) continue;
        as.det[owner[kbest]] = -1;
      }
      owner[kbest] = i;
      best[kbest] = dbest;
      as.det[i] = kbest;
    }
    as.count =
        static_cast<int>(std::count_if(as.det.begin(), as.det.end(), [](int k) { return k >= 0; }));
    return as;
  };
  // Least-squares similarity over the matched pairs (complex Umeyama, no reflection).
  auto refine = [&](Assignment& as) {
    Cx zm = 0, wm = 0;
    for (int i = 0; i < n; ++i) {
      if (as.det[i] < 0) continue;
      zm += z[i];
      wm += w[as.det[i]];
    }
    zm /= as.count;
    wm /= as.count;
    Cx num = 0;
    double den = 0;
    for (int i = 0; i < n; ++i) {
      if (as.det[i] < 0) continue;
      num += (w[as.det[i]] - wm) * std::conj(z[i] - zm);
      den += std::norm(z[i] - zm);
    }
    as.a = num / den;
    as.b = wm - as.a * zm;
    double ssr = 0, dsum = 0;
    for (int i = 0; i < n; ++i) {
      if (as.det[i] < 0) continue;
      ssr += std::norm(w[as.det[i]] - (as.a * z[i] + as.b));
      dsum += std::pow(diameter_err(i, as.det[i], std::abs(as.a)), 2);
    }
    as.rms = std::sqrt(ssr / as.count);
    as.diameter_rms = std::sqrt(dsum / as.count);
  };

  std::vector<Assignment> found;
  std::set<std::vector<int>> seen;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      for (int k = 0; k < m; ++k) {
        for (int l = 0; l < m; ++l) {
          if (k == l) continue;
          const Cx a = (w[l] - w[k]) / (z[j] - z[i]);
          const double s = std::abs(a);
          if (!scale_ok(s) || !rotation_ok(std::arg(a) * 180.0 / std::numbers::pi)) continue;
          if (!diameter_ok(i, k, s) || !diameter_ok(j, l, s)) continue;
          Assignment as = assign(a, w[k] - a * z[i]);
          if (as.count < need || seen.count(as.det)) continue;
          refine(as);
          Assignment again = assign(as.a, as.b);  // re-match under the refined transform
          if (again.count >= as.count && again.det != as.det) {
            refine(again);
            as = again;
          }
          if (!seen.insert(as.det).second) continue;
          if (!scale_ok(std::abs(as.a)) || !rotation_ok(std::arg(as.a) * 180.0 / std::numbers::pi))
            continue;
          found.push_back(as);
        }
      }
    }
  }
  if (found.empty()) {
    std::string why = "no placement of plate '" + plate.name + "' matches " + std::to_string(need) +
                      " or more of the " + std::to_string(m) + " detected holes within " +
                      Fmt("%.1f", options.max_residual_px) + " px";
    if (options.expected_rotation_deg)
      why += " at rotation " + Fmt("%.1f", *options.expected_rotation_deg) + " +- " +
             Fmt("%.0f", options.rotation_tolerance_deg) + " deg";
    if (options.use_diameters)
      why += " with hole diameters within " + Fmt("%.0f", 100 * options.diameter_tolerance) +
             " % of the plate's (detected radii are converted with the fitted scale)";
    return MakeError(ErrorCode::kNotFound, "plate identification: " + why);
  }
  const int best_count =
      std::max_element(found.begin(), found.end(), [](const Assignment& x, const Assignment& y) {
        return x.count < y.count;
      })->count;
  std::vector<Assignment> top;
  for (const Assignment& as : found) {
    if (as.count == best_count) top.push_back(as);
  }
  std::sort(top.begin(), top.end(),
            [](const Assignment& x, const Assignment& y) { return x.rms < y.rms; });
  if (top.size() > 1 && options.use_diameters) {
    // Distinct diameters break the symmetry when the best assignment fits them clearly better.
    std::sort(top.begin(), top.end(), [](const Assignment& x, const Assignment& y) {
      return x.diameter_rms < y.diameter_rms;
    });
    std::vector<Assignment> keep{top[0]};
    for (size_t q = 1; q < top.size(); ++q) {
      if (top[q].diameter_rms <= 2.0 * top[0].diameter_rms + 0.03) keep.push_back(top[q]);
    }
    top = keep;
  }
  if (top.size() > 1) {
    std::string rots;
    for (const Assignment& as : top) {
      rots += (rots.empty() ? "" : ", ") +
              Fmt("%.1f", WrapDeg(std::arg(as.a) * 180.0 / std::numbers::pi));
    }
    std::string msg = "plate identification: the layout of plate '" + plate.name +
                      "' is symmetric: " + std::to_string(top.size()) +
                      " assignments fit equally well (plate rotations " + rots + " deg); ";
    msg += options.expected_rotation_deg
               ? "reduce the rotation tolerance (now +- " +
                     Fmt("%.0f", options.rotation_tolerance_deg) + " deg)"
               : "give the expected plate rotation, or use a plate whose holes differ in diameter";
    return MakeError(ErrorCode::kDegenerateGeometry, msg);
  }
  const Assignment& best = top[0];
  PlateIdentification out;
  out.px_per_mm = std::abs(best.a);
  out.rotation_deg = WrapDeg(std::arg(best.a) * 180.0 / std::numbers::pi);
  out.translation_px = Eigen::Vector2d(best.b.real(), best.b.imag());
  out.rms_px = best.rms;
  std::vector<bool> used(m, false);
  for (int i = 0; i < n; ++i) {
    const std::string& id = plate.holes[i].id;
    if (best.det[i] < 0) {
      out.missing_ids.push_back(id);
      continue;
    }
    const int k = best.det[i];
    used[k] = true;
    out.holes[id] = detected[k].centre_px;
    out.detection_index[id] = k;
    const Cx r = w[k] - (best.a * z[i] + best.b);
    out.residuals_px[id] = Eigen::Vector2d(r.real(), r.imag());
  }
  for (int k = 0; k < m; ++k) {
    if (!used[k]) out.extra_detections.push_back(k);
  }
  if (!out.missing_ids.empty()) {
    std::string ids;
    for (const auto& id : out.missing_ids) ids += (ids.empty() ? "" : ", ") + id;
    out.warnings.push_back("plate hole(s) " + ids + " not found in the image");
  }
  if (!out.extra_detections.empty()) {
    out.warnings.push_back(std::to_string(out.extra_detections.size()) +
                           " detected hole(s) are not on the plate");
  }
  out.message = "identified " + std::to_string(best.count) + " of " + std::to_string(n) +
                " holes of plate '" + plate.name + "' (scale " + Fmt("%.3f", out.px_per_mm) +
                " px/mm, rotation " + Fmt("%.2f", out.rotation_deg) + " deg, RMS " +
                Fmt("%.3f", out.rms_px) + " px)";
  return out;
}

}  // namespace drillcal
