#include "devices/net/stream_channel.h"

#include "core/common/format.h"
#include "core/common/text.h"

#include <QSerialPort>
#include <QTcpSocket>

namespace drillcal::devices {
namespace {

// A reply larger than this is garbage (the largest real reply, an In-Sight 64 MiB BMP in hex
// lines, is about 135 MB).
constexpr size_t kMaxBuffer = 160u << 20;

std::string LabelOf(const ChannelOptions& o, const ChannelEndpoint& e) {
  if (const auto* hp = std::get_if<HostPort>(&e)) return o.device + " " + hp->ToString();
  const auto& sp = std::get<SerialPortSettings>(e);
  return o.device + " on " + sp.port_name + " (" + std::to_string(sp.baud) + " bit/s)";
}

bool DropsConnection(const Error& e) {
  return e.code == ErrorCode::kParse || e.code == ErrorCode::kInternal;
}

}  // namespace

StreamChannel::StreamChannel(ChannelEndpoint endpoint, ChannelOptions options, QObject* parent)
    : QObject(parent), endpoint_(std::move(endpoint)), options_(std::move(options)) {
  label_ = LabelOf(options_, endpoint_);
  timer_.setSingleShot(true);
  connect(&timer_, &QTimer::timeout, this, [this] { OnTimer(); });
}

StreamChannel::~StreamChannel() {
  const Error closed = MakeError(
      ErrorCode::kInternal,
      label_ + DRILLCAL_TEXT(": the connection was closed by drillcal before the reply arrived; "
                             "retry the step."));
  if (in_flight_) {
    in_flight_->fail(closed);
    in_flight_.reset();
  }
  while (!queue_.empty()) {
    queue_.front().fail(closed);
    queue_.pop_front();
  }
  if (io_) {
    QObject::disconnect(io_, nullptr, this, nullptr);
    delete io_.data();
  }
}

QDeadlineTimer StreamChannel::Deadline(int timeout_ms) const {
  return QDeadlineTimer(timeout_ms < 0 ? options_.default_timeout_ms : timeout_ms);
}

void StreamChannel::SetSessionSetup(std::vector<SetupStep> steps) { setup_ = std::move(steps); }

bool StreamChannel::IsConnected() const { return state_ == State::kConnected; }

void StreamChannel::Disconnect() {
  DropConnection();
  const Error closed = MakeError(
      ErrorCode::kInternal,
      label_ + DRILLCAL_TEXT(": the connection was closed by drillcal before the reply arrived; "
                             "retry the step."));
  if (in_flight_) {
    Job job = std::move(*in_flight_);
    in_flight_.reset();
    job.fail(closed);
  }
  while (!queue_.empty()) {
    Job job = std::move(queue_.front());
    queue_.pop_front();
    job.fail(closed);
  }
}

Error StreamChannel::Decorate(const Error& e, const std::string& what) const {
  std::string msg = label_ + ", " + what + ": " + e.message;
  if (e.code == ErrorCode::kParse && !options_.check_garbage.empty())
    msg += "; " + options_.check_garbage;
  if (!msg.empty() && msg.back() != '.') msg += ".";
  return FromDevice(MakeError(e.code, msg), options_.source);
}

Error StreamChannel::TimeoutError(const Job& job) const {
  std::string what =
      buffer_.empty() ? Format(DRILLCAL_TEXT("no reply within %d ms"), job.timeout_ms)
                      : Format(DRILLCAL_TEXT("incomplete reply within %d ms (%zu bytes received)"),
                               job.timeout_ms, buffer_.size());
  return MakeError(ErrorCode::kTimeout,
                   label_ + ", " + job.what + ": " + what + "; " + options_.check_timeout + ".");
}

Error StreamChannel::ConnectionError(const std::string& why, const Job* job) const {
  const std::string what = job ? job->what : std::string("idle");
  return MakeError(ErrorCode::kDevice,
                   label_ + ", " + what + ": " + why + "; " + options_.check_connection + ".");
}

void StreamChannel::Enqueue(Job job) {
  queue_.push_back(std::move(job));
  Pump();
}

void StreamChannel::ArmTimer(const QDeadlineTimer& deadline) {
  timer_.start(static_cast<int>(std::max<qint64>(0, deadline.remainingTime())));
}

void StreamChannel::FailHead(const Error& e) {
  // Setup steps at the head belong to the request behind them; fail up to and including it.
  while (!queue_.empty()) {
    Job job = std::move(queue_.front());
    queue_.pop_front();
    job.fail(e);
    if (!job.setup) break;
  }
}

void StreamChannel::Pump() {
  while (!in_flight_) {
    while (!queue_.empty() && !queue_.front().setup && queue_.front().deadline.hasExpired()) {
      Job job = std::move(queue_.front());
      queue_.pop_front();
      job.fail(MakeError(ErrorCode::kTimeout,
                         label_ + ", " + job.what + ": " +
                             Format(DRILLCAL_TEXT("not sent because its %d ms ran out while "
                                                  "earlier requests were being answered"),
                                    job.timeout_ms) +
                             "; " + options_.check_timeout + "."));
    }
    if (queue_.empty()) {
      timer_.stop();
      return;
    }
    if (state_ == State::kDisconnected) {
      StartConnect();
      if (state_ == State::kDisconnected) continue;  // failed at once; the head was failed
    }
    if (state_ == State::kConnecting) {
      ArmTimer(queue_.front().deadline);
      return;
    }
    if (!setup_done_ && !setup_.empty()) {
      const Job& head = queue_.front();
      const QDeadlineTimer deadline = head.deadline;
      const int timeout_ms = head.timeout_ms;
      for (auto it = setup_.rbegin(); it != setup_.rend(); ++it) {
        Job step;
        step.request = it->send;
        step.what = it->what;
        step.deadline = deadline;
        step.timeout_ms = timeout_ms;
        step.setup = true;
        step.feed = [this, decode = it->decode,
                     what = it->what](std::string_view bytes) -> std::optional<FeedOutcome> {
          Decoded<Ok> d = decode(bytes);
          if (!d.complete()) return std::nullopt;
          FeedOutcome out;
          out.consumed = d.consumed;
          if (!d.result->ok()) out.error = Decorate(d.result->error(), what);
          return out;
        };
        step.fail = [](const Error&) {};
        queue_.push_front(std::move(step));
      }
      setup_done_ = true;
    }
    in_flight_ = std::move(queue_.front());
    queue_.pop_front();
    in_flight_->fresh_connection = exchanges_on_connection_++ == 0;
    if (!in_flight_->request.empty() && io_) {
      io_->write(in_flight_->request.data(), static_cast<qint64>(in_flight_->request.size()));
      if (auto* tcp = qobject_cast<QTcpSocket*>(io_.data())) tcp->flush();
    }
    ArmTimer(in_flight_->deadline);
    if (!buffer_.empty()) {
      OnReadyRead();
      return;
    }
  }
}

void StreamChannel::StartConnect() {
  buffer_.clear();
  setup_done_ = false;
  if (const auto* hp = std::get_if<HostPort>(&endpoint_)) {
    auto* socket = new QTcpSocket(this);
    io_ = socket;
    state_ = State::kConnecting;
    connect(socket, &QTcpSocket::connected, this, [this] { OnConnected(); });
    connect(socket, &QTcpSocket::readyRead, this, [this] { OnReadyRead(); });
    connect(socket, &QTcpSocket::errorOccurred, this,
            [this, socket](QAbstractSocket::SocketError err) {
              if (err == QAbstractSocket::RemoteHostClosedError) {
                OnConnectionError("the connection was closed by the device");
              } else {
                OnConnectionError(socket->errorString().toStdString());
              }
            });
    connect(socket, &QTcpSocket::disconnected, this,
            [this] { OnConnectionError("the connection was closed by the device"); });
    socket->connectToHost(QString::fromStdString(hp->host), hp->port);
    return;
  }
  const auto& sp = std::get<SerialPortSettings>(endpoint_);
  auto* port = new QSerialPort(this);
  port->setPortName(QString::fromStdString(sp.port_name));
  port->setBaudRate(sp.baud);
  port->setDataBits(QSerialPort::Data8);
  port->setParity(QSerialPort::NoParity);
  port->setStopBits(QSerialPort::OneStop);
  port->setFlowControl(QSerialPort::NoFlowControl);
  if (!port->open(QIODevice::ReadWrite)) {
    const std::string why =
        "cannot open the serial port (" + port->errorString().toStdString() + ")";
    delete port;
    state_ = State::kDisconnected;
    const Job* head = queue_.empty() ? nullptr : &queue_.front();
    FailHead(ConnectionError(why, head));
    return;
  }
  io_ = port;
  connect(port, &QSerialPort::readyRead, this, [this] { OnReadyRead(); });
  connect(port, &QSerialPort::errorOccurred, this, [this, port](QSerialPort::SerialPortError err) {
    if (err == QSerialPort::NoError || err == QSerialPort::TimeoutError) return;
    OnConnectionError("serial port error (" + port->errorString().toStdString() + ")");
  });
  state_ = State::kConnected;
  ++connection_count_;
  exchanges_on_connection_ = 0;
}

void StreamChannel::OnConnected() {
  state_ = State::kConnected;
  ++connection_count_;
  exchanges_on_connection_ = 0;
  if (auto* tcp = qobject_cast<QTcpSocket*>(io_.data()))
    tcp->setSocketOption(QAbstractSocket::LowDelayOption, 1);
  timer_.stop();
  Pump();
}

void StreamChannel::OnReadyRead() {
  if (io_) {
    const QByteArray bytes = io_->readAll();
    buffer_.append(bytes.constData(), static_cast<size_t>(bytes.size()));
  }
  while (in_flight_ && !buffer_.empty()) {
    std::optional<FeedOutcome> outcome = in_flight_->feed(buffer_);
    if (!outcome) {
      if (buffer_.size() > kMaxBuffer) {
        Job job = std::move(*in_flight_);
        in_flight_.reset();
        const Error e =
            Decorate(MakeError(ErrorCode::kParse,
                               "the reply exceeds " + std::to_string(kMaxBuffer >> 20) + " MiB"),
                     job.what);
        DropConnection();
        job.fail(e);
        if (job.setup) FailHead(e);
        Pump();
      }
      return;
    }
    Job job = std::move(*in_flight_);
    in_flight_.reset();
    buffer_.erase(0, std::min(outcome->consumed, buffer_.size()));
    if (job.setup) {
      if (outcome->error) {
        DropConnection();
        FailHead(*outcome->error);
      }
      // Leftover bytes after a prompt belong to the next login step.
    } else if ((outcome->error && DropsConnection(*outcome->error)) || !buffer_.empty()) {
      DropConnection();
    }
    timer_.stop();
    Pump();
    return;  // Pump feeds any buffered bytes to the next job itself
  }
  if (!in_flight_ && !buffer_.empty()) {
    // Bytes nobody asked for: the stream is out of step; start afresh on the next request.
    DropConnection();
    Pump();
  }
}

void StreamChannel::OnConnectionError(const std::string& why) {
  if (state_ == State::kDisconnected) return;
  const bool was_connecting = state_ == State::kConnecting;
  const bool nothing_received = buffer_.empty();
  DropConnection();
  if (in_flight_ && options_.retry_on_stale_connection && nothing_received && !in_flight_->setup &&
      !in_flight_->fresh_connection && !in_flight_->retried && !in_flight_->deadline.hasExpired()) {
    // The connection was closed while idle and we only learnt it now: send again on a new one.
    Job job = std::move(*in_flight_);
    in_flight_.reset();
    job.retried = true;
    queue_.push_front(std::move(job));
    Pump();
    return;
  }
  if (in_flight_) {
    Job job = std::move(*in_flight_);
    in_flight_.reset();
    const Error e = ConnectionError(why + " before the reply was complete", &job);
    job.fail(e);
    if (job.setup) FailHead(e);
  } else if (was_connecting && !queue_.empty()) {
    FailHead(ConnectionError("cannot connect (" + why + ")", &queue_.front()));
  }
  Pump();
}

void StreamChannel::OnTimer() {
  if (in_flight_) {
    Job job = std::move(*in_flight_);
    in_flight_.reset();
    const Error e = TimeoutError(job);
    DropConnection();
    job.fail(e);
    if (job.setup) FailHead(e);
  } else if (state_ == State::kConnecting && !queue_.empty()) {
    DropConnection();
    const Job& head = queue_.front();
    FailHead(MakeError(ErrorCode::kTimeout,
                       label_ + ", " + head.what + ": " +
                           Format(DRILLCAL_TEXT("no connection within %d ms"), head.timeout_ms) +
                           "; " + options_.check_connection + "."));
  }
  Pump();
}

void StreamChannel::DropConnection() {
  timer_.stop();
  if (io_) {
    QObject::disconnect(io_, nullptr, this, nullptr);
    if (auto* tcp = qobject_cast<QTcpSocket*>(io_.data())) {
      tcp->abort();
    } else {
      io_->close();
    }
    io_->deleteLater();
    io_ = nullptr;
  }
  state_ = State::kDisconnected;
  setup_done_ = false;
  buffer_.clear();
}

}  // namespace drillcal::devices
