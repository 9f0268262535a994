#include "report/report_content.h"

#include "core/basedetect/base_detection.h"
#include "core/codec/json_codec.h"
#include "core/common/format.h"
#include "core/common/text.h"
#include "core/quality/quality_export.h"
#include "core/session/measurement_kinds.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>

namespace drillcal::report {
namespace {

using nlohmann::json;
using session::MeasurementRecord;
using session::ResultRecord;
using session::SessionContents;
using session::Step;

// The number at `path` in `j`, when it is there and finite.
std::optional<double> Num(const json& j, std::initializer_list<const char*> path) {
  const json* at = &j;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) return std::nullopt;
    at = &(*at)[key];
  }
  if (!at->is_number()) return std::nullopt;
  const double v = at->get<double>();
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<double> At(const json& j, size_t i) {
  if (!j.is_array() || i >= j.size() || !j[i].is_number()) return std::nullopt;
  const double v = j[i].get<double>();
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::string Str(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_string()) return "";
  return j[key].get<std::string>();
}

// An uncertainty with two significant digits in fixed notation ("0.00017", "0.0058", "1.2").
std::string Unc(double v) {
  if (!std::isfinite(v)) return "";
  if (v == 0) return "0";
  const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(std::abs(v)))), 0, 9);
  return Format("%.*f", decimals, v);
}

std::string Opt(const std::optional<double>& v, std::string (*f)(double)) { return v ? f(*v) : ""; }

void Add(std::vector<Quantity>& q, const std::string& name, const std::optional<double>& v,
         std::string (*f)(double), const std::optional<double>& u, const std::string& unit) {
  if (!v) return;
  q.push_back({name, f(*v), u ? Unc(*u) : "", unit});
}

std::string Count(double v) { return Format("%.0f", v); }
std::string Plain(double v) { return Format("%.6g", v); }
std::string Percent(double v) { return Format("%.1f", 100 * v); }

std::string StatusOf(const SessionContents& c, Step st) {
  std::string status = DRILLCAL_TEXT("not started");
  for (const auto& e : c.step_events) {
    if (e.step == st) status = e.completed ? DRILLCAL_TEXT("completed") : DRILLCAL_TEXT("started");
  }
  return status;
}

const ResultRecord* LatestOf(const SessionContents& c, Step st) {
  const ResultRecord* latest = nullptr;
  for (const auto& r : c.results) {
    if (r.step == st) latest = &r;
  }
  return latest;
}

std::string ResultLine(const ResultRecord& r) {
  const std::string id = std::to_string(r.id);
  if (r.created_by.empty())
    return Format(DRILLCAL_TEXT("result %s (%s), %s"), id.c_str(), r.method.c_str(),
                  r.created_utc.c_str());
  return Format(DRILLCAL_TEXT("result %s (%s), %s, by %s"), id.c_str(), r.method.c_str(),
                r.created_utc.c_str(), r.created_by.c_str());
}

void AddResult(Section& s, const ResultRecord* r) {
  if (!r) {
    s.notes.push_back(DRILLCAL_TEXT("No result is stored for this step."));
    return;
  }
  s.verdict = VerdictName(r->verdict);
  s.result = ResultLine(*r);
  s.reasons = r->reasons;
}

std::vector<const MeasurementRecord*> MeasurementsOf(const SessionContents& c, Step st,
                                                     const char* kind) {
  std::vector<const MeasurementRecord*> out;
  for (const auto& m : c.measurements) {
    if (m.step == st && m.kind == kind) out.push_back(&m);
  }
  return out;
}

// px per mm of the session: the position calibration's, else the calibration in use.
std::optional<double> PxPerMm(const SessionContents& c) {
  if (const ResultRecord* r = LatestOf(c, Step::kPositionCalibration)) {
    if (auto v = Num(r->summary, {"scale", "px_per_mm"})) return v;
  }
  for (auto it = c.measurements.rbegin(); it != c.measurements.rend(); ++it) {
    if (it->kind == session::kinds::kHeadCalibration) {
      return Num(it->payload, {"calibration", "px_per_mm"});
    }
  }
  return std::nullopt;
}

std::vector<ImageMark> MarksOf(const json& holes) {
  std::vector<ImageMark> marks;
  if (!holes.is_object()) return marks;
  for (auto it = holes.begin(); it != holes.end(); ++it) {
    auto x = At(it.value(), 0), y = At(it.value(), 1);
    if (x && y) marks.push_back({it.key(), *x, *y});
  }
  return marks;
}

Section PositionSection(const SessionContents& c, const ResultRecord* r) {
  Section s;
  if (const MeasurementRecord* m = [&]() -> const MeasurementRecord* {
        auto list = MeasurementsOf(c, Step::kPositionCalibration, session::kinds::kPlateImage);
        return list.empty() ? nullptr : list.back();
      }()) {
    if (m->image_bytes > 0) {
      ReportImage img{
          m->id,
          Format(DRILLCAL_TEXT("plate image (measurement %s) with the detected hole centres"),
                 std::to_string(m->id).c_str()),
          MarksOf(m->payload.value("holes", json::object())), 0};
      const auto d = Num(m->payload, {"plate", "hole_diameter_mm"});
      const auto scale = PxPerMm(c);
      if (d && scale) img.mark_radius_px = *d * *scale / 2;
      s.images.push_back(std::move(img));
    }
  }
  if (!r) return s;
  const json& sum = r->summary;
  Add(s.quantities, DRILLCAL_TEXT("pixel scale"), Num(sum, {"scale", "px_per_mm"}), &Plain,
      Num(sum, {"scale", "sigma_px_per_mm"}), "px/mm");
  Add(s.quantities, DRILLCAL_TEXT("scale fit rms"), Num(sum, {"scale", "rms_px"}), &Px,
      std::nullopt, "px");
  const json& pos = sum.value("position", json::object());
  const json& sp = pos.value("spindle_in_visual_mm", json::array());
  const auto sigma = Num(pos, {"sigma_spindle_mm"});
  Add(s.quantities, DRILLCAL_TEXT("spindle offset x (image fit)"), At(sp, 0), &Mm, sigma, "mm");
  Add(s.quantities, DRILLCAL_TEXT("spindle offset y (image fit)"), At(sp, 1), &Mm, sigma, "mm");
  Add(s.quantities, DRILLCAL_TEXT("plate rotation in the image"), Num(pos, {"plate_rotation_deg"}),
      &Deg, std::nullopt, "deg");
  Add(s.quantities, DRILLCAL_TEXT("hole position fit rms"), Num(pos, {"rms_mm"}), &Mm, std::nullopt,
      "mm");
  Table t{
      DRILLCAL_TEXT(
          "Plate holes: detected centre, its uncertainty and the residuals (image px, plate mm)"),
      {DRILLCAL_TEXT("hole"), DRILLCAL_TEXT("centre x px"), DRILLCAL_TEXT("centre y px"),
       DRILLCAL_TEXT("1σ px"), DRILLCAL_TEXT("residual x px"), DRILLCAL_TEXT("residual y px"),
       DRILLCAL_TEXT("position residual x mm"), DRILLCAL_TEXT("position residual y mm")},
      {}};
  const json& holes = sum.value("identification", json::object()).value("holes", json::array());
  const json& pres = pos.value("hole_residuals_mm", json::object());
  for (const auto& h : holes) {
    const std::string id = Str(h, "id");
    const json& cp = h.value("centre_px", json::array());
    const json& rp = h.value("residual_px", json::array());
    const json& rm = pres.is_object() && pres.contains(id) ? pres[id] : json::array();
    t.rows.push_back({id, Opt(At(cp, 0), &Px), Opt(At(cp, 1), &Px),
                      Num(h, {"sigma_px"}) ? Unc(*Num(h, {"sigma_px"})) : "", Opt(At(rp, 0), &Px),
                      Opt(At(rp, 1), &Px), Opt(At(rm, 0), &Mm), Opt(At(rm, 1), &Mm)});
  }
  if (!t.rows.empty()) s.tables.push_back(std::move(t));
  return s;
}

Section DirectionSection(const SessionContents& c, const ResultRecord* r) {
  Section s;
  const auto images =
      MeasurementsOf(c, Step::kDirectionCalibration, session::kinds::kDirectionImage);
  // The first move's two images; the others are listed by count.
  int shown = 0;
  for (const MeasurementRecord* m : images) {
    if (shown == 2 || m->image_bytes <= 0) continue;
    const std::string phase = Str(m->payload, "phase");
    s.images.push_back({m->id,
                        Format(DRILLCAL_TEXT("direction image (measurement %s), move %s"),
                               std::to_string(m->id).c_str(),
                               Count(Num(m->payload, {"move_index"}).value_or(0) + 1).c_str()) +
                            (phase.empty() ? "" : ", " + phase),
                        MarksOf(m->payload.value("holes", json::object())), 0});
    ++shown;
  }
  if (images.size() > 2) {
    s.notes.push_back(Format(
        DRILLCAL_TEXT("%zu direction images are stored; the first two are shown."), images.size()));
  }
  if (!r) return s;
  const json& sum = r->summary.value("summary", json::object());
  // Its uncertainty: the one the calibration in use carries (the direction summary has none).
  std::optional<double> u;
  for (const auto& m : c.measurements) {
    if (m.kind == session::kinds::kHeadCalibration)
      u = Num(m.payload, {"calibration", "uncertainty", "camera_rotation_deg"});
  }
  Add(s.quantities, DRILLCAL_TEXT("camera rotation"), Num(sum, {"camera_rotation_deg"}), &Deg, u,
      "deg");
  Add(s.quantities, DRILLCAL_TEXT("largest move length error"), Num(sum, {"max_length_error_mm"}),
      &Mm, std::nullopt, "mm");
  Table t{DRILLCAL_TEXT("Hole displacements of the moves: residuals (mm)"),
          {DRILLCAL_TEXT("move"), DRILLCAL_TEXT("hole"), DRILLCAL_TEXT("measured x mm"),
           DRILLCAL_TEXT("measured y mm"), DRILLCAL_TEXT("residual x mm"),
           DRILLCAL_TEXT("residual y mm"), DRILLCAL_TEXT("length error mm")},
          {}};
  for (const auto& h : sum.value("residuals", json::array())) {
    const json& me = h.value("measured_mm", json::array());
    const json& re = h.value("residual_mm", json::array());
    t.rows.push_back({Count(Num(h, {"move_index"}).value_or(0) + 1), Str(h, "id"),
                      Opt(At(me, 0), &Mm), Opt(At(me, 1), &Mm), Opt(At(re, 0), &Mm),
                      Opt(At(re, 1), &Mm), Opt(Num(h, {"length_error_mm"}), &Mm)});
  }
  if (!t.rows.empty()) s.tables.push_back(std::move(t));
  return s;
}

Section LaserSection(const SessionContents& c, const ResultRecord* r) {
  Section s;
  std::vector<double> heights, readings;
  for (const MeasurementRecord* m :
       MeasurementsOf(c, Step::kLaserCalibration, session::kinds::kLaserGauge)) {
    if (r && !r->input_ids.empty() &&
        std::find(r->input_ids.begin(), r->input_ids.end(), m->id) == r->input_ids.end())
      continue;
    auto h = Num(m->payload, {"gauge_height_mm"}), v = Num(m->payload, {"reading_mm"});
    if (h && v) {
      heights.push_back(*h);
      readings.push_back(*v);
    }
  }
  if (!r) return s;
  const json& sum = r->summary;
  Add(s.quantities, DRILLCAL_TEXT("laser beam angle"), Num(sum, {"beam_angle_deg"}), &Deg,
      Num(sum, {"sigma_beam_angle_deg"}), "deg");
  Add(s.quantities, DRILLCAL_TEXT("slope of reading over gauge height"), Num(sum, {"slope"}),
      &Plain, std::nullopt, "mm/mm");
  Add(s.quantities, DRILLCAL_TEXT("intercept"), Num(sum, {"intercept_mm"}), &Mm, std::nullopt,
      "mm");
  Add(s.quantities, DRILLCAL_TEXT("reading sign"), Num(sum, {"reading_sign"}), &Plain, std::nullopt,
      "");
  Add(s.quantities, DRILLCAL_TEXT("fit residual rms"), Num(sum, {"rms_mm"}), &Mm, std::nullopt,
      "mm");
  const json& res = sum.value("residuals_mm", json::array());
  Table t{DRILLCAL_TEXT("Gauge readings and the fit's residuals"),
          {DRILLCAL_TEXT("gauge"), DRILLCAL_TEXT("gauge height mm"), DRILLCAL_TEXT("reading mm"),
           DRILLCAL_TEXT("residual mm")},
          {}};
  std::vector<double> rx, ry;
  for (size_t i = 0; i < heights.size(); ++i) {
    const auto d = At(res, i);
    t.rows.push_back({std::to_string(i + 1), Mm(heights[i]), Mm(readings[i]), Opt(d, &Mm)});
    if (d) {
      rx.push_back(heights[i]);
      ry.push_back(*d * 1000);
    }
  }
  if (!t.rows.empty()) s.tables.push_back(std::move(t));
  if (!heights.empty()) {
    Plot fit{DRILLCAL_TEXT("Laser fit: reading over gauge height"),
             DRILLCAL_TEXT("gauge height (mm)"),
             DRILLCAL_TEXT("laser reading (mm)"),
             heights,
             readings,
             Num(sum, {"intercept_mm"}),
             Num(sum, {"slope"}),
             false};
    s.plots.push_back(std::move(fit));
  }
  if (!rx.empty()) {
    s.plots.push_back({DRILLCAL_TEXT("Laser fit residuals"), DRILLCAL_TEXT("gauge height (mm)"),
                       DRILLCAL_TEXT("residual (µm)"), rx, ry, std::nullopt, std::nullopt, true});
  }
  return s;
}

Section ZeroSection(const SessionContents& c, const ResultRecord* r) {
  Section s;
  std::vector<double> x, y;
  for (const MeasurementRecord* m :
       MeasurementsOf(c, Step::kLaserZeroing, session::kinds::kLaserZero)) {
    if (auto v = Num(m->payload, {"reading_mm"})) {
      x.push_back(static_cast<double>(x.size() + 1));
      y.push_back(*v);
    }
  }
  if (!r) return s;
  const json& sum = r->summary;
  Add(s.quantities, DRILLCAL_TEXT("laser zero s_z0 (mean)"), Num(sum, {"s_z0_mm"}), &Mm,
      Num(sum, {"sigma_mean_mm"}), "mm");
  Add(s.quantities, DRILLCAL_TEXT("scatter of one reading"), Num(sum, {"sigma_mm"}), &Mm,
      std::nullopt, "mm");
  Add(s.quantities, "readings", Num(sum, {"count"}), &Count, std::nullopt, "");
  Add(s.quantities, DRILLCAL_TEXT("safety height"), Num(sum, {"safety_height_mm"}), &Mm,
      std::nullopt, "mm");
  if (!x.empty()) {
    s.plots.push_back({DRILLCAL_TEXT("Laser zero readings"), DRILLCAL_TEXT("reading"),
                       DRILLCAL_TEXT("laser reading (mm)"), x, y, Num(sum, {"s_z0_mm"}), 0.0,
                       false});
  }
  return s;
}

std::string Vec3(const json& v, std::string (*f)(double), size_t k) { return Opt(At(v, k), f); }

// One base-detection result (its run of the session result JSON and its decoded summary).
Result<Section> RunSection(const SessionContents& c, const ResultRecord& r, const json& run) {
  Section s;
  s.title = Format(DRILLCAL_TEXT("Base detection: result %s (%s)"), std::to_string(r.id).c_str(),
                   r.method.c_str());
  // A result of one compensation zone (its options' "zone", written by workflow::StoreBase).
  const json zone = r.options.is_object() ? r.options.value("zone", json()) : json();
  if (zone.is_object() && zone.value("name", json()).is_string() &&
      zone.value("base_index", json()).is_number_integer()) {
    s.title += Format(DRILLCAL_TEXT(", zone %s (base %d)"), zone["name"].get<std::string>().c_str(),
                      zone["base_index"].get<int>());
  }
  s.new_page = true;
  AddResult(s, &r);
  auto sum = codec::FromJson<BaseDetectionSummary>(
      r.summary, "'" + c.path + "' result " + std::to_string(r.id) + " summary");
  if (!sum) return MakeError(ErrorCode::kCorrupt, sum.error().message);
  if (r.derived_from)
    s.notes.push_back(
        Format(DRILLCAL_TEXT("re-solve of result %s"), std::to_string(*r.derived_from).c_str()));
  const json& f = run.value("actual_from_nominal", json::object());
  const json& sig = run.value("uncertainty", json::object()).value("sigma", json());
  Table frame{DRILLCAL_TEXT(
                  "Compensation frame actual_from_nominal (p_actual = C · p_nominal, robot base)"),
              {"", DRILLCAL_TEXT("X mm"), DRILLCAL_TEXT("Y mm"), DRILLCAL_TEXT("Z mm"),
               DRILLCAL_TEXT("A deg"), DRILLCAL_TEXT("B deg"), DRILLCAL_TEXT("C deg")},
              {}};
  frame.rows.push_back({DRILLCAL_TEXT("value"), Opt(Num(f, {"x_mm"}), &Mm),
                        Opt(Num(f, {"y_mm"}), &Mm), Opt(Num(f, {"z_mm"}), &Mm),
                        Opt(Num(f, {"a_deg"}), &Deg), Opt(Num(f, {"b_deg"}), &Deg),
                        Opt(Num(f, {"c_deg"}), &Deg)});
  if (sig.is_object()) {
    // The covariance is of a small rotation about the base axes z, y, x: A, B and C near zero.
    auto u = [&](const char* k) { return Num(sig, {k}) ? Unc(*Num(sig, {k})) : ""; };
    frame.rows.push_back(
        {"1σ", u("tx_mm"), u("ty_mm"), u("tz_mm"), u("rz_deg"), u("ry_deg"), u("rx_deg")});
  } else {
    s.notes.push_back(
        DRILLCAL_TEXT("This result has no covariance: the frame's uncertainty is not known."));
  }
  s.tables.push_back(std::move(frame));
  const BaseDetectionSummary& bs = *sum;
  s.quantities.push_back({DRILLCAL_TEXT("fit holes"), Format("%zu", bs.fit_ids.size()), "", ""});
  Add(s.quantities, DRILLCAL_TEXT("fit residual rms"), bs.rms_mm, &Mm, std::nullopt, "mm");
  Add(s.quantities, DRILLCAL_TEXT("largest fit residual"), bs.max_mm, &Mm, std::nullopt, "mm");
  if (!bs.check_residuals.empty()) {
    Add(s.quantities, DRILLCAL_TEXT("check residual rms"), bs.check_rms_mm, &Mm, std::nullopt,
        "mm");
    Add(s.quantities, DRILLCAL_TEXT("largest check residual"), bs.check_max_mm, &Mm, std::nullopt,
        "mm");
  }
  if (bs.part_shift) {
    s.quantities.push_back(
        {Format(DRILLCAL_TEXT("largest displacement of the part (%s)"), bs.part_shift->at.c_str()),
         Mm(bs.part_shift->mm), "", "mm"});
  }
  if (bs.residual_test) {
    s.quantities.push_back(
        {Format(DRILLCAL_TEXT("residual test: chi-square on %d dof"), bs.residual_test->dof),
         Format("%.3f", bs.residual_test->chi_square), "", ""});
    s.quantities.push_back({DRILLCAL_TEXT("variance factor"),
                            Format("%.3f", bs.residual_test->variance_factor), "", ""});
    s.quantities.push_back(
        {DRILLCAL_TEXT("p-value"), Format("%.4f", bs.residual_test->p_value), "", ""});
  }
  Table holes{
      DRILLCAL_TEXT(
          "Datum holes: nominal, measured and residual (robot base, mm); 1σ of the measured hole"),
      {DRILLCAL_TEXT("hole"), DRILLCAL_TEXT("kind"), DRILLCAL_TEXT("nominal X Y Z"),
       DRILLCAL_TEXT("measured X Y Z"), DRILLCAL_TEXT("residual dX dY dZ"), DRILLCAL_TEXT("|r| mm"),
       "1σ X Y Z"},
      {}};
  auto triple = [](const json& v) {
    if (!v.is_array()) return std::string();
    return Vec3(v, &Mm, 0) + " " + Vec3(v, &Mm, 1) + " " + Vec3(v, &Mm, 2);
  };
  auto utriple = [](const json& v) {
    if (!v.is_array() || v.size() != 3) return std::string();
    std::string out;
    for (size_t k = 0; k < 3; ++k) out += (k ? " " : "") + Opt(At(v, k), &Unc);
    return out;
  };
  for (const auto& h : run.value("holes", json::array())) {
    holes.rows.push_back(
        {Str(h, "id"), Str(h, "kind"), triple(h.value("nominal_mm", json())),
         triple(h.value("measured_mm", json())), triple(h.value("residual_mm", json())),
         Opt(Num(h, {"residual_norm_mm"}), &Mm), utriple(h.value("sigma_mm", json()))});
  }
  if (!holes.rows.empty()) s.tables.push_back(std::move(holes));
  Table prog{
      DRILLCAL_TEXT("Program holes: predicted error after compensation"),
      {DRILLCAL_TEXT("hole"), DRILLCAL_TEXT("nominal X Y Z mm"), DRILLCAL_TEXT("1σ X Y Z mm"),
       DRILLCAL_TEXT("rms radial mm"), DRILLCAL_TEXT("95 % radius mm")},
      {}};
  for (const auto& h : run.value("program_holes", json::array())) {
    prog.rows.push_back({Str(h, "id"), triple(h.value("nominal_mm", json())),
                         utriple(h.value("sigma_mm", json())), Opt(Num(h, {"sigma_norm_mm"}), &Mm),
                         Opt(Num(h, {"radius95_mm"}), &Mm)});
  }
  if (!prog.rows.empty()) s.tables.push_back(std::move(prog));
  if (!bs.budget.empty()) {
    std::string where = DRILLCAL_TEXT("the worst program hole");
    if (bs.budget_target >= 0 && static_cast<size_t>(bs.budget_target) < bs.target_errors.size())
      where = Format(DRILLCAL_TEXT("program hole %d"), static_cast<int>(bs.budget_target + 1));
    Table budget{
        Format(DRILLCAL_TEXT("Uncertainty budget at %s (share of the variance)"), where.c_str()),
        {DRILLCAL_TEXT("input"), DRILLCAL_TEXT("source"), DRILLCAL_TEXT("common"),
         DRILLCAL_TEXT("u mm"), DRILLCAL_TEXT("share %")},
        {}};
    for (const auto& b : bs.budget) {
      budget.rows.push_back({b.input, b.source,
                             b.common ? DRILLCAL_TEXT("all holes") : DRILLCAL_TEXT("per hole"),
                             Mm(b.sigma_norm_mm), Percent(b.share)});
    }
    s.tables.push_back(std::move(budget));
  }
  if (!bs.distances.empty()) {
    Table d{DRILLCAL_TEXT("Hole distances (independent of the fit)"),
            {"holes", DRILLCAL_TEXT("nominal mm"), DRILLCAL_TEXT("measured mm"),
             DRILLCAL_TEXT("difference mm")},
            {}};
    for (const auto& x : bs.distances) {
      d.rows.push_back({x.id_a + "–" + x.id_b, Mm(x.nominal_mm), Mm(x.measured_mm), Mm(x.diff_mm)});
    }
    s.tables.push_back(std::move(d));
  }
  for (const auto& w : bs.warnings)
    s.notes.push_back(Format(DRILLCAL_TEXT("warning: %s"), w.c_str()));
  return s;
}

// The hole images of the base detection (the newest capture of each hole first in order).
std::vector<ReportImage> HoleImages(const SessionContents& c, double radius_px) {
  std::vector<ReportImage> out;
  for (const MeasurementRecord* m :
       MeasurementsOf(c, Step::kBaseDetection, session::kinds::kHoleObservation)) {
    if (m->image_bytes <= 0) continue;
    const json& obs = m->payload.value("observation", json::object());
    const json& px = obs.value("pixel", json::array());
    ReportImage img{m->id,
                    Format(DRILLCAL_TEXT("datum hole %s (measurement %s)"),
                           Str(m->payload, "hole_id").c_str(), std::to_string(m->id).c_str()),
                    {},
                    radius_px};
    if (auto x = At(px, 0), y = At(px, 1); x && y) {
      img.marks.push_back({Str(m->payload, "hole_id"), *x, *y});
      img.caption += Format(DRILLCAL_TEXT(": centre %s, %s px"), Px(*x).c_str(), Px(*y).c_str());
      if (auto u = Num(m->payload, {"pixel_sigma_px"}); u && *u > 0)
        img.caption += " ± " + Unc(*u) + " px";
    }
    if (auto l = Num(obs, {"laser_mm"})) {
      img.caption += Format(DRILLCAL_TEXT(", laser %s mm"), Mm(*l).c_str());
      if (auto u = Num(m->payload, {"laser_sigma_mm"}); u && *u > 0)
        img.caption += " ± " + Unc(*u) + " mm";
    }
    const std::string reason = Str(m->payload, "reason");
    if (!reason.empty()) img.caption += Format(DRILLCAL_TEXT(" (re-measured: %s)"), reason.c_str());
    out.push_back(std::move(img));
  }
  return out;
}

bool IsOverride(const session::AuditRecord& a) {
  if (a.details.is_object() &&
      (a.details.contains("override_engineer") || a.details.contains("override")))
    return true;
  return a.what.find("override") != std::string::npos ||
         a.what.find("accepted") != std::string::npos;
}

Section ExportSection(const SessionContents& c) {
  Section s;
  s.title = DRILLCAL_TEXT("Frame exported and its read-back");
  Table files{
      DRILLCAL_TEXT("Exports saved to a file"),
      {DRILLCAL_TEXT("time"), DRILLCAL_TEXT("who"), DRILLCAL_TEXT("format"), DRILLCAL_TEXT("file")},
      {}};
  int writes = 0;
  for (size_t i = 0; i < c.audit.size(); ++i) {
    const auto& a = c.audit[i];
    const json& d = a.details;
    if (!d.is_object()) continue;
    if (d.contains("written")) {
      // "writing ..." is followed by its outcome (verified, differs, failed) with the same value:
      // one table for the two.
      if (!d.contains("read_back") && !d.contains("error") && i + 1 < c.audit.size()) {
        const json& next = c.audit[i + 1].details;
        if (next.is_object() && next.value("written", json()) == d["written"] &&
            next.value("target", json()) == d.value("target", json()))
          continue;
      }
      ++writes;
      std::string caption = a.what + " (" + a.at_utc + ", " + a.who + ")";
      if (auto mm = Num(d, {"difference_mm"}), deg = Num(d, {"difference_deg"}); mm && deg)
        caption += Format(DRILLCAL_TEXT("; read back %.6f mm, %.6f deg from the value written"),
                          *mm, *deg);
      if (d.contains("error"))
        caption += Format(DRILLCAL_TEXT("; not written: %s"), Str(d, "error").c_str());
      Table t{caption,
              {"", DRILLCAL_TEXT("X mm"), DRILLCAL_TEXT("Y mm"), DRILLCAL_TEXT("Z mm"),
               DRILLCAL_TEXT("A deg"), DRILLCAL_TEXT("B deg"), DRILLCAL_TEXT("C deg")},
              {}};
      auto row = [&](const char* name, const char* key) {
        const json& v = d.value(key, json());
        if (!v.is_array() || v.size() != 6) return;
        std::vector<std::string> cells = {name};
        for (size_t k = 0; k < 6; ++k) cells.push_back(Vec3(v, k < 3 ? &Mm : &Deg, k));
        t.rows.push_back(std::move(cells));
      };
      row("written", "written");
      row(DRILLCAL_TEXT("read back"), "read_back");
      row(DRILLCAL_TEXT("held before"), "previous");
      row(DRILLCAL_TEXT("nominal base"), "nominal_base");
      row(DRILLCAL_TEXT("correction C"), "correction");
      const std::string frame = Str(d, "frame");
      if (!frame.empty()) t.caption += "; " + frame;
      s.tables.push_back(std::move(t));
    } else if (d.contains("format") && d.contains("file")) {
      files.rows.push_back({a.at_utc, a.who, Str(d, "format"), Str(d, "file")});
    }
  }
  if (writes == 0 && files.rows.empty())
    s.notes.push_back(
        DRILLCAL_TEXT("No frame was exported or written to a robot in this session."));
  if (!files.rows.empty()) s.tables.push_back(std::move(files));
  s.status = StatusOf(c, Step::kExport);
  if (const ResultRecord* r = LatestOf(c, Step::kExport)) AddResult(s, r);
  return s;
}

}  // namespace

std::string Mm(double v) { return Format("%.4f", v); }
std::string Deg(double v) { return Format("%.5f", v); }
std::string Px(double v) { return Format("%.3f", v); }

Result<ReportContent> BuildReportContent(const SessionContents& c) {
  auto doc = quality::SessionResultJson(c);
  if (!doc) return doc.error();
  ReportContent out;
  const auto& m = c.session.metadata;
  out.session_path = c.path;
  out.uuid = c.session.uuid;
  out.cell = m.cell;
  out.workpiece = m.workpiece;
  out.operator_name = m.operator_name;
  out.software_version = m.software_version;
  out.created_utc = m.created_utc;
  out.status = c.resume.message;
  out.notes = m.notes;
  out.schema_version = c.stored_schema_version;

  // The calibration in use: the newest snapshot a base detection stored.
  const MeasurementRecord* snap = nullptr;
  for (const auto& x : c.measurements) {
    if (x.kind == session::kinds::kHeadCalibration) snap = &x;
  }
  if (snap) {
    const json& cal = snap->payload.value("calibration", json::object());
    const json& u = cal.value("uncertainty", json::object());
    const std::string src = Str(snap->payload, "source");
    out.calibration_source =
        src == "this session" ? Format(DRILLCAL_TEXT("this session (%s)"), c.session.uuid.c_str())
                              : src;
    out.calibration_date = snap->captured_utc;
    if (src == "this session") {
      if (const ResultRecord* r = LatestOf(c, Step::kLaserZeroing))
        out.calibration_date = r->created_utc;
    }
    auto& q = out.calibration;
    Add(q, DRILLCAL_TEXT("pixel scale"), Num(cal, {"px_per_mm"}), &Plain, Num(u, {"px_per_mm"}),
        "px/mm");
    const json& sp = cal.value("spindle_in_visual_mm", json::array());
    Add(q, DRILLCAL_TEXT("spindle offset x"), At(sp, 0), &Mm, Num(u, {"spindle_mm"}), "mm");
    Add(q, DRILLCAL_TEXT("spindle offset y"), At(sp, 1), &Mm, Num(u, {"spindle_mm"}), "mm");
    Add(q, DRILLCAL_TEXT("camera rotation"), Num(cal, {"camera_rotation_deg"}), &Deg,
        Num(u, {"camera_rotation_deg"}), "deg");
    Add(q, DRILLCAL_TEXT("laser beam angle"), Num(cal, {"laser_beam_angle_deg"}), &Deg,
        Num(u, {"laser_beam_angle_deg"}), "deg");
    Add(q, DRILLCAL_TEXT("laser zero s_z0"), Num(cal, {"laser_zero_mm"}), &Mm,
        Num(u, {"laser_zero_mm"}), "mm");
    Add(q, DRILLCAL_TEXT("laser reading (one reading)"), std::nullopt, &Mm,
        Num(u, {"laser_reading_mm"}), "mm");
    Add(q, DRILLCAL_TEXT("safety height"), Num(cal, {"safety_height_mm"}), &Mm, std::nullopt, "mm");
  }

  out.steps = Table{DRILLCAL_TEXT("Steps"),
                    {DRILLCAL_TEXT("step"), DRILLCAL_TEXT("status"), DRILLCAL_TEXT("verdict"),
                     DRILLCAL_TEXT("results"), DRILLCAL_TEXT("measurements")},
                    {}};
  const std::vector<Step>& list = m.planned_steps.empty() ? session::AllSteps() : m.planned_steps;
  const json& runs = (*doc)["base_detection_runs"];
  const auto scale = PxPerMm(c);
  double datum_radius = 0;
  if (auto d = Num(m.device_config, {"cell_config", "datum_hole_diameter_mm"}); d && scale)
    datum_radius = *d * *scale / 2;
  for (Step st : list) {
    int results = 0, measurements = 0;
    for (const auto& r : c.results) results += r.step == st;
    for (const auto& x : c.measurements) measurements += x.step == st;
    const ResultRecord* latest = LatestOf(c, st);
    const session::StepInfo& info = session::InfoOf(st);
    out.steps.rows.push_back({Format("%d. ", info.operator_step) + info.title, StatusOf(c, st),
                              latest ? VerdictName(latest->verdict) : "–", std::to_string(results),
                              std::to_string(measurements)});
    if (st == Step::kExport) continue;
    Section s;
    switch (st) {
      case Step::kPositionCalibration:
        s = PositionSection(c, latest);
        break;
      case Step::kDirectionCalibration:
        s = DirectionSection(c, latest);
        break;
      case Step::kLaserCalibration:
        s = LaserSection(c, latest);
        break;
      case Step::kLaserZeroing:
        s = ZeroSection(c, latest);
        break;
      default:
        break;
    }
    s.title = Format(DRILLCAL_TEXT("Step %d: %s"), info.operator_step, info.title);
    s.status = StatusOf(c, st);
    if (st == Step::kBaseDetection) {
      s.images = HoleImages(c, datum_radius);
      int n = 0;
      for (const auto& r : c.results) n += r.step == st;
      s.notes.push_back(
          Format(DRILLCAL_TEXT("%d base-detection result(s) stored, each below."), n));
      if (latest) {
        s.verdict = VerdictName(latest->verdict);
        s.result = Format(DRILLCAL_TEXT("newest: %s"), ResultLine(*latest).c_str());
      }
      out.sections.push_back(std::move(s));
      size_t k = 0;
      for (const auto& r : c.results) {
        if (r.step != st) continue;
        if (k >= runs.size()) break;
        auto run = RunSection(c, r, runs[k++]);
        if (!run) return run.error();
        out.sections.push_back(std::move(*run));
      }
      continue;
    }
    AddResult(s, latest);
    out.sections.push_back(std::move(s));
  }
  out.export_section = ExportSection(c);

  out.audit = Table{DRILLCAL_TEXT("Audit log"),
                    {"#", DRILLCAL_TEXT("time (UTC)"), DRILLCAL_TEXT("who"), DRILLCAL_TEXT("step"),
                     DRILLCAL_TEXT("what")},
                    {}};
  for (const auto& a : c.audit) {
    std::string what = a.what;
    if (IsOverride(a)) {
      ++out.overrides;
      what = Format(DRILLCAL_TEXT("OVERRIDE: %s"), what.c_str());
      if (a.details.is_object()) {
        const std::string reason = Str(a.details, "override_reason");
        if (!reason.empty()) what += Format(DRILLCAL_TEXT(" (reason: %s)"), reason.c_str());
      }
    }
    out.audit.rows.push_back({std::to_string(a.id), a.at_utc, a.who,
                              a.step ? session::InfoOf(*a.step).title : "session", what});
  }
  return out;
}

}  // namespace drillcal::report
