#pragma once
// Keyence DL-EN1 simulator: ASCII commands ending CR LF on TCP (default port 64000) answered as
// the unit does: M0 (all values), MS (output status + value pairs), SR/SW (settings), anything
// else ER,<cmd>,255. Readings come from a provider callback (the virtual cell computes the true
// surface distance); statuses map to the special value codes.

#include "devices/laser/keyence_codec.h"
#include "devices/laser/laser_sensor.h"
#include "devices/sim/fault_injector.h"

#include <functional>
#include <map>
#include <string>

namespace drillcal::devices::sim {

// Loopback Keyence DL-EN1 server.
class KeyenceServer : public SimulatorServer {
  Q_OBJECT

 public:
  // The reading of amplifier `sensor_id` (1..sensor_count) at the moment of the request.
  using ReadingProvider = std::function<LaserReading(int sensor_id)>;

  struct Options {
    int sensor_count = 1;  // amplifiers on the bus (IDs 01..)
    En1Format format;      // decimal places of the values
    int error_code = 31;   // ER code sent for FaultKind::kErrorReply (031: wrong mode)
  };

  explicit KeyenceServer(Options options, QObject* parent = nullptr);
  explicit KeyenceServer(QObject* parent = nullptr) : KeyenceServer(Options{}, parent) {}

  // Replaces the reading provider (default: 123.456 mm on every sensor).
  void SetReadingProvider(ReadingProvider provider) { provider_ = std::move(provider); }
  // Measurement requests (M0/MS) served so far.
  int measurements() const { return measurements_; }

 protected:
  std::optional<Reply> TakeRequest(Session& s) override;

 private:
  std::string Field(const LaserReading& r) const;

  Options options_;
  ReadingProvider provider_;
  std::map<std::pair<int, int>, std::string> settings_;
  int measurements_ = 0;
};

}  // namespace drillcal::devices::sim
