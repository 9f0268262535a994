#include "devices/sim/insight_server.h"

#include "devices/camera/bmp_codec.h"
#include "devices/camera/insight_codec.h"
#include "devices/common/line_reader.h"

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
  SendUnsolicited(s,
                  "Welcome to In-Sight(TM) " + options_.model + " Session " +
                      std::to_string(session_counter_++) + "\r\nUser: ",
                  options_.split_prompts);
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
  if (s.stage == kUser) {
    s.user = text;
    s.stage = kPassword;
    reply.bytes = "Password: ";
    reply.faultable = false;
    return reply;
  }
  if (s.stage == kPassword) {
    reply.faultable = false;
    if (s.user == options_.user && text == options_.password) {
      s.stage = kLoggedIn;
      reply.bytes = "User Logged In\r\n";
    } else {
      s.stage = kUser;
      reply.bytes = "Invalid Password\r\nUser: ";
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
      reply.bytes = bmp.ok() ? EncodeInSightImageReply(*bmp) : Status(-4);
      ++images_sent_;
    }
  } else {
    reply.bytes = Status(0);
  }
  emit requestHandled(QString::fromStdString(cmd));
  return reply;
}

}  // namespace drillcal::devices::sim
