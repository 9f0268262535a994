#pragma once
// Request/reply over one byte stream (QTcpSocket or QSerialPort) with one request in flight,
// deadlines, lazy connect and reconnect. Requests issued while one is in flight wait in a queue;
// their deadline counts from the call, so no call waits longer than its timeout. After a timeout,
// a malformed reply or unexpected bytes the connection is dropped (a late reply can never be
// taken for the answer to the next request) and the next request reconnects.
// Not thread-safe: call it from the thread it lives in (a GUI thread is fine, nothing blocks).

#include "core/common/result.h"
#include "devices/common/decoded.h"
#include "devices/common/endpoint.h"
#include "devices/common/pending.h"

#include <QDeadlineTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

class QIODevice;

namespace drillcal::devices {

// Where a channel connects to.
using ChannelEndpoint = std::variant<HostPort, SerialPortSettings>;

// Wording of a channel's error messages and its default timeout.
struct ChannelOptions {
  std::string device = "device";            // "KUKA controller", starts every message
  ErrorSource source = ErrorSource::kNone;  // marks every error of this channel
  // What to check when the connection cannot be made or is lost.
  std::string check_connection = "check the cable, the address and that the device is switched on";
  // What to check when no (complete) reply arrives in time.
  std::string check_timeout = "check that the device is running and not overloaded";
  // What to check when a reply is malformed.
  std::string check_garbage = "check that the address belongs to this kind of device";
  int default_timeout_ms = 2000;  // per call when the caller passes -1
  // Resend a request once on a new connection if an established, previously used connection
  // turns out to be closed before any reply byte arrived (a device that drops idle clients, like
  // KUKAVARPROXY after ~30 s, is noticed only when the next request is sent). Only for devices
  // whose requests are idempotent (reads, absolute writes, triggers).
  bool retry_on_stale_connection = true;
};

// One request/reply byte stream to one device (see the file comment).
class StreamChannel : public QObject {
  Q_OBJECT

 public:
  // One login step run on every new connection before the first request.
  struct SetupStep {
    std::string send;                                     // bytes to send (may be empty)
    std::function<Decoded<Ok>(std::string_view)> decode;  // waits for the expected answer
    std::string what;                                     // "waiting for the login prompt"
  };

  StreamChannel(ChannelEndpoint endpoint, ChannelOptions options, QObject* parent = nullptr);
  ~StreamChannel() override;

  // A deadline `timeout_ms` from now (-1: the default timeout of the options).
  QDeadlineTimer Deadline(int timeout_ms = -1) const;

  // Sends `request` (in one write) and decodes the reply with `decode`, which sees all bytes
  // received for this exchange so far. `what` completes "while <what>" in messages.
  template <typename T>
  Pending<T> Exchange(std::string request, std::function<Decoded<T>(std::string_view)> decode,
                      std::string what, QDeadlineTimer deadline) {
    Promise<T> promise;
    Job job;
    job.request = std::move(request);
    job.what = std::move(what);
    job.deadline = deadline;
    job.timeout_ms = static_cast<int>(std::max<qint64>(0, deadline.remainingTime()));
    job.feed = [this, promise, decode = std::move(decode),
                what = job.what](std::string_view bytes) -> std::optional<FeedOutcome> {
      Decoded<T> d = decode(bytes);
      if (!d.complete()) return std::nullopt;
      FeedOutcome out;
      out.consumed = d.consumed;
      if (!d.result->ok()) {
        out.error = Decorate(d.result->error(), what);
        promise.Resolve(*out.error);
      } else {
        promise.Resolve(std::move(*d.result));
      }
      return out;
    };
    job.fail = [promise, source = options_.source](const Error& e) {
      promise.Resolve(FromDevice(e, source));
    };
    Enqueue(std::move(job));
    return promise.pending();
  }

  // Login steps for every new connection (In-Sight); a failed step fails the request that caused
  // it.
  void SetSessionSetup(std::vector<SetupStep> steps);

  // Drops the connection; queued and in-flight requests fail. The next request reconnects.
  void Disconnect();

  // True while a connection is established (and logged in, if there are setup steps).
  bool IsConnected() const;

  // "KUKA controller 127.0.0.1:7000" as used in messages.
  const std::string& label() const { return label_; }

  // Number of connections established so far (tests use it to see reconnects).
  int connection_count() const { return connection_count_; }

  // Options as given.
  const ChannelOptions& options() const { return options_; }

 private:
  struct FeedOutcome {
    size_t consumed = 0;
    std::optional<Error> error;
  };
  struct Job {
    std::string request;
    std::string what;
    QDeadlineTimer deadline;
    int timeout_ms = 0;
    bool setup = false;
    bool fresh_connection = false;  // first exchange on its connection
    bool retried = false;
    std::function<std::optional<FeedOutcome>(std::string_view)> feed;
    std::function<void(const Error&)> fail;
  };
  enum class State { kDisconnected, kConnecting, kConnected };

  void Enqueue(Job job);
  void Pump();
  void StartConnect();
  void OnConnected();
  void OnReadyRead();
  void OnConnectionError(const std::string& why);
  void OnTimer();
  void DropConnection();
  void FailHead(const Error& e);
  void ArmTimer(const QDeadlineTimer& deadline);
  Error TimeoutError(const Job& job) const;
  Error Decorate(const Error& e, const std::string& what) const;
  Error ConnectionError(const std::string& why, const Job* job) const;

  ChannelEndpoint endpoint_;
  ChannelOptions options_;
  std::string label_;
  std::vector<SetupStep> setup_;
  State state_ = State::kDisconnected;
  bool setup_done_ = false;
  QPointer<QIODevice> io_;
  std::deque<Job> queue_;
  std::optional<Job> in_flight_;
  std::string buffer_;
  QTimer timer_;
  int connection_count_ = 0;
  int exchanges_on_connection_ = 0;
  bool pump_scheduled_ = false;
};

}  // namespace drillcal::devices
