#pragma once
// KUKAVARPROXY client: reads and writes KRL variables of a KUKA controller over TCP (port 7000),
// one request in flight, each request in one write, replies of any length. An empty value (unknown
// variable) and status 0 are errors.

#include "devices/common/endpoint.h"
#include "devices/common/pending.h"
#include "devices/net/stream_channel.h"
#include "devices/robot/kvp_codec.h"

#include <QDeadlineTimer>
#include <QObject>

#include <string>

namespace drillcal::devices {

// Options of a KUKAVARPROXY connection.
struct KvpClientOptions {
  int timeout_ms = 2000;  // per request (median latency is ~2 ms; the controller may stall briefly)
};

// Reads and writes KRL variables through KUKAVARPROXY.
class KukaVarProxyClient : public QObject {
  Q_OBJECT

 public:
  KukaVarProxyClient(HostPort endpoint, KvpClientOptions options = {}, QObject* parent = nullptr);

  // Reads a variable ("$POS_ACT", "BASE_DATA[3]", "$POS_ACT.X"); the value string as sent.
  Pending<std::string> Read(const std::string& name, QDeadlineTimer deadline);
  Pending<std::string> Read(const std::string& name, int timeout_ms = -1) {
    return Read(name, Deadline(timeout_ms));
  }

  // Writes a value string; returns the value the proxy echoed (no read-back: see Robot).
  Pending<std::string> Write(const std::string& name, const std::string& value,
                             QDeadlineTimer deadline);
  Pending<std::string> Write(const std::string& name, const std::string& value,
                             int timeout_ms = -1) {
    return Write(name, value, Deadline(timeout_ms));
  }

  // A deadline timeout_ms from now (-1: the configured timeout).
  QDeadlineTimer Deadline(int timeout_ms = -1) const { return channel_.Deadline(timeout_ms); }

  // "KUKA controller HOST:PORT".
  const std::string& label() const { return channel_.label(); }

  // The underlying channel (connection state, reconnect count).
  StreamChannel& channel() { return channel_; }

 private:
  Pending<std::string> Exchange(KvpRequest request, QDeadlineTimer deadline);

  StreamChannel channel_;
  uint16_t next_id_ = 1;
};

}  // namespace drillcal::devices
