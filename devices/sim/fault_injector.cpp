#include "devices/sim/fault_injector.h"

#include <QHostAddress>

namespace drillcal::devices::sim {

const char kGarbageReply[] = "\xFF\xFE\x13garbage#~\x7F\r\n";

const char* FaultKindName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kNone:
      return "none";
    case FaultKind::kDelay:
      return "delay";
    case FaultKind::kDropMidReply:
      return "drop mid-reply";
    case FaultKind::kGarbage:
      return "garbage";
    case FaultKind::kErrorReply:
      return "error reply";
    case FaultKind::kSlowPartial:
      return "slow partial writes";
    case FaultKind::kSilence:
      return "silence";
  }
  return "unknown";
}

void FaultInjector::Set(const FaultPlan& plan) {
  plan_ = plan;
  seen_ = 0;
  injected_ = 0;
}

FaultKind FaultInjector::Next() {
  const int index = seen_++;
  if (plan_.kind == FaultKind::kNone || index < plan_.skip) return FaultKind::kNone;
  if (plan_.count >= 0 && index >= plan_.skip + plan_.count) return FaultKind::kNone;
  ++injected_;
  return plan_.kind;
}

SimulatorServer::SimulatorServer(QObject* parent) : QObject(parent) {
  connect(&server_, &QTcpServer::newConnection, this, [this] { OnNewConnection(); });
}

SimulatorServer::~SimulatorServer() { Close(); }

Result<uint16_t> SimulatorServer::Listen(const std::string& host, uint16_t port) {
  if (server_.isListening()) return static_cast<uint16_t>(server_.serverPort());
  QHostAddress address;
  if (!address.setAddress(QString::fromStdString(host))) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "simulator: '" + host + "' is not an IP address to listen on");
  }
  if (!server_.listen(address, port)) {
    return MakeError(ErrorCode::kIo,
                     "simulator: cannot listen on " + host + ":" + std::to_string(port) + " (" +
                         server_.errorString().toStdString() + "); choose another port");
  }
  return static_cast<uint16_t>(server_.serverPort());
}

void SimulatorServer::Close() {
  server_.close();
  while (!sessions_.empty()) CloseSession(sessions_.begin()->first);
}

void SimulatorServer::DropSessions() {
  while (!sessions_.empty()) CloseSession(sessions_.begin()->first);
}

uint16_t SimulatorServer::port() const {
  return server_.isListening() ? static_cast<uint16_t>(server_.serverPort()) : 0;
}

SimulatorServer::Session* SimulatorServer::Find(int session_id) {
  auto it = sessions_.find(session_id);
  return it == sessions_.end() ? nullptr : it->second.get();
}

void SimulatorServer::CloseSession(int session_id) {
  auto it = sessions_.find(session_id);
  if (it == sessions_.end()) return;
  std::unique_ptr<Session> s = std::move(it->second);
  sessions_.erase(it);
  if (s->socket) {
    QObject::disconnect(s->socket, nullptr, this, nullptr);
    s->socket->disconnectFromHost();
    s->socket->deleteLater();
  }
}

void SimulatorServer::OnNewConnection() {
  while (QTcpSocket* socket = server_.nextPendingConnection()) {
    ++accepted_;
    if (static_cast<int>(sessions_.size()) >= max_clients_) {
      if (!newest_wins_ || sessions_.empty()) {
        socket->abort();
        socket->deleteLater();
        continue;
      }
      CloseSession(sessions_.begin()->first);
    }
    auto session = std::make_unique<Session>();
    const int id = next_id_++;
    session->id = id;
    session->socket = socket;
    socket->setParent(this);
    socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
    session->idle.setSingleShot(true);
    connect(&session->idle, &QTimer::timeout, this, [this, id] { CloseSession(id); });
    connect(socket, &QTcpSocket::readyRead, this, [this, id] {
      Session* s = Find(id);
      if (s == nullptr || !s->socket) return;
      const QByteArray bytes = s->socket->readAll();
      s->buffer.append(bytes.constData(), static_cast<size_t>(bytes.size()));
      if (idle_timeout_ms_ > 0) s->idle.start(idle_timeout_ms_);
      Process(id);
    });
    connect(socket, &QTcpSocket::disconnected, this, [this, id] { CloseSession(id); });
    Session& ref = *session;
    sessions_[id] = std::move(session);
    if (idle_timeout_ms_ > 0) ref.idle.start(idle_timeout_ms_);
    OnSessionStarted(ref);
  }
}

void SimulatorServer::SendUnsolicited(Session& s, const std::string& bytes, bool split) {
  if (!s.socket) return;
  if (!split || bytes.size() < 2) {
    s.socket->write(bytes.data(), static_cast<qint64>(bytes.size()));
    s.socket->flush();
    return;
  }
  const size_t half = bytes.size() / 2;
  s.socket->write(bytes.data(), static_cast<qint64>(half));
  s.socket->flush();
  const int id = s.id;
  const std::string rest = bytes.substr(half);
  QTimer::singleShot(5, this, [this, id, rest] {
    Session* t = Find(id);
    if (t == nullptr || !t->socket) return;
    t->socket->write(rest.data(), static_cast<qint64>(rest.size()));
    t->socket->flush();
  });
}

void SimulatorServer::Process(int session_id) {
  while (true) {
    Session* s = Find(session_id);
    if (s == nullptr || s->busy) return;
    std::optional<Reply> reply = TakeRequest(*s);
    if (!reply) return;
    ++replies_;
    const FaultKind kind = reply->faultable ? faults_.Next() : FaultKind::kNone;
    std::string bytes = reply->bytes;
    if (kind == FaultKind::kErrorReply) bytes = reply->error_bytes;
    if (kind == FaultKind::kGarbage) bytes = std::string(kGarbageReply, sizeof(kGarbageReply) - 1);
    s->busy = true;
    Send(session_id, std::move(bytes), kind, reply->close_after);
  }
}

void SimulatorServer::Send(int session_id, std::string bytes, FaultKind kind, bool close_after) {
  Session* s = Find(session_id);
  if (s == nullptr || !s->socket) return;
  switch (kind) {
    case FaultKind::kSilence:
      return;  // stays busy: nothing more is answered on this session
    case FaultKind::kDelay:
      QTimer::singleShot(faults_.plan().delay_ms, this, [this, session_id, bytes, close_after] {
        Send(session_id, bytes, FaultKind::kNone, close_after);
      });
      return;
    case FaultKind::kDropMidReply: {
      const size_t half = bytes.size() / 2;
      s->socket->write(bytes.data(), static_cast<qint64>(half));
      s->socket->flush();
      // disconnectFromHost sends what was written before closing.
      QObject::disconnect(s->socket, nullptr, this, nullptr);
      QPointer<QTcpSocket> socket = s->socket;
      sessions_.erase(session_id);
      if (socket) {
        socket->disconnectFromHost();
        socket->deleteLater();
      }
      return;
    }
    case FaultKind::kSlowPartial:
      SendChunks(session_id, std::make_shared<std::string>(std::move(bytes)), 0, close_after);
      return;
    default:
      s->socket->write(bytes.data(), static_cast<qint64>(bytes.size()));
      s->socket->flush();
      Finish(session_id, close_after);
      return;
  }
}

void SimulatorServer::SendChunks(int session_id, std::shared_ptr<std::string> bytes, size_t offset,
                                 bool close_after) {
  Session* s = Find(session_id);
  if (s == nullptr || !s->socket) return;
  const size_t n =
      std::min(std::max<size_t>(1, faults_.plan().chunk_bytes), bytes->size() - offset);
  s->socket->write(bytes->data() + offset, static_cast<qint64>(n));
  s->socket->flush();
  if (offset + n >= bytes->size()) {
    Finish(session_id, close_after);
    return;
  }
  QTimer::singleShot(faults_.plan().chunk_interval_ms, this,
                     [this, session_id, bytes, offset, n, close_after] {
                       SendChunks(session_id, bytes, offset + n, close_after);
                     });
}

void SimulatorServer::Finish(int session_id, bool close_after) {
  Session* s = Find(session_id);
  if (s == nullptr) return;
  if (close_after) {
    CloseSession(session_id);
    return;
  }
  s->busy = false;
  // More requests may have arrived while this reply was in progress; handle them next time round.
  QTimer::singleShot(0, this, [this, session_id] { Process(session_id); });
}

}  // namespace drillcal::devices::sim
