// Scenario JSON of the virtual cell (drillcal-cli simulate --scenario, sim serve --scenario):
// nlohmann parse as LoadScenarioFile does, then VirtualCellConfigFromJson.
// Invariants: an accepted scenario validates; written back with VirtualCellConfigToJson it is
// accepted again and gives the same JSON (normals to 1e-12, they are normalised on reading).

#include "core/sim/virtual_cell_config.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using nlohmann::json;

bool SameJson(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) {
    return drillcal::fuzz::Near(a.get<double>(), b.get<double>());
  }
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_array()) {
    for (size_t i = 0; i < a.size(); ++i) {
      if (!SameJson(a[i], b[i])) return false;
    }
    return true;
  }
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key()) || !SameJson(it.value(), b.at(it.key()))) return false;
    }
    return true;
  }
  return a == b;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace drillcal;
  const std::string_view text = fuzz::AsView(data, size);
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) return 0;
  auto c = sim::VirtualCellConfigFromJson(j);
  if (!c.ok()) {
    FUZZ_CHECK(c.error().code == ErrorCode::kParse ||
               c.error().code == ErrorCode::kInvalidArgument);
    return 0;
  }
  FUZZ_CHECK(c->Validate().ok());
  const json j1 = sim::VirtualCellConfigToJson(*c);
  auto c2 = sim::VirtualCellConfigFromJson(json::parse(j1.dump()));
  if (!c2.ok()) std::fprintf(stderr, "re-read: %s\n", c2.error().message.c_str());
  FUZZ_CHECK(c2.ok());
  const json j2 = sim::VirtualCellConfigToJson(*c2);
  if (!SameJson(j1, j2)) std::fprintf(stderr, "%s\n%s\n", j1.dump().c_str(), j2.dump().c_str());
  FUZZ_CHECK(SameJson(j1, j2));
  FUZZ_CHECK(j1["noise"]["seed"] == j2["noise"]["seed"]);
  return 0;
}
