#include "devices/robot/krl_value.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "devices/common/line_reader.h"

#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>

namespace drillcal::devices {
namespace {

bool IsIdentChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$';
}

bool EqualNoCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && StartsWithNoCase(a, b);
}

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

Error ParseError(std::string_view text, const std::string& why) {
  std::string shown(text.substr(0, 80));
  if (text.size() > 80) shown += "...";
  return MakeError(
      ErrorCode::kParse,
      Format(DRILLCAL_TEXT("the KRL value '%s' could not be read: "), shown.c_str()) + why);
}

// Reads one field value starting at i (after the name): balanced braces, a quoted string, or
// everything up to the next ',' / '}' at this level. Returns the end offset or npos on error.
size_t ScanValue(std::string_view s, size_t i, size_t stop) {
  if (i < stop && s[i] == '{') {
    int depth = 0;
    bool in_string = false;
    for (size_t k = i; k < stop; ++k) {
      if (in_string) {
        if (s[k] == '"') in_string = false;
        continue;
      }
      if (s[k] == '"') in_string = true;
      if (s[k] == '{') ++depth;
      if (s[k] == '}' && --depth == 0) return k + 1;
    }
    return std::string_view::npos;
  }
  if (i < stop && s[i] == '"') {
    const size_t close = s.find('"', i + 1);
    if (close == std::string_view::npos || close >= stop) return std::string_view::npos;
    return close + 1;
  }
  size_t k = i;
  while (k < stop && s[k] != ',') ++k;
  return k;
}

bool IsAngleField(std::string_view name) {
  static const char* kAngles[] = {"A", "B", "C", "A1", "A2", "A3", "A4", "A5", "A6"};
  for (const char* a : kAngles) {
    if (EqualNoCase(name, a)) return true;
  }
  return false;
}

}  // namespace

const KrlField* KrlStruct::Find(std::string_view name) const {
  for (const auto& f : fields) {
    if (EqualNoCase(f.name, name)) return &f;
  }
  return nullptr;
}

Result<double> KrlStruct::Number(std::string_view name) const {
  const KrlField* f = Find(name);
  const std::string component(name);
  if (f == nullptr) {
    return MakeError(ErrorCode::kParse,
                     type.empty() ? Format(DRILLCAL_TEXT("the structure value has no component %s"),
                                           component.c_str())
                                  : Format(DRILLCAL_TEXT("the %s value has no component %s"),
                                           type.c_str(), component.c_str()));
  }
  auto v = ParseKrlReal(f->text);
  if (!v.ok()) {
    return MakeError(
        ErrorCode::kParse,
        type.empty()
            ? Format(DRILLCAL_TEXT("component %s of the structure value is not a number ('%s')"),
                     component.c_str(), f->text.c_str())
            : Format(DRILLCAL_TEXT("component %s of the %s value is not a number ('%s')"),
                     component.c_str(), type.c_str(), f->text.c_str()));
  }
  return v;
}

Result<KrlStruct> ParseKrlStruct(std::string_view text) {
  const std::string_view s = Trimmed(text);
  if (s.empty()) {
    return MakeError(ErrorCode::kNotFound,
                     DRILLCAL_TEXT("the controller returned an empty value (the variable does not "
                                   "exist, is not declared GLOBAL, or its name is misspelt)"));
  }
  if (s.front() != '{' || s.back() != '}')
    return ParseError(s, DRILLCAL_TEXT("a structure must be written {...}"));
  KrlStruct out;
  size_t i = 1;
  const size_t stop = s.size() - 1;
  // The blanks Trimmed() removes: a value is scanned from where its trimmed text starts, so that
  // "Y\n{..." is a structure (unbalanced here) and not the text "{..." (which would not read back).
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  auto skip_ws = [&] {
    while (i < stop && blank(s[i])) ++i;
  };
  skip_ws();
  // Optional "TYPE:" prefix.
  {
    size_t k = i;
    while (k < stop && IsIdentChar(s[k])) ++k;
    size_t after = k;
    while (after < stop && blank(s[after])) ++after;
    if (k > i && after < stop && s[after] == ':') {
      out.type = Upper(s.substr(i, k - i));
      i = after + 1;
    }
  }
  skip_ws();
  if (i >= stop) return ParseError(s, DRILLCAL_TEXT("the structure has no components"));
  while (i < stop) {
    skip_ws();
    const size_t name_begin = i;
    while (i < stop && (IsIdentChar(s[i]) || s[i] == '[' || s[i] == ']')) ++i;
    if (i == name_begin)
      return ParseError(s, Format(DRILLCAL_TEXT("expected a component name at position %zu"), i));
    KrlField field;
    field.name = Upper(s.substr(name_begin, i - name_begin));
    // Find() would return the first one: "{X 1, ..., X 5}" must not silently read as X 1.
    if (out.Find(field.name) != nullptr)
      return ParseError(s, Format(DRILLCAL_TEXT("component %s appears twice"), field.name.c_str()));
    skip_ws();
    const size_t value_end = ScanValue(s, i, stop);
    if (value_end == std::string_view::npos)
      return ParseError(s, DRILLCAL_TEXT("unbalanced braces or quotes"));
    field.text = std::string(Trimmed(s.substr(i, value_end - i)));
    if (field.text.empty())
      return ParseError(s, Format(DRILLCAL_TEXT("component %s has no value"), field.name.c_str()));
    out.fields.push_back(std::move(field));
    i = value_end;
    skip_ws();
    if (i < stop) {
      if (s[i] != ',')
        return ParseError(s, Format(DRILLCAL_TEXT("expected ',' at position %zu"), i));
      ++i;
      skip_ws();
      if (i >= stop) return ParseError(s, DRILLCAL_TEXT("a ',' is followed by no component"));
    }
  }
  return out;
}

std::string FormatKrlStruct(const KrlStruct& s) {
  std::string out = "{";
  if (!s.type.empty()) out += s.type + ": ";
  for (size_t k = 0; k < s.fields.size(); ++k) {
    if (k > 0) out += ", ";
    out += s.fields[k].name + " " + s.fields[k].text;
  }
  return out + "}";
}

Result<double> ParseKrlReal(std::string_view text) {
  std::string_view s = Trimmed(text);
  if (s.empty()) return ParseError(text, DRILLCAL_TEXT("it is empty"));
  if (s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return ParseError(text, DRILLCAL_TEXT("it is not a number"));
  double value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range)
    return ParseError(text, DRILLCAL_TEXT("the number is out of range"));
  if (ec != std::errc() || ptr != s.data() + s.size())
    return ParseError(text, DRILLCAL_TEXT("it is not a number"));
  if (!std::isfinite(value)) return ParseError(text, DRILLCAL_TEXT("it is not a finite number"));
  return value;
}

std::string FormatKrlReal(double value) {
  DRILLCAL_CHECK(std::isfinite(value) && std::abs(value) <= FLT_MAX);
  float f = static_cast<float>(value);
  if (f == 0.0f) f = 0.0f;  // no "-0.0"
  char buf[64];
  const float mag = std::abs(f);
  const bool fixed = f == 0.0f || (mag >= 1e-4f && mag < 1e9f);
  const auto res = std::to_chars(buf, buf + sizeof(buf), f,
                                 fixed ? std::chars_format::fixed : std::chars_format::scientific);
  DRILLCAL_CHECK(res.ec == std::errc());
  std::string s(buf, res.ptr);
  std::string mantissa = s, exponent;
  const size_t e = s.find('e');
  if (e != std::string::npos) {
    mantissa = s.substr(0, e);
    exponent = s.substr(e + 1);
    std::string sign;
    if (!exponent.empty() && (exponent.front() == '+' || exponent.front() == '-')) {
      if (exponent.front() == '-') sign = "-";
      exponent.erase(0, 1);
    }
    while (exponent.size() > 1 && exponent.front() == '0') exponent.erase(0, 1);
    exponent = sign + exponent;
  }
  if (mantissa.find('.') == std::string::npos) mantissa += ".0";
  return exponent.empty() ? mantissa : mantissa + "E" + exponent;
}

Result<XyzAbc> ParseKrlFrame(std::string_view text) {
  auto s = ParseKrlStruct(text);
  if (!s.ok()) return s.error();
  const std::string& t = s->type;
  if (!t.empty() && t != "FRAME" && t != "POS" && t != "E6POS") {
    return MakeError(ErrorCode::kParse,
                     Format(DRILLCAL_TEXT("expected a FRAME, POS or E6POS value but the controller "
                                          "sent a %s value; check the variable name"),
                            t.c_str()));
  }
  std::array<double, 6> v{};
  const char* names[] = {"X", "Y", "Z", "A", "B", "C"};
  for (int k = 0; k < 6; ++k) {
    auto n = s->Number(names[k]);
    if (!n.ok()) return n.error();
    v[k] = *n;
  }
  return XyzAbc::FromArray(v);
}

std::string FormatKrlFrame(const XyzAbc& frame, std::string_view type) {
  const auto v = frame.ToArray();
  const char* names[] = {"X", "Y", "Z", "A", "B", "C"};
  std::string out = "{";
  if (!type.empty()) out += std::string(type) + ": ";
  for (int k = 0; k < 6; ++k) {
    if (k > 0) out += type.empty() ? "," : ", ";
    out += std::string(names[k]) + " " + FormatKrlReal(v[k]);
  }
  return out + "}";
}

Status ValidateFrame(const XyzAbc& frame, const std::string& what) {
  const auto v = frame.ToArray();
  const char* names[] = {"X", "Y", "Z", "A", "B", "C"};
  for (int k = 0; k < 6; ++k) {
    if (!std::isfinite(v[k])) {
      return MakeError(
          ErrorCode::kInvalidArgument,
          what + Format(DRILLCAL_TEXT(": component %s is not a finite number"), names[k]));
    }
    if (std::abs(v[k]) > 1e7) {
      return MakeError(ErrorCode::kInvalidArgument,
                       what + Format(DRILLCAL_TEXT(": component %s = %f is outside any robot's "
                                                   "range"),
                                     names[k], v[k]));
    }
  }
  return Ok{};
}

Result<std::array<double, 6>> ParseKrlAxis(std::string_view text) {
  auto s = ParseKrlStruct(text);
  if (!s.ok()) return s.error();
  if (!s->type.empty() && s->type != "AXIS" && s->type != "E6AXIS") {
    return MakeError(
        ErrorCode::kParse,
        Format(DRILLCAL_TEXT("expected an AXIS or E6AXIS value but the controller sent a %s value"),
               s->type.c_str()));
  }
  std::array<double, 6> out{};
  for (int k = 0; k < 6; ++k) {
    auto n = s->Number("A" + std::to_string(k + 1));
    if (!n.ok()) return n.error();
    out[k] = *n;
  }
  return out;
}

bool SameKrlReal(double a, double b, bool angle_deg) {
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  double d = a - b;
  if (angle_deg) d = std::remainder(d, 360.0);
  const double scale = std::max({1.0, std::abs(a), std::abs(b)});
  return std::abs(d) <= 2.0 * FLT_EPSILON * scale;
}

namespace {

Status CompareField(const std::string& where, std::string_view w, std::string_view r, bool angle) {
  auto mismatch = [&] {
    const std::string wrote(w), holds(r);
    return MakeError(
        ErrorCode::kDevice,
        where.empty()
            ? Format(DRILLCAL_TEXT("the value read back differs from the value written: wrote %s, "
                                   "the controller holds %s"),
                     wrote.c_str(), holds.c_str())
            : Format(DRILLCAL_TEXT("the value read back differs from the value written in "
                                   "component %s: wrote %s, the controller holds %s"),
                     where.c_str(), wrote.c_str(), holds.c_str()));
  };
  w = Trimmed(w);
  r = Trimmed(r);
  if (!w.empty() && w.front() == '{') {
    auto ws = ParseKrlStruct(w);
    auto rs = ParseKrlStruct(r);
    if (!ws.ok()) return MakeError(ErrorCode::kInvalidArgument, ws.error().message);
    if (!rs.ok()) return mismatch();
    for (const auto& f : ws->fields) {
      const KrlField* g = rs->Find(f.name);
      const std::string sub = where.empty() ? f.name : where + "." + f.name;
      if (g == nullptr) {
        return MakeError(
            ErrorCode::kDevice,
            Format(DRILLCAL_TEXT("the value read back has no component %s although it was written"),
                   sub.c_str()));
      }
      Status st = CompareField(sub, f.text, g->text, IsAngleField(f.name));
      if (!st.ok()) return st;
    }
    return Ok{};
  }
  auto wn = ParseKrlReal(w);
  if (wn.ok()) {
    auto rn = ParseKrlReal(r);
    if (!rn.ok() || !SameKrlReal(*wn, *rn, angle)) return mismatch();
    return Ok{};
  }
  if (!w.empty() && w.front() == '"') {
    if (w != r) return mismatch();
    return Ok{};
  }
  if (!EqualNoCase(w, r)) return mismatch();
  return Ok{};
}

}  // namespace

Status CompareWrittenValue(std::string_view written, std::string_view read_back) {
  if (Trimmed(read_back).empty()) {
    return MakeError(
        ErrorCode::kNotFound,
        DRILLCAL_TEXT("the controller returned an empty value when the variable was read back "
                      "(it does not exist or is not declared GLOBAL)"));
  }
  return CompareField("", written, read_back, false);
}

bool IsValidKrlVariableName(std::string_view name) {
  if (name.empty() || name.size() > 200) return false;
  const char first = name.front();
  if (!(std::isalpha(static_cast<unsigned char>(first)) || first == '$' || first == '_'))
    return false;
  int depth = 0;
  for (char c : name) {
    if (c == '[') {
      ++depth;
    } else if (c == ']') {
      if (--depth < 0) return false;
    } else if (c == ' ' || c == ',') {
      if (depth == 0) return false;
    } else if (!(IsIdentChar(c) || c == '.' || c == '-')) {
      return false;
    }
  }
  return depth == 0;
}

}  // namespace drillcal::devices
