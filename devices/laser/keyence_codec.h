#pragma once
// Keyence IL series through a DL-EN1 (TCP) or DL-RS1A (RS-232C) unit (pure, no Qt).
// Commands are ASCII ending CR LF; replies echo the command ("M0,...") or are "ER,<cmd>,<code>".
// DL-EN1 values: sign + 9 digits, no decimal point (12.345 with 3 decimals -> "+000012345"); the
// decimal position of a value is read from the unit with "FR,<id>,<data no.>".
// DL-RS1A values keep the decimal point ("+123.45"); "+EEE.EE" is an error, all nines over range.

#include "core/common/result.h"
#include "devices/common/decoded.h"

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace drillcal::devices {

// What one measured value field means.
enum class KeyenceValueKind { kValue, kOverRange, kUnderRange, kError, kInvalid };

// Human word for a value kind ("over range").
const char* KeyenceValueKindName(KeyenceValueKind kind);

// One measured value of one sensor amplifier.
struct KeyenceValue {
  KeyenceValueKind kind = KeyenceValueKind::kError;
  double value_mm = std::nan("");  // only for kValue (NaN otherwise: a code is never a distance)
  std::string text;                // the field as received
};

// What a special value means for the technician and what to check, with the field as received:
// "over range (+099999999): the surface is too far from the sensor head ...; move ...".
std::string KeyenceSpecialValueMessage(KeyenceValueKind kind, std::string_view field);

// One value of an MS reply: the amplifier's output (judgement) status field and its value.
struct KeyenceOutputValue {
  std::string output_status;  // as received (bit field of the outputs; format unconfirmed)
  KeyenceValue value;
};

// Options of the DL-EN1 value format.
struct En1Format {
  int decimal_places = 3;  // digits after the (implicit) decimal point, as read with FR
  // The manual lists a second, short set of special values (+000100000, +000099999, -000099999,
  // -000099998); with this flag they are special too (a real reading of exactly that value is then
  // reported as error / out of range rather than risk a wrong value).
  bool short_special_set = true;
};

// Builds a command line: "M0" -> "M0\r\n".
std::string EncodeKeyenceCommand(std::string_view command);

// Builds "SR,<id>,<data_no>\r\n" (read a setting of amplifier `sensor_id`, 0 = the unit itself).
std::string EncodeKeyenceReadSetting(int sensor_id, int data_number);

// The data number of the value M0 reports (judgement value, P.V.), whose decimal position FR reads.
constexpr int kKeyenceMeasuredValueDataNumber = 37;
// Largest decimal position accepted from FR (the IL series uses 1..3; other amplifiers up to 4).
constexpr int kEn1MaxDecimalPlaces = 5;

// Parses one DL-EN1 value field: exactly a sign and 9 digits ("+000012345"), special values
// included; anything else (a truncated field, a decimal point, letters) is a parse error.
Result<KeyenceValue> ParseEn1Value(std::string_view field, const En1Format& format);

// Formats a reading as a DL-EN1 field; values that do not fit are sent as the over-range code.
std::string FormatEn1Value(double value_mm, const En1Format& format);

// The DL-EN1 field for a special kind (first set of the manual).
std::string En1SpecialField(KeyenceValueKind kind);

// Parses one DL-RS1A value field ("+123.45", "-001.50", "+EEE.EE", "+999.99").
Result<KeyenceValue> ParseRs1aValue(std::string_view field);

// Formats a reading as a DL-RS1A field with `int_digits` and `decimals` ("+123.45" for 3/2).
std::string FormatRs1aValue(double value_mm, int int_digits, int decimals);

// The DL-RS1A field for a special kind ("+EEE.EE", "+999.99", "-999.99", "-FFF.FF").
std::string Rs1aSpecialField(KeyenceValueKind kind, int int_digits, int decimals);

// Decodes one reply line to `command` (e.g. "M0"): the comma-separated fields after the echoed
// command. "ER,<cmd>,<code>" becomes a device error naming the code; anything else is garbage.
Decoded<std::vector<std::string>> DecodeKeyenceLine(std::string_view bytes,
                                                    std::string_view command);

// Decodes a DL-EN1 M0 reply into the values of all amplifiers.
Decoded<std::vector<KeyenceValue>> DecodeEn1M0(std::string_view bytes, const En1Format& format);

// Decodes a DL-EN1 MS reply (pairs of output status and value).
Decoded<std::vector<KeyenceOutputValue>> DecodeEn1Ms(std::string_view bytes,
                                                     const En1Format& format);

// Decodes a DL-RS1A M0 reply into the values of all amplifiers.
Decoded<std::vector<KeyenceValue>> DecodeRs1aM0(std::string_view bytes);

// Builds "FR,<id>,<data_no>\r\n": the decimal position of data `data_number` of amplifier
// `sensor_id` (the measured value by default).
std::string EncodeKeyenceDecimalQuery(int sensor_id,
                                      int data_number = kKeyenceMeasuredValueDataNumber);

// Decodes an FR reply "FR,<id>,<no>,<places>" (places as "3", "03" or "+000000003") into the
// number of decimal places, 0..kEn1MaxDecimalPlaces; an ER reply is a device error naming the code.
Decoded<int> DecodeKeyenceDecimalPoint(std::string_view bytes, int sensor_id,
                                       int data_number = kKeyenceMeasuredValueDataNumber);

// The FR reply line the unit sends ("FR,01,037,+000000003\r\n"; used by the simulator).
std::string EncodeKeyenceDecimalReply(int sensor_id, int data_number, int decimal_places);

// Decodes an SR reply "SR,<id>,<no>,<value>" into the value field.
Decoded<std::string> DecodeKeyenceReadSetting(std::string_view bytes, int sensor_id,
                                              int data_number);

// "ER,<cmd>,<code>\r\n" (used by the simulator).
std::string EncodeKeyenceError(std::string_view command, int code);

// One ER code of the DL-EN1 / DL-RS1A units.
struct KeyenceErrorInfo {
  int code;
  const char* name;   // "mode error"
  const char* cause;  // what the unit objected to
  const char* check;  // what the technician should check or do
};

// The known ER codes (000 command, 020 length, 021 parameter count, 022 parameter, 029
// communication, 031 mode, 065 ID, 066 expansion line, 067 write control, 255 format).
const std::vector<KeyenceErrorInfo>& KeyenceErrorCodes();

// The entry of `code`, or nullptr for a code drillcal does not know.
const KeyenceErrorInfo* FindKeyenceError(int code);

// Name of an ER code ("mode error"; "unknown error" for others).
std::string KeyenceErrorName(int code);

// Sentence for an ER code: "mode error (031): <cause>; <check>"; an unknown code is still named by
// its number ("error code 099 (not in drillcal's list; look it up in the DL-EN1 manual)").
std::string KeyenceErrorMeaning(int code);

}  // namespace drillcal::devices
