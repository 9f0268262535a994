#include "app/cli/frame_json.h"

namespace drillcal::cli {

nlohmann::json XyzAbcJson(const XyzAbc& f) {
  return {{"x", f.x}, {"y", f.y}, {"z", f.z}, {"a", f.a}, {"b", f.b}, {"c", f.c}};
}

nlohmann::json BaseDetectionToJson(const BaseDetectionSummary& s, const Acceptance& acc) {
  using nlohmann::json;
  json j;
  j["method"] = BaseMethodName(s.method);
  j["actual_from_nominal"] = XyzAbcJson(XyzAbcFromRigid(s.actual_from_nominal));
  json m = json::array();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m.push_back(s.actual_from_nominal.matrix()(r, c));
  }
  j["matrix"] = m;
  auto residuals = [](const std::vector<HoleResidual>& list) {
    json a = json::array();
    for (const auto& r : list) {
      a.push_back({{"id", r.id},
                   {"dx", r.d_mm.x()},
                   {"dy", r.d_mm.y()},
                   {"dz", r.d_mm.z()},
                   {"norm", r.norm_mm}});
    }
    return a;
  };
  j["residuals"] = residuals(s.residuals);
  j["check_residuals"] = residuals(s.check_residuals);
  j["rms_mm"] = s.rms_mm;
  j["max_mm"] = s.max_mm;
  j["check_rms_mm"] = s.check_rms_mm;
  j["check_max_mm"] = s.check_max_mm;
  json d = json::array();
  for (const auto& x : s.distances) {
    d.push_back({{"a", x.id_a},
                 {"b", x.id_b},
                 {"nominal_mm", x.nominal_mm},
                 {"measured_mm", x.measured_mm},
                 {"diff_mm", x.diff_mm}});
  }
  j["distances"] = d;
  j["warnings"] = s.warnings;
  if (s.covariance) {
    json c = json::array();
    for (int r = 0; r < 6; ++r) {
      json row = json::array();
      for (int k = 0; k < 6; ++k) row.push_back((*s.covariance)(r, k));
      c.push_back(row);
    }
    j["covariance"] = {{"order", {"tx_mm", "ty_mm", "tz_mm", "rx_deg", "ry_deg", "rz_deg"}},
                       {"matrix", c}};
    json t = json::array();
    for (const auto& te : s.target_errors) {
      t.push_back({{"x", te.p_nominal_mm.x()},
                   {"y", te.p_nominal_mm.y()},
                   {"z", te.p_nominal_mm.z()},
                   {"sigma_x_mm", te.sigma_xyz_mm.x()},
                   {"sigma_y_mm", te.sigma_xyz_mm.y()},
                   {"sigma_z_mm", te.sigma_xyz_mm.z()},
                   {"sigma_mm", te.sigma_norm_mm}});
    }
    j["target_errors"] = t;
  }
  j["verdict"] = {{"verdict", VerdictName(acc.verdict)}, {"reasons", acc.reasons}};
  return j;
}

}  // namespace drillcal::cli
