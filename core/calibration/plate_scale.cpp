#include "core/calibration/calibration.h"
#include "core/geometry/similarity2d.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace drillcal {

Status PlateScaleOptions::Validate() const { return plate.Validate(); }

namespace {
Status CheckPixels(const PixelHoles& holes) {
  for (const auto& [id, p] : holes) {
    if (!p.allFinite())
      return MakeError(ErrorCode::kInvalidArgument,
                       "hole '" + id + "' has a non-finite pixel position");
  }
  return Ok{};
}
}  // namespace

Result<PlateScaleSummary> CalibratePlateScale(const PixelHoles& holes,
                                              const PlateScaleOptions& options) {
  if (auto s = options.Validate(); !s) return s.error();
  if (auto s = CheckPixels(holes); !s) return s.error();
  const auto& ph = options.plate.holes;
  PlateScaleSummary out;
  double num = 0, den = 0;
  for (size_t i = 0; i < ph.size(); ++i) {
    for (size_t j = i + 1; j < ph.size(); ++j) {
      if (!options.all_pairs && i != 0) continue;
      auto a = holes.find(ph[i].id), b = holes.find(ph[j].id);
      if (a == holes.end() || b == holes.end()) continue;
      PairResidual r;
      r.id_a = ph[i].id;
      r.id_b = ph[j].id;
      r.nominal_mm = (ph[i].p_mm - ph[j].p_mm).norm();
      r.measured_px = (a->second - b->second).norm();
      num += r.measured_px * r.nominal_mm;
      den += r.nominal_mm * r.nominal_mm;
      out.pairs.push_back(r);
    }
  }
  if (out.pairs.empty()) {
    return MakeError(
        ErrorCode::kNotFound,
        "no pair of plate holes was identified in the image; the scale needs at least two holes");
  }
  out.px_per_mm = num / den;
  if (!(out.px_per_mm > 0))
    return MakeError(ErrorCode::kDegenerateGeometry,
                     "the identified holes coincide in the image; no scale");
  double ss = 0;
  for (auto& r : out.pairs) {
    r.residual_px = r.measured_px - out.px_per_mm * r.nominal_mm;
    ss += r.residual_px * r.residual_px;
  }
  const double n = static_cast<double>(out.pairs.size());
  out.rms_px = std::sqrt(ss / n);
  // Uncertainty: the per-hole centre noise sigma_px comes from a 2D similarity fit of the plate to
  // the image (2m - 4 degrees of freedom for m holes); it is propagated through the pair estimator
  // s = sum(d_ij D_ij) / sum(D_ij^2), whose pairs share holes and are therefore correlated.
  std::vector<std::string> ids;
  std::vector<Eigen::Vector2d> pm, px;
  for (const auto& h : ph) {
    auto it = holes.find(h.id);
    if (it == holes.end()) continue;
    ids.push_back(h.id);
    pm.push_back(h.p_mm);
    px.push_back(it->second);
  }
  const double m = static_cast<double>(ids.size());
  if (ids.size() >= 3) {
    auto fit = FitSimilarity2d(pm, px);
    if (!fit) return fit.error();
    const Eigen::Matrix2d sr = fit->ScaledRotation();  // scale * rotation, about the centroids
    double rss = 0;
    for (size_t i = 0; i < ids.size(); ++i)
      rss += (px[i] - fit->centre_q - sr * (pm[i] - fit->centre_p)).squaredNorm();
    const double sigma_px = std::sqrt(rss / (2.0 * m - 4.0));
    std::map<std::string, Eigen::Vector2d> grad;
    for (const auto& id : ids) grad[id] = Eigen::Vector2d::Zero();
    for (const auto& r : out.pairs) {
      const Eigen::Vector2d u = (holes.at(r.id_a) - holes.at(r.id_b)) / r.measured_px;
      grad[r.id_a] += u * r.nominal_mm / den;
      grad[r.id_b] -= u * r.nominal_mm / den;
    }
    double g2 = 0;
    for (const auto& [id, g] : grad) g2 += g.squaredNorm();
    out.sigma_px_per_mm = sigma_px * std::sqrt(g2);
    out.message = "scale from " + std::to_string(out.pairs.size()) + " hole pairs of " +
                  std::to_string(ids.size()) + " holes";
  } else {
    out.message =
        "scale from two holes: its uncertainty cannot be estimated; identify three or more";
  }
  return out;
}

Eigen::Vector2d VisualFromPixel(const Eigen::Vector2d& px, const Eigen::Vector2d& centre_px,
                                double px_per_mm) {
  return (px - centre_px) / px_per_mm;
}

Eigen::Vector2d PixelFromVisual(const Eigen::Vector2d& v_mm, const Eigen::Vector2d& centre_px,
                                double px_per_mm) {
  return centre_px + v_mm * px_per_mm;
}

}  // namespace drillcal
