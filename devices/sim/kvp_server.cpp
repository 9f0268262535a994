#include "devices/sim/kvp_server.h"

#include "devices/common/line_reader.h"
#include "devices/robot/krl_value.h"
#include "devices/robot/kvp_codec.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace drillcal::devices::sim {
namespace {

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool LooksReal(const std::string& text) {
  return text.find_first_of(".Ee") != std::string::npos && ParseKrlReal(text).ok();
}

std::string ControllerReal(double v) {
  const float f = static_cast<float>(v);
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.9G", static_cast<double>(f == 0.0f ? 0.0f : f));
  std::string s = buf;
  if (s.find_first_of(".E") == std::string::npos) s += ".0";
  return s;
}

std::optional<std::pair<std::string, std::string>> SplitComponent(const std::string& name) {
  const size_t dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 >= name.size()) return std::nullopt;
  return std::make_pair(name.substr(0, dot), name.substr(dot + 1));
}

// An INT in [lo, hi] ("50", "+50", " 7 "), printed as the controller does ("50"); nullopt else.
std::optional<std::string> IntInRange(const std::string& text, int lo, int hi) {
  std::string_view t = Trimmed(text);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  int v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size() || v < lo || v > hi)
    return std::nullopt;
  return std::to_string(v);
}

constexpr const char* kZeroFrame = "{FRAME: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0}";

}  // namespace

KukaVarProxyServer::KukaVarProxyServer(QObject* parent) : KukaVarProxyServer(Options{}, parent) {}

KukaVarProxyServer::KukaVarProxyServer(Options options, QObject* parent) : SimulatorServer(parent) {
  SetOptions(options);
}

void KukaVarProxyServer::SetOptions(const Options& options) {
  options_ = options;
  SetMaxClients(options.max_clients);
  SetIdleTimeoutMs(options.idle_timeout_ms);
}

std::string KukaVarProxyServer::FormatKrlDate(const QDateTime& t) {
  const QDate d = t.date();
  const QTime h = t.time();
  return "{DATE: CSEC " + std::to_string(h.msec() / 10) + ", SEC " + std::to_string(h.second()) +
         ", MIN " + std::to_string(h.minute()) + ", HOUR " + std::to_string(h.hour()) + ", DAY " +
         std::to_string(d.day()) + ", MONTH " + std::to_string(d.month()) + ", YEAR " +
         std::to_string(d.year()) + "}";
}

void KukaVarProxyServer::DeclareKrcSystemVariables(const std::string& robot_name) {
  auto declare = [this](const std::string& name, const std::string& value) {
    if (!Variable(name)) SetVariable(name, value);
  };
  // The controller state (enums with '#', BOOL as TRUE/FALSE, INT without a decimal point).
  declare("$MODE_OP", "#T1");
  declare("$OV_PRO", "100");
  declare("$PRO_STATE1", "#P_FREE");
  declare("$PERI_RDY", "TRUE");
  declare("$ROBNAME[]", "\"" + robot_name + "\"");
  declare("$BASE", kZeroFrame);
  declare("$TOOL", kZeroFrame);
  // The KUKA home position (no kinematics here: $AXIS_ACT does not follow $POS_ACT).
  declare("$AXIS_ACT",
          "{E6AXIS: A1 0.0, A2 -90.0, A3 90.0, A4 0.0, A5 0.0, A6 0.0, E1 0.0, E2 0.0, E3 0.0, E4 "
          "0.0, E5 0.0, E6 0.0}");
  declare("$POS_ACT",
          "{E6POS: X 1000.0, Y 0.0, Z 1000.0, A 0.0, B 90.0, C 0.0, S 2, T 10, E1 0.0, E2 0.0, E3 "
          "0.0, E4 0.0, E5 0.0, E6 0.0}");
  // $config.dat: DECL FRAME BASE_DATA[32], TOOL_DATA[16]; DECL CHAR BASE_NAME[32,24], TOOL_NAME.
  for (int n = 1; n <= 32; ++n) {
    declare("BASE_DATA[" + std::to_string(n) + "]", kZeroFrame);
    declare("BASE_NAME[" + std::to_string(n) + ",]", "\" \"");
  }
  for (int n = 1; n <= 16; ++n) {
    declare("TOOL_DATA[" + std::to_string(n) + "]", kZeroFrame);
    declare("TOOL_NAME[" + std::to_string(n) + ",]", "\" \"");
  }
  AddReadHook([](const std::string& name) -> std::optional<std::string> {
    if (name == "$DATE") return FormatKrlDate(QDateTime::currentDateTime());
    return std::nullopt;
  });
  // $BASE and $TOOL are set by the robot program (BAS, $BASE = ...), not through KVP.
  for (const char* v : {"$POS_ACT", "$AXIS_ACT", "$MODE_OP", "$PRO_STATE1", "$PERI_RDY",
                        "$ROBNAME[]", "$DATE", "$BASE", "$TOOL"})
    SetReadOnly(v);
  SetWriteCheck("$OV_PRO", [](const std::string& v) { return IntInRange(v, 0, 100); });
}

void KukaVarProxyServer::SetWriteCheck(const std::string& name, WriteCheck check) {
  if (check) {
    write_checks_[Upper(name)] = std::move(check);
  } else {
    write_checks_.erase(Upper(name));
  }
}

void KukaVarProxyServer::InjectReplyFault(KvpReplyFault fault, int count) {
  reply_fault_ = fault;
  reply_fault_count_ = count;
}

std::string KukaVarProxyServer::NormaliseValue(const std::string& value) {
  const std::string_view t = Trimmed(value);
  if (!t.empty() && t.front() == '{') {
    auto s = ParseKrlStruct(t);
    if (!s.ok()) return std::string(t);
    for (auto& f : s->fields) {
      if (!f.text.empty() && f.text.front() == '{') {
        f.text = NormaliseValue(f.text);
      } else if (LooksReal(f.text)) {
        f.text = ControllerReal(*ParseKrlReal(f.text));
      }
    }
    return FormatKrlStruct(*s);
  }
  const std::string plain(t);
  if (LooksReal(plain)) return ControllerReal(*ParseKrlReal(plain));
  return plain;
}

void KukaVarProxyServer::SetVariable(const std::string& name, const std::string& value) {
  store_[Upper(name)] = value;
}

std::optional<std::string> KukaVarProxyServer::Variable(const std::string& name) const {
  auto it = store_.find(Upper(name));
  if (it == store_.end()) return std::nullopt;
  return it->second;
}

void KukaVarProxyServer::SetReadOnly(const std::string& name, bool read_only) {
  if (read_only) {
    read_only_.insert(Upper(name));
  } else {
    read_only_.erase(Upper(name));
  }
}

std::optional<std::string> KukaVarProxyServer::Lookup(const std::string& name) {
  for (const auto& hook : read_hooks_) {
    if (auto v = hook(name)) return v;
  }
  if (auto it = store_.find(name); it != store_.end()) return it->second;
  if (auto parts = SplitComponent(name)) {
    if (auto base = Lookup(parts->first)) {
      auto s = ParseKrlStruct(*base);
      if (s.ok()) {
        if (const KrlField* f = s->Find(parts->second)) return f->text;
      }
    }
  }
  return std::nullopt;
}

std::string KukaVarProxyServer::Read(const std::string& name) {
  ++reads_;
  if (name == "PING") return "PONG";
  return Lookup(name).value_or("");
}

bool KukaVarProxyServer::Write(const std::string& name, const std::string& value,
                               std::string& stored) {
  ++writes_;
  const auto parts = SplitComponent(name);
  if (read_only_.count(name) || (parts && read_only_.count(parts->first))) return false;
  if (parts && write_checks_.count(parts->first)) return false;  // a checked value is no struct
  if (auto check = write_checks_.find(name); check != write_checks_.end()) {
    auto it = store_.find(name);
    auto accepted = check->second(value);
    if (it == store_.end() || !accepted) return false;
    it->second = stored = *accepted;
    for (const auto& hook : write_hooks_) hook(name, stored);
    return true;
  }
  auto it = store_.find(name);
  if (it != store_.end()) {
    const std::string_view old_text = Trimmed(it->second);
    const std::string_view new_text = Trimmed(value);
    const bool old_struct = !old_text.empty() && old_text.front() == '{';
    const bool new_struct = !new_text.empty() && new_text.front() == '{';
    if (old_struct != new_struct) return false;  // type mismatch
    if (old_struct) {
      auto old_s = ParseKrlStruct(old_text);
      auto new_s = ParseKrlStruct(new_text);
      if (!old_s.ok() || !new_s.ok()) return false;
      for (const auto& f : new_s->fields) {
        bool found = false;
        for (auto& g : old_s->fields) {
          if (g.name == f.name) {
            g.text = f.text;
            found = true;
          }
        }
        if (!found) return false;  // no such component
      }
      stored = NormaliseValue(FormatKrlStruct(*old_s));
    } else {
      if (new_text.empty()) return false;
      stored = NormaliseValue(std::string(new_text));
    }
    it->second = stored;
  } else if (parts && store_.count(parts->first)) {
    auto base = ParseKrlStruct(store_[parts->first]);
    if (!base.ok()) return false;
    bool found = false;
    for (auto& g : base->fields) {
      if (g.name == parts->second) {
        g.text = std::string(Trimmed(value));
        found = true;
      }
    }
    if (!found || Trimmed(value).empty()) return false;
    const std::string whole = NormaliseValue(FormatKrlStruct(*base));
    store_[parts->first] = whole;
    stored = NormaliseValue(std::string(Trimmed(value)));
  } else {
    return false;  // undeclared variable
  }
  for (const auto& hook : write_hooks_) hook(name, stored);
  return true;
}

std::string KukaVarProxyServer::Spoil(std::string bytes) {
  if (reply_fault_ == KvpReplyFault::kNone || reply_fault_count_ == 0 || bytes.size() < 10)
    return bytes;
  if (reply_fault_count_ > 0) --reply_fault_count_;
  switch (reply_fault_) {
    case KvpReplyFault::kWrongId:
      bytes[1] = static_cast<char>(bytes[1] ^ 0x5A);
      break;
    case KvpReplyFault::kBadLength:
      bytes[2] = static_cast<char>(0x7F);
      break;
    case KvpReplyFault::kBadTail:
      bytes.replace(bytes.size() - 3, 3, std::string("\x00\x07\x05", 3));
      break;
    case KvpReplyFault::kTruncated:
      bytes.resize(bytes.size() - 3);
      break;
    case KvpReplyFault::kNone:
      break;
  }
  return bytes;
}

std::optional<SimulatorServer::Reply> KukaVarProxyServer::TakeRequest(Session& s) {
  auto d = DecodeKvpRequest(s.buffer);
  if (!d.complete()) {
    if (s.buffer.empty()) return std::nullopt;
    ++split_requests_;
    if (options_.reassemble_split_requests) return std::nullopt;
    // The original proxy parses what one read returned: the rest of the request would be taken
    // for a new one, so it loses the client instead.
    s.buffer.clear();
    Reply drop;
    drop.close_after = true;
    drop.faultable = false;
    return drop;
  }
  s.buffer.erase(0, d.consumed);
  Reply reply;
  if (!d.result->ok()) {
    // The real proxy cannot resynchronise either: it drops the client.
    reply.bytes = reply.error_bytes = "";
    reply.close_after = true;
    reply.faultable = false;
    return reply;
  }
  const KvpRequest& req = d.result->value();
  const std::string name = Upper(req.name);
  KvpReply out;
  out.id = req.id;
  out.function = static_cast<uint8_t>(req.function);
  if (req.function == KvpFunction::kRead) {
    out.value = Read(name);
    out.status = 1;
  } else {
    std::string stored;
    const bool ok = Write(name, req.value, stored);
    out.value = ok ? req.value : "";
    out.status = ok ? 1 : 0;
  }
  out.length = options_.reply_length;
  KvpReply failed = out;
  failed.value.clear();
  failed.status = 0;
  if (options_.zero_failure_tail) {
    failed.tail_lo = 0;
    if (!out.ok()) out.tail_lo = 0;
  }
  reply.bytes = Spoil(EncodeKvpReply(out));
  reply.error_bytes = EncodeKvpReply(failed);
  emit requestHandled(
      QString::fromStdString((req.function == KvpFunction::kRead ? "read " : "write ") + name));
  return reply;
}

}  // namespace drillcal::devices::sim
