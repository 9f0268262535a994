#include "devices/sim/kvp_server.h"

#include "devices/common/line_reader.h"
#include "devices/robot/krl_value.h"
#include "devices/robot/kvp_codec.h"

#include <cctype>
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

}  // namespace

KukaVarProxyServer::KukaVarProxyServer(QObject* parent) : SimulatorServer(parent) {
  SetMaxClients(10);
  SetIdleTimeoutMs(30000);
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

std::optional<SimulatorServer::Reply> KukaVarProxyServer::TakeRequest(Session& s) {
  auto d = DecodeKvpRequest(s.buffer);
  if (!d.complete()) {
    if (!s.buffer.empty()) ++split_requests_;
    return std::nullopt;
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
  reply.bytes = EncodeKvpReply(out);
  KvpReply failed = out;
  failed.value.clear();
  failed.status = 0;
  reply.error_bytes = EncodeKvpReply(failed);
  emit requestHandled(
      QString::fromStdString((req.function == KvpFunction::kRead ? "read " : "write ") + name));
  return reply;
}

}  // namespace drillcal::devices::sim
