#include "devices/robot/kvp_client.h"

#include "core/common/format.h"
#include "core/common/text.h"
#include "devices/robot/krl_value.h"

namespace drillcal::devices {
namespace {

ChannelOptions KvpChannelOptions(const KvpClientOptions& o) {
  ChannelOptions c;
  c.device = DRILLCAL_TEXT("KUKA controller");
  c.source = ErrorSource::kRobot;
  c.check_connection = DRILLCAL_TEXT(
      "check the network cable and the controller's IP address, that KUKAVARPROXY runs on the "
      "controller and that "
      "its port (7000) is open in the controller's NAT settings");
  c.check_timeout = DRILLCAL_TEXT(
      "check that the address and port are the controller's (another device may listen there "
      "without answering KUKAVARPROXY requests), that KUKAVARPROXY is still running on the "
      "controller and the network is not overloaded");
  c.check_garbage = DRILLCAL_TEXT("check that the address and port belong to KUKAVARPROXY");
  c.default_timeout_ms = o.timeout_ms;
  return c;
}

}  // namespace

KukaVarProxyClient::KukaVarProxyClient(HostPort endpoint, KvpClientOptions options, QObject* parent)
    : QObject(parent),
      options_(options),
      channel_(std::move(endpoint), KvpChannelOptions(options), this) {
  keepalive_.setSingleShot(true);
  connect(&keepalive_, &QTimer::timeout, this, &KukaVarProxyClient::OnKeepalive);
}

void KukaVarProxyClient::OnKeepalive() {
  // Only an open connection is kept alive: a PING never opens one (nor takes a client slot).
  if (!channel_.IsConnected()) return;
  ++keepalives_sent_;
  // The answer is not needed: a failed PING drops the connection and the next request reopens it.
  (void)Exchange(KvpRequest{0, KvpFunction::kRead, "PING", ""}, Deadline());
}

Pending<std::string> KukaVarProxyClient::Read(const std::string& name, QDeadlineTimer deadline) {
  return Exchange(KvpRequest{0, KvpFunction::kRead, name, ""}, deadline);
}

Pending<std::string> KukaVarProxyClient::Write(const std::string& name, const std::string& value,
                                               QDeadlineTimer deadline) {
  return Exchange(KvpRequest{0, KvpFunction::kWrite, name, value}, deadline);
}

Pending<std::string> KukaVarProxyClient::Exchange(KvpRequest request, QDeadlineTimer deadline) {
  const bool is_write = request.function == KvpFunction::kWrite;
  const std::string what = (is_write ? "writing " : "reading ") + request.name;
  if (!IsValidKrlVariableName(request.name)) {
    return Pending<std::string>::Ready(MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("'%s' is not a KRL variable name (e.g. $POS_ACT, BASE_DATA[3])"),
               request.name.c_str())));
  }
  if (is_write && request.value.empty()) {
    return Pending<std::string>::Ready(MakeError(
        ErrorCode::kInvalidArgument,
        Format(DRILLCAL_TEXT("an empty value cannot be written to %s"), request.name.c_str())));
  }
  request.id = next_id_++;
  if (options_.keepalive_ms > 0) keepalive_.start(options_.keepalive_ms);
  auto bytes = EncodeKvpRequest(request);
  if (!bytes.ok()) return Pending<std::string>::Ready(bytes.error());
  const uint16_t id = request.id;
  const KvpFunction fn = request.function;
  std::function<Decoded<std::string>(std::string_view)> decode = [id, fn, is_write](
                                                                     std::string_view received) {
    Decoded<KvpReply> d = DecodeKvpReply(received, id, fn);
    if (!d.complete()) return Decoded<std::string>::More();
    if (!d.result->ok()) return Decoded<std::string>::Fail(d.result->error(), d.consumed);
    const KvpReply& r = d.result->value();
    if (!r.ok()) {
      return Decoded<std::string>::Done(
          MakeError(
              ErrorCode::kDevice,
              is_write
                  ? DRILLCAL_TEXT("the controller refused the write (status 0): the variable does "
                                  "not exist, is write-protected (e.g. $POS_ACT, $MODE_OP, $BASE "
                                  "outside a program) or the value does not fit its type or range "
                                  "(e.g. $OV_PRO 0..100); check the name and the value")
                  : DRILLCAL_TEXT("the controller reported a failed read (status 0); check the "
                                  "variable name")),
          d.consumed);
    }
    if (!is_write && r.value.empty()) {
      return Decoded<std::string>::Done(
          MakeError(ErrorCode::kNotFound,
                    DRILLCAL_TEXT("the controller returned an empty value: the variable does not "
                                  "exist, is not declared GLOBAL or its name is misspelt; check "
                                  "the name in the robot program's .dat file")),
          d.consumed);
    }
    return Decoded<std::string>::Done(r.value, d.consumed);
  };
  return channel_.Exchange<std::string>(std::move(*bytes), std::move(decode), what, deadline);
}

}  // namespace drillcal::devices
