#pragma once
// Keyence IL laser sensors through a DL-EN1 (TCP, default port 64000) or a DL-RS1A (RS-232C,
// 9600 8N1 by default) unit; each Read sends M0 and picks the configured amplifier's value. The
// DL-EN1 values carry no decimal point: before every M0 the DL-EN1 client asks the unit for the
// decimal position of the amplifier's value ("FR,<id>,037"), so a changed display resolution on the
// amplifier can never scale a reading silently.

#include "devices/common/endpoint.h"
#include "devices/laser/keyence_codec.h"
#include "devices/laser/laser_sensor.h"
#include "devices/net/stream_channel.h"

#include <string>

namespace drillcal::devices {

// Options of a Keyence IL sensor.
struct KeyenceLaserOptions {
  int sensor_id = 1;      // amplifier ID 01.. (position of the value in the M0 reply)
  int timeout_ms = 1000;  // the units answer within ~1 s
  // DL-EN1 only: which special-value sets count. `format.decimal_places` is NOT used by the
  // DL-EN1 client: it reads the decimal position from the unit (FR) for every reading.
  En1Format format;
};

// An IL sensor behind a DL-EN1 Ethernet unit (TCP).
class KeyenceDlEn1Laser : public LaserSensor {
  Q_OBJECT

 public:
  KeyenceDlEn1Laser(HostPort endpoint, KeyenceLaserOptions options = {}, QObject* parent = nullptr);
  Pending<LaserReading> Read(int timeout_ms = -1) override;
  std::string label() const override { return channel_.label(); }
  StreamChannel& channel() { return channel_; }

 private:
  KeyenceLaserOptions options_;
  StreamChannel channel_;
};

// An IL sensor behind a DL-RS1A RS-232C unit (QSerialPort).
class KeyenceDlRs1aLaser : public LaserSensor {
  Q_OBJECT

 public:
  KeyenceDlRs1aLaser(SerialPortSettings port, KeyenceLaserOptions options = {},
                     QObject* parent = nullptr);
  Pending<LaserReading> Read(int timeout_ms = -1) override;
  std::string label() const override { return channel_.label(); }
  StreamChannel& channel() { return channel_; }

 private:
  KeyenceLaserOptions options_;
  StreamChannel channel_;
};

// The reading of amplifier `sensor_id` among the values of an M0 reply; a missing ID is an error.
// Special values become statuses whose detail names the code and what to check
// (KeyenceSpecialValueMessage), never a distance.
Result<LaserReading> PickKeyenceReading(const std::vector<KeyenceValue>& values, int sensor_id);

}  // namespace drillcal::devices
