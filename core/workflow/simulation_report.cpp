#include "core/workflow/simulation_report.h"

#include "core/codec/json_codec.h"
#include "core/workflow/zones.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace drillcal::workflow {

namespace {
using nlohmann::json;

json Frame(const Rigid3& t) {
  const XyzAbc f = XyzAbcFromRigid(t);
  return {{"x", f.x}, {"y", f.y}, {"z", f.z}, {"a", f.a}, {"b", f.b}, {"c", f.c}};
}

json FramesJson(const BaseStepResult& base, const CellConfig& cfg, const Rigid3& c_true);

json Step(const std::string& name, const json& est, const json& truth, const Acceptance& acc) {
  json err = json::object();
  for (auto it = est.begin(); it != est.end(); ++it) {
    if (truth.contains(it.key()) && it->is_number())
      err[it.key()] = it->get<double>() - truth[it.key()].get<double>();
  }
  return {{"name", name},
          {"estimated", est},
          {"truth", truth},
          {"error", err},
          {"verdict", VerdictName(acc.verdict)},
          {"reasons", acc.reasons}};
}
}  // namespace

nlohmann::json CycleTimeJson(const SessionTimes& times, const sim::VirtualCell::TimeTally& tally,
                             double clock_s) {
  json steps = json::array();
  for (const auto& [step, st] : times.steps) {
    json holes = json::array();
    for (const HoleTime& h : st.holes)
      holes.push_back({{"id", h.id}, {"duration_s", h.duration_s}});
    json e = {{"name", session::StepName(step)}, {"duration_s", st.duration_s}};
    if (!holes.empty()) {
      e["holes"] = holes;
      e["after_last_hole_s"] = st.after_last_hole_s;
    }
    steps.push_back(e);
  }
  return {{"clock", times.clock},
          {"total_s", times.total_s},
          {"steps", steps},
          {"cell",
           {{"moves", tally.moves},
            {"images", tally.images},
            {"laser_readings", tally.laser_readings},
            {"move_s", tally.move_s},
            {"image_s", tally.image_s},
            {"laser_s", tally.laser_s},
            {"clock_s", clock_s}}}};
}

nlohmann::json SimulationReportJson(const ProcedureRun& run, const CellConfig& cfg,
                                    const sim::VirtualCell& cell, const SessionTimes* times) {
  const HeadCalibration t = cell.TrueHead();
  const HeadCalibration& e = run.head;
  json steps = json::array();
  steps.push_back(Step("position_calibration",
                       {{"px_per_mm", e.px_per_mm},
                        {"spindle_x_mm", e.spindle_in_visual_mm.x()},
                        {"spindle_y_mm", e.spindle_in_visual_mm.y()},
                        {"sigma_spindle_mm", run.position.position.sigma_spindle_mm}},
                       {{"px_per_mm", t.px_per_mm},
                        {"spindle_x_mm", t.spindle_in_visual_mm.x()},
                        {"spindle_y_mm", t.spindle_in_visual_mm.y()}},
                       run.position.acceptance));
  steps.push_back(Step("direction_calibration",
                       {{"camera_rotation_deg", e.camera_rotation_deg},
                        {"sigma_deg", run.direction.summary.sigma_rotation_deg},
                        {"paper_moves_only_deg", run.direction.plate_only.camera_rotation_deg}},
                       {{"camera_rotation_deg", t.camera_rotation_deg}}, run.direction.acceptance));
  steps.push_back(
      Step("laser_calibration",
           {{"beam_angle_deg", e.laser_beam_angle_deg},
            {"sigma_deg", run.laser.summary.sigma_beam_angle_deg},
            {"reading_sign", e.laser_reading_sign}},
           {{"beam_angle_deg", t.laser_beam_angle_deg}, {"reading_sign", t.laser_reading_sign}},
           run.laser.acceptance));
  steps.push_back(Step("laser_zeroing",
                       {{"s_z0_mm", e.laser_zero_mm}, {"sigma_mm", run.zero.summary.sigma_mm}},
                       {{"s_z0_mm", t.laser_zero_mm}}, run.zero.acceptance));
  // Datum holes: measured vs true, robot base coordinates.
  // (Matched by id: with zones the holes are measured zone by zone, not in the cell's order.)
  const auto actual = cell.TrueDatumHolesInBase();
  const HoleList& ids = cell.config().datum_holes;
  json holes = json::array();
  std::vector<const DatumMeasurement*> measured;
  for (const DatumMeasurement& h : run.base.holes) measured.push_back(&h);
  for (const ProcedureRun::Zone& z : run.zones)
    for (const DatumMeasurement& h : z.base.holes) measured.push_back(&h);
  for (const DatumMeasurement* h : measured) {
    std::size_t i = 0;
    while (i < ids.size() && ids[i].id != h->id) ++i;
    if (i >= ids.size() || i >= actual.size()) continue;
    holes.push_back({{"id", h->id},
                     {"measured", {h->p_base.x(), h->p_base.y(), h->p_base.z()}},
                     {"truth", {actual[i].x(), actual[i].y(), actual[i].z()}},
                     {"error_mm", (h->p_base - actual[i]).norm()},
                     {"search_images", h->search_positions},
                     {"centring_moves", h->centring_moves}});
  }
  steps.push_back({{"name", "base_detection"}, {"holes", holes}});
  const Rigid3 c_true = cell.TrueActualFromNominal();
  json report = {{"steps", steps},
                 {"frames", FramesJson(run.base, cfg, c_true)},
                 {"installation_error_in_workpiece_frame",
                  Frame(RigidFromXyzAbc(cell.config().installation_error))}};
  if (!run.zones.empty()) {
    json zones = json::array();
    for (const ProcedureRun::Zone& z : run.zones) {
      auto zc = ZoneConfig(cfg, static_cast<std::size_t>(z.index));
      if (!zc) continue;  // the run was measured with these zones: not reached
      zones.push_back({{"name", z.name},
                       {"base_index", zc->base_index},
                       {"method", BaseMethodName(cfg.zones[z.index].method)},
                       {"frames", FramesJson(z.base, *zc, c_true)}});
    }
    report["zones"] = zones;
  }
  if (times != nullptr) report["cycle_time"] = CycleTimeJson(*times, cell.Tally(), cell.ClockS());
  return report;
}

namespace {
// Each frame of `base` scored against the truth at `cfg`'s datum and program holes.
json FramesJson(const BaseStepResult& base, const CellConfig& cfg, const Rigid3& c_true) {
  const Rigid3 base_nominal = RigidFromXyzAbc(cfg.nominal_base);
  json frames = json::object();
  for (const auto& [m, s] : base.frames) {
    json at = json::object();
    double worst = 0, worst_program = 0, worst_pred = 0, worst_r95 = 0;
    for (const auto& h : cfg.datum_holes) {
      const double err = (s.actual_from_nominal * h.p_mm - c_true * h.p_mm).norm();
      at[h.id] = err;
      worst = std::max(worst, err);
    }
    for (size_t k = 0; k < cfg.program_holes.size(); ++k) {
      worst_program = std::max(
          worst_program,
          (s.actual_from_nominal * cfg.program_holes[k] - c_true * cfg.program_holes[k]).norm());
      if (k < s.target_errors.size()) {
        worst_pred = std::max(worst_pred, s.target_errors[k].sigma_norm_mm);
        worst_r95 = std::max(worst_r95, s.target_errors[k].radius95_mm);
      }
    }
    const Acceptance& acc = base.acceptance.at(m);
    frames[BaseMethodName(m)] = {
        {"actual_from_nominal", Frame(s.actual_from_nominal)},
        {"truth", Frame(c_true)},
        // The same frame expressed in the nominal workpiece base: BASE^-1 * C * BASE,
        // directly comparable with the injected installation error.
        {"in_workpiece_frame",
         Frame(base_nominal.inverse() * s.actual_from_nominal * base_nominal)},
        {"error_at_holes_mm", at},
        {"max_error_mm", worst},
        {"max_error_at_program_holes_mm", worst_program},
        {"predicted_sigma_at_program_holes_mm", worst_pred},
        {"predicted_radius95_at_program_holes_mm", worst_r95},
        {"budget", json(s.budget)},
        {"residual_test", s.residual_test ? codec::ToJson(*s.residual_test) : json()},
        {"rms_mm", s.rms_mm},
        {"verdict", VerdictName(acc.verdict)},
        {"reasons", acc.reasons}};
  }
  for (const auto& [m, why] : base.errors) frames[BaseMethodName(m)] = {{"error", why}};
  return frames;
}
}  // namespace

std::string SimulationReportText(const nlohmann::json& r) {
  std::ostringstream o;
  char buf[400];
  o << "step                     parameter              estimated          truth          error   "
       "verdict\n";
  for (const auto& s : r["steps"]) {
    if (!s.contains("estimated")) continue;
    bool first = true;
    for (auto it = s["truth"].begin(); it != s["truth"].end(); ++it) {
      std::snprintf(buf, sizeof(buf), "%-24s %-20s %14.5f %14.5f %+14.5f   %s\n",
                    first ? s["name"].get<std::string>().c_str() : "", it.key().c_str(),
                    s["estimated"][it.key()].get<double>(), it->get<double>(),
                    s["error"][it.key()].get<double>(),
                    first ? s["verdict"].get<std::string>().c_str() : "");
      o << buf;
      first = false;
    }
  }
  o << "\ndatum hole   error mm   (measured vs the virtual cell's true hole, robot base)\n";
  for (const auto& s : r["steps"]) {
    if (!s.contains("holes")) continue;
    for (const auto& h : s["holes"]) {
      std::snprintf(buf, sizeof(buf), "%-10s %10.4f   (%d search image(s), %d centring move(s))\n",
                    h["id"].get<std::string>().c_str(), h["error_mm"].get<double>(),
                    h["search_images"].get<int>(), h["centring_moves"].get<int>());
      o << buf;
    }
  }
  const auto& e = r["installation_error_in_workpiece_frame"];
  std::snprintf(buf, sizeof(buf),
                "\ncompensation frame actual_from_nominal (robot base, mm / deg); 'in wp' is the "
                "same frame in the\n"
                "nominal workpiece base, to compare with the injected error X %.4f Y %.4f Z %.4f A "
                "%.5f B %.5f C %.5f\n",
                e["x"].get<double>(), e["y"].get<double>(), e["z"].get<double>(),
                e["a"].get<double>(), e["b"].get<double>(), e["c"].get<double>());
  o << buf;
  const auto print_frames = [&](const nlohmann::json& frames) {
    for (auto it = frames.begin(); it != frames.end(); ++it) {
      const auto& f = *it;
      if (f.contains("error")) {
        o << it.key() << ": not solved: " << f["error"].get<std::string>() << "\n";
        continue;
      }
      for (const char* which : {"actual_from_nominal", "truth", "in_workpiece_frame"}) {
        const auto& x = f[which];
        const std::string w = which;
        std::snprintf(buf, sizeof(buf),
                      "%-9s %-6s X %10.4f Y %10.4f Z %10.4f A %9.5f B %9.5f C %9.5f\n",
                      w == "actual_from_nominal" ? it.key().c_str() : "",
                      w == "truth"                ? "truth"
                      : w == "in_workpiece_frame" ? "in wp"
                                                  : "ours",
                      x["x"].get<double>(), x["y"].get<double>(), x["z"].get<double>(),
                      x["a"].get<double>(), x["b"].get<double>(), x["c"].get<double>());
        o << buf;
      }
      std::snprintf(buf, sizeof(buf),
                    "          error at datum holes up to %.4f mm, at program holes up to %.4f mm "
                    "(predicted: u %.4f mm rms radial, 95 %% radius %.4f mm); verdict %s\n",
                    f["max_error_mm"].get<double>(),
                    f["max_error_at_program_holes_mm"].get<double>(),
                    f["predicted_sigma_at_program_holes_mm"].get<double>(),
                    f.value("predicted_radius95_at_program_holes_mm", 0.0),
                    f["verdict"].get<std::string>().c_str());
      o << buf;
      if (f.contains("residual_test") && f["residual_test"].is_object()) {
        const auto& t = f["residual_test"];
        std::snprintf(buf, sizeof(buf),
                      "          residuals vs budget: chi2 %.2f on %d dof, variance factor %.2f, "
                      "p = %.3f\n",
                      t["chi_square"].get<double>(), t["dof"].get<int>(),
                      t["variance_factor"].get<double>(), t["p_value"].get<double>());
        o << buf;
      }
      if (f.contains("budget") && f["budget"].is_array() && !f["budget"].empty()) {
        o << "          budget at the worst program hole (share of variance, u of the input):\n";
        for (const auto& b : f["budget"]) {
          std::snprintf(buf, sizeof(buf), "            %5.1f %%  %.4f mm  %s%s  [%s]\n",
                        100 * b["share"].get<double>(), b["sigma_norm_mm"].get<double>(),
                        b["input"].get<std::string>().c_str(),
                        b.value("common", false) ? " (common to all holes)" : "",
                        b.value("source", std::string()).c_str());
          o << buf;
        }
      }
    }
  };
  print_frames(r["frames"]);
  if (r.contains("zones")) {
    for (const auto& z : r["zones"]) {
      std::snprintf(buf, sizeof(buf), "\nzone %s (base %d, exported: %s)\n",
                    z["name"].get<std::string>().c_str(), z["base_index"].get<int>(),
                    z["method"].get<std::string>().c_str());
      o << buf;
      print_frames(z["frames"]);
    }
  }
  if (r.contains("cycle_time")) {
    const auto& c = r["cycle_time"];
    o << "\ncycle time ("
      << (c["clock"] == "modelled" ? "the virtual cell's motion-time model"
                                   : c["clock"].get<std::string>() + " clock")
      << ")\n";
    for (const auto& s : c["steps"]) {
      std::snprintf(buf, sizeof(buf), "%-24s %9.1f s\n", s["name"].get<std::string>().c_str(),
                    s["duration_s"].get<double>());
      o << buf;
      if (!s.contains("holes")) continue;
      for (const auto& h : s["holes"]) {
        std::snprintf(buf, sizeof(buf), "  datum hole %-11s %9.1f s\n",
                      h["id"].get<std::string>().c_str(), h["duration_s"].get<double>());
        o << buf;
      }
      std::snprintf(buf, sizeof(buf), "  after the last hole    %9.1f s\n",
                    s["after_last_hole_s"].get<double>());
      o << buf;
    }
    std::snprintf(buf, sizeof(buf), "%-24s %9.1f s\n", "total", c["total_s"].get<double>());
    o << buf;
    const auto& k = c["cell"];
    std::snprintf(buf, sizeof(buf),
                  "  the cell: %d moves %.1f s, %d images %.1f s, %d laser readings %.1f s\n",
                  k["moves"].get<int>(), k["move_s"].get<double>(), k["images"].get<int>(),
                  k["image_s"].get<double>(), k["laser_readings"].get<int>(),
                  k["laser_s"].get<double>());
    o << buf;
  }
  return o.str();
}

}  // namespace drillcal::workflow
