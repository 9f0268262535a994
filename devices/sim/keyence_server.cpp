#include "devices/sim/keyence_server.h"

#include "devices/common/line_reader.h"

#include <charconv>
#include <cstdio>

namespace drillcal::devices::sim {
namespace {

bool ToInt(const std::string& s, int& v) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

KeyenceServer::KeyenceServer(Options options, QObject* parent)
    : SimulatorServer(parent), options_(options) {
  SetMaxClients(1, true);  // the DL-EN1 serves one socket
  provider_ = [](int id) { return LaserReading::Ok(123.456, id); };
}

std::string KeyenceServer::Field(const LaserReading& r) const {
  switch (r.status) {
    case LaserStatus::kOk:
      return FormatEn1Value(r.distance_mm, options_.format);
    case LaserStatus::kOutOfRange:
      return En1SpecialField(r.above_range ? KeyenceValueKind::kOverRange
                                           : KeyenceValueKind::kUnderRange);
    case LaserStatus::kError:
      return En1SpecialField(KeyenceValueKind::kError);
  }
  return En1SpecialField(KeyenceValueKind::kError);
}

std::optional<SimulatorServer::Reply> KeyenceServer::TakeRequest(Session& s) {
  std::optional<LineSpan> line;
  while ((line = NextLine(s.buffer, 0, true)) && Trimmed(line->text).empty())
    s.buffer.erase(0, line->end);
  if (!line) return std::nullopt;
  const std::string text(Trimmed(line->text));
  s.buffer.erase(0, line->end);
  const std::vector<std::string> f = SplitTrimmedFields(text);
  const std::string& cmd = f[0];
  Reply reply;
  reply.error_bytes = EncodeKeyenceError(cmd.substr(0, 2), options_.error_code);
  if (cmd == "M0" && f.size() == 1) {
    ++measurements_;
    std::string out = "M0";
    for (int id = 1; id <= options_.sensor_count; ++id) out += "," + Field(provider_(id));
    reply.bytes = out + "\r\n";
  } else if (cmd == "MS" && f.size() == 1) {
    ++measurements_;
    std::string out = "MS";
    for (int id = 1; id <= options_.sensor_count; ++id) {
      const LaserReading r = provider_(id);
      out += std::string(",") + (r.status == LaserStatus::kOk ? "00" : "01") + "," + Field(r);
    }
    reply.bytes = out + "\r\n";
  } else if ((cmd == "SR" && f.size() == 3) || (cmd == "SW" && f.size() == 4)) {
    int id = -1, no = -1;
    if (!ToInt(f[1], id) || !ToInt(f[2], no) || no < 0 || no > 999) {
      reply.bytes = EncodeKeyenceError(cmd, 255);
    } else if (id < 0 || id > options_.sensor_count) {
      reply.bytes = EncodeKeyenceError(cmd, 22);
    } else {
      char head[32];
      std::snprintf(head, sizeof(head), "%s,%02d,%03d", cmd.c_str(), id, no);
      if (cmd == "SW") {
        settings_[{id, no}] = f[3];
        reply.bytes = std::string(head) + "\r\n";
      } else {
        auto it = settings_.find({id, no});
        reply.bytes = std::string(head) + "," +
                      (it == settings_.end() ? std::string("+000000000") : it->second) + "\r\n";
      }
    }
  } else {
    reply.bytes = EncodeKeyenceError(cmd.substr(0, 2), 255);
  }
  emit requestHandled(QString::fromStdString(text));
  return reply;
}

}  // namespace drillcal::devices::sim
