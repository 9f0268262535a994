#include "core/workflow/session_restore.h"

#include "core/codec/json_codec.h"
#include "core/session/measurement_kinds.h"
#include "core/session/session_resolve.h"
#include "core/workflow/session_recording.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>

namespace drillcal::workflow {

using session::Step;

namespace {

// The fitted holes of step 1 as stored with its result (sessions before they were stored: none).
void RestoreIdentifiedHoles(const nlohmann::json& summary, PositionStepResult* p) {
  if (!summary.contains("identification") || !summary["identification"].is_object()) return;
  const nlohmann::json& ident = summary["identification"];
  p->identification.rms_px = ident.value("rms_px", 0.0);
  p->identification.rotation_deg = ident.value("rotation_deg", 0.0);
  if (!ident.contains("holes") || !ident["holes"].is_array()) return;
  for (const auto& e : ident["holes"]) {
    try {
      DetectedHole h;
      const auto c = e.at("centre_px");
      h.centre_px = Eigen::Vector2d(c.at(0).get<double>(), c.at(1).get<double>());
      h.semi_major_px = e.at("semi_major_px").get<double>();
      h.semi_minor_px = e.at("semi_minor_px").get<double>();
      h.radius_px = std::sqrt(h.semi_major_px * h.semi_minor_px);
      h.angle_deg = e.at("angle_deg").get<double>();
      h.sigma_px = e.at("sigma_px").get<double>();
      const std::string id = e.at("id").get<std::string>();
      p->identification.detection_index[id] = static_cast<int>(p->capture.detection.holes.size());
      p->capture.detection.holes.push_back(h);
      if (e.contains("residual_px")) {
        const auto rp = e["residual_px"];
        p->identification.residuals_px[id] =
            Eigen::Vector2d(rp.at(0).get<double>(), rp.at(1).get<double>());
      }
    } catch (const nlohmann::json::exception&) {
      continue;  // a damaged entry shows as "-" in the table; the stored result stays the truth
    }
  }
}

Acceptance AcceptanceOf(const session::ResultRecord& r) {
  Acceptance a;
  a.verdict = r.verdict;
  a.reasons = r.reasons;
  return a;
}

cv::Mat DecodeImage(const session::SessionReader& reader, std::int64_t id) {
  auto png = reader.Image(id);
  if (!png || png->empty()) return cv::Mat();
  return cv::imdecode(*png, cv::IMREAD_UNCHANGED);
}

template <typename T>
Result<T> Decode(const nlohmann::json& j, const char* key, const std::string& what) {
  if (!j.contains(key))
    return MakeError(ErrorCode::kCorrupt, what + ": the stored result has no '" + key + "'");
  return codec::FromJson<T>(j[key], what + "." + key);
}

}  // namespace

Result<RestoredSession> RestoreSession(const session::SessionReader& reader) {
  RestoredSession out;
  auto s = reader.Session();
  if (!s) return s.error();
  out.session = *s;
  auto resume = reader.Resume();
  if (!resume) return resume.error();
  out.resume = *resume;
  const auto& dc = out.session.metadata.device_config;
  if (dc.is_object() && dc.contains("cell_config")) {
    auto c = CellConfigFromJson(dc["cell_config"]);
    if (!c)
      return MakeError(c.error().code, "the session's cell configuration: " + c.error().message);
    out.cell_config = *c;
  }

  // Step 1.
  if (auto r = reader.LatestResult(Step::kPositionCalibration); r) {
    PositionStepResult p;
    auto scale = Decode<PlateScaleSummary>(r->summary, "scale", "position calibration");
    if (!scale) return scale.error();
    auto pos = Decode<PositionCalibrationSummary>(r->summary, "position", "position calibration");
    if (!pos) return pos.error();
    p.scale = *scale;
    p.position = *pos;
    p.acceptance = AcceptanceOf(*r);
    auto m = reader.Measurements(Step::kPositionCalibration, session::kinds::kPlateImage);
    if (m && !m->empty()) {
      auto cap = codec::FromJson<session::PlateCapture>(m->back().payload, "plate image");
      if (cap) {
        p.capture.base_from_tool = cap->base_from_tool;
        p.identification.holes = cap->holes;
      }
      p.capture.image = DecodeImage(reader, m->back().id);
    }
    RestoreIdentifiedHoles(r->summary, &p);
    out.position = p;
  }
  // Step 2.
  if (auto r = reader.LatestResult(Step::kDirectionCalibration); r) {
    DirectionStepResult d;
    auto sum = Decode<DirectionCalibrationSummary>(r->summary, "summary", "direction calibration");
    if (!sum) return sum.error();
    d.summary = *sum;
    if (r->summary.contains("plate_only")) {
      auto po =
          Decode<DirectionCalibrationSummary>(r->summary, "plate_only", "direction calibration");
      if (po) d.plate_only = *po;
    }
    d.sighting_used = r->summary.value("sighting_used", false);
    if (r->summary.contains("moves") && r->summary["moves"].is_array()) {
      for (const auto& mj : r->summary["moves"]) {
        auto mv = codec::FromJson<DirectionMove>(mj, "direction move");
        if (!mv) return mv.error();
        d.moves.push_back(*mv);
      }
    }
    d.acceptance = AcceptanceOf(*r);
    out.direction = d;
  }
  // Step 3.
  if (auto r = reader.LatestResult(Step::kLaserCalibration); r) {
    LaserStepResult l;
    auto sum = codec::FromJson<LaserCalibrationSummary>(r->summary, "laser calibration");
    if (!sum) return sum.error();
    l.summary = *sum;
    l.acceptance = AcceptanceOf(*r);
    auto m = reader.Measurements(Step::kLaserCalibration, session::kinds::kLaserGauge);
    if (m) {
      for (const auto& rec : *m) {
        auto g = codec::FromJson<session::LaserGaugeReading>(rec.payload, "laser gauge");
        if (!g) return g.error();
        l.heights_mm.push_back(g->gauge_height_mm);
        l.readings_mm.push_back(g->reading_mm);
      }
    }
    out.laser = l;
  }
  // Step 3b.
  if (auto r = reader.LatestResult(Step::kLaserZeroing); r) {
    LaserZeroStepResult z;
    auto sum = codec::FromJson<LaserZeroSummary>(r->summary, "laser zero");
    if (!sum) return sum.error();
    z.summary = *sum;
    z.acceptance = AcceptanceOf(*r);
    auto m = reader.Measurements(Step::kLaserZeroing, session::kinds::kLaserZero);
    if (m) {
      for (const auto& rec : *m) {
        auto v = codec::FromJson<session::LaserZeroReading>(rec.payload, "laser zero");
        if (!v) return v.error();
        z.readings_mm.push_back(v->reading_mm);
      }
    }
    out.zero = z;
  }
  // The head calibration: the snapshot the base detection recorded, else assembled from the steps.
  auto snaps = reader.Measurements(Step::kBaseDetection, session::kinds::kHeadCalibration);
  if (snaps && !snaps->empty()) {
    auto snap = codec::FromJson<session::HeadCalibrationSnapshot>(snaps->back().payload,
                                                                  "head calibration");
    if (!snap) return snap.error();
    out.head = snap->calibration;
  } else if (out.cell_config && out.position && out.direction && out.laser && out.zero) {
    out.head = AssembleHeadCalibration(*out.cell_config, *out.position, *out.direction, *out.laser,
                                       *out.zero);
  }
  // Datum holes measured so far.
  auto obs = reader.Measurements(Step::kBaseDetection, session::kinds::kHoleObservation);
  const std::int64_t snapshot_id = snaps && !snaps->empty() ? snaps->back().id : 0;
  // A hole measured twice (re-measured after a problem) counts with its newest observation.
  auto keep_newest = [](std::vector<DatumMeasurement>& holes, const DatumMeasurement& dm) {
    auto same = std::find_if(holes.begin(), holes.end(),
                             [&](const DatumMeasurement& d) { return d.id == dm.id; });
    if (same != holes.end()) {
      *same = dm;
    } else {
      holes.push_back(dm);
    }
  };
  const bool step4_interrupted =
      !out.resume.complete && out.resume.step == Step::kBaseDetection && snapshot_id > 0;
  if (obs && out.head) {
    for (const auto& rec : *obs) {
      auto hc = codec::FromJson<session::HoleCapture>(rec.payload, "hole observation");
      if (!hc) return hc.error();
      if (hc->repeat_of > 0) {
        // A further capture of a hole (repeats_per_hole): kept with its first capture, averaged.
        const DatumRepeat rep{hc->observation, hc->pixel_sigma_px, hc->laser_sigma_mm, rec.id};
        for (auto* holes : {&out.holes, &out.resume_holes})
          for (DatumMeasurement& d : *holes)
            if (d.id == hc->hole_id && d.measurement_id == hc->repeat_of) {
              d.repeats.push_back(rep);
              d.p_base = DatumHoleInBase(d, *out.head);
            }
        continue;
      }
      DatumMeasurement dm;
      dm.id = hc->hole_id;
      dm.observation = hc->observation;
      dm.normal = hc->normal;
      dm.normal_sigma_deg = hc->normal_sigma_deg;
      dm.detected.sigma_px = hc->pixel_sigma_px;
      dm.detected.centre_px = hc->observation.pixel;
      dm.laser_sigma_mm = hc->laser_sigma_mm;
      dm.p_base = HoleInBase(dm.observation, *out.head);
      dm.image = DecodeImage(reader, rec.id);
      dm.measurement_id = rec.id;
      dm.supersedes = hc->supersedes;
      keep_newest(out.holes, dm);
      if (step4_interrupted && rec.id > snapshot_id) keep_newest(out.resume_holes, dm);
    }
  }
  if (step4_interrupted && !out.resume_holes.empty()) {
    out.resume_head = out.head;
    out.resume_input_ids.push_back(snapshot_id);
    auto nominal = reader.Measurements(Step::kBaseDetection, session::kinds::kNominalHoles);
    if (nominal) {
      for (const auto& rec : *nominal)
        if (rec.id > snapshot_id) out.resume_input_ids.push_back(rec.id);
    }
  }
  // Step 4 results: newest per method.
  auto results = reader.Results(Step::kBaseDetection);
  if (results && !results->empty() && out.head) {
    BaseStepResult b;
    b.head = *out.head;
    b.holes = out.holes;
    std::map<int, RestoredZoneRun> zones;
    for (const auto& r : *results) {
      auto method = ParseBaseMethod(r.method);
      if (!method) continue;
      auto sum = codec::FromJson<BaseDetectionSummary>(r.summary, "base detection");
      if (!sum) return sum.error();
      const std::string of = "result " + std::to_string(r.id);
      auto zone = StoredZoneOf(r.options, of);
      if (!zone) return zone.error();
      BaseStepResult* into = &b;
      if (*zone) {
        RestoredZoneRun& z = zones[(*zone)->index];
        z.zone = (*zone)->index;
        z.name = (*zone)->name;
        z.base.head = *out.head;
        into = &z.base;
        z.result_ids[*method] = r.id;
        z.stored_utc = r.created_utc;
        z.inputs = r.input_ids;
      } else {
        out.base_result_ids[*method] = r.id;
        out.base_stored_utc = r.created_utc;
      }
      into->frames[*method] = *sum;
      into->acceptance[*method] = AcceptanceOf(r);
      // The exclusions the newest result was solved with (they hold for its whole run; a malformed
      // entry reads as none, the stored frames stay the truth).
      auto excluded = session::ExcludedHolesOf(r.options, of);
      into->excluded = excluded ? std::move(*excluded) : std::map<std::string, std::string>();
    }
    if (!b.frames.empty()) out.base = b;
    for (auto& [index, z] : zones) {
      // The zone's holes: those its newest result was solved from (its inputs).
      for (const DatumMeasurement& d : out.holes)
        if (std::find(z.inputs.begin(), z.inputs.end(), d.measurement_id) != z.inputs.end())
          z.base.holes.push_back(d);
      out.zone_runs.push_back(std::move(z));
    }
  }
  return out;
}

}  // namespace drillcal::workflow
