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

void KeyenceServer::InjectSpecialValue(KeyenceValueKind kind, int sensor_id) {
  if (kind == KeyenceValueKind::kValue) {
    injected_fields_.erase(sensor_id);
  } else {
    injected_fields_[sensor_id] = En1SpecialField(kind);
  }
}

void KeyenceServer::InjectRawValue(std::string field, int sensor_id) {
  if (field.empty()) {
    injected_fields_.erase(sensor_id);
  } else {
    injected_fields_[sensor_id] = std::move(field);
  }
}

void KeyenceServer::ClearInjections() {
  injected_fields_.clear();
  injected_error_.reset();
  injected_decimal_field_.clear();
}

std::optional<std::string> KeyenceServer::TakeInjectedError(const std::string& command) {
  if (!injected_error_ || injected_error_->count == 0) return std::nullopt;
  if (!injected_error_->command.empty() && injected_error_->command != command) return std::nullopt;
  if (injected_error_->count > 0) --injected_error_->count;
  return EncodeKeyenceError(command.substr(0, 2), injected_error_->code);
}

std::string KeyenceServer::Field(int sensor_id, const LaserReading& r) const {
  auto it = injected_fields_.find(sensor_id);
  if (it == injected_fields_.end()) it = injected_fields_.find(0);
  if (it != injected_fields_.end()) return it->second;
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
  if (auto injected = TakeInjectedError(cmd)) {
    reply.bytes = *injected;
  } else if (cmd == "M0" && f.size() == 1) {
    ++measurements_;
    std::string out = "M0";
    for (int id = 1; id <= options_.sensor_count; ++id) out += "," + Field(id, provider_(id));
    reply.bytes = out + "\r\n";
  } else if (cmd == "MS" && f.size() == 1) {
    ++measurements_;
    std::string out = "MS";
    for (int id = 1; id <= options_.sensor_count; ++id) {
      const LaserReading r = provider_(id);
      out += std::string(",") + (r.status == LaserStatus::kOk ? "00" : "01") + "," + Field(id, r);
    }
    reply.bytes = out + "\r\n";
  } else if (cmd == "FR" && f.size() == 3) {
    ++decimal_queries_;
    int id = -1, no = -1;
    if (!ToInt(f[1], id) || !ToInt(f[2], no) || no < 0 || no > 999) {
      reply.bytes = EncodeKeyenceError(cmd, 255);
    } else if (id < 1 || id > options_.sensor_count) {
      reply.bytes = EncodeKeyenceError(cmd, 22);  // the DL-EN1 itself (00) has no value
    } else if (!injected_decimal_field_.empty()) {
      char head[32];
      std::snprintf(head, sizeof(head), "FR,%02d,%03d,", id, no);
      reply.bytes = head + injected_decimal_field_ + "\r\n";
    } else {
      reply.bytes = EncodeKeyenceDecimalReply(id, no, options_.format.decimal_places);
    }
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
