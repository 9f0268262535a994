#include "core/workflow/zones.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "core/workflow/json_positions.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

namespace drillcal::workflow {

int ZoneMinDatumHoles(BaseMethod method) { return method == BaseMethod::kTwoHole ? 2 : 3; }

namespace {

std::string ZonePath(std::size_t i) { return JsonElementPath("zones", i); }

std::string ZoneName(const CellConfig& c, std::size_t i) {
  return ZonePath(i) + (c.zones[i].name.empty() ? "" : " ('" + c.zones[i].name + "')");
}

const Hole* FindHole(const CellConfig& c, const std::string& id) {
  for (const Hole& h : c.datum_holes)
    if (h.id == id) return &h;
  return nullptr;
}

}  // namespace

std::vector<CellConfigProblem> CheckZones(const CellConfig& c) {
  std::vector<CellConfigProblem> out;
  const auto add = [&](std::string path, std::string message) {
    out.push_back({std::move(path), std::move(message)});
  };
  std::map<std::string, std::size_t> names;
  std::map<int, std::size_t> bases;
  std::map<std::string, std::size_t> datum_zone;  // datum hole id -> zone
  std::map<int, std::size_t> program_zone;        // program hole index -> zone
  const int n_program = static_cast<int>(c.program_holes.size());
  for (std::size_t i = 0; i < c.zones.size(); ++i) {
    const CompensationZone& z = c.zones[i];
    const std::string at = ZonePath(i);
    if (z.name.empty()) {
      add(at + ".name", "a zone needs a name (\"inboard\", \"mid\", ...)");
    } else if (auto [it, fresh] = names.emplace(z.name, i); !fresh) {
      add(at + ".name", "the name '" + z.name + "' is already used by " + ZonePath(it->second) +
                            ": every zone needs its own name");
    }
    if (z.base_index < 1 || z.base_index > 32) {
      add(at + ".base_index",
          "must be 1..32 (KUKA BASE_DATA[1..32]), is " + std::to_string(z.base_index));
    } else if (auto [it, fresh] = bases.emplace(z.base_index, i); !fresh) {
      add(at + ".base_index", "base " + std::to_string(z.base_index) + " is already the base of " +
                                  ZoneName(c, it->second) +
                                  ": each zone needs its own base index, or one frame would "
                                  "overwrite the other in the robot");
    }
    // Datum holes.
    int known = 0, fit = 0;
    for (std::size_t k = 0; k < z.datum_hole_ids.size(); ++k) {
      const std::string& id = z.datum_hole_ids[k];
      const std::string hp = JsonElementPath(at + ".datum_holes", k);
      const Hole* h = FindHole(c, id);
      if (!h) {
        std::string ids;
        for (const Hole& d : c.datum_holes) ids += (ids.empty() ? "" : ", ") + d.id;
        add(hp, "unknown datum hole '" + id + "': a zone lists ids of datum_holes (" + ids + ")");
        continue;
      }
      if (auto [it, fresh] = datum_zone.emplace(id, i); !fresh) {
        add(hp, it->second == i
                    ? "datum hole '" + id + "' is listed twice in this zone"
                    : "datum hole '" + id + "' is already in " + ZoneName(c, it->second) +
                          ": a datum hole belongs to one zone (each zone's frame is solved from "
                          "its own holes)");
        continue;
      }
      ++known;
      fit += h->role == HoleRole::kFit;
    }
    const int need = ZoneMinDatumHoles(z.method);
    const int have = z.method == BaseMethod::kLeastSquares ? fit : known;
    if (have < need) {
      add(at + ".datum_holes",
          Format(DRILLCAL_TEXT(
                     "%s has %d %s, the %s method needs at least %d: add datum holes to the zone "
                     "or choose another method"),
                 ZoneName(c, i).c_str(), have,
                 z.method == BaseMethod::kLeastSquares ? DRILLCAL_TEXT("fit holes")
                                                       : DRILLCAL_TEXT("datum holes"),
                 BaseMethodName(z.method), need));
    }
    if (!z.datum_hole_ids.empty()) {
      const Hole* first = FindHole(c, z.datum_hole_ids.front());
      if (first && !first->normal)
        add(JsonElementPath(at + ".datum_holes", 0),
            "the zone's first datum hole '" + first->id +
                "' needs its nominal surface normal in datum_holes (the zone's normal is probed "
                "there): give it one or put a hole with a normal first");
    }
    if (!(z.form_mm >= 0 && z.form_mm <= 5))
      add(at + ".form_mm",
          "must be 0..5 mm (the part's form inside the zone off a rigid body, +/-), is " +
              Format("%g", z.form_mm));
    // Program holes.
    if (z.program_holes.empty())
      add(at + ".program_holes",
          "a zone needs at least one program hole (indices into program_holes, from 0): its "
          "predicted and actual errors are judged there");
    for (std::size_t k = 0; k < z.program_holes.size(); ++k) {
      const int p = z.program_holes[k];
      const std::string pp = JsonElementPath(at + ".program_holes", k);
      if (p < 0 || p >= n_program) {
        add(pp, Format(DRILLCAL_TEXT(
                           "program hole %d does not exist: program_holes has %d entries (0..%d)"),
                       p, n_program, n_program - 1));
        continue;
      }
      if (auto [it, fresh] = program_zone.emplace(p, i); !fresh)
        add(pp, it->second == i
                    ? Format(DRILLCAL_TEXT("program hole %d is listed twice in this zone"), p)
                    : Format(DRILLCAL_TEXT(
                                 "program hole %d is already in %s: a program hole is drilled in "
                                 "one zone's frame"),
                             p, ZoneName(c, it->second).c_str()));
    }
    if (z.nominal_base) {
      const auto a = z.nominal_base->ToArray();
      bool finite = true;
      for (int k = 0; k < 6; ++k)
        if (!std::isfinite(a[k])) {
          add(at + ".nominal_base." + "xyzabc"[k], "must be a finite number");
          finite = false;
        }
      // The zone's programmed base lies on the part near its holes (as the workpiece's does).
      const Eigen::Vector3d o(a[0], a[1], a[2]);
      for (std::size_t k = 0; finite && k < z.datum_hole_ids.size(); ++k) {
        const Hole* h = FindHole(c, z.datum_hole_ids[k]);
        if (!h || !h->p_mm.allFinite()) continue;
        const double d = (h->p_mm - o).norm();
        if (d > kMaxHoleDistanceFromBaseMm) {
          add(at + ".nominal_base",
              Format(
                  DRILLCAL_TEXT(
                      "is %.1f mm from the zone's datum hole '%s', more than %.0f mm: the zone's "
                      "base lies on the part near its holes; check the units (mm) and that it is "
                      "in robot base coordinates"),
                  d, h->id.c_str(), kMaxHoleDistanceFromBaseMm));
          break;
        }
      }
    }
  }
  if (!c.zones.empty()) {
    for (int p = 0; p < n_program; ++p)
      if (!program_zone.count(p))
        add(JsonElementPath("program_holes", static_cast<std::size_t>(p)),
            Format(
                DRILLCAL_TEXT(
                    "program hole %d is in no zone: with zones, every program hole is drilled in "
                    "one zone's frame (add it to a zone's program_holes)"),
                p));
  }
  return out;
}

Result<CellConfig> ZoneConfig(const CellConfig& c, std::size_t index) {
  if (index >= c.zones.size())
    return MakeError(ErrorCode::kInvalidArgument,
                     Format(DRILLCAL_TEXT("there is no zone %zu: the cell configuration has %zu"),
                            index, c.zones.size()));
  if (auto problems = CheckZones(c); !problems.empty())
    return MakeError(ErrorCode::kInvalidArgument, "cell configuration: " + problems.front().path +
                                                      ": " + problems.front().message);
  const CompensationZone& z = c.zones[index];
  CellConfig out = c;
  out.zones.clear();
  out.base_index = z.base_index;
  // The zone's form: its program holes off the zone's rigid frame, and its datum holes too (with
  // their drawing tolerance: independent, added in quadrature).
  if (z.form_mm > 0) {
    out.program_hole_form_mm = z.form_mm;
    out.datum_hole_tolerance_mm = std::hypot(c.datum_hole_tolerance_mm, z.form_mm);
  }
  if (z.nominal_base) out.nominal_base = *z.nominal_base;
  out.datum_holes.clear();
  for (const std::string& id : z.datum_hole_ids) out.datum_holes.push_back(*FindHole(c, id));
  out.program_holes.clear();
  for (int p : z.program_holes) out.program_holes.push_back(c.program_holes[p]);
  out.workpiece_name = c.workpiece_name + ", zone " + z.name;
  return out;
}

namespace {

// Forwards to `to`, counting the datum holes over every zone (hole 5 of 12, not 1 of 4 again).
class ZoneProgress : public MeasurementSink {
 public:
  ZoneProgress(MeasurementSink& to, int planned) : to_(to), planned_(planned) {}
  void StartZone(int before) { before_ = before; }
  Result<std::int64_t> Record(session::Step step, const std::string& kind,
                              const nlohmann::json& payload, const cv::Mat& image) override {
    return to_.Record(step, kind, payload, image);
  }
  void DatumHoleMeasured(const DatumMeasurement& hole, int done, int) override {
    to_.DatumHoleMeasured(hole, before_ + done, planned_);
  }
  void UseClock(std::function<double()> now_s, std::string kind) override {
    to_.UseClock(std::move(now_s), std::move(kind));
  }

 private:
  MeasurementSink& to_;
  int planned_ = 0, before_ = 0;
};

}  // namespace

Result<std::vector<ZoneStepResult>> RunZonedBaseDetection(CellIo& io, const CellConfig& cfg,
                                                          const HeadCalibration& cal,
                                                          MeasurementSink& sink) {
  if (cfg.zones.empty())
    return MakeError(ErrorCode::kInvalidArgument,
                     "the cell configuration defines no zones: the whole part is one frame");
  if (auto problems = CheckZones(cfg); !problems.empty())
    return MakeError(ErrorCode::kInvalidArgument, "cell configuration: " + problems.front().path +
                                                      ": " + problems.front().message);
  int planned = 0;
  for (const CompensationZone& z : cfg.zones) planned += static_cast<int>(z.datum_hole_ids.size());
  ZoneProgress progress(sink, planned);
  std::vector<ZoneStepResult> out;
  int before = 0;
  for (std::size_t i = 0; i < cfg.zones.size(); ++i) {
    auto zc = ZoneConfig(cfg, i);
    if (!zc) return zc.error();
    // The cell's via poses lead from the plate to the part: only the first zone passes them.
    if (i > 0) zc->via_poses.clear();
    progress.StartZone(before);
    before += static_cast<int>(zc->datum_holes.size());
    auto r = RunBaseDetection(io, *zc, cal, progress);
    if (!r)
      return Error{r.error().code, "zone '" + cfg.zones[i].name + "': " + r.error().message,
                   r.error().source};
    out.push_back({cfg.zones[i], std::move(*zc), std::move(*r)});
  }
  return out;
}

Result<BaseStepResult> SolveWholePart(const CellConfig& cfg, const HeadCalibration& cal,
                                      const std::vector<ZoneStepResult>& zones) {
  CellConfig whole = cfg;
  whole.zones.clear();
  // Only the measured datum holes, in the cell's order (its first must carry the probed normal
  // for the two-hole method).
  std::map<std::string, const DatumMeasurement*> measured;
  for (const ZoneStepResult& z : zones)
    for (const DatumMeasurement& d : z.base.holes) measured[d.id] = &d;
  whole.datum_holes.clear();
  BaseStepResult r;
  r.head = cal;
  for (const Hole& h : cfg.datum_holes) {
    auto it = measured.find(h.id);
    if (it == measured.end()) continue;
    whole.datum_holes.push_back(h);
    r.holes.push_back(*it->second);
  }
  if (auto s = whole.Validate(); !s) return s.error();
  SolveAllMethods(whole, &r);
  return r;
}

Result<std::vector<robot_export::ZoneFrame>> ZoneFrames(const std::vector<ZoneStepResult>& zones,
                                                        const std::string& comment) {
  std::vector<robot_export::ZoneFrame> out;
  for (const ZoneStepResult& z : zones) {
    auto f = z.base.frames.find(z.zone.method);
    if (f == z.base.frames.end()) {
      auto why = z.base.errors.find(z.zone.method);
      return MakeError(ErrorCode::kNotFound,
                       "zone '" + z.zone.name + "' has no " + BaseMethodName(z.zone.method) +
                           " frame to export" +
                           (why != z.base.errors.end() ? ": " + why->second : std::string()));
    }
    robot_export::ZoneFrame zf;
    zf.zone = z.zone.name;
    zf.request.actual_from_nominal = f->second.actual_from_nominal;
    zf.request.nominal_base = RigidFromXyzAbc(z.config.nominal_base);
    zf.request.base_index = z.zone.base_index;
    zf.request.name = z.zone.name;
    zf.request.comment = comment;
    out.push_back(std::move(zf));
  }
  return out;
}

Result<CellConfig> WithZonesFile(const CellConfig& cfg, const std::string& path) {
  std::ifstream in(path);
  if (!in) return MakeError(ErrorCode::kNotFound, "cannot read the zones file " + path);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded())
    return MakeError(ErrorCode::kParse, "the zones file " + path + " is not JSON");
  if (j.is_object() && (j.size() != 1 || !j.contains("zones")))
    return MakeError(ErrorCode::kParse,
                     "the zones file " + path + " must be a list of zones or {\"zones\": [...]}");
  nlohmann::json merged = CellConfigToJson(cfg);
  merged["zones"] = j.is_object() ? j["zones"] : j;
  auto out = CellConfigFromJson(merged);
  if (!out) return Error{out.error().code, path + ": " + out.error().message, out.error().source};
  return out;
}

std::vector<Eigen::Vector3d> ZoneOutline(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return points;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // The plane's axes: the two largest principal directions (eigenvalues ascending).
  const Eigen::Vector3d u = eig.eigenvectors().col(2), v = eig.eigenvectors().col(1);
  if (!(eig.eigenvalues()(1) > 1e-12 * std::max(1.0, eig.eigenvalues()(2)))) return points;
  // Andrew's monotone chain on the points' plane coordinates.
  std::vector<std::size_t> idx(points.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  const auto uv = [&](std::size_t i) {
    return Eigen::Vector2d((points[i] - mean).dot(u), (points[i] - mean).dot(v));
  };
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    const Eigen::Vector2d pa = uv(a), pb = uv(b);
    return pa.x() < pb.x() || (pa.x() == pb.x() && pa.y() < pb.y());
  });
  const auto cross = [&](std::size_t o, std::size_t a, std::size_t b) {
    const Eigen::Vector2d po = uv(o), pa = uv(a) - po, pb = uv(b) - po;
    return pa.x() * pb.y() - pa.y() * pb.x();
  };
  std::vector<std::size_t> hull(2 * idx.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], idx[i]) <= 0) --k;
    hull[k++] = idx[i];
  }
  for (std::size_t i = idx.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], idx[i]) <= 0) --k;
    hull[k++] = idx[i];
  }
  hull.resize(k - 1);  // the last is the first again
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i : hull) out.push_back(points[i]);
  return out;
}

}  // namespace drillcal::workflow
