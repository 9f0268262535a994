// Keyence DL-EN1 / DL-RS1A replies (devices/laser/keyence_codec.h) on any bytes: M0 (both units),
// MS, SR and the single value fields. The first input byte sets the DL-EN1 format (decimal places
// 0..5, short special set on/off); the rest is what the unit sent.
// Invariants: consumed never exceeds the input and a complete reply ends with its LF; a DL-EN1
// value formatted with FormatEn1Value reads back as the same value; a DL-RS1A value formatted with
// FormatRs1aValue in its own layout reads back as the same value; special fields read back as
// their kind.

#include "devices/laser/keyence_codec.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

using namespace drillcal;
using namespace drillcal::devices;

template <typename T>
void CheckDecoded(const Decoded<T>& d, std::string_view bytes) {
  if (!d.complete()) return;
  FUZZ_CHECK(d.consumed <= bytes.size());
  if (d.result->ok()) FUZZ_CHECK(d.consumed > 0 && bytes[d.consumed - 1] == '\n');
}

void En1Field(std::string_view field, const En1Format& format) {
  auto v = ParseEn1Value(field, format);
  if (!v.ok()) return;
  FUZZ_CHECK(v->text == field);
  if (v->kind != KeyenceValueKind::kValue) {
    auto special = ParseEn1Value(En1SpecialField(v->kind), format);
    FUZZ_CHECK(special.ok() && special->kind == v->kind);
    return;
  }
  FUZZ_CHECK(std::isfinite(v->value_mm));
  const std::string formatted = FormatEn1Value(v->value_mm, format);
  auto again = ParseEn1Value(formatted, format);
  if (!again.ok() || again->kind != KeyenceValueKind::kValue || again->value_mm != v->value_mm) {
    std::fprintf(stderr, "'%.*s' (%.17g mm) -> '%s'\n", static_cast<int>(field.size()),
                 field.data(), v->value_mm, formatted.c_str());
  }
  FUZZ_CHECK(again.ok());
  FUZZ_CHECK(again->kind == KeyenceValueKind::kValue);
  FUZZ_CHECK(again->value_mm == v->value_mm);
}

void Rs1aField(std::string_view field) {
  auto v = ParseRs1aValue(field);
  if (!v.ok()) return;
  FUZZ_CHECK(v->text == field);
  const size_t dot = field.find('.');
  const int int_digits = static_cast<int>(dot) - 1;
  const int decimals = static_cast<int>(field.size() - dot - 1);
  if (v->kind != KeyenceValueKind::kValue) {
    if (int_digits > 0 && decimals > 0) {
      auto special = ParseRs1aValue(Rs1aSpecialField(v->kind, int_digits, decimals));
      FUZZ_CHECK(special.ok() && special->kind == v->kind);
    }
    return;
  }
  FUZZ_CHECK(std::isfinite(v->value_mm));
  if (int_digits < 1 || decimals < 1) return;  // a real unit always sends both
  const std::string formatted = FormatRs1aValue(v->value_mm, int_digits, decimals);
  auto again = ParseRs1aValue(formatted);
  if (!again.ok() || again->kind != KeyenceValueKind::kValue ||
      !fuzz::Near(again->value_mm, v->value_mm, 1e-12)) {
    std::fprintf(stderr, "'%.*s' (%.17g mm) -> '%s'\n", static_cast<int>(field.size()),
                 field.data(), v->value_mm, formatted.c_str());
  }
  FUZZ_CHECK(again.ok());
  FUZZ_CHECK(again->kind == KeyenceValueKind::kValue);
  FUZZ_CHECK(fuzz::Near(again->value_mm, v->value_mm, 1e-12));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  En1Format format;
  format.decimal_places = data[0] % 6;
  format.short_special_set = (data[0] & 0x80) != 0;
  const std::string_view bytes = fuzz::AsView(data + 1, size - 1);

  CheckDecoded(DecodeKeyenceLine(bytes, "M0"), bytes);
  auto en1 = DecodeEn1M0(bytes, format);
  CheckDecoded(en1, bytes);
  if (en1.complete() && en1.result->ok()) FUZZ_CHECK(!en1.result->value().empty());
  CheckDecoded(DecodeEn1Ms(bytes, format), bytes);
  auto rs1a = DecodeRs1aM0(bytes);
  CheckDecoded(rs1a, bytes);
  if (rs1a.complete() && rs1a.result->ok()) FUZZ_CHECK(!rs1a.result->value().empty());
  CheckDecoded(DecodeKeyenceReadSetting(bytes, 1, 65), bytes);

  // The value fields on their own (the line without its end, split at commas).
  const std::string_view line = bytes.substr(0, bytes.find_first_of("\r\n"));
  size_t from = 0;
  while (from <= line.size()) {
    const size_t comma = line.find(',', from);
    const std::string_view field =
        line.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from);
    En1Field(field, format);
    Rs1aField(field);
    if (comma == std::string_view::npos) break;
    from = comma + 1;
  }
  return 0;
}
