#include "devices/laser/keyence_laser.h"

#include "core/common/text.h"

#include <cmath>
#include <cstdio>

namespace drillcal::devices {
namespace {

ChannelOptions KeyenceChannelOptions(const std::string& unit, int timeout_ms, bool serial) {
  ChannelOptions c;
  c.device = "Keyence " + unit;
  c.source = ErrorSource::kLaser;
  c.check_connection = serial
                           ? DRILLCAL_TEXT(
                                 "check the RS-232C cable, the port name, that your user may open "
                                 "it (group dialout) and the "
                                 "baud rate set on the DL-RS1A")
                           : DRILLCAL_TEXT(
                                 "check the network cable, the DL-EN1's IP address and port (64000 "
                                 "by default) and that no "
                                 "other program holds its only connection");
  c.check_timeout =
      serial ? DRILLCAL_TEXT(
                   "check the cable, the baud rate (9600 8N1 by default) and that the DL-RS1A is "
                   "powered")
             : DRILLCAL_TEXT("check that the DL-EN1 is powered and its amplifiers are connected");
  c.check_garbage =
      serial ? DRILLCAL_TEXT("check the baud rate and that the port belongs to the DL-RS1A")
             : DRILLCAL_TEXT("check that the address belongs to a DL-EN1");
  c.default_timeout_ms = timeout_ms;
  return c;
}

}  // namespace

Result<LaserReading> PickKeyenceReading(const std::vector<KeyenceValue>& values, int sensor_id) {
  if (sensor_id < 1 || sensor_id > static_cast<int>(values.size())) {
    return MakeError(ErrorCode::kNotFound, "the unit reports " + std::to_string(values.size()) +
                                               " amplifier value(s) but sensor ID " +
                                               std::to_string(sensor_id) +
                                               " was configured; check the amplifier IDs");
  }
  const KeyenceValue& v = values[sensor_id - 1];
  LaserReading r;
  switch (v.kind) {
    case KeyenceValueKind::kValue:
      if (!std::isfinite(v.value_mm)) break;
      return LaserReading::Ok(v.value_mm, sensor_id);
    case KeyenceValueKind::kOverRange:
    case KeyenceValueKind::kUnderRange:
      r = LaserReading::OutOfRange(v.kind == KeyenceValueKind::kOverRange, sensor_id);
      r.detail = KeyenceSpecialValueMessage(v.kind, v.text);
      return r;
    case KeyenceValueKind::kInvalid:
    case KeyenceValueKind::kError:
      return LaserReading::Failure(KeyenceSpecialValueMessage(v.kind, v.text), sensor_id);
  }
  return LaserReading::Failure(KeyenceSpecialValueMessage(KeyenceValueKind::kError, v.text),
                               sensor_id);
}

namespace {
// The reading of sensor `id` in a decoded M0 reply (DL-EN1 or DL-RS1A): more bytes needed, the
// reply's own error, the amplifier's status for that sensor, or its distance.
template <typename DecodedValues>
Decoded<LaserReading> ReadingOf(const DecodedValues& d, int id) {
  if (!d.complete()) return Decoded<LaserReading>::More();
  if (!d.result->ok()) return Decoded<LaserReading>::Fail(d.result->error(), d.consumed);
  auto r = PickKeyenceReading(d.result->value(), id);
  if (!r.ok())
    return Decoded<LaserReading>::Done(MakeError(ErrorCode::kDevice, r.error().message),
                                       d.consumed);
  return Decoded<LaserReading>::Done(*r, d.consumed);
}
}  // namespace

KeyenceDlEn1Laser::KeyenceDlEn1Laser(HostPort endpoint, KeyenceLaserOptions options,
                                     QObject* parent)
    : LaserSensor(parent),
      options_(options),
      channel_(std::move(endpoint), KeyenceChannelOptions("DL-EN1", options.timeout_ms, false),
               this) {}

Pending<LaserReading> KeyenceDlEn1Laser::Read(int timeout_ms) {
  const int id = options_.sensor_id;
  const QDeadlineTimer deadline = channel_.Deadline(timeout_ms);
  std::function<Decoded<int>(std::string_view)> decode_places = [id](std::string_view bytes) {
    return DecodeKeyenceDecimalPoint(bytes, id);
  };
  char what[64];
  std::snprintf(what, sizeof(what), "reading the decimal position of sensor ID %d (FR)", id);
  Pending<int> places = channel_.Exchange<int>(EncodeKeyenceDecimalQuery(id),
                                               std::move(decode_places), what, deadline);
  const En1Format base = options_.format;
  return places.AndThen(this, [this, id, base, deadline](const int& decimal_places) {
    En1Format format = base;
    format.decimal_places = decimal_places;
    std::function<Decoded<LaserReading>(std::string_view)> decode =
        [format, id](std::string_view bytes) { return ReadingOf(DecodeEn1M0(bytes, format), id); };
    return channel_.Exchange<LaserReading>(EncodeKeyenceCommand("M0"), std::move(decode),
                                           "reading the distance (M0)", deadline);
  });
}

KeyenceDlRs1aLaser::KeyenceDlRs1aLaser(SerialPortSettings port, KeyenceLaserOptions options,
                                       QObject* parent)
    : LaserSensor(parent),
      options_(options),
      channel_(std::move(port), KeyenceChannelOptions("DL-RS1A", options.timeout_ms, true), this) {}

Pending<LaserReading> KeyenceDlRs1aLaser::Read(int timeout_ms) {
  const int id = options_.sensor_id;
  std::function<Decoded<LaserReading>(std::string_view)> decode = [id](std::string_view bytes) {
    return ReadingOf(DecodeRs1aM0(bytes), id);
  };
  return channel_.Exchange<LaserReading>(EncodeKeyenceCommand("M0"), std::move(decode),
                                         "reading the distance (M0)",
                                         channel_.Deadline(timeout_ms));
}

}  // namespace drillcal::devices
