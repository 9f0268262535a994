#include "tests/core/session/synthetic_session.h"

#include "core/codec/json_codec.h"
#include "core/session/schema.h"
#include "core/session/sqlite_db.h"

#include <opencv2/core.hpp>

namespace drillcal::session::test {

SyntheticBase MakeSyntheticBase() {
  HeadCalibration cal;
  cal.px_per_mm = 48.5;
  cal.image_centre_px = {811.25, 602.75};
  cal.spindle_in_visual_mm = {-109.3, 185.1};
  cal.camera_mount_deg = 90.0;
  cal.camera_rotation_deg = 0.42;
  cal.laser_beam_angle_deg = 74.0;
  cal.laser_reading_sign = -1.0;
  cal.laser_zero_mm = 3.25;
  cal.safety_height_mm = 45.0;
  cal.camera_standoff_mm = 0.0;
  return MakeSyntheticBase(cal);
}

SyntheticBase MakeSyntheticBase(const HeadCalibration& calibration) {
  SyntheticBase s;
  s.calibration = calibration;
  s.nominal.source = "synthetic panel";
  // A panel tilted 5 deg about base X; holes in its plane.
  const Eigen::Matrix3d tilt = RotationFromKukaAbc(Abc{0, 0, 5});
  const Eigen::Vector3d origin(2000, -300, 600);
  const std::vector<std::pair<std::string, Eigen::Vector2d>> in_panel = {
      {"P1", {0, 0}}, {"P2", {600, 0}}, {"P3", {0, 450}}, {"P4", {580, 470}}};
  for (const auto& [id, uv] : in_panel) {
    Hole h;
    h.id = id;
    h.p_mm = origin + tilt * Eigen::Vector3d(uv.x(), uv.y(), 0);
    if (id == "P1") h.normal = tilt * Eigen::Vector3d(0, 0, 1);
    s.nominal.holes.push_back(h);
  }
  s.truth = RigidFromXyzAbc(XyzAbc{1.2, -0.8, 0.5, 0.3, -0.1, 0.05});
  for (const Hole& h : s.nominal.holes) {
    // The robot brings the camera over the nominal hole (the hole a little off the image centre),
    // tool +Z against the panel normal, the surface at the safety height.
    const Eigen::Matrix3d r = tilt * RotationFromKukaAbc(Abc{0, 0, 180});
    const Eigen::Vector2d v_wanted(0.3, -0.2);  // visual mm
    const Eigen::Vector2d xy_head =
        HeadFromVisualRotation(s.calibration) * (v_wanted - s.calibration.spindle_in_visual_mm);
    const Eigen::Vector3d p_tool =
        ToolFromHeadRotation(s.calibration.approach_axis) *
        Eigen::Vector3d(xy_head.x(), xy_head.y(), s.calibration.safety_height_mm);
    Rigid3 base_from_tool = MakeRigid(r, h.p_mm - r * p_tool);
    const Eigen::Vector3d actual = s.truth * h.p_mm;
    const PredictedObservation o = PredictObservation(actual, base_from_tool, s.calibration);
    HoleCapture c;
    c.hole_id = h.id;
    c.observation.pixel = o.pixel;
    c.observation.laser_mm = o.laser_mm;
    c.observation.base_from_tool = XyzAbcFromRigid(base_from_tool);
    if (h.normal) c.normal = s.truth.linear() * *h.normal;
    s.captures.push_back(c);
  }
  return s;
}

std::vector<std::uint8_t> TestPng(int value) {
  cv::Mat img(16, 20, CV_8UC1, cv::Scalar(value));
  return EncodePng(img).value();
}

std::vector<std::int64_t> StoreBaseDetection(SessionWriter& w, const SyntheticBase& data) {
  std::vector<std::int64_t> ids;
  ids.push_back(
      w.AddMeasurement(Step::kBaseDetection, kinds::kHeadCalibration,
                       codec::ToJson(HeadCalibrationSnapshot{data.calibration, "synthetic"}))
          .value());
  ids.push_back(
      w.AddMeasurement(Step::kBaseDetection, kinds::kNominalHoles, codec::ToJson(data.nominal))
          .value());
  int k = 0;
  for (const auto& c : data.captures) {
    ids.push_back(w.AddMeasurement(Step::kBaseDetection, kinds::kHoleObservation, codec::ToJson(c),
                                   TestPng(40 + k++))
                      .value());
  }
  return ids;
}

Status WriteV1Session(const std::string& path, const SyntheticBase& data) {
  auto db = SqliteDb::Open(path, OpenMode::kCreate);
  if (!db) return db.error();
  SqliteDb& d = **db;
  const std::string pragmas =
      "PRAGMA application_id = " + std::to_string(kApplicationId) + "; PRAGMA user_version = 1;";
  for (const std::string& sql : {pragmas, std::string(SchemaV1Sql())}) {
    if (auto s = d.Exec(sql); !s.ok()) return s;
  }
  auto info = d.Prepare("INSERT INTO info(key, value) VALUES (?1, ?2)");
  if (!info) return info.error();
  const std::vector<std::pair<std::string, std::string>> kv = {
      {"cell", "Cell 1 / KR500 (v1)"},
      {"workpiece", "FUSELAGE-7"},
      {"operator", "B. Veteran"},
      {"software_version", "0.0.9"},
      {"created_utc", "2023-11-02T08:15:00.000Z"},
      {"device_config", R"({"robot":{"type":"kuka","host":"10.0.0.5"}})"}};
  for (const auto& [k, v] : kv) {
    info->Reset();
    info->Bind(1, k).Bind(2, v);
    if (auto s = info->Run(); !s.ok()) return s;
  }
  auto m = d.Prepare(
      "INSERT INTO measurement(step, kind, taken_at, data, png) VALUES (?1, ?2, ?3, ?4, ?5)");
  if (!m) return m.error();
  auto add = [&](const char* step, const char* kind, const std::string& at,
                 const nlohmann::json& payload, const std::vector<std::uint8_t>& png) -> Status {
    m->Reset();
    m->Bind(1, std::string(step))
        .Bind(2, std::string(kind))
        .Bind(3, at)
        .Bind(4, payload.dump())
        .BindBlob(5, png);
    return m->Run();
  };
  // v1 had no approach axis in the head calibration.
  nlohmann::json cal =
      codec::ToJson(HeadCalibrationSnapshot{data.calibration, "calibrated 2023-11-01"});
  cal["calibration"].erase("approach_axis");
  Status s = add("laser_zeroing", "laser_zero", "2023-11-02T08:16:00.000Z",
                 {{"reading_mm", 3.25}, {"safety_height_mm", 45.0}}, {});
  if (s.ok())
    s = add("base_detection", kinds::kHeadCalibration, "2023-11-02T08:20:00.000Z", cal, {});
  if (s.ok())
    s = add("base_detection", kinds::kNominalHoles, "2023-11-02T08:20:01.000Z",
            codec::ToJson(data.nominal), {});
  int k = 0;
  for (const auto& c : data.captures) {
    if (!s.ok()) break;
    s = add("base_detection", kinds::kHoleObservation,
            "2023-11-02T08:21:0" + std::to_string(k) + ".000Z", codec::ToJson(c), TestPng(40 + k));
    ++k;
  }
  if (!s.ok()) return s;
  if (auto e = d.Exec(
          "INSERT INTO step_done(step, at) VALUES ('laser_zeroing', '2023-11-02T08:16:30.000Z');"
          "INSERT INTO audit(at, who, what) VALUES ('2023-11-02T08:15:00.000Z', 'B. Veteran', "
          "'session created');"
          "INSERT INTO audit(at, who, what) VALUES ('2023-11-02T08:16:30.000Z', 'B. Veteran', "
          "'laser zeroed');");
      !e.ok()) {
    return e;
  }
  auto r = d.Prepare(
      "INSERT INTO result(step, method, options, summary, verdict, created_at) VALUES "
      "('base_detection', 'lsq', ?1, ?2, "
      "'green', '2023-11-02T08:22:00.000Z')");
  if (!r) return r.error();
  BaseDetectionSummary summary;
  summary.method = BaseMethod::kLeastSquares;
  summary.actual_from_nominal = data.truth;
  for (const auto& h : data.nominal.holes) summary.fit_ids.push_back(h.id);
  r->Bind(1, codec::ToJson(BaseDetectionOptions{}).dump()).Bind(2, codec::ToJson(summary).dump());
  return r->Run();
}

}  // namespace drillcal::session::test
