#include "devices/laser/keyence_codec.h"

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
  return MakeError(ErrorCode::kParse, "the reply to " + std::string(command) +
                                          " is not a Keyence reply ('" +
                                          PrintableBytes(std::string(line)) + "')");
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
  const std::string f = " (" + PrintableBytes(std::string(field)) + ")";
  switch (kind) {
    case KeyenceValueKind::kValue:
      return "a measured value" + f;
    case KeyenceValueKind::kError:
      return "sensor error / alarm" + f +
             ": the amplifier reports an error instead of a distance; check the sensor head, its "
             "cable and connector on the amplifier, and the amplifier's display for an alarm or "
             "error code (head disconnected or faulty, laser emission stopped)";
    case KeyenceValueKind::kOverRange:
      return "over range" + f +
             ": the surface is too far from the sensor head, beyond its measuring range; move the "
             "sensor closer to the surface and check that the laser spot falls on the part";
    case KeyenceValueKind::kUnderRange:
      return "under range" + f +
             ": the surface is too close to the sensor head, below its measuring range; move the "
             "sensor away from the surface";
    case KeyenceValueKind::kInvalid:
      return "invalid value, not measured yet" + f +
             ": the amplifier has no valid measurement: it is still warming up after power-on, no "
             "light returns from the surface (nothing in front of the head, or a dark, "
             "transparent, steep or mirror-like surface) or the laser is stopped; wait a few "
             "seconds after power-on, check that the laser spot falls on the part, that the sensor "
             "head is connected and that the amplifier is measuring";
  }
  return "unknown value kind" + f;
}

Result<KeyenceValue> ParseEn1Value(std::string_view field, const En1Format& format) {
  const std::string text(field);
  auto bad = [&](const std::string& why) {
    return MakeError(
        ErrorCode::kParse,
        "'" + PrintableBytes(text) + "' is not a DL-EN1 value (sign and 9 digits" + why + ")");
  };
  if (field.empty() || (field[0] != '+' && field[0] != '-')) return bad("");
  long long digits = 0;
  for (size_t i = 1; i < field.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(field[i]))) return bad("");
    if (i <= 10) digits = digits * 10 + (field[i] - '0');
  }
  if (field.size() != 10) {
    return bad("; it has " + std::to_string(field.size() - 1) +
               ": a truncated or corrupted reply, never read as a distance");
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
      return bad("; beyond the range codes no reading exists");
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
                     "'" + PrintableBytes(text) + "' is not a DL-RS1A value (e.g. +123.45)");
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
      return D::Fail(MakeError(ErrorCode::kParse, "the reply to " + std::string(command) +
                                                      " is a malformed error reply ('" +
                                                      PrintableBytes(std::string(line->text)) +
                                                      "', expected ER,<command>,<code>)"),
                     line->end);
    }
    std::string message =
        "the unit answered " + std::string(line->text) + ": " + KeyenceErrorMeaning(code);
    if (fields[1] != command)
      message += " (the error names " + fields[1] + ", not " + std::string(command) + ")";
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
    return D::Fail(MakeError(ErrorCode::kParse, "the M0 reply carries no values"), line.consumed);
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
    return D::Fail(MakeError(ErrorCode::kParse, "the MS reply does not hold status/value pairs"),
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
    return D::Fail(MakeError(ErrorCode::kParse, "the M0 reply carries no values"), line.consumed);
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
        MakeError(ErrorCode::kParse, "the SR reply does not echo ID " + std::to_string(sensor_id) +
                                         " and data number " + std::to_string(data_number)),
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
        MakeError(ErrorCode::kParse, "the FR reply does not echo ID " + std::to_string(sensor_id) +
                                         " and data number " + std::to_string(data_number) +
                                         " followed by the decimal position"),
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
    return D::Fail(MakeError(ErrorCode::kParse, "the FR reply's decimal position '" +
                                                    PrintableBytes(f[2]) + "' is not a number"),
                   line.consumed);
  }
  if (n > kEn1MaxDecimalPlaces) {
    return D::Fail(MakeError(ErrorCode::kParse,
                             "the FR reply gives " + std::to_string(n) +
                                 " decimal places for sensor ID " + std::to_string(sensor_id) +
                                 "; amplifiers have 0 to " + std::to_string(kEn1MaxDecimalPlaces) +
                                 ", so no value of this unit can be trusted"),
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
      {0, "invalid command error", "the unit does not know the command",
       "check that the address belongs to a DL-EN1 and that its firmware supports the command"},
      {20, "data length error", "the command did not arrive with the expected length",
       "check that nothing else writes to the unit's connection (commands end with CR LF)"},
      {21, "number of parameters error", "the command had the wrong number of parameters",
       "the command format is wrong; report it with the command shown"},
      {22, "parameter error",
       "no amplifier with that ID or no such data number (also sent while the amplifiers start "
       "up or are being reset)",
       "check the IDs on the amplifiers and the sensor ID configured in drillcal; after a power-on "
       "wait until the amplifiers show values and retry"},
      {29, "communication error", "the unit detected a communication error",
       "check the network cable and that the amplifiers are firmly attached to the unit"},
      {31, "mode error", "the amplifier refuses the command in its current mode",
       "put it back into measuring mode (leave the setting menu on the amplifier)"},
      {65, "ID number error", "the ID in the command names no connected amplifier",
       "check the IDs on the amplifiers and the sensor ID configured in drillcal"},
      {66, "expansion line error", "the unit cannot reach the amplifiers over the expansion line",
       "check that the amplifiers are attached to the unit and are of a series it supports"},
      {67, "write control error", "the unit is not in a writable state",
       "set the unit's read/write switch to R/W before writing settings"},
      {255, "command format error", "the unit did not accept the command",
       "check that the address belongs to a DL-EN1 and not to another device"},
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
    return "error code " + std::string(number) +
           " (not in drillcal's list of DL-EN1 codes; look it up in the unit's manual)";
  }
  return std::string(e->name) + " (" + number + "): " + e->cause + "; " + e->check;
}

}  // namespace drillcal::devices
