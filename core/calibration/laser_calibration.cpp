#include "core/calibration/calibration.h"
#include "core/geometry/rotation.h"

#include <cmath>
#include <cstdio>

namespace drillcal {

Status LaserCalibrationOptions::Validate() const {
  if (!(std::isfinite(min_abs_slope) && min_abs_slope > 0))
    return MakeError(ErrorCode::kInvalidArgument, "min_abs_slope must be positive");
  return Ok{};
}

Result<LaserCalibrationSummary> CalibrateLaser(const std::vector<double>& h,
                                               const std::vector<double>& s,
                                               const LaserCalibrationOptions& o) {
  if (auto st = o.Validate(); !st) return st.error();
  if (h.size() != s.size())
    return MakeError(ErrorCode::kInvalidArgument,
                     "laser calibration: the number of gauge heights and readings differ");
  if (h.size() < 2)
    return MakeError(ErrorCode::kInvalidArgument,
                     "laser calibration needs readings at two or more gauge heights");
  for (size_t i = 0; i < h.size(); ++i) {
    if (!std::isfinite(h[i]) || !std::isfinite(s[i])) {
      return MakeError(ErrorCode::kInvalidArgument, "laser calibration: gauge " +
                                                        std::to_string(i + 1) +
                                                        " has a non-finite height or reading");
    }
  }
  const double n = static_cast<double>(h.size());
  double hm = 0, sm = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    hm += h[i];
    sm += s[i];
  }
  hm /= n;
  sm /= n;
  double shh = 0, shs = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    shh += (h[i] - hm) * (h[i] - hm);
    shs += (h[i] - hm) * (s[i] - sm);
  }
  if (shh < 1e-12)
    return MakeError(ErrorCode::kInvalidArgument,
                     "laser calibration: all gauge heights are equal; use different gauges");
  LaserCalibrationSummary out;
  out.slope = shs / shh;
  out.intercept_mm = sm - out.slope * hm;
  if (!(std::abs(out.slope) >= o.min_abs_slope)) {
    char buf[300];
    std::snprintf(buf, sizeof(buf),
                  "laser calibration: the reading changes by %.4f mm per mm of gauge height; below "
                  "1 the beam would be "
                  "steeper than perpendicular: check the gauge heights and that the laser spot "
                  "lands on the gauge",
                  std::abs(out.slope));
    return MakeError(ErrorCode::kDegenerateGeometry, buf);
  }
  out.reading_sign = out.slope < 0 ? -1.0 : 1.0;
  const double b = std::abs(out.slope);
  out.beam_angle_deg = RadToDeg(std::asin(1.0 / b));
  double ss = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    const double r = s[i] - (out.intercept_mm + out.slope * h[i]);
    out.residuals_mm.push_back(r);
    ss += r * r;
  }
  out.rms_mm = std::sqrt(ss / n);
  if (h.size() > 2) {
    const double sigma_b = std::sqrt(ss / (n - 2) / shh);
    // d/db asin(1/b) = -1 / (b^2 sqrt(1 - 1/b^2)); infinite at b = 1 (beam perpendicular).
    const double root = std::sqrt(std::max(0.0, 1.0 - 1.0 / (b * b)));
    out.sigma_beam_angle_deg =
        root > 1e-9 ? RadToDeg(sigma_b / (b * b * root)) : RadToDeg(std::sqrt(2.0 * sigma_b));
    out.message =
        "beam angle from a least-squares slope over " + std::to_string(h.size()) + " gauge heights";
  } else {
    out.message =
        "beam angle from two gauge heights (equation 2): no uncertainty estimate; measure three or "
        "more";
  }
  return out;
}

Result<LaserZeroSummary> ZeroLaser(const std::vector<double>& r, double safety_height_mm) {
  if (r.empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     "laser zero needs at least one reading at the safety height");
  if (!std::isfinite(safety_height_mm))
    return MakeError(ErrorCode::kInvalidArgument, "the safety height is not a number");
  double m = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    if (!std::isfinite(r[i]))
      return MakeError(ErrorCode::kInvalidArgument,
                       "laser zero: reading " + std::to_string(i + 1) + " is not a number");
    m += r[i];
  }
  const double n = static_cast<double>(r.size());
  m /= n;
  double ss = 0;
  for (double v : r) ss += (v - m) * (v - m);
  LaserZeroSummary out;
  out.s_z0_mm = m;
  out.count = static_cast<int>(r.size());
  out.sigma_mm = r.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  out.sigma_mean_mm = out.sigma_mm / std::sqrt(n);
  out.safety_height_mm = safety_height_mm;
  return out;
}

}  // namespace drillcal
