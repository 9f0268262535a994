#include "devices/laser/keyence_codec.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "devices/common/device_error.h"
#include "devices/common/line_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace drillcal::devices {
namespace {

// Lines longer than this without a line end are garbage (the longest real reply, M0 with ten
// amplifiers, is about 120 characters).
constexpr size_t kMaxLine = 4096;

Error Garbage(std::string_view line, std::string_view command) {
  return MakeError(ErrorCode::kParse,
                   Format(DRILLCAL_TEXT("the reply to %s is not a Keyence reply ('%s')"),
                          std::string(command).c_str(), PrintableBytes(std::string(line)).c_str()));
}

template <typename T>
Decoded<T> Convert(Decoded<std::vector<std::string>>&& d) {
  if (!d.complete()) return Decoded<T>::More();
  return Decoded<T>::Fail(d.result->error(), d.consumed);
}

bool ParseInt(std::string_view s, int& out) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

const char* KeyenceValueKindName(KeyenceValueKind kind) {
  switch (kind) {
    case KeyenceValueKind::kValue:
      return "value";
    case KeyenceValueKind::kOverRange:
      return "over range";
    case KeyenceValueKind::kUnderRange:
      return "under range";
    case KeyenceValueKind::kError:
      return "sensor error";
    case KeyenceValueKind::kInvalid:
      return "invalid value";
  }
  return "unknown";
}

std::string EncodeKeyenceCommand(std::string_view command) { return std::string(command) + "\r\n"; }

std::string EncodeKeyenceReadSetting(int sensor_id, int data_number) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "SR,%02d,%03d\r\n", sensor_id, data_number);
  return buf;
}

std::string KeyenceSpecialValueMessage(KeyenceValueKind kind, std::string_view field) {
  const std::string f = PrintableBytes(std::string(field));
  switch (kind) {
    case KeyenceValueKind::kValue:
      return Format(DRILLCAL_TEXT("a measured value (%s)"), f.c_str());
    case KeyenceValueKind::kError:
      return Format(
          DRILLCAL_TEXT("sensor error / alarm (%s): the amplifier reports an error instead of a "
                        "distance; check the sensor head, its cable and connector on the "
                        "amplifier, and the amplifier's display for an alarm or error code (head "
                        "disconnected or faulty, laser emission stopped)"),
          f.c_str());
    case KeyenceValueKind::kOverRange:
      return Format(
          DRILLCAL_TEXT("over range (%s): the surface is too far from the sensor head, beyond its "
                        "measuring range; move the sensor closer to the surface and check that "
                        "the laser spot falls on the part"),
          f.c_str());
    case KeyenceValueKind::kUnderRange:
      return Format(
          DRILLCAL_TEXT("under range (%s): the surface is too close to the sensor head, below its "
                        "measuring range; move the sensor away from the surface"),
          f.c_str());
    case KeyenceValueKind::kInvalid:
      return Format(
          DRILLCAL_TEXT("invalid value, not measured yet (%s): the amplifier has no valid "
                        "measurement: it is still warming up after power-on, no light returns "
                        "from the surface (nothing in front of the head, or a dark, transparent, "
                        "steep or mirror-like surface) or the laser is stopped; wait a few "
                        "seconds after power-on, check that the laser spot falls on the part, "
                        "that the sensor head is connected and that the amplifier is measuring"),
          f.c_str());
  }
  return Format(DRILLCAL_TEXT("unknown value kind (%s)"), f.c_str());
}

Result<KeyenceValue> ParseEn1Value(std::string_view field, const En1Format& format) {
  const std::string text(field);
  // `why`: a template taking the received text.
  auto bad = [&](const char* why) {
    return MakeError(ErrorCode::kParse, Format(why, PrintableBytes(text).c_str()));
  };
  const char* kNotEn1 = DRILLCAL_TEXT("'%s' is not a DL-EN1 value (sign and 9 digits)");
  if (field.empty() || (field[0] != '+' && field[0] != '-')) return bad(kNotEn1);
  long long digits = 0;
  for (size_t i = 1; i < field.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(field[i]))) return bad(kNotEn1);
    if (i <= 10) digits = digits * 10 + (field[i] - '0');
  }
  if (field.size() != 10) {
    return MakeError(ErrorCode::kParse,
                     Format(DRILLCAL_TEXT("'%s' is not a DL-EN1 value (sign and 9 digits; it has "
                                          "%zu: a truncated or corrupted reply, never read as a "
                                          "distance)"),
                            PrintableBytes(text).c_str(), field.size() - 1));
  }
  if (format.decimal_places < 0 || format.decimal_places > 8) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "internal: " + std::to_string(format.decimal_places) +
                         " decimal places do not fit a DL-EN1 value of 9 digits");
  }
  const long long raw = field[0] == '-' ? -digits : digits;
  KeyenceValue v;
  v.text = text;
  v.kind = KeyenceValueKind::kValue;
  if (raw == 100000000 || (format.short_special_set && raw == 100000))
    v.kind = KeyenceValueKind::kError;
  if (raw == 99999999 || (format.short_special_set && raw == 99999))
    v.kind = KeyenceValueKind::kOverRange;
  if (raw == -99999999 || (format.short_special_set && raw == -99999))
    v.kind = KeyenceValueKind::kUnderRange;
  if (raw == -99999998 || (format.short_special_set && raw == -99998))
    v.kind = KeyenceValueKind::kInvalid;
  if (v.kind == KeyenceValueKind::kValue) {
    // Beyond the over/under-range codes no reading exists ("+100020000" is not 1000.02 mm).
    if (raw >= 99999999 || raw <= -99999999)
      return bad(DRILLCAL_TEXT(
          "'%s' is not a DL-EN1 value (sign and 9 digits; beyond the range codes no reading "
          "exists)"));
    v.value_mm = static_cast<double>(raw) / std::pow(10.0, format.decimal_places);
  }
  return v;
}

std::string FormatEn1Value(double value_mm, const En1Format& format) {
  if (!std::isfinite(value_mm)) return En1SpecialField(KeyenceValueKind::kError);
  const double scaled = std::round(value_mm * std::pow(10.0, format.decimal_places));
  if (scaled >= 99999999) return En1SpecialField(KeyenceValueKind::kOverRange);
  if (scaled <= -99999999) return En1SpecialField(KeyenceValueKind::kUnderRange);
  const long long raw = static_cast<long long>(scaled);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%c%09lld", raw < 0 ? '-' : '+', raw < 0 ? -raw : raw);
  return buf;
}

std::string En1SpecialField(KeyenceValueKind kind) {
  switch (kind) {
    case KeyenceValueKind::kOverRange:
      return "+099999999";
    case KeyenceValueKind::kUnderRange:
      return "-099999999";
    case KeyenceValueKind::kInvalid:
      return "-099999998";
    default:
      return "+100000000";
  }
}

Result<KeyenceValue> ParseRs1aValue(std::string_view field) {
  const std::string text(field);
  auto bad = [&] {
    return MakeError(ErrorCode::kParse,
                     Format(DRILLCAL_TEXT("'%s' is not a DL-RS1A value (e.g. +123.45)"),
                            PrintableBytes(text).c_str()));
  };
  if (field.size() < 2 || field.size() > 16 || (field[0] != '+' && field[0] != '-')) return bad();
  const std::string_view body = field.substr(1);
  const size_t dot = body.find('.');
  if (dot == std::string_view::npos || body.find('.', dot + 1) != std::string_view::npos)
    return bad();
  KeyenceValue v;
  v.text = text;
  bool all_digits = true, all_nines = true, all_e = true, all_f = true;
  int n = 0;
  for (char c : body) {
    if (c == '.') continue;
    ++n;
    all_digits &= std::isdigit(static_cast<unsigned char>(c)) != 0;
    all_nines &= c == '9';
    all_e &= c == 'E';
    all_f &= c == 'F' || c == '-';
  }
  if (n == 0) return bad();
  if (all_e) {
    v.kind = KeyenceValueKind::kError;
  } else if (all_f) {
    v.kind = KeyenceValueKind::kInvalid;  // unconfirmed code, see DEVICES.md
  } else if (!all_digits) {
    return bad();
  } else if (all_nines) {
    v.kind = field[0] == '+' ? KeyenceValueKind::kOverRange : KeyenceValueKind::kUnderRange;
  } else {
    v.kind = KeyenceValueKind::kValue;
    double d = 0;
    const auto [p, ec] = std::from_chars(body.data(), body.data() + body.size(), d);
    if (ec != std::errc() || p != body.data() + body.size()) return bad();
    v.value_mm = field[0] == '-' ? -d : d;
  }
  return v;
}

std::string FormatRs1aValue(double value_mm, int int_digits, int decimals) {
  const double limit = std::pow(10.0, int_digits) - std::pow(10.0, -decimals);
  if (!std::isfinite(value_mm))
    return Rs1aSpecialField(KeyenceValueKind::kError, int_digits, decimals);
  const double rounded = std::round(value_mm * std::pow(10.0, decimals)) / std::pow(10.0, decimals);
  if (rounded >= limit) return Rs1aSpecialField(KeyenceValueKind::kOverRange, int_digits, decimals);
  if (rounded <= -limit)
    return Rs1aSpecialField(KeyenceValueKind::kUnderRange, int_digits, decimals);
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%c%0*.*f", rounded < 0 ? '-' : '+', int_digits + 1 + decimals,
                decimals, std::abs(rounded));
  return buf;
}

std::string Rs1aSpecialField(KeyenceValueKind kind, int int_digits, int decimals) {
  char sign = '+', digit = 'E';
  if (kind == KeyenceValueKind::kOverRange) digit = '9';
  if (kind == KeyenceValueKind::kUnderRange) sign = '-', digit = '9';
  if (kind == KeyenceValueKind::kInvalid) sign = '-', digit = 'F';
  return std::string(1, sign) + std::string(int_digits, digit) + "." + std::string(decimals, digit);
}

Decoded<std::vector<std::string>> DecodeKeyenceLine(std::string_view bytes,
                                                    std::string_view command) {
  using D = Decoded<std::vector<std::string>>;
  const auto line = NextLine(bytes);
  if (!line) {
    if (bytes.size() > kMaxLine)
      return D::Fail(Garbage(bytes.substr(0, 40), command), bytes.size());
    // Fail early if what has arrived cannot start a reply to this command or an ER line.
    const std::string_view head =
        bytes.substr(0, std::min<size_t>(bytes.size(), command.size() + 1));
    const std::string expect = std::string(command) + ",";
    const bool could_be_reply =
        StartsWithNoCase(expect, head) ||
        StartsWithNoCase(std::string_view("ER,"),
                         bytes.substr(0, std::min<size_t>(bytes.size(), 3)));
    if (!could_be_reply) return D::Fail(Garbage(bytes, command), bytes.size());
    return D::More();
  }
  std::vector<std::string> fields = SplitTrimmedFields(line->text);
  if (!fields.empty() && fields[0] == "ER") {
    int code = -1;
    if (fields.size() != 3 || !ParseInt(fields[2], code) || code < 0) {
      return D::Fail(
          MakeError(ErrorCode::kParse,
                    Format(DRILLCAL_TEXT("the reply to %s is a malformed error reply ('%s', "
                                         "expected ER,<command>,<code>)"),
                           std::string(command).c_str(),
                           PrintableBytes(std::string(line->text)).c_str())),
          line->end);
    }
    std::string message =
        Format(DRILLCAL_TEXT("the unit answered %s: "), std::string(line->text).c_str()) +
        KeyenceErrorMeaning(code);
    if (fields[1] != command)
      message += Format(DRILLCAL_TEXT(" (the error names %s, not %s)"), fields[1].c_str(),
                        std::string(command).c_str());
    return D::Done(MakeError(ErrorCode::kDevice, message), line->end);
  }
  if (fields.empty() || fields[0] != command)
    return D::Fail(Garbage(line->text, command), line->end);
  fields.erase(fields.begin());
  return D::Done(std::move(fields), line->end);
}

Decoded<std::vector<KeyenceValue>> DecodeEn1M0(std::string_view bytes, const En1Format& format) {
  using D = Decoded<std::vector<KeyenceValue>>;
  auto line = DecodeKeyenceLine(bytes, "M0");
  if (!line.complete() || !line.result->ok())
    return Convert<std::vector<KeyenceValue>>(std::move(line));
  std::vector<KeyenceValue> out;
  for (const auto& f : line.result->value()) {
    auto v = ParseEn1Value(f, format);
    if (!v.ok()) return D::Fail(v.error(), line.consumed);
    out.push_back(*v);
  }
  if (out.empty())
    return D::Fail(MakeError(ErrorCode::kParse, DRILLCAL_TEXT("the M0 reply carries no values")),
                   line.consumed);
  return D::Done(std::move(out), line.consumed);
}

Decoded<std::vector<KeyenceOutputValue>> DecodeEn1Ms(std::string_view bytes,
                                                     const En1Format& format) {
  using D = Decoded<std::vector<KeyenceOutputValue>>;
  auto line = DecodeKeyenceLine(bytes, "MS");
  if (!line.complete() || !line.result->ok())
    return Convert<std::vector<KeyenceOutputValue>>(std::move(line));
  const auto& f = line.result->value();
  if (f.empty() || f.size() % 2 != 0) {
    return D::Fail(MakeError(ErrorCode::kParse,
                             DRILLCAL_TEXT("the MS reply does not hold status/value pairs")),
                   line.consumed);
  }
  std::vector<KeyenceOutputValue> out;
  for (size_t i = 0; i < f.size(); i += 2) {
    auto v = ParseEn1Value(f[i + 1], format);
    if (!v.ok()) return D::Fail(v.error(), line.consumed);
    out.push_back(KeyenceOutputValue{f[i], *v});
  }
  return D::Done(std::move(out), line.consumed);
}

Decoded<std::vector<KeyenceValue>> DecodeRs1aM0(std::string_view bytes) {
  using D = Decoded<std::vector<KeyenceValue>>;
  auto line = DecodeKeyenceLine(bytes, "M0");
  if (!line.complete() || !line.result->ok())
    return Convert<std::vector<KeyenceValue>>(std::move(line));
  std::vector<KeyenceValue> out;
  for (const auto& f : line.result->value()) {
    auto v = ParseRs1aValue(f);
    if (!v.ok()) return D::Fail(v.error(), line.consumed);
    out.push_back(*v);
  }
  if (out.empty())
    return D::Fail(MakeError(ErrorCode::kParse, DRILLCAL_TEXT("the M0 reply carries no values")),
                   line.consumed);
  return D::Done(std::move(out), line.consumed);
}

Decoded<std::string> DecodeKeyenceReadSetting(std::string_view bytes, int sensor_id,
                                              int data_number) {
  using D = Decoded<std::string>;
  auto line = DecodeKeyenceLine(bytes, "SR");
  if (!line.complete() || !line.result->ok()) return Convert<std::string>(std::move(line));
  const auto& f = line.result->value();
  int id = -1, no = -1;
  if (f.size() != 3 || !ParseInt(f[0], id) || !ParseInt(f[1], no) || id != sensor_id ||
      no != data_number) {
    return D::Fail(
        MakeError(ErrorCode::kParse,
                  Format(DRILLCAL_TEXT("the SR reply does not echo ID %d and data number %d"),
                         sensor_id, data_number)),
        line.consumed);
  }
  return D::Done(f[2], line.consumed);
}

std::string EncodeKeyenceDecimalQuery(int sensor_id, int data_number) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "FR,%02d,%03d\r\n", sensor_id, data_number);
  return buf;
}

Decoded<int> DecodeKeyenceDecimalPoint(std::string_view bytes, int sensor_id, int data_number) {
  using D = Decoded<int>;
  auto line = DecodeKeyenceLine(bytes, "FR");
  if (!line.complete() || !line.result->ok()) return Convert<int>(std::move(line));
  const auto& f = line.result->value();
  int id = -1, no = -1;
  if (f.size() != 3 || !ParseInt(f[0], id) || !ParseInt(f[1], no) || id != sensor_id ||
      no != data_number) {
    return D::Fail(
        MakeError(ErrorCode::kParse,
                  Format(DRILLCAL_TEXT("the FR reply does not echo ID %d and data number %d "
                                       "followed by the decimal position"),
                         sensor_id, data_number)),
        line.consumed);
  }
  std::string_view places = f[2];
  if (!places.empty() && places[0] == '+') places.remove_prefix(1);
  int n = -1;
  const bool digits_only = !places.empty() && places.size() <= 9 &&
                           std::all_of(places.begin(), places.end(), [](char c) {
                             return std::isdigit(static_cast<unsigned char>(c)) != 0;
                           });
  if (!digits_only || !ParseInt(places, n)) {
    return D::Fail(
        MakeError(ErrorCode::kParse,
                  Format(DRILLCAL_TEXT("the FR reply's decimal position '%s' is not a number"),
                         PrintableBytes(f[2]).c_str())),
        line.consumed);
  }
  if (n > kEn1MaxDecimalPlaces) {
    return D::Fail(MakeError(ErrorCode::kParse,
                             Format(DRILLCAL_TEXT("the FR reply gives %d decimal places for sensor "
                                                  "ID %d; amplifiers have 0 to %d, so no value of "
                                                  "this unit can be trusted"),
                                    n, sensor_id, kEn1MaxDecimalPlaces)),
                   line.consumed);
  }
  return D::Done(n, line.consumed);
}

std::string EncodeKeyenceDecimalReply(int sensor_id, int data_number, int decimal_places) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "FR,%02d,%03d,+%09d\r\n", sensor_id, data_number, decimal_places);
  return buf;
}

std::string EncodeKeyenceError(std::string_view command, int code) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "ER,%.*s,%03d\r\n", static_cast<int>(command.size()),
                command.data(), code);
  return buf;
}

const std::vector<KeyenceErrorInfo>& KeyenceErrorCodes() {
  static const std::vector<KeyenceErrorInfo> codes = {
      {0, DRILLCAL_TEXT("invalid command error"),
       DRILLCAL_TEXT("the unit does not know the command"),
       DRILLCAL_TEXT("check that the address belongs to a DL-EN1 and that its firmware supports "
                     "the command")},
      {20, DRILLCAL_TEXT("data length error"),
       DRILLCAL_TEXT("the command did not arrive with the expected length"),
       DRILLCAL_TEXT(
           "check that nothing else writes to the unit's connection (commands end with CR LF)")},
      {21, DRILLCAL_TEXT("number of parameters error"),
       DRILLCAL_TEXT("the command had the wrong number of parameters"),
       DRILLCAL_TEXT("the command format is wrong; report it with the command shown")},
      {22, DRILLCAL_TEXT("parameter error"),
       DRILLCAL_TEXT(
           "no amplifier with that ID or no such data number (also sent while the amplifiers start "
           "up or are being reset)"),
       DRILLCAL_TEXT("check the IDs on the amplifiers and the sensor ID configured in drillcal; "
                     "after a power-on "
                     "wait until the amplifiers show values and retry")},
      {29, DRILLCAL_TEXT("communication error"),
       DRILLCAL_TEXT("the unit detected a communication error"),
       DRILLCAL_TEXT(
           "check the network cable and that the amplifiers are firmly attached to the unit")},
      {31, DRILLCAL_TEXT("mode error"),
       DRILLCAL_TEXT("the amplifier refuses the command in its current mode"),
       DRILLCAL_TEXT("put it back into measuring mode (leave the setting menu on the amplifier)")},
      {65, DRILLCAL_TEXT("ID number error"),
       DRILLCAL_TEXT("the ID in the command names no connected amplifier"),
       DRILLCAL_TEXT("check the IDs on the amplifiers and the sensor ID configured in drillcal")},
      {66, DRILLCAL_TEXT("expansion line error"),
       DRILLCAL_TEXT("the unit cannot reach the amplifiers over the expansion line"),
       DRILLCAL_TEXT(
           "check that the amplifiers are attached to the unit and are of a series it supports")},
      {67, DRILLCAL_TEXT("write control error"),
       DRILLCAL_TEXT("the unit is not in a writable state"),
       DRILLCAL_TEXT("set the unit's read/write switch to R/W before writing settings")},
      {255, DRILLCAL_TEXT("command format error"),
       DRILLCAL_TEXT("the unit did not accept the command"),
       DRILLCAL_TEXT("check that the address belongs to a DL-EN1 and not to another device")},
  };
  return codes;
}

const KeyenceErrorInfo* FindKeyenceError(int code) {
  for (const auto& e : KeyenceErrorCodes())
    if (e.code == code) return &e;
  return nullptr;
}

std::string KeyenceErrorName(int code) {
  const KeyenceErrorInfo* e = FindKeyenceError(code);
  return e != nullptr ? e->name : "unknown error";
}

std::string KeyenceErrorMeaning(int code) {
  char number[16];
  std::snprintf(number, sizeof(number), "%03d", code);
  const KeyenceErrorInfo* e = FindKeyenceError(code);
  if (e == nullptr) {
    return Format(DRILLCAL_TEXT("error code %s (not in drillcal's list of DL-EN1 codes; look it up "
                                "in the unit's manual)"),
                  number);
  }
  return std::string(e->name) + " (" + number + "): " + e->cause + "; " + e->check;
}

}  // namespace drillcal::devices
