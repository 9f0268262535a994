#pragma once
// Keyence DL-EN1 simulator: ASCII commands ending CR LF on TCP (default port 64000) answered as
// the unit does: M0 (all values), MS (output status + value pairs), FR (decimal position of a
// value), SR/SW (settings), anything else ER,<cmd>,255. Readings come from a provider callback (the
// virtual cell computes the true surface distance); statuses map to the special value codes.
// Besides the transport faults of faults(), the unit's own misbehaviour can be injected: special
// values, ER replies to one command, another decimal position and a malformed FR answer.

#include "devices/laser/keyence_codec.h"
#include "devices/laser/laser_sensor.h"
#include "devices/sim/fault_injector.h"

#include <functional>
#include <map>
#include <optional>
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
    En1Format format;      // decimal places of the values (what FR answers)
    int error_code = 31;   // ER code sent for FaultKind::kErrorReply (031: wrong mode)
  };

  // An ER reply injected for one command.
  struct InjectedError {
    std::string command;  // "M0", "FR", "SR", ...; empty: every command
    int code = 31;
    int count = -1;  // replies affected (-1: until cleared)
  };

  explicit KeyenceServer(Options options, QObject* parent = nullptr);
  explicit KeyenceServer(QObject* parent = nullptr) : KeyenceServer(Options{}, parent) {}

  // Replaces the reading provider (default: 123.456 mm on every sensor).
  void SetReadingProvider(ReadingProvider provider) { provider_ = std::move(provider); }
  // Measurement requests (M0/MS) served so far.
  int measurements() const { return measurements_; }
  // FR requests served so far.
  int decimal_queries() const { return decimal_queries_; }

  // The amplifiers' decimal position from now on: FR answers it and M0/MS values use it (the
  // technician changed the display resolution on the amplifier).
  void SetDecimalPlaces(int places) { options_.format.decimal_places = places; }
  int decimal_places() const { return options_.format.decimal_places; }
  // M0/MS send the special code of `kind` for amplifier `sensor_id` (0: every amplifier) instead
  // of its reading, until cleared (kValue clears it).
  void InjectSpecialValue(KeyenceValueKind kind, int sensor_id = 0);
  // M0/MS send `field` verbatim for amplifier `sensor_id` (0: every amplifier), e.g. the short
  // special set "+000099999" or a truncated "+0000123"; an empty field clears it.
  void InjectRawValue(std::string field, int sensor_id = 0);
  // Requests of `e.command` are answered ER,<cmd>,<code>.
  void InjectErrorReply(InjectedError e) { injected_error_ = std::move(e); }
  // FR answers `field` as the decimal position ("7", "x"; empty: the real one).
  void InjectDecimalField(std::string field) { injected_decimal_field_ = std::move(field); }
  // Back to a well-behaved unit (the decimal position and faults() stay as they are).
  void ClearInjections();

 protected:
  std::optional<Reply> TakeRequest(Session& s) override;

 private:
  std::string Field(int sensor_id, const LaserReading& r) const;
  std::optional<std::string> TakeInjectedError(const std::string& command);

  Options options_;
  std::map<int, std::string> injected_fields_;  // sensor ID (0: all) -> field
  std::optional<InjectedError> injected_error_;
  std::string injected_decimal_field_;
  int decimal_queries_ = 0;
  ReadingProvider provider_;
  std::map<std::pair<int, int>, std::string> settings_;
  int measurements_ = 0;
};

}  // namespace drillcal::devices::sim
