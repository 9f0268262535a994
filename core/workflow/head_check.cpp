#include "core/workflow/head_check.h"

#include "core/codec/json_codec.h"
#include "core/codec/json_fields.h"
#include "core/common/format.h"
#include "core/common/text.h"
#include "core/export/export_text.h"
#include "core/geometry/rotation.h"
#include "core/session/file_util.h"
#include "core/session/schema.h"
#include "core/session/session_reader.h"
#include "core/session/session_writer.h"
#include "core/workflow/procedure_util.h"
#include "core/workflow/session_recording.h"
#include "core/workflow/session_restore.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <system_error>

namespace drillcal::codec {
template <>
struct NamesOf<workflow::DriftVerdict> {
  static constexpr const char* what = "head-check verdict";
  static inline const std::array<std::pair<workflow::DriftVerdict, const char*>, 3> names = {
      {{workflow::DriftVerdict::kWithin,
        workflow::DriftVerdictName(workflow::DriftVerdict::kWithin)},
       {workflow::DriftVerdict::kDrift, workflow::DriftVerdictName(workflow::DriftVerdict::kDrift)},
       {workflow::DriftVerdict::kNotJudged,
        workflow::DriftVerdictName(workflow::DriftVerdict::kNotJudged)}}};
};
template <>
struct FieldsOf<workflow::QuantityDrift> {
  using T = workflow::QuantityDrift;
  static constexpr auto fields = std::make_tuple(
      Required("quantity", &T::quantity), Required("unit", &T::unit),
      Required("calibrated", &T::calibrated), Required("measured", &T::measured),
      Required("drift", &T::drift), Required("drift_xy", &T::drift_xy),
      Required("sigma_calibration", &T::sigma_calibration),
      Required("sigma_check", &T::sigma_check), Required("k", &T::k), Required("limit", &T::limit),
      Required("verdict", &T::verdict), Required("reason", &T::reason));
};
template <>
struct FieldsOf<workflow::HeadCheckResult> {
  using T = workflow::HeadCheckResult;
  static constexpr auto fields = std::make_tuple(
      Required("verdict", &T::verdict), Required("summary", &T::summary),
      Required("quantities", &T::quantities), Required("px_per_mm", &T::px_per_mm),
      Required("spindle_mm", &T::spindle_mm),
      Required("plate_rotation_deg", &T::plate_rotation_deg),
      Required("laser_zero_mm", &T::laser_zero_mm), Optional("duration_s", &T::duration_s),
      Optional("clock", &T::clock), Optional("reference_path", &T::reference_path),
      Optional("reference_uuid", &T::reference_uuid));
};
}  // namespace drillcal::codec

namespace drillcal::workflow {

using robot_export::text::Trim;
using session::Step;

namespace {

constexpr const char* kResultKey = "head_check";       // audit details of a finished check
constexpr const char* kErrorKey = "head_check_error";  // audit details of one that did not finish
constexpr const char* kFilePrefix = "headcheck_";

double WrapDeg(double d) {
  while (d > 180.0) d -= 360.0;
  while (d <= -180.0) d += 360.0;
  return d;
}

bool SameCell(const std::string& a, const std::string& b) { return Trim(a) == Trim(b); }

// Fills limit, verdict and reason of a quantity whose values and sigmas are set.
void Judge(QuantityDrift& q, const char* title, int decimals) {
  const bool finite = std::isfinite(q.calibrated) && std::isfinite(q.measured) &&
                      std::isfinite(q.drift) && std::isfinite(q.sigma_calibration) &&
                      std::isfinite(q.sigma_check);
  if (!finite) {
    q.verdict = DriftVerdict::kNotJudged;
    q.reason =
        std::string(title) + DRILLCAL_TEXT(": not judged, a value or sigma is not a finite number");
    return;
  }
  if (!(q.sigma_calibration > 0)) {
    q.verdict = DriftVerdict::kNotJudged;
    q.reason = std::string(title) +
               DRILLCAL_TEXT(
                   ": not judged, the calibration in use carries no uncertainty for it "
                   "(stored before the uncertainty budget): no limit can be derived");
    return;
  }
  if (!(q.sigma_check > 0)) {
    q.verdict = DriftVerdict::kNotJudged;
    q.reason = std::string(title) +
               DRILLCAL_TEXT(": not judged, the check's own uncertainty of it is not known");
    return;
  }
  q.limit = q.k * std::hypot(q.sigma_calibration, q.sigma_check);
  const bool drift = std::abs(q.drift) > q.limit;
  q.verdict = drift ? DriftVerdict::kDrift : DriftVerdict::kWithin;
  const int d = decimals;
  // The numbers printed first (their decimals vary by quantity; the catalogue of the translations
  // takes no '*' precision).
  const std::string changed = Format("%+.*f", d, q.drift),
                    calibrated = Format("%.*f", d, q.calibrated),
                    measured = Format("%.*f", d, q.measured), limit = Format("%.*f", d, q.limit),
                    sigma_cal = Format("%.*f", d + 1, q.sigma_calibration),
                    sigma_check = Format("%.*f", d + 1, q.sigma_check);
  q.reason =
      std::string(title) +
      Format(drift ? DRILLCAL_TEXT(": DRIFT, changed by %s %s (calibrated %s, now %s), beyond its "
                                   "limit %s %s = %.2f x sqrt(%s^2 + %s^2) (the calibration's and "
                                   "the check's sigma)")
                   : DRILLCAL_TEXT(": within, changed by %s %s (calibrated %s, now %s), inside its "
                                   "limit %s %s = %.2f x sqrt(%s^2 + %s^2) (the calibration's and "
                                   "the check's sigma)"),
             changed.c_str(), q.unit.c_str(), calibrated.c_str(), measured.c_str(), limit.c_str(),
             q.unit.c_str(), q.k, sigma_cal.c_str(), sigma_check.c_str());
}

// The newest result of `step` in `reader`: its time, or empty.
std::string ResultUtc(const session::SessionReader& reader, Step step) {
  auto r = reader.LatestResult(step);
  return r ? r->created_utc : std::string();
}

std::vector<std::string> SessionFiles(const std::string& folder, std::string* error) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    *error = "'" + folder + "' is not a folder";
    return files;
  }
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code ec2;
    if (it->is_regular_file(ec2) && it->path().extension() == session::kSessionExtension)
      files.push_back(it->path().string());
  }
  if (ec) *error = "cannot list '" + folder + "': " + ec.message();
  std::sort(files.begin(), files.end());
  return files;
}

// A file name part of a cell name: letters and digits, others as '-'.
std::string FileSafe(const std::string& s) {
  std::string out;
  for (unsigned char c : Trim(s)) out += std::isalnum(c) ? static_cast<char>(c) : '-';
  return out.empty() ? std::string("cell") : out;
}

// "20261224T031502Z" of NowUtc's "2026-12-24T03:15:02.123Z".
std::string CompactUtc(const std::string& utc) {
  std::string out;
  for (char c : utc.substr(0, 19))
    if (c != '-' && c != ':') out += c;
  return out + "Z";
}

}  // namespace

const char* DriftVerdictName(DriftVerdict v) {
  switch (v) {
    case DriftVerdict::kWithin:
      return "within";
    case DriftVerdict::kDrift:
      return "drift";
    case DriftVerdict::kNotJudged:
      return "not judged";
  }
  return "not judged";
}

const QuantityDrift* HeadCheckResult::Find(const std::string& quantity) const {
  for (const QuantityDrift& q : quantities)
    if (q.quantity == quantity) return &q;
  return nullptr;
}

double PlateRotationSigmaDeg(const CellConfig& cfg, const PositionCalibrationSummary& pos) {
  // A rigid 2D fit (rotation and translation, known scale) of n holes: the residuals have 2n - 3
  // degrees of freedom; the rotation's sigma is the point sigma over the holes' spread.
  std::vector<Eigen::Vector2d> at;
  double ss = 0;
  for (const auto& [id, res] : pos.hole_residuals_mm) {
    const int i = cfg.plate.IndexOf(id);
    if (i < 0) continue;
    at.push_back(cfg.plate.holes[i].p_mm);
    ss += res.squaredNorm();
  }
  double fit_deg = 0;
  const int dof = 2 * static_cast<int>(at.size()) - 3;
  if (dof > 0) {
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto& p : at) c += p;
    c /= static_cast<double>(at.size());
    double spread = 0;
    for (const auto& p : at) spread += (p - c).squaredNorm();
    if (spread > 0) fit_deg = RadToDeg(std::sqrt(ss / dof) / std::sqrt(spread));
  }
  return std::hypot(fit_deg, cfg.robot_orientation_deg);
}

HeadCheckReference HeadCheckReferenceOf(const CellConfig& cfg, const PositionStepResult& pos,
                                        const HeadCalibration& head) {
  HeadCheckReference r;
  r.head = head;
  r.plate_rotation_deg = pos.position.plate_rotation_deg;
  r.plate_rotation_sigma_deg = PlateRotationSigmaDeg(cfg, pos.position);
  return r;
}

Result<HeadCheckReference> HeadCheckReferenceFromSession(const std::string& path,
                                                         const CellConfig& fallback) {
  auto reader = session::SessionReader::Open(path);
  if (!reader) return reader.error();
  auto s = (*reader)->Session();
  if (!s) return s.error();
  if (IsHeadCheckSession(s->metadata.device_config))
    return MakeError(ErrorCode::kInvalidArgument,
                     "'" + path +
                         "' is a head check, not a calibration session: name the session "
                         "whose head calibration (steps 1-3) is in use");
  auto restored = RestoreSession(**reader);
  if (!restored) return restored.error();
  if (!restored->position || !restored->direction || !restored->laser || !restored->zero)
    return MakeError(ErrorCode::kNotFound,
                     "'" + path +
                         "' holds no complete head calibration (steps 1-3: position, direction, "
                         "laser calibration and laser zero): nothing to check the head against");
  const CellConfig cfg = restored->cell_config.value_or(fallback);
  HeadCheckReference r =
      HeadCheckReferenceOf(cfg, *restored->position,
                           AssembleHeadCalibration(cfg, *restored->position, *restored->direction,
                                                   *restored->laser, *restored->zero));
  r.session_path = path;
  r.session_uuid = s->uuid;
  r.position_utc = ResultUtc(**reader, Step::kPositionCalibration);
  r.direction_utc = ResultUtc(**reader, Step::kDirectionCalibration);
  r.laser_zero_utc = ResultUtc(**reader, Step::kLaserZeroing);
  return r;
}

Result<std::string> NewestCalibrationSession(const std::string& folder, const std::string& cell) {
  std::string error;
  const std::vector<std::string> files = SessionFiles(folder, &error);
  if (!error.empty()) return MakeError(ErrorCode::kIo, error);
  std::string best, best_utc;
  for (const std::string& f : files) {
    auto reader = session::SessionReader::Open(f);
    if (!reader) continue;  // unreadable: not a calibration this check can use
    auto s = (*reader)->Session();
    if (!s || IsHeadCheckSession(s->metadata.device_config) || !SameCell(s->metadata.cell, cell))
      continue;
    std::string newest;
    bool complete = true;
    for (Step step : {Step::kPositionCalibration, Step::kDirectionCalibration,
                      Step::kLaserCalibration, Step::kLaserZeroing}) {
      const std::string utc = ResultUtc(**reader, step);
      if (utc.empty()) complete = false;
      newest = std::max(newest, utc);
    }
    if (complete && newest > best_utc) {
      best = f;
      best_utc = newest;
    }
  }
  if (best.empty())
    return MakeError(ErrorCode::kNotFound, "no calibration session of cell \"" + cell +
                                               "\" with steps 1-3 in '" + folder +
                                               "': calibrate the head first (or name the session)");
  return best;
}

Result<HeadCheckMeasurement> MeasureHeadCheck(CellIo& io, const CellConfig& cfg,
                                              MeasurementSink& sink) {
  const double t0 = io.CellTimeS();
  HeadCheckMeasurement m;
  auto pos = RunPositionCalibration(io, cfg, sink);
  if (!pos) return pos.error();
  m.position = std::move(*pos);
  auto zero = RunLaserZero(io, cfg, sink);
  if (!zero) return zero.error();
  m.zero = std::move(*zero);
  m.duration_s = io.CellTimeS() - t0;
  m.clock = io.CellClockKind();
  return m;
}

HeadCheckResult CompareHeadCheck(const HeadCheckReference& ref, const HeadCheckMeasurement& m,
                                 const CellConfig& cfg) {
  // The check's own sigmas as the calibration steps compute theirs (the same robot terms at the
  // same pose); the beam angle is the calibration's (the check does not measure it).
  LaserStepResult laser;
  laser.summary.beam_angle_deg = ref.head.laser_beam_angle_deg;
  const HeadUncertainty u =
      AssembleHeadUncertainty(cfg, m.position, DirectionStepResult{}, laser, m.zero);
  const HeadUncertainty& uc = ref.head.uncertainty;
  HeadCheckResult r;
  r.px_per_mm = m.position.scale.px_per_mm;
  r.spindle_mm = m.position.position.spindle_in_visual_mm;
  r.plate_rotation_deg = m.position.position.plate_rotation_deg;
  r.laser_zero_mm = m.zero.summary.s_z0_mm;
  r.duration_s = m.duration_s;
  r.clock = m.clock;
  r.reference_path = ref.session_path;
  r.reference_uuid = ref.session_uuid;

  QuantityDrift scale;
  scale.quantity = kQuantityPixelScale;
  scale.unit = "px/mm";
  scale.calibrated = ref.head.px_per_mm;
  scale.measured = r.px_per_mm;
  scale.drift = scale.measured - scale.calibrated;
  scale.sigma_calibration = uc.px_per_mm;
  scale.sigma_check = u.px_per_mm;
  Judge(scale, DRILLCAL_TEXT("pixel scale"), 5);

  QuantityDrift spindle;
  spindle.quantity = kQuantitySpindle;
  spindle.unit = "mm";
  spindle.k = kHeadCheckRadialK;
  spindle.calibrated = ref.head.spindle_in_visual_mm.norm();
  spindle.measured = r.spindle_mm.norm();
  spindle.drift_xy = r.spindle_mm - ref.head.spindle_in_visual_mm;
  spindle.drift = spindle.drift_xy.norm();
  spindle.sigma_calibration = uc.spindle_mm;
  spindle.sigma_check = u.spindle_mm;
  Judge(spindle, DRILLCAL_TEXT("spindle offset (radial, visual frame)"), 4);
  if (spindle.verdict != DriftVerdict::kNotJudged)
    spindle.reason += Format(DRILLCAL_TEXT(" (moved by %+.4f, %+.4f mm in visual x, y)"),
                             spindle.drift_xy.x(), spindle.drift_xy.y());

  // The camera turned by delta in the head turns the plate by -delta in the view (the robot at the
  // same taught pose, the plate where it was).
  QuantityDrift rot;
  rot.quantity = kQuantityCameraRotation;
  rot.unit = "deg";
  rot.drift = -WrapDeg(r.plate_rotation_deg - ref.plate_rotation_deg);
  rot.calibrated = ref.head.camera_rotation_deg;
  rot.measured = rot.calibrated + rot.drift;
  rot.sigma_calibration = ref.plate_rotation_sigma_deg;
  rot.sigma_check = PlateRotationSigmaDeg(cfg, m.position.position);
  Judge(rot, DRILLCAL_TEXT("camera rotation (from the plate's rotation in the view)"), 4);

  QuantityDrift zero;
  zero.quantity = kQuantityLaserZero;
  zero.unit = "mm";
  zero.calibrated = ref.head.laser_zero_mm;
  zero.measured = r.laser_zero_mm;
  zero.drift = zero.measured - zero.calibrated;
  // Both sides hold the robot's turn at the zero pose times the lever to the laser spot
  // (LaserZeroSigmaMm). A calibration stored before that term existed (laser_zero_tilt_mm 0) gets
  // it here: without it its s_z0 sigma is 0.0059 mm on the default virtual cell where repeated
  // checks scatter by 0.0099 mm.
  const double old_tilt_mm =
      uc.laser_zero_tilt_mm > 0
          ? 0.0
          : detail::LaserZeroTiltSigmaMm(cfg, ref.head.spindle_in_visual_mm.norm());
  zero.sigma_calibration = uc.laser_zero_mm > 0 ? std::hypot(uc.laser_zero_mm, old_tilt_mm) : 0.0;
  zero.sigma_check = u.laser_zero_mm;
  Judge(zero, DRILLCAL_TEXT("laser zero s_z0"), 4);

  r.quantities = {scale, spindle, rot, zero};
  std::string drifted, unjudged;
  int within = 0;
  for (const QuantityDrift& q : r.quantities) {
    if (q.verdict == DriftVerdict::kDrift)
      drifted += (drifted.empty() ? "" : "; ") + q.reason;
    else if (q.verdict == DriftVerdict::kNotJudged)
      unjudged += (unjudged.empty() ? "" : "; ") + q.reason;
    else
      ++within;
  }
  if (!drifted.empty()) {
    r.verdict = DriftVerdict::kDrift;
    r.summary = "head check: the head has drifted since its calibration: " + drifted +
                ". Recalibrate the head (steps 1-3) before base detection.";
  } else if (unjudged.empty()) {
    r.verdict = DriftVerdict::kWithin;
    r.summary = Format(DRILLCAL_TEXT("head check: all %d quantities within their limits"), within);
  } else {
    r.verdict = DriftVerdict::kNotJudged;
    r.summary = "head check: not judged: " + unjudged;
  }
  return r;
}

DRILLCAL_JSON_FIELDS_CODEC(DriftVerdict)
DRILLCAL_JSON_FIELDS_CODEC(QuantityDrift)
DRILLCAL_JSON_FIELDS_CODEC(HeadCheckResult)

nlohmann::json HeadCheckResultToJson(const HeadCheckResult& r) { return codec::ToJson(r); }

Result<HeadCheckResult> HeadCheckResultFromJson(const nlohmann::json& j) {
  auto r = codec::FromJson<HeadCheckResult>(j, "head check: stored verdict unreadable");
  if (!r) return MakeError(ErrorCode::kCorrupt, r.error().message);
  return r;
}

Result<HeadCheckRun> RunHeadCheck(CellIo& io, const CellConfig& cfg, const HeadCheckReference& ref,
                                  const HeadCheckRequest& request) {
  namespace fs = std::filesystem;
  if (Trim(request.cell).empty())
    return MakeError(ErrorCode::kInvalidArgument, "head check: the cell has no name");
  if (!ref.head.uncertainty.Known())
    return MakeError(ErrorCode::kInvalidArgument,
                     "head check: the calibration in use carries no uncertainty (stored before "
                     "the uncertainty budget), so no drift limit can be derived from it: "
                     "recalibrate the head (steps 1-3) first");
  std::error_code ec;
  fs::create_directories(request.folder, ec);
  const std::string now = session::NowUtc();
  const std::string path =
      (fs::path(request.folder) / (kFilePrefix + FileSafe(request.cell) + "_" + CompactUtc(now) +
                                   "_" + session::NewUuid().substr(0, 8) + ".drillcal"))
          .string();
  session::SessionMetadata meta;
  meta.cell = request.cell;
  meta.workpiece = "head check";
  meta.operator_name = request.operator_name;
  meta.device_config =
      request.device_config.is_object() ? request.device_config : nlohmann::json::object();
  meta.device_config[kSessionKindKey] = kHeadCheckKind;
  meta.device_config["head_check_reference"] = {{"session_path", ref.session_path},
                                                {"session_uuid", ref.session_uuid},
                                                {"position_utc", ref.position_utc},
                                                {"direction_utc", ref.direction_utc},
                                                {"laser_zero_utc", ref.laser_zero_utc}};
  meta.planned_steps = {Step::kPositionCalibration, Step::kLaserZeroing};
  meta.notes = "head check of the measuring head against the calibration in " +
               (ref.session_path.empty() ? std::string("use") : ref.session_path);
  auto w = session::SessionWriter::Create(path, meta);
  if (!w) return w.error();
  session::SessionWriter& writer = **w;
  const std::string& who = request.operator_name;
  SessionSink sink(writer);
  UseCellClock(sink, io);
  // A check that stops half way keeps what it measured and says why.
  auto fail = [&](const Error& e) -> Error {
    (void)writer.Audit(who, std::nullopt, "head check could not be completed: " + e.message,
                       {{kErrorKey, e.message}});
    (void)writer.Close();
    Error out = e;
    out.message = "head check: " + e.message + " (what was measured is stored in '" + path + "')";
    return out;
  };
  const double t0 = io.CellTimeS();
  HeadCheckRun run;
  run.path = path;
  if (auto s = writer.MarkStepStarted(Step::kPositionCalibration, who); !s) return fail(s.error());
  auto pos = RunPositionCalibration(io, cfg, sink);
  if (!pos) return fail(pos.error());
  if (auto s = StorePosition(writer, sink, *pos, who); !s) return fail(s.error());
  if (auto s = writer.MarkStepStarted(Step::kLaserZeroing, who); !s) return fail(s.error());
  auto zero = RunLaserZero(io, cfg, sink);
  if (!zero) return fail(zero.error());
  if (auto s = StoreLaserZero(writer, sink, *zero, who); !s) return fail(s.error());
  run.measurement.position = std::move(*pos);
  run.measurement.zero = std::move(*zero);
  run.measurement.duration_s = io.CellTimeS() - t0;
  run.measurement.clock = io.CellClockKind();
  run.result = CompareHeadCheck(ref, run.measurement, cfg);
  if (auto a = writer.Audit(who, std::nullopt, run.result.summary,
                            {{kResultKey, HeadCheckResultToJson(run.result)}});
      !a)
    return fail(a.error());
  if (auto s = writer.Close(); !s) return s.error();
  return run;
}

bool IsHeadCheckSession(const nlohmann::json& device_config) {
  return device_config.is_object() && device_config.contains(kSessionKindKey) &&
         device_config[kSessionKindKey].is_string() &&
         device_config[kSessionKindKey].get<std::string>() == kHeadCheckKind;
}

namespace {

// What one session file says about head checks, read once per version of the file.
struct ReadHeadCheck {
  bool head_check = false;  // a head-check session (or a file named as one that cannot be read)
  bool unreadable = false;  // named as a head check but cannot be read: listed for any cell
  StoredHeadCheck check;
};

ReadHeadCheck ReadOneHeadCheck(const std::string& f) {
  ReadHeadCheck out;
  StoredHeadCheck& c = out.check;
  c.path = f;
  auto reader = session::SessionReader::Open(f);
  auto s = reader ? (*reader)->Session() : Result<session::StoredSession>(reader.error());
  if (!s) {
    // Unreadable: only a file named as a head check is one this list can claim.
    if (std::filesystem::path(f).filename().string().rfind(kFilePrefix, 0) == 0) {
      out.head_check = out.unreadable = true;
      c.error = "the head check's file cannot be read: " + s.error().message;
    }
    return out;
  }
  if (!IsHeadCheckSession(s->metadata.device_config)) return out;
  out.head_check = true;
  c.cell = s->metadata.cell;
  c.operator_name = s->metadata.operator_name;
  c.checked_utc = s->metadata.created_utc;
  c.error = "the check did not finish (no verdict stored)";
  auto audit = (*reader)->AuditLog();
  if (!audit) {
    c.error = "the head check's audit log cannot be read: " + audit.error().message;
    return out;
  }
  for (auto it = audit->rbegin(); it != audit->rend(); ++it) {
    if (!it->details.is_object()) continue;
    if (it->details.contains(kResultKey)) {
      auto r = HeadCheckResultFromJson(it->details[kResultKey]);
      if (r) {
        c.result = *r;
        c.complete = true;
        c.error.clear();
      } else {
        c.error = r.error().message;
      }
      c.checked_utc = it->at_utc;
      break;
    }
    if (it->details.contains(kErrorKey)) {
      c.error = "the check did not finish: " + it->details[kErrorKey].dump();
      if (it->details[kErrorKey].is_string())
        c.error = "the check did not finish: " + it->details[kErrorKey].get<std::string>();
      c.checked_utc = it->at_utc;
      break;
    }
  }
  return out;
}

// A version of a session file: its size and modification time and those of its -wal journal (a
// commit in WAL mode changes only the journal until a checkpoint).
struct FileVersion {
  std::uintmax_t size = 0, wal_size = 0;
  std::filesystem::file_time_type mtime{}, wal_mtime{};
  bool operator==(const FileVersion&) const = default;
};

std::optional<FileVersion> VersionOf(const std::string& f) {
  std::error_code ec;
  FileVersion v;
  v.size = std::filesystem::file_size(f, ec);
  if (ec) return std::nullopt;
  v.mtime = std::filesystem::last_write_time(f, ec);
  if (ec) return std::nullopt;
  const std::string wal = f + "-wal";
  if (std::filesystem::exists(wal, ec)) {
    v.wal_size = std::filesystem::file_size(wal, ec);
    if (ec) return std::nullopt;
    v.wal_mtime = std::filesystem::last_write_time(wal, ec);
    if (ec) return std::nullopt;
  }
  return v;
}

// The gate runs at every step-4 start and the review lists the checks on every refresh: each
// file of a folder is opened once per version, not once per call (a plant's folder holds
// thousands of sessions). Process-wide, guarded by a mutex (the GUI worker and the review may
// list at once).
class HeadCheckFileCache {
 public:
  ReadHeadCheck Get(const std::string& f) {
    const std::optional<FileVersion> v = VersionOf(f);
    if (v) {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = entries_.find(f);
      if (it != entries_.end() && it->second.first == *v) return it->second.second;
    }
    ReadHeadCheck r = ReadOneHeadCheck(f);
    // Cached only when the file did not change while it was read.
    if (v && VersionOf(f) == v) {
      std::lock_guard<std::mutex> lock(mutex_);
      entries_[f] = {*v, r};
    }
    return r;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::pair<FileVersion, ReadHeadCheck>> entries_;
};

HeadCheckFileCache& FileCache() {
  static HeadCheckFileCache cache;
  return cache;
}

}  // namespace

Result<std::vector<StoredHeadCheck>> ListHeadChecks(const std::string& folder,
                                                    const std::string& cell) {
  std::string error;
  const std::vector<std::string> files = SessionFiles(folder, &error);
  if (!error.empty()) return MakeError(ErrorCode::kIo, error);
  std::vector<StoredHeadCheck> out;
  for (const std::string& f : files) {
    ReadHeadCheck r = FileCache().Get(f);
    if (!r.head_check) continue;
    if (r.unreadable) {
      r.check.cell = cell;
    } else if (!Trim(cell).empty() && !SameCell(r.check.cell, cell)) {
      continue;
    }
    out.push_back(std::move(r.check));
  }
  std::stable_sort(out.begin(), out.end(), [](const StoredHeadCheck& a, const StoredHeadCheck& b) {
    return a.checked_utc < b.checked_utc;
  });
  return out;
}

void AnnotateHeadChecks(const std::string& folder, std::vector<session::SessionListing>* rows) {
  auto checks = ListHeadChecks(folder, std::string());
  if (!checks || rows == nullptr) return;
  std::map<std::string, const StoredHeadCheck*> by_path;
  for (const StoredHeadCheck& c : *checks) by_path[c.path] = &c;
  for (session::SessionListing& l : *rows) {
    auto it = by_path.find(l.path);
    if (it == by_path.end()) continue;
    const StoredHeadCheck& c = *it->second;
    l.kind = "head check";
    l.verdict_result_id.reset();
    if (!c.complete) {
      l.verdict.reset();
      l.summary = c.error;
      continue;
    }
    l.verdict = c.result.verdict == DriftVerdict::kWithin  ? Verdict::kGreen
                : c.result.verdict == DriftVerdict::kDrift ? Verdict::kRed
                                                           : Verdict::kAmber;
    l.summary = c.result.summary;
  }
}

Result<HeadCheckTrend> TrendOfHeadChecks(const std::vector<StoredHeadCheck>& stored) {
  HeadCheckTrend t;
  for (const StoredHeadCheck& c : stored) (c.complete ? t.checks : t.incomplete).push_back(c);
  struct Def {
    const char* key;
    const char* title;
    double (*value)(const HeadCheckResult&);
  };
  static const Def kDefs[] = {
      {"px_per_mm", "pixel scale (px/mm)", [](const HeadCheckResult& r) { return r.px_per_mm; }},
      {"spindle_x_mm", "spindle offset x (visual mm)",
       [](const HeadCheckResult& r) { return r.spindle_mm.x(); }},
      {"spindle_y_mm", "spindle offset y (visual mm)",
       [](const HeadCheckResult& r) { return r.spindle_mm.y(); }},
      {"plate_rotation_deg", "plate rotation in the view (deg; camera rotation turns it back)",
       [](const HeadCheckResult& r) { return r.plate_rotation_deg; }},
      {"laser_zero_mm", "laser zero s_z0 (mm)",
       [](const HeadCheckResult& r) { return r.laser_zero_mm; }},
  };
  for (const Def& d : kDefs) {
    std::vector<double> v;
    for (const StoredHeadCheck& c : t.checks) v.push_back(d.value(c.result));
    auto chart = BuildControlChart(v);
    if (!chart)
      return MakeError(chart.error().code,
                       std::string("head check trend, ") + d.title + ": " + chart.error().message);
    t.series.push_back({d.key, d.title, std::move(*chart)});
  }
  return t;
}

}  // namespace drillcal::workflow
