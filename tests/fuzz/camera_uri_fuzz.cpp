// Camera addresses (devices/camera/camera_uri.h; --camera, Settings > Devices) on any text.
// Invariants: an accepted URI keeps its text, an In-Sight one has a user and an endpoint whose
// "host:port" form parses back to the same endpoint; a folder URI has a path.

#include "devices/camera/camera_uri.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace drillcal;
  using namespace drillcal::devices;
  const std::string_view text = fuzz::AsView(data, size);
  auto uri = ParseCameraUri(text);
  if (!uri.ok()) {
    FUZZ_CHECK(uri.error().code == ErrorCode::kInvalidArgument);
    return 0;
  }
  FUZZ_CHECK(uri->text == text);
  switch (uri->kind) {
    case CameraKind::kInSight: {
      FUZZ_CHECK(!uri->user.empty());
      FUZZ_CHECK(uri->endpoint.port > 0 && !uri->endpoint.host.empty());
      auto hp = ParseHostPort(uri->endpoint.ToString());
      FUZZ_CHECK(hp.ok() && hp->host == uri->endpoint.host && hp->port == uri->endpoint.port);
      break;
    }
    case CameraKind::kFolder:
      FUZZ_CHECK(!uri->path.empty());
      break;
    case CameraKind::kAravis:
      break;
  }
  return 0;
}
