#include "devices/sim/insight_server.h"

#include "devices/camera/bmp_codec.h"
#include "devices/camera/insight_codec.h"
#include "devices/common/line_reader.h"

#include <QPointer>
#include <QTcpSocket>
#include <QTimer>

#include <algorithm>
#include <cctype>

namespace drillcal::devices::sim {
namespace {

enum Stage { kUser = 0, kPassword = 1, kLoggedIn = 2 };

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string Status(int status) { return std::to_string(status) + "\r\n"; }

}  // namespace

cv::Mat InSightTestPattern(int frame, int width, int height) {
  cv::Mat m(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    auto* row = m.ptr<uint8_t>(y);
    for (int x = 0; x < width; ++x) row[x] = static_cast<uint8_t>((x + 2 * y + 16 * frame) & 0xff);
  }
  return m;
}

InSightServer::InSightServer(Options options, QObject* parent)
    : SimulatorServer(parent), options_(std::move(options)) {
  SetMaxClients(4);
  provider_ = [this] { return InSightTestPattern(triggers_ - 1); };
}

void InSightServer::OnSessionStarted(Session& s) {
  s.stage = kUser;
  const int session = session_counter_++;
  if (options_.login_fault == LoginFault::kGarbageUserPrompt) {
    SendLogin(s, std::string(kGarbageReply));
    return;
  }
  std::string greeting;
  if (options_.banner)
    greeting = "Welcome to In-Sight(tm) " + options_.model + " Session " + std::to_string(session) +
               "\r\n";
  SendLogin(s, greeting + "User: ");
}

void InSightServer::SendLogin(Session& s, const std::string& bytes) {
  if (!s.socket) return;
  if (options_.segments == Segments::kJoined || bytes.size() <= 3) {
    s.socket->write(bytes.data(), static_cast<qint64>(bytes.size()));
    s.socket->flush();
    return;
  }
  // Each piece in its own write, the next one after 1 ms: the client sees them in separate reads.
  // Pieces of consecutive steps queue behind each other, so they never interleave.
  Outbox& box = outbox_[s.socket.data()];
  box.socket = s.socket;
  const bool idle = box.pieces.empty();
  for (size_t i = 0; i < bytes.size(); i += 3) box.pieces.push_back(bytes.substr(i, 3));
  if (idle) SendNextPiece(s.socket.data());
}

void InSightServer::SendNextPiece(const QTcpSocket* key) {
  for (auto it = outbox_.begin(); it != outbox_.end();)  // queues of closed sessions go
    it = it->second.socket ? std::next(it) : outbox_.erase(it);
  auto it = outbox_.find(key);
  if (it == outbox_.end()) return;
  Outbox& box = it->second;
  if (!box.pieces.empty()) {
    const std::string piece = std::move(box.pieces.front());
    box.pieces.pop_front();
    box.socket->write(piece.data(), static_cast<qint64>(piece.size()));
    box.socket->flush();
  }
  if (box.pieces.empty()) {
    outbox_.erase(it);
    return;
  }
  QTimer::singleShot(1, this, [this, key] { SendNextPiece(key); });
}

std::string InSightServer::ImageReply(const std::string& bmp) const {
  std::string size;
  switch (options_.size_line) {
    case SizeLine::kBytes:
      size = InSightSizeLine(bmp.size(), InSightSizeUnit::kBytes);
      break;
    case SizeLine::kHexChars:
      size = InSightSizeLine(bmp.size(), InSightSizeUnit::kHexChars);
      break;
    case SizeLine::kNeither:
      size = std::to_string(bmp.size() + 7);
      break;
    case SizeLine::kNotANumber:
      size = "12AB?";
      break;
  }
  const size_t sent = options_.truncate_image_bytes > 0
                          ? std::min(options_.truncate_image_bytes, bmp.size())
                          : bmp.size();
  return EncodeInSightImageReply(std::string_view(bmp).substr(0, sent), size);
}

bool InSightServer::Acquire() {
  ++triggers_;
  cv::Mat img = provider_ ? provider_() : cv::Mat();
  if (img.empty() || img.type() != CV_8UC1) return false;
  current_ = img.clone();
  return true;
}

std::optional<SimulatorServer::Reply> InSightServer::TakeRequest(Session& s) {
  const auto line = NextLine(s.buffer);
  if (!line) return std::nullopt;
  const std::string text(Trimmed(line->text));
  s.buffer.erase(0, line->end);
  Reply reply;
  reply.error_bytes = Status(options_.error_status);
  // Login text goes out through SendLogin (split or joined); the reply itself is empty.
  const bool joined = options_.segments == Segments::kJoined;
  if (s.stage == kUser) {
    s.user = text;
    s.stage = kPassword;
    reply.faultable = false;
    if (options_.login_fault == LoginFault::kGarbagePasswordPrompt) {
      SendLogin(s, std::string(kGarbageReply));
    } else {
      SendLogin(s, (joined ? text + "\r\n" : std::string()) + "Password: ");
    }
    return reply;
  }
  if (s.stage == kPassword) {
    reply.faultable = false;
    const std::string echo = joined ? "\r\n" : "";
    const bool right = s.user == options_.user && text == options_.password;
    const bool refuse = options_.login_fault == LoginFault::kRefuse ||
                        options_.login_fault == LoginFault::kRefuseByPrompt;
    if (right && !refuse) {
      s.stage = kLoggedIn;
      SendLogin(s, echo + "User Logged In\r\n");
    } else {
      s.stage = kUser;
      const bool bare = options_.login_fault == LoginFault::kRefuseByPrompt;
      SendLogin(s, echo + (bare ? "" : "Invalid Password\r\n") + "User: ");
    }
    return reply;
  }
  const std::string cmd = Upper(text);
  if (cmd == "SO0" || cmd == "SO1") {
    online_ = cmd == "SO1";
    reply.bytes = Status(1);
  } else if (cmd == "GO") {
    reply.bytes = Status(1) + (online_ ? "1" : "0") + "\r\n";
  } else if (cmd == "SE8" || cmd == "SW8") {
    reply.bytes = Status(Acquire() ? 1 : -2);
  } else if (cmd == "RB" || cmd == "RI") {
    if (current_.empty() && !Acquire()) {
      reply.bytes = Status(-2);
    } else {
      auto bmp = EncodeBmpGray8(current_);
      reply.bytes = bmp.ok() ? ImageReply(*bmp) : Status(-4);
      ++images_sent_;
    }
  } else {
    reply.bytes = Status(0);
  }
  emit requestHandled(QString::fromStdString(cmd));
  return reply;
}

}  // namespace drillcal::devices::sim
