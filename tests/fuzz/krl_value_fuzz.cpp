// KRL values as KUKAVARPROXY returns them (devices/robot/krl_value.h): structures, REAL/INT, FRAME,
// AXIS, the read-back comparison and variable names. The input is one value; for
// CompareWrittenValue it is split at the first LF into the written and the read-back value.
// Invariants: a parsed structure formatted with FormatKrlStruct parses to the same type and fields;
// a parsed REAL formatted with FormatKrlReal reads back as the same single-precision value; a valid
// parsed FRAME formatted with FormatKrlFrame (typed and untyped) reads back within single
// precision; a value compared with itself is equal (or the written value is refused as such).

#include "devices/robot/krl_value.h"
#include "tests/fuzz/fuzz_util.h"

#include <cfloat>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace drillcal;
  using namespace drillcal::devices;
  const std::string_view text = fuzz::AsView(data, size);

  if (auto s = ParseKrlStruct(text); s.ok()) {
    FUZZ_CHECK(!s->fields.empty());
    const std::string formatted = FormatKrlStruct(*s);
    auto again = ParseKrlStruct(formatted);
    if (!again.ok())
      std::fprintf(stderr, "'%s': %s\n", formatted.c_str(), again.error().message.c_str());
    FUZZ_CHECK(again.ok());
    FUZZ_CHECK(again->type == s->type);
    FUZZ_CHECK(again->fields.size() == s->fields.size());
    for (size_t i = 0; i < s->fields.size(); ++i) {
      FUZZ_CHECK(again->fields[i].name == s->fields[i].name);
      FUZZ_CHECK(again->fields[i].text == s->fields[i].text);
    }
  }

  if (auto v = ParseKrlReal(text); v.ok()) {
    FUZZ_CHECK(std::isfinite(*v));
    if (std::abs(*v) <= FLT_MAX) {
      const std::string formatted = FormatKrlReal(*v);
      auto again = ParseKrlReal(formatted);
      FUZZ_CHECK(again.ok());
      // The controller stores single precision: the text reads back as the same float.
      FUZZ_CHECK(static_cast<float>(*again) == static_cast<float>(*v));
      FUZZ_CHECK(SameKrlReal(*v, *again));
    }
  }

  if (auto f = ParseKrlFrame(text); f.ok() && ValidateFrame(*f, "fuzz").ok()) {
    const auto a = f->ToArray();
    for (const char* type : {"", "FRAME", "E6POS"}) {
      auto again = ParseKrlFrame(FormatKrlFrame(*f, type));
      FUZZ_CHECK(again.ok());
      const auto b = again->ToArray();
      for (int k = 0; k < 6; ++k) FUZZ_CHECK(SameKrlReal(a[k], b[k], k >= 3));
    }
  }

  (void)ParseKrlAxis(text);
  (void)IsValidKrlVariableName(text);

  const size_t lf = text.find('\n');
  const std::string_view written = text.substr(0, lf);
  const std::string_view read_back = lf == std::string_view::npos ? text : text.substr(lf + 1);
  (void)CompareWrittenValue(written, read_back);
  if (auto self = CompareWrittenValue(written, written); !self.ok()) {
    FUZZ_CHECK(self.error().code == ErrorCode::kInvalidArgument ||
               self.error().code == ErrorCode::kNotFound);
  }
  return 0;
}
