// Step 4 of the procedure: datum holes (search, centring, normal probe) and the compensation
// frames.
#include "core/basedetect/hole_frames.h"
#include "core/codec/json_codec.h"
#include "core/common/format.h"
#include "core/common/text.h"
#include "core/session/measurement_kinds.h"
#include "core/workflow/live_guidance.h"
#include "core/workflow/procedure.h"
#include "core/workflow/procedure_util.h"

#include <algorithm>
#include <cmath>

namespace drillcal::workflow {

XyzAbc MeasurePose(const Eigen::Vector3d& p_base, const Eigen::Vector3d& approach_base,
                   const Eigen::Vector3d& x_hint_base, const HeadCalibration& cal) {
  const Eigen::Vector3d z = approach_base.normalized();
  Eigen::Vector3d x = x_hint_base - z * z.dot(x_hint_base);
  if (x.norm() < 1e-6) x = z.unitOrthogonal();
  x.normalize();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  // Optical axis in the head XY plane: the spindle sits at d in visual coordinates.
  const Eigen::Vector2d axis = -(HeadFromVisualRotation(cal) * cal.spindle_in_visual_mm);
  const Eigen::Vector3d tcp =
      p_base - r * Eigen::Vector3d(axis.x(), axis.y(), cal.safety_height_mm);
  Rigid3 head_from_tool = Rigid3::Identity();
  head_from_tool.linear() = ToolFromHeadRotation(cal.approach_axis).transpose();
  return XyzAbcFromRigid(MakeRigid(r, tcp) * head_from_tool);
}

Eigen::Vector3d PredictHole(const Hole& nominal, const CellConfig& cfg,
                            const std::vector<DatumMeasurement>& done) {
  if (done.empty()) return nominal.p_mm;
  std::vector<Eigen::Vector3d> p, q;
  for (const auto& d : done) {
    for (const auto& n : cfg.datum_holes) {
      if (n.id == d.id) {
        p.push_back(n.p_mm);
        q.push_back(d.p_base);
      }
    }
  }
  if (p.size() >= 3) {
    auto c = FitRigidWeighted(p, q, std::vector<double>(p.size(), 1.0));
    if (c) return *c * nominal.p_mm;
  }
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < p.size(); ++i) shift += (q[i] - p[i]) / static_cast<double>(p.size());
  return nominal.p_mm + shift;
}

namespace {

// The detected hole nearest the image centre whose radius fits a datum hole.
const DetectedHole* Nearest(const Capture& c, const Eigen::Vector2d& centre) {
  const DetectedHole* best = nullptr;
  for (const auto& h : c.detection.holes) {
    if (!best || (h.centre_px - centre).norm() < (best->centre_px - centre).norm()) best = &h;
  }
  return best;
}

// The normal's plane fit: 8 probes on a ring and the centre reading, 3 parameters.
constexpr int kNormalProbes = 8;
constexpr int kNormalFitDof = kNormalProbes + 1 - 3;

struct NormalProbe {
  Eigen::Vector3d normal_base;
  double sigma_deg = 0;  // from the plane-fit residuals
};

// Surface normal from laser depths on a ring of 8 probes around the hole plus the centre: plane
// depth = c0 + gx x + gy y in the head frame, normal (-gx, -gy, 1) (into the part).
Result<NormalProbe> ProbeNormal(CellIo& io, const CellConfig& cfg, const HeadCalibration& cal,
                                const XyzAbc& at, double centre_reading, const std::string& id) {
  const int n = kNormalProbes;
  const double l = cfg.normal_probe_offset_mm;
  Eigen::MatrixXd a(n + 1, 3);
  Eigen::VectorXd z(n + 1);
  a.row(0) << 1, 0, 0;
  z(0) = SurfaceDepthMm(centre_reading, cal);
  for (int i = 0; i < n; ++i) {
    const double ang = 2.0 * kPi * i / n;
    const Eigen::Vector2d o(l * std::cos(ang), l * std::sin(ang));
    const XyzAbc target = OffsetInHead(at, Eigen::Vector3d(o.x(), o.y(), 0), cal.approach_axis);
    if (auto s = detail::Move(
            io, target,
            Format(
                DRILLCAL_TEXT("surface normal at %s: laser probe %d of %d, %.0f mm from the hole"),
                id.c_str(), i + 1, n, l));
        !s) {
      return s.error();
    }
    auto v = detail::ReadLaserAveraged(io, cfg.laser_samples);
    if (!v)
      return FromDevice(
          MakeError(v.error().code, Format(DRILLCAL_TEXT("surface normal at %s: "), id.c_str()) +
                                        v.error().message),
          v.error().source);
    a.row(i + 1) << 1, o.x(), o.y();
    z(i + 1) = SurfaceDepthMm(*v, cal);
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(z);
  const double s2 = (a * c - z).squaredNorm() / (n + 1 - 3);
  const Eigen::Matrix3d cov = s2 * (a.transpose() * a).inverse();
  NormalProbe out;
  const Eigen::Vector3d n_head = Eigen::Vector3d(-c(1), -c(2), 1.0).normalized();
  out.normal_base =
      (RigidFromXyzAbc(at).linear() * ToolFromHeadRotation(cal.approach_axis) * n_head)
          .normalized();
  // Estimated from the residuals with kNormalFitDof degrees of freedom (SolveAllMethods widens
  // the program holes' 95 % radius for it).
  out.sigma_deg = RadToDeg(std::sqrt(0.5 * (cov(1, 1) + cov(2, 2))));
  return out;
}

}  // namespace

Result<DatumMeasurement> MeasureDatumHole(CellIo& io, const CellConfig& cfg,
                                          const HeadCalibration& cal, const Hole& nominal,
                                          const Eigen::Vector3d& expected_base, bool measure_normal,
                                          MeasurementSink& sink, const std::vector<XyzAbc>& via,
                                          std::int64_t supersedes, const std::string& why) {
  const Eigen::Vector3d approach =
      nominal.normal ? *nominal.normal : RigidFromXyzAbc(cfg.nominal_base).linear().col(2);
  const Eigen::Vector3d x_hint = RigidFromXyzAbc(cfg.nominal_base).linear().col(0);
  HoleDetectorOptions det = cfg.detector;
  const double r_px = 0.5 * cfg.datum_hole_diameter_mm * cal.px_per_mm;
  det.min_radius_px = 0.65 * r_px;
  det.max_radius_px = 1.35 * r_px;
  const Eigen::Vector2d centre = cfg.ImageCentre();

  DatumMeasurement m;
  m.id = nominal.id;
  const XyzAbc pose0 = MeasurePose(expected_base, approach, x_hint, cal);
  std::vector<Eigen::Vector2d> offsets = {{0, 0}};
  for (int ring = 1; ring <= cfg.search_rings; ++ring) {
    const double s = ring * cfg.search_step_mm;
    for (const Eigen::Vector2d& o :
         {Eigen::Vector2d(s, 0), Eigen::Vector2d(0, s), Eigen::Vector2d(-s, 0),
          Eigen::Vector2d(0, -s), Eigen::Vector2d(s, s), Eigen::Vector2d(-s, s),
          Eigen::Vector2d(-s, -s), Eigen::Vector2d(s, -s)}) {
      offsets.push_back(o);
    }
  }
  Capture cap;
  const DetectedHole* hole = nullptr;
  XyzAbc commanded = pose0;  // where the final capture was commanded to
  for (const auto& o : offsets) {
    const XyzAbc target = OffsetInHead(pose0, Eigen::Vector3d(o.x(), o.y(), 0), cal.approach_axis);
    const std::string why =
        o.norm() == 0
            ? Format(DRILLCAL_TEXT("datum hole %s: camera over its expected position"),
                     m.id.c_str())
            : Format(DRILLCAL_TEXT("datum hole %s: search %.0f mm beside the expected position"),
                     m.id.c_str(), o.norm());
    // To the hole through the clearance height; the search around it stays at the measuring height.
    if (auto s = o.norm() == 0 ? detail::MoveViaClearance(io, cfg, target, why, via)
                               : detail::Move(io, target, why);
        !s)
      return s.error();
    commanded = target;
    io.ShowGuidance(
        DatumGuidance(cal, target, expected_base, cfg.datum_hole_diameter_mm, m.id + " expected"));
    auto c = detail::CaptureHere(io, det);
    if (!c) return c.error();
    ++m.search_positions;
    cap = std::move(*c);
    hole = Nearest(cap, centre);
    if (hole) break;
  }
  if (!hole) {
    return MakeError(
        ErrorCode::kNotFound,
        Format(DRILLCAL_TEXT(
                   "datum hole %s was not found within %.0f mm of its expected position; check the "
                   "part is "
                   "loaded, the light, and the hole diameter (%.2f mm) in the cell configuration"),
               m.id.c_str(), cfg.search_rings * cfg.search_step_mm * std::sqrt(2.0),
               cfg.datum_hole_diameter_mm));
  }
  double reading = 0;
  for (int iter = 0;; ++iter) {
    auto v = detail::ReadLaserAveraged(io, cfg.laser_samples);
    if (!v)
      return FromDevice(
          MakeError(v.error().code,
                    Format(DRILLCAL_TEXT("datum hole %s: "), m.id.c_str()) + v.error().message),
          v.error().source);
    reading = *v;
    m.observation = HoleObservation{hole->centre_px, reading, cap.base_from_tool};
    m.p_base = HoleInBase(m.observation, cal);
    const XyzAbc centred = MeasurePose(m.p_base, approach, x_hint, cal);
    const double off =
        (Eigen::Vector3d(centred.x, centred.y, centred.z) -
         Eigen::Vector3d(cap.base_from_tool.x, cap.base_from_tool.y, cap.base_from_tool.z))
            .norm();
    if (off <= cfg.centring_tolerance_mm || iter >= cfg.max_centring_moves) break;
    if (auto s =
            detail::Move(io, centred,
                         Format(DRILLCAL_TEXT("datum hole %s: centre the camera on it (%.2f mm)"),
                                m.id.c_str(), off));
        !s)
      return s.error();
    commanded = centred;
    ++m.centring_moves;
    io.ShowGuidance(
        DatumGuidance(cal, centred, m.p_base, cfg.datum_hole_diameter_mm, m.id + " centred"));
    auto c = detail::CaptureHere(io, det);
    if (!c) return c.error();
    cap = std::move(*c);
    hole = Nearest(cap, centre);
    if (!hole)
      return MakeError(
          ErrorCode::kNotFound,
          Format(DRILLCAL_TEXT("datum hole %s was lost while centring the camera on it"),
                 m.id.c_str()));
  }
  m.detected = *hole;
  m.image = cap.image;
  m.laser_sigma_mm = cal.uncertainty.laser_reading_mm /
                     std::sqrt(static_cast<double>(std::max(1, cfg.laser_samples)));
  // The further captures (repeats_per_hole): each from an independent approach, up along the
  // approach axis to the clearance height and down again to the centred pose, so the robot's
  // repeatability error, the laser's and the detector's noise are drawn anew; no re-centring (the
  // hole stays in view). Before the normal probe, which moves away from the hole.
  const int captures = std::clamp(cfg.repeats_per_hole, 1, kMaxRepeatsPerHole);
  std::vector<cv::Mat> repeat_images;
  if (captures > 1) {
    const XyzAbc retreat = OffsetInHead(
        commanded, Eigen::Vector3d(0, 0, -(cfg.clearance_height_mm - cfg.safety_height_mm)),
        cal.approach_axis);
    for (int k = 2; k <= captures; ++k) {
      if (auto s = detail::Move(
              io, retreat,
              Format(DRILLCAL_TEXT("datum hole %s: capture %d of %d, up to the clearance "
                                   "height for an independent approach"),
                     m.id.c_str(), k, captures));
          !s)
        return s.error();
      if (auto s = detail::Move(
              io, commanded,
              Format(DRILLCAL_TEXT("datum hole %s: capture %d of %d, down to the centred pose"),
                     m.id.c_str(), k, captures));
          !s)
        return s.error();
      io.ShowGuidance(DatumGuidance(cal, commanded, m.p_base, cfg.datum_hole_diameter_mm,
                                    Format("%s capture %d", m.id.c_str(), k)));
      auto c = detail::CaptureHere(io, det);
      if (!c) return c.error();
      const DetectedHole* again = Nearest(*c, centre);
      if (!again)
        return MakeError(
            ErrorCode::kNotFound,
            Format(DRILLCAL_TEXT("datum hole %s was not found again on capture %d of %d; check "
                                 "the light and that the part has not moved"),
                   m.id.c_str(), k, captures));
      auto v = detail::ReadLaserAveraged(io, cfg.laser_samples);
      if (!v)
        return FromDevice(
            MakeError(v.error().code,
                      Format(DRILLCAL_TEXT("datum hole %s: "), m.id.c_str()) + v.error().message),
            v.error().source);
      m.repeats.push_back(DatumRepeat{HoleObservation{again->centre_px, *v, c->base_from_tool},
                                      again->sigma_px, m.laser_sigma_mm, 0});
      repeat_images.push_back(c->image);
    }
  }
  if (measure_normal) {
    auto n = ProbeNormal(io, cfg, cal, cap.base_from_tool, reading, m.id);
    if (!n) return n.error();
    m.normal = n->normal_base;
    m.normal_sigma_deg = n->sigma_deg;
  }
  session::HoleCapture rec{m.id,
                           m.observation,
                           m.normal,
                           m.detected.sigma_px,
                           m.laser_sigma_mm,
                           m.normal_sigma_deg,
                           supersedes,
                           why};
  auto stored = sink.Record(session::Step::kBaseDetection, session::kinds::kHoleObservation,
                            codec::ToJson(rec), m.image);
  if (!stored) return stored.error();
  m.measurement_id = *stored;
  m.supersedes = supersedes;
  for (size_t k = 0; k < m.repeats.size(); ++k) {
    DatumRepeat& rep = m.repeats[k];
    session::HoleCapture r{
        m.id,
        rep.observation,
        std::nullopt,
        rep.pixel_sigma_px,
        rep.laser_sigma_mm,
        0.0,
        0,
        Format(DRILLCAL_TEXT("capture %zu of %d from an independent approach, averaged with "
                             "measurement %lld"),
               k + 2, captures, static_cast<long long>(m.measurement_id)),
        m.measurement_id};
    auto again = sink.Record(session::Step::kBaseDetection, session::kinds::kHoleObservation,
                             codec::ToJson(r), repeat_images[k]);
    if (!again) return again.error();
    rep.measurement_id = *again;
  }
  m.p_base = DatumHoleInBase(m, cal);
  return m;
}

Eigen::Vector3d DatumHoleInBase(const DatumMeasurement& d, const HeadCalibration& cal) {
  Eigen::Vector3d sum = HoleInBase(d.observation, cal);
  for (const DatumRepeat& r : d.repeats) sum += HoleInBase(r.observation, cal);
  return sum / static_cast<double>(1 + d.repeats.size());
}

namespace {
// With 5 or more fit holes the least-squares fit is robust (Ceres, Huber loss): a hole beyond 3x
// the largest per-hole radial sigma of the budget weighs linearly, not quadratically, so one
// mis-measured hole cannot drag the frame; the acceptance names it (normalised residuals). With 4
// or fewer a single bad hole cannot be told from the others' errors, and plain least squares is
// kept.
void SetRobustLoss(const CellConfig& cfg, const std::optional<HoleCovariance>& budget,
                   BaseDetectionOptions* o) {
  const auto fit_holes = std::count_if(cfg.datum_holes.begin(), cfg.datum_holes.end(),
                                       [](const Hole& h) { return h.role == HoleRole::kFit; });
  if (fit_holes < kRobustFitMinHoles) return;
  double sigma = std::sqrt(3.0) * cfg.hole_sigma_mm;
  if (budget) {
    const Eigen::MatrixXd total = budget->Total();
    sigma = 0;
    for (Eigen::Index k = 0; k + 2 < total.rows(); k += 3)
      sigma = std::max(sigma, std::sqrt(total.block<3, 3>(k, k).trace()));
  }
  if (!(sigma > 0)) return;
  o->ceres_refine = true;
  o->loss = RobustLoss::kHuber;
  o->loss_scale_mm = 3.0 * sigma;
}

// The nominal holes at the part's declared temperature: scaled by cfg.ThermalScale() about the
// nominal base's origin (where the scaling is centred only moves the frame's translation, which
// the fit finds anyway; datum and program holes are scaled alike).
void ScaleNominalForTemperature(const CellConfig& cfg, HoleList* datum,
                                std::vector<Eigen::Vector3d>* program) {
  const double s = cfg.ThermalScale();
  if (s == 1.0) return;
  const Eigen::Vector3d o = RigidFromXyzAbc(cfg.nominal_base).translation();
  for (Hole& h : *datum) h.p_mm = o + s * (h.p_mm - o);
  for (Eigen::Vector3d& p : *program) p = o + s * (p - o);
}

}  // namespace

HoleList MeasuredHoles(const std::vector<DatumMeasurement>& holes, const HoleList& nominal) {
  HoleList out;
  for (const DatumMeasurement& d : holes) {
    Hole h;
    h.id = d.id;
    h.p_mm = d.p_base;
    h.normal = d.normal;
    for (const Hole& n : nominal)
      if (n.id == d.id) h.role = n.role;
    out.push_back(h);
  }
  return out;
}

void SolveAllMethods(const CellConfig& cfg, BaseStepResult* r) {
  // A hole captured several times is where the mean of its captures puts it (also when p_base was
  // set from the first capture alone, as a restored session does).
  for (DatumMeasurement& d : r->holes)
    if (!d.repeats.empty()) d.p_base = DatumHoleInBase(d, r->head);
  HoleList all_nominal = cfg.datum_holes;
  std::vector<Eigen::Vector3d> program = cfg.program_holes;
  ScaleNominalForTemperature(cfg, &all_nominal, &program);
  auto excluded = [&](const std::string& id) { return r->excluded.count(id) > 0; };
  HoleList nominal;
  for (const Hole& h : all_nominal)
    if (!excluded(h.id)) nominal.push_back(h);
  // The holes the frames are solved from: every measured one the technician did not exclude.
  std::vector<DatumMeasurement> used;
  for (const auto& d : r->holes)
    if (!excluded(d.id)) used.push_back(d);
  const HoleList measured = MeasuredHoles(used);
  r->frames.clear();
  r->acceptance.clear();
  r->errors.clear();
  r->options.clear();
  r->limits = cfg.limits;
  // The measured holes' covariance from the budget; a calibration without uncertainties (stored
  // before the budget existed) falls back to the typed-in hole_sigma_mm.
  std::optional<HoleCovariance> budget;
  r->budget_note.clear();
  if (r->head.uncertainty.Known()) {
    std::vector<BudgetHole> bh;
    for (const auto& d : used) {
      BudgetHole b{d.id, d.observation, d.detected.sigma_px, d.laser_sigma_mm, {}};
      for (const DatumRepeat& rep : d.repeats)
        b.repeats.push_back({rep.observation, rep.pixel_sigma_px, rep.laser_sigma_mm});
      bh.push_back(std::move(b));
    }
    auto cov =
        PropagateHoleBudget(bh, r->head, detail::DeclaredRobot(cfg), {cfg.datum_hole_tolerance_mm});
    if (cov)
      budget = std::move(*cov);
    else
      r->budget_note =
          cov.error().message + "; " + DRILLCAL_TEXT("the typed-in hole_sigma_mm is used instead");
  } else {
    r->budget_note =
        Format(DRILLCAL_TEXT("the head calibration carries no uncertainties (stored before the "
                             "budget existed): the typed-in hole_sigma_mm = %.3g mm per axis is "
                             "used instead"),
               cfg.hole_sigma_mm);
  }
  double normal_sigma_deg = cfg.normal_sigma_deg, normal_dof = 0;
  // A measured normal brings its own uncertainty from the plane fit; never claim better than
  // that. A fit's sigma is an estimate with kNormalFitDof degrees of freedom, the declared floor
  // is known.
  for (const auto& d : used) {
    if (d.normal && d.normal_sigma_deg > normal_sigma_deg) {
      normal_sigma_deg = d.normal_sigma_deg;
      normal_dof = kNormalFitDof;
    }
  }
  // The probes' depths are taken in the head frame and turned into the base by the reported
  // orientation: the robot's absolute orientation error there (common to the nine probe poses,
  // so invisible in the plane fit's residuals) tilts the measured normal one to one. A declared
  // input: the sum's degrees of freedom by Welch-Satterthwaite.
  const double fit = normal_sigma_deg;
  normal_sigma_deg = std::hypot(fit, cfg.robot_abs_orientation_deg);
  if (normal_dof > 0 && fit > 0) normal_dof *= std::pow(normal_sigma_deg / fit, 4);
  for (BaseMethod m : {BaseMethod::kDirect, BaseMethod::kLeastSquares, BaseMethod::kTwoHole}) {
    BaseDetectionOptions o;
    o.method = m;
    o.hole_sigma_mm = cfg.hole_sigma_mm;
    o.hole_covariance = budget;
    o.normal_sigma_deg = normal_sigma_deg;
    o.normal_dof = normal_dof;
    o.targets_nominal = program;
    o.target_form_sigma_mm = cfg.program_hole_form_mm / 2;  // the drawing's +/- as 2 sigma
    if (m == BaseMethod::kLeastSquares) SetRobustLoss(cfg, budget, &o);
    r->options[m] = o;
    auto s = DetectBase(nominal, measured, o);
    if (!s) {
      r->errors[m] = s.error().message;
      continue;
    }
    // Where each excluded hole lies against this frame (shown, not judged).
    for (const auto& d : r->holes) {
      if (!excluded(d.id)) continue;
      auto n = std::find_if(all_nominal.begin(), all_nominal.end(),
                            [&](const Hole& h) { return h.id == d.id; });
      if (n == all_nominal.end()) continue;
      HoleResidual e;
      e.id = d.id;
      e.role = n->role;
      e.d_mm = d.p_base - s->actual_from_nominal * n->p_mm;
      e.norm_mm = e.d_mm.norm();
      s->excluded_residuals.push_back(e);
    }
    r->acceptance[m] = AcceptBaseDetection(*s, cfg.limits);
    r->frames[m] = *s;
  }
}

Result<BaseStepResult> RunBaseDetection(CellIo& io, const CellConfig& cfg,
                                        const HeadCalibration& cal, MeasurementSink& sink,
                                        const std::vector<DatumMeasurement>& measured) {
  if (auto s = cfg.Validate(); !s) return s.error();
  if (auto s = cal.Validate(); !s) return s.error();
  BaseStepResult r;
  r.head = cal;
  auto before = [&](const std::string& id) {
    return std::find_if(measured.begin(), measured.end(),
                        [&](const DatumMeasurement& d) { return d.id == id; });
  };
  const bool resumed = std::any_of(cfg.datum_holes.begin(), cfg.datum_holes.end(),
                                   [&](const Hole& h) { return before(h.id) != measured.end(); });
  if (!resumed) {
    session::HeadCalibrationSnapshot snap{cal, "this session"};
    if (auto s = sink.Record(session::Step::kBaseDetection, session::kinds::kHeadCalibration,
                             codec::ToJson(snap), cv::Mat());
        !s)
      return s.error();
    session::NominalHoles nom{cfg.datum_holes, cfg.workpiece_name};
    if (auto s = sink.Record(session::Step::kBaseDetection, session::kinds::kNominalHoles,
                             codec::ToJson(nom), cv::Mat());
        !s)
      return s.error();
  }
  for (size_t i = 0; i < cfg.datum_holes.size(); ++i) {
    const Hole& h = cfg.datum_holes[i];
    if (auto kept = before(h.id); kept != measured.end()) {
      DatumMeasurement d = *kept;
      d.p_base = DatumHoleInBase(d, cal);  // the raw observations with this calibration
      r.holes.push_back(std::move(d));
    } else {
      // The first hole after the plate passes the cell's via poses; a resumed step starts at a
      // later hole from wherever the robot is, through the clearance height.
      auto m = MeasureDatumHole(io, cfg, cal, h, PredictHole(h, cfg, r.holes), i == 0, sink,
                                i == 0 ? cfg.via_poses : std::vector<XyzAbc>{});
      if (!m) return m.error();
      r.holes.push_back(std::move(*m));
    }
    sink.DatumHoleMeasured(r.holes.back(), static_cast<int>(r.holes.size()),
                           static_cast<int>(cfg.datum_holes.size()));
  }
  SolveAllMethods(cfg, &r);
  return r;
}

namespace {

// A capture predicted at the nominal hole: the hole in the image centre at its measuring pose,
// the laser reading that puts it on the nominal surface (Newton along the reading's column).
BudgetHole PredictedCapture(const Hole& h, const CellConfig& cfg, const HeadCalibration& cal,
                            double pixel_sigma_px) {
  const Eigen::Vector3d approach =
      h.normal ? *h.normal : RigidFromXyzAbc(cfg.nominal_base).linear().col(2);
  const Eigen::Vector3d x_hint = RigidFromXyzAbc(cfg.nominal_base).linear().col(0);
  HoleObservation obs{cal.image_centre_px, cal.laser_zero_mm,
                      MeasurePose(h.p_mm, approach, x_hint, cal)};
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d col = HoleInBaseJacobian(obs, cal).laser;
    if (!(col.squaredNorm() > 0)) break;
    obs.laser_mm -= col.dot(HoleInBase(obs, cal) - h.p_mm) / col.squaredNorm();
  }
  BudgetHole b;
  b.id = h.id;
  b.observation = obs;
  b.pixel_sigma_px = pixel_sigma_px;
  b.laser_sigma_mm = cal.uncertainty.laser_reading_mm /
                     std::sqrt(static_cast<double>(std::max(1, cfg.laser_samples)));
  return b;
}

}  // namespace

Result<PlanPrediction> PredictBasePlan(const CellConfig& cfg, const HeadCalibration& cal,
                                       int repeats, BaseMethod method, double pixel_sigma_px) {
  if (auto s = cal.Validate(); !s) return s.error();
  if (!cal.uncertainty.Known())
    return MakeError(
        ErrorCode::kInvalidArgument,
        DRILLCAL_TEXT("the head calibration carries no uncertainties: no plan can be predicted"));
  if (repeats < 1 || repeats > kMaxRepeatsPerHole)
    return MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("the repeats per hole must be 1..%d"), kMaxRepeatsPerHole));
  PlanInput in;
  in.datum = cfg.datum_holes;
  for (const Hole& h : cfg.datum_holes)
    in.captures.push_back(PredictedCapture(h, cfg, cal, pixel_sigma_px));
  in.program = cfg.program_holes;
  in.head = cal;
  in.robot = detail::DeclaredRobot(cfg);
  in.nominal = {cfg.datum_hole_tolerance_mm};
  in.program_form_sigma_mm = cfg.program_hole_form_mm / 2;
  in.method = method;
  in.tolerance_mm = cfg.program_hole_tolerance_mm;
  if (method == BaseMethod::kTwoHole) {
    // The normal's expected plane-fit sigma: 9 depths (8 on a ring of radius l and the centre),
    // each off by the laser's and the robot's scatter along the approach: slope sigma
    // s / (2 l); the declared floor and the absolute orientation error as in SolveAllMethods.
    const double l = cfg.normal_probe_offset_mm;
    const double depth =
        std::hypot(cal.uncertainty.laser_reading_mm /
                       std::sqrt(static_cast<double>(std::max(1, cfg.laser_samples))),
                   cfg.RobotRepeatabilityMm() / kRpPerSigma);
    const double fit = std::max(cfg.normal_sigma_deg, RadToDeg(depth / (2 * l)));
    in.normal_sigma_deg = std::hypot(fit, cfg.robot_abs_orientation_deg);
  }
  return PredictPlan(in, repeats);
}

Result<BasePlanOptions> PredictBasePlanOptions(const CellConfig& cfg, const HeadCalibration& cal,
                                               int repeats, BaseMethod method) {
  BasePlanOptions out;
  auto chosen = PredictBasePlan(cfg, cal, repeats, method);
  if (!chosen) return chosen.error();
  out.chosen = std::move(*chosen);
  if (repeats < kMaxRepeatsPerHole) {
    auto more = PredictBasePlan(cfg, cal, repeats + 1, method);
    if (more) out.one_more_repeat = std::move(*more);
  }
  for (int k = 1; k <= kMaxRepeatsPerHole; ++k) {
    auto p =
        k == repeats ? Result<PlanPrediction>(out.chosen) : PredictBasePlan(cfg, cal, k, method);
    if (p && p->meets_tolerance) {
      out.repeats_to_meet = k;
      break;
    }
  }
  // Each check hole made a fit hole, then all of them (the direct and two-hole frames use fixed
  // holes: more fit holes change nothing there).
  if (method != BaseMethod::kLeastSquares) return out;
  std::vector<std::string> checks;
  for (const Hole& h : cfg.datum_holes)
    if (h.role == HoleRole::kCheck) checks.push_back(h.id);
  std::vector<std::vector<std::string>> sets;
  for (const auto& id : checks) sets.push_back({id});
  if (checks.size() > 1) sets.push_back(checks);
  for (const auto& set : sets) {
    CellConfig c = cfg;
    for (Hole& h : c.datum_holes)
      if (std::find(set.begin(), set.end(), h.id) != set.end()) h.role = HoleRole::kFit;
    auto p = PredictBasePlan(c, cal, repeats, method);
    if (p) out.more_holes.push_back({set, std::move(*p)});
  }
  return out;
}

}  // namespace drillcal::workflow
