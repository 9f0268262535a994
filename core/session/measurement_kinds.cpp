#include "core/session/measurement_kinds.h"

#include "core/session/json_codec.h"
#include "core/session/json_codec_util.h"

namespace drillcal::session {

using codec::Get;
using codec::GetOptional;
using codec::GetOr;
using nlohmann::json;

void to_json(json& j, const PlateCapture& v) {
  j = {{"base_from_tool", v.base_from_tool},
       {"holes", codec::PointMap(v.holes)},
       {"plate", v.plate}};
}
void from_json(const json& j, PlateCapture& v) {
  Get(j, "base_from_tool", v.base_from_tool);
  Get(j, "holes", v.holes);
  Get(j, "plate", v.plate);
}

void to_json(json& j, const DirectionCapture& v) {
  j = {{"move_index", v.move_index},
       {"phase", v.after ? "after" : "before"},
       {"base_from_tool", v.base_from_tool},
       {"holes", codec::PointMap(v.holes)}};
}
void from_json(const json& j, DirectionCapture& v) {
  Get(j, "move_index", v.move_index);
  std::string phase;
  Get(j, "phase", phase);
  if (phase != "before" && phase != "after")
    throw codec::CodecError("'phase' must be \"before\" or \"after\"");
  v.after = phase == "after";
  Get(j, "base_from_tool", v.base_from_tool);
  Get(j, "holes", v.holes);
}

void to_json(json& j, const LaserGaugeReading& v) {
  j = {{"gauge_height_mm", v.gauge_height_mm}, {"reading_mm", v.reading_mm}};
}
void from_json(const json& j, LaserGaugeReading& v) {
  Get(j, "gauge_height_mm", v.gauge_height_mm);
  Get(j, "reading_mm", v.reading_mm);
}

void to_json(json& j, const LaserZeroReading& v) {
  j = {{"reading_mm", v.reading_mm}, {"safety_height_mm", v.safety_height_mm}};
}
void from_json(const json& j, LaserZeroReading& v) {
  Get(j, "reading_mm", v.reading_mm);
  Get(j, "safety_height_mm", v.safety_height_mm);
}

void to_json(json& j, const HeadCalibrationSnapshot& v) {
  j = {{"calibration", v.calibration}, {"source", v.source}};
}
void from_json(const json& j, HeadCalibrationSnapshot& v) {
  Get(j, "calibration", v.calibration);
  GetOr(j, "source", v.source);
}

void to_json(json& j, const NominalHoles& v) { j = {{"holes", v.holes}, {"source", v.source}}; }
void from_json(const json& j, NominalHoles& v) {
  Get(j, "holes", v.holes);
  GetOr(j, "source", v.source);
}

void to_json(json& j, const HoleCapture& v) {
  j = {{"hole_id", v.hole_id}, {"observation", v.observation}};
  if (v.normal) j["normal"] = codec::Vec(*v.normal);
}
void from_json(const json& j, HoleCapture& v) {
  Get(j, "hole_id", v.hole_id);
  Get(j, "observation", v.observation);
  GetOptional(j, "normal", v.normal);
}

}  // namespace drillcal::session
