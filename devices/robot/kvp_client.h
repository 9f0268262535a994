#pragma once
// KUKAVARPROXY client: reads and writes KRL variables of a KUKA controller over TCP (port 7000),
// one request in flight, each request in one write, replies of any length, both reply-length
// conventions and both failure tails (kvp_codec.h). An empty value (unknown variable) and status 0
// are errors. A connection the proxy dropped while idle (~30 s) is reopened by the next request,
// which is resent once if the drop is noticed only after sending it
// (ChannelOptions::retry_on_stale_connection); optionally a PING keeps the connection alive.

#include "devices/common/endpoint.h"
#include "devices/common/pending.h"
#include "devices/net/stream_channel.h"
#include "devices/robot/kvp_codec.h"

#include <QDeadlineTimer>
#include <QObject>
#include <QTimer>

#include <string>

namespace drillcal::devices {

// Options of a KUKAVARPROXY connection.
struct KvpClientOptions {
  int timeout_ms = 2000;  // per request (median latency is ~2 ms; the controller may stall briefly)
  // > 0: while connected, PING after this long without a request, so the proxy (which drops
  // clients idle for ~30 s) keeps the connection; e.g. 20000. 0: no keep-alive (the connection is
  // reopened when needed; the proxy's 10 client slots are not held by idle tools).
  int keepalive_ms = 0;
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

  // Keep-alive PINGs sent so far.
  int keepalives_sent() const { return keepalives_sent_; }

 private:
  Pending<std::string> Exchange(KvpRequest request, QDeadlineTimer deadline);
  void OnKeepalive();

  KvpClientOptions options_;
  StreamChannel channel_;
  QTimer keepalive_;
  int keepalives_sent_ = 0;
  uint16_t next_id_ = 1;
};

}  // namespace drillcal::devices
