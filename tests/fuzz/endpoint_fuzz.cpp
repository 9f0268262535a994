// Device endpoints (devices/common/endpoint.h; --robot/--laser HOST:PORT, Settings > Devices) on
// any text, with and without a default port. Invariants: an accepted endpoint has a host and a
// port 1..65535; its ToString() form parses back to the same host and port.

#include "devices/common/endpoint.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace drillcal;
  using namespace drillcal::devices;
  const std::string_view text = fuzz::AsView(data, size);
  for (uint16_t default_port : {uint16_t{0}, uint16_t{7000}}) {
    auto hp = ParseHostPort(text, default_port);
    if (!hp.ok()) {
      FUZZ_CHECK(hp.error().code == ErrorCode::kInvalidArgument);
      continue;
    }
    FUZZ_CHECK(!hp->host.empty() && hp->port > 0);
    const std::string s = hp->ToString();
    auto again = ParseHostPort(s);
    if (!again.ok()) std::fprintf(stderr, "'%s': %s\n", s.c_str(), again.error().message.c_str());
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(again->host == hp->host && again->port == hp->port);
  }
  return 0;
}
