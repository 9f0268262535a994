// Session payload decoders (core/session json_codec.h, measurement_kinds.h; a session file is
// outside input: it may come from another machine or version). Input: one selector byte (which
// decoder, modulo the table below), then the JSON text as stored in payload_json / summary_json /
// options_json / device_config_json.cell_config.
// Invariants: decoding never throws (errors are kParse Results); a decoded value encoded with
// ToJson decodes again and encodes to the same JSON (the codec promises exact round trips).

#include "core/codec/json_codec.h"
#include "core/session/measurement_kinds.h"
#include "core/workflow/cell_config.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using nlohmann::json;
using namespace drillcal;

template <typename T>
void RoundTrip(const json& j) {
  auto v = codec::FromJson<T>(j, "fuzz");
  if (!v.ok()) {
    FUZZ_CHECK(v.error().code == ErrorCode::kParse);
    return;
  }
  const json j1 = codec::ToJson(*v);
  auto v2 = codec::FromJson<T>(json::parse(j1.dump()), "again");
  if (!v2.ok())
    std::fprintf(stderr, "re-read: %s\n%s\n", v2.error().message.c_str(), j1.dump().c_str());
  FUZZ_CHECK(v2.ok());
  const json j2 = codec::ToJson(*v2);
  if (j1 != j2) std::fprintf(stderr, "%s\n%s\n", j1.dump().c_str(), j2.dump().c_str());
  FUZZ_CHECK(j1 == j2);
}

void Rigid(const json& j) {
  auto r = codec::RigidFromJson(j);
  if (!r.ok()) return;
  FUZZ_CHECK(r->matrix().allFinite());
  const json j1 = codec::JsonFromRigid(*r);
  auto r2 = codec::RigidFromJson(json::parse(j1.dump()));
  FUZZ_CHECK(r2.ok());
  FUZZ_CHECK(codec::JsonFromRigid(*r2) == j1);
}

void Pixels(const json& j) {
  auto p = codec::PixelHolesFromJson(j);
  if (!p.ok()) return;
  const json j1 = codec::JsonFromPixelHoles(*p);
  auto p2 = codec::PixelHolesFromJson(json::parse(j1.dump()));
  FUZZ_CHECK(p2.ok());
  FUZZ_CHECK(codec::JsonFromPixelHoles(*p2) == j1);
}

void StoredCellConfig(const json& j) {
  auto c = workflow::CellConfigFromJson(j, workflow::CellConfigSource::kStoredSession);
  if (!c.ok()) return;
  FUZZ_CHECK(c->Validate().ok());
  const json j1 = workflow::CellConfigToJson(*c);
  auto c2 = workflow::CellConfigFromJson(json::parse(j1.dump()));
  if (!c2.ok()) std::fprintf(stderr, "re-read: %s\n", c2.error().message.c_str());
  FUZZ_CHECK(c2.ok());
  FUZZ_CHECK(workflow::CellConfigToJson(*c2) == j1);
}

using Decoder = void (*)(const json&);
// The selector byte is the index (modulo the size); keep the order, the corpus depends on it.
const Decoder kDecoders[] = {
    RoundTrip<session::PlateCapture>,             // 0  measurement plate_image
    RoundTrip<session::DirectionCapture>,         // 1  measurement direction_image
    RoundTrip<session::LaserGaugeReading>,        // 2  measurement laser_gauge
    RoundTrip<session::LaserZeroReading>,         // 3  measurement laser_zero
    RoundTrip<session::HeadCalibrationSnapshot>,  // 4  measurement head_calibration
    RoundTrip<session::NominalHoles>,             // 5  measurement nominal_holes
    RoundTrip<session::HoleCapture>,              // 6  measurement hole_observation
    RoundTrip<BaseDetectionSummary>,              // 7  result summary base_detection
    RoundTrip<BaseDetectionOptions>,              // 8  result options base_detection
    RoundTrip<PlateScaleSummary>,                 // 9
    RoundTrip<PositionCalibrationSummary>,        // 10 result summary position_calibration
    RoundTrip<DirectionCalibrationSummary>,       // 11 result summary direction_calibration
    RoundTrip<LaserCalibrationSummary>,           // 12 result summary laser_calibration
    RoundTrip<LaserZeroSummary>,                  // 13 result summary laser_zeroing
    RoundTrip<HeadCalibration>,                   // 14
    RoundTrip<DirectionMove>,                     // 15
    RoundTrip<Acceptance>,                        // 16
    RoundTrip<BaseAcceptanceLimits>,              // 17
    RoundTrip<PositionCalibrationOptions>,        // 18 result options
    RoundTrip<DirectionCalibrationOptions>,       // 19
    RoundTrip<LaserCalibrationOptions>,           // 20
    RoundTrip<PlateDefinition>,                   // 21
    Rigid,                                        // 22
    Pixels,                                       // 23
    StoredCellConfig,                             // 24 device_config_json.cell_config
};
constexpr size_t kCount = sizeof(kDecoders) / sizeof(kDecoders[0]);

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const Decoder decode = kDecoders[data[0] % kCount];
  const std::string_view text = fuzz::AsView(data + 1, size - 1);
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) return 0;
  decode(j);
  return 0;
}
