#include "devices/robot/kvp_client.h"

#include "devices/common/device_error.h"
#include "devices/sim/kvp_server.h"
#include "tests/devices/fault_matrix.h"
#include "tests/devices/test_util.h"

#include <QTcpServer>
#include <QTcpSocket>
#include <catch2/catch.hpp>

using namespace drillcal;
using namespace drillcal::devices;
using namespace drillcal::devices::sim;
using namespace drillcal::devices::test;

namespace {

struct Rig {
  KukaVarProxyServer server;
  std::unique_ptr<KukaVarProxyClient> client;
  explicit Rig(int timeout_ms = 1000) {
    App();
    auto port = server.Listen();
    REQUIRE(port.ok());
    server.SetVariable("$POS_ACT",
                       "{E6POS: X 284.994965, Y -694.390015, Z 41.2502708, A 131.432007, B "
                       "-0.0190000087, C 179.994003, "
                       "S 2, T 10, E1 0.0, E2 0.0, E3 0.0, E4 0.0, E5 0.0, E6 0.0}");
    server.SetReadOnly("$POS_ACT");
    server.SetVariable("BASE_DATA[3]", "{FRAME: X 0.0, Y 0.0, Z 0.0, A 0.0, B 0.0, C 0.0}");
    server.SetVariable("COUNTER", "0");
    client = std::make_unique<KukaVarProxyClient>(HostPort{"127.0.0.1", *port},
                                                  KvpClientOptions{timeout_ms});
  }
};

}  // namespace

TEST_CASE("KUKAVARPROXY client reads, writes, pings and reads components against the simulator") {
  Rig rig;
  auto pos = Await(rig.client->Read("$POS_ACT"));
  REQUIRE(pos.ok());
  CHECK(pos->rfind("{E6POS: X 284.994965", 0) == 0);
  auto x = Await(rig.client->Read("$pos_act.x"));
  REQUIRE(x.ok());
  CHECK(*x == "284.994965");
  auto pong = Await(rig.client->Read("PING"));
  REQUIRE(pong.ok());
  CHECK(*pong == "PONG");
  auto echo = Await(rig.client->Write("BASE_DATA[3]", "{X 2700.0,Y -500.0,Z -656.0}"));
  REQUIRE(echo.ok());
  CHECK(*echo == "{X 2700.0,Y -500.0,Z -656.0}");
  auto back = Await(rig.client->Read("BASE_DATA[3]"));
  REQUIRE(back.ok());
  CHECK(*back == "{FRAME: X 2700.0, Y -500.0, Z -656.0, A 0.0, B 0.0, C 0.0}");
  CHECK(rig.client->channel().connection_count() == 1);  // one connection for everything
  // Each request went out in one write (the real proxy does not reassemble split requests),
  // also a 20 kB one.
  REQUIRE(Await(rig.client->Write("BASE_DATA[3]", "{X 1.0,Y 2.0,Z 3.0,A 0.0,B 0.0,C 0.0" +
                                                      std::string(20000, ' ') + "}"))
              .ok());
  CHECK(rig.server.split_requests() == 0);
}

TEST_CASE("KUKAVARPROXY client turns an empty value and a refused write into errors") {
  Rig rig;
  auto unknown = Await(rig.client->Read("NO_SUCH_VAR"));
  REQUIRE_FALSE(unknown.ok());
  CHECK(unknown.error().code == ErrorCode::kNotFound);
  CHECK(unknown.error().message.find("KUKA controller 127.0.0.1:") == 0);
  CHECK(unknown.error().message.find("reading NO_SUCH_VAR") != std::string::npos);
  CHECK(unknown.error().message.find("does not exist") != std::string::npos);
  auto ro = Await(rig.client->Write("$POS_ACT", "{X 0.0}"));
  REQUIRE_FALSE(ro.ok());
  CHECK(ro.error().code == ErrorCode::kDevice);
  CHECK(ro.error().message.find("write-protected") != std::string::npos);
  auto bad = Await(rig.client->Read("A;B"));
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().code == ErrorCode::kInvalidArgument);
  auto empty = Await(rig.client->Write("COUNTER", ""));
  CHECK(empty.error().code == ErrorCode::kInvalidArgument);
  // Errors are single sentences on one line.
  CHECK(unknown.error().message.find('\n') == std::string::npos);
  CHECK(rig.client->channel().connection_count() == 1);  // error replies keep the connection
}

TEST_CASE("KUKAVARPROXY client reads replies longer than 255 bytes") {
  Rig rig;
  std::string longv = "\"";
  while (longv.size() < 3000) longv += "abcdefghij";
  longv += "\"";
  rig.server.SetVariable("LONG_TEXT", longv);
  auto v = Await(rig.client->Read("LONG_TEXT"));
  REQUIRE(v.ok());
  CHECK(*v == longv);
  rig.server.faults().Set({FaultKind::kSlowPartial, 0, -1, 0, 97, 1});
  auto slow = Await(rig.client->Read("LONG_TEXT"));
  REQUIRE(slow.ok());
  CHECK(*slow == longv);
}

TEST_CASE("KUKAVARPROXY client survives every injected fault within its timeout") {
  const int timeout = 1000;
  const std::vector<FaultCase> cases =
      FaultMatrix({.long_delay_ms = 3000, .in_time = {16, 2}, .too_slow = {1, 100}});
  for (const auto& c : cases) {
    SECTION(c.name) {
      Rig rig(timeout);
      // One good exchange first, so the fault hits an established connection.
      REQUIRE(Await(rig.client->Read("$POS_ACT.X")).ok());
      rig.server.faults().Set(c.plan);
      qint64 ms = 0;
      auto r = AwaitTimed(rig.client->Read("$POS_ACT"), ms);
      INFO(c.name << ": " << (r.ok() ? *r : r.error().message));
      CheckFaultOutcome(c, r, ms, timeout, "KUKA controller");
      if (!c.ok && !r.ok()) CHECK(r.error().message.find("check") != std::string::npos);
      if (c.ok && r.ok()) CHECK(r->rfind("{E6POS:", 0) == 0);
      // The next call works again (on a new connection if the old one could not be trusted).
      auto after = Await(rig.client->Read("$POS_ACT.Y"));
      REQUIRE(after.ok());
      CHECK(*after == "-694.390015");
      CHECK(rig.server.faults().injected() == 1);
    }
  }
}

TEST_CASE("KUKAVARPROXY client queues concurrent calls and keeps every deadline") {
  Rig rig(2000);
  rig.server.faults().Set({FaultKind::kDelay, 0, 1, 200});
  auto a = rig.client->Read("$POS_ACT.X");
  auto b = rig.client->Read("$POS_ACT.Y");
  auto c = rig.client->Write("COUNTER", "5");
  auto rc = Await(c);
  REQUIRE(Await(a).ok());
  REQUIRE(Await(b).ok());
  REQUIRE(rc.ok());
  CHECK(*Await(a) == "284.994965");
  CHECK(*Await(b) == "-694.390015");
  CHECK(*rig.server.Variable("COUNTER") == "5");
  // A stalled first request makes the queued one fail at its own deadline, not later.
  rig.server.faults().Set({FaultKind::kDelay, 0, 1, 5000});
  QElapsedTimer t;
  t.start();
  auto first = rig.client->Read("$POS_ACT.X", 300);
  auto second = rig.client->Read("$POS_ACT.Y", 500);
  auto r1 = Await(first);
  auto r2 = Await(second);
  CHECK(t.elapsed() <= 500 + kTimeoutSlackMs);
  REQUIRE_FALSE(r1.ok());
  CHECK(r1.error().code == ErrorCode::kTimeout);
  // The second was sent on a fresh connection after the first timed out, or timed out itself.
  if (!r2.ok()) CHECK(r2.error().code == ErrorCode::kTimeout);
  REQUIRE(Await(rig.client->Read("$POS_ACT.Z")).ok());
}

TEST_CASE("KUKAVARPROXY client reconnects after the controller drops an idle client") {
  Rig rig;
  rig.server.SetIdleTimeoutMs(100);
  REQUIRE(Await(rig.client->Read("$POS_ACT.X")).ok());
  REQUIRE(WaitUntil([&] { return rig.server.open_sessions() == 0; }));
  REQUIRE(WaitUntil([&] { return !rig.client->channel().IsConnected(); }));
  auto again = Await(rig.client->Read("$POS_ACT.X"));
  REQUIRE(again.ok());
  CHECK(rig.client->channel().connection_count() == 2);
}

TEST_CASE("KUKAVARPROXY client resends once when a used connection turns out to be closed") {
  Rig rig;
  REQUIRE(Await(rig.client->Read("$POS_ACT.X")).ok());
  // The controller drops the client; the client has not noticed yet when it sends the next request.
  rig.server.DropSessions();
  auto r = Await(rig.client->Read("$POS_ACT.Y"));
  REQUIRE(r.ok());
  CHECK(*r == "-694.390015");
  CHECK(rig.client->channel().connection_count() == 2);
  // A fresh connection that is closed is not retried: the error is reported.
  rig.server.faults().Set({FaultKind::kDropMidReply, 0, -1});
  rig.server.DropSessions();
  auto lost = Await(rig.client->Read("$POS_ACT.Z"));
  REQUIRE_FALSE(lost.ok());
  CHECK(lost.error().code == ErrorCode::kDevice);
}

TEST_CASE("KUKAVARPROXY simulator allows ten clients, the eleventh gets a clear error") {
  Rig rig;
  std::vector<std::unique_ptr<KukaVarProxyClient>> clients;
  for (int i = 0; i < 10; ++i) {
    clients.push_back(std::make_unique<KukaVarProxyClient>(HostPort{"127.0.0.1", rig.server.port()},
                                                           KvpClientOptions{1000}));
    REQUIRE(Await(clients.back()->Read("PING")).ok());
  }
  // rig.client is the eleventh.
  auto r = Await(rig.client->Read("PING"));
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kDevice);
  clients.pop_back();
  REQUIRE(WaitUntil([&] { return rig.server.open_sessions() == 9; }));
  CHECK(Await(rig.client->Read("PING")).ok());
}

TEST_CASE("KUKAVARPROXY client reports a refused connection at once, naming what to check") {
  App();
  uint16_t port = 0;
  {
    QTcpServer probe;
    REQUIRE(probe.listen(QHostAddress::LocalHost, 0));
    port = probe.serverPort();
  }
  KukaVarProxyClient client(HostPort{"127.0.0.1", port}, KvpClientOptions{2000});
  qint64 ms = 0;
  auto r = AwaitTimed(client.Read("$POS_ACT"), ms);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kDevice);
  CHECK(r.error().message.find("KUKAVARPROXY") != std::string::npos);
  CHECK(r.error().message.find("7000") != std::string::npos);
  CHECK(ms < 2000);
  // An address where nothing answers (or something else answers: some sandboxes intercept
  // outgoing connections) fails within the deadline.
  KukaVarProxyClient far(HostPort{"10.255.255.1", 7000}, KvpClientOptions{300});
  auto t = AwaitTimed(far.Read("$POS_ACT"), ms);
  REQUIRE_FALSE(t.ok());
  INFO(t.error().message);
  CHECK(IsDeviceError(t.error()));
  CHECK(ms <= 300 + kTimeoutSlackMs);
}

TEST_CASE("KUKAVARPROXY client works with both reply lengths and both failure tails") {
  for (auto length : {KvpReplyLength::kCountsTail, KvpReplyLength::kWithoutTail}) {
    for (bool zero_tail : {false, true}) {
      INFO("tail counted " << (length == KvpReplyLength::kCountsTail) << ", failure tail "
                           << (zero_tail ? "00 00 00" : "00 01 00"));
      Rig rig;
      KukaVarProxyServer::Options o;
      o.reply_length = length;
      o.zero_failure_tail = zero_tail;
      rig.server.SetOptions(o);
      auto x = Await(rig.client->Read("$POS_ACT.X"));
      REQUIRE(x.ok());
      CHECK(*x == "284.994965");
      auto w = Await(rig.client->Write("COUNTER", "7"));
      REQUIRE(w.ok());
      CHECK(*w == "7");
      auto ro = Await(rig.client->Write("$POS_ACT", "{X 0.0}"));
      REQUIRE_FALSE(ro.ok());
      CHECK(ro.error().code == ErrorCode::kDevice);
      CHECK(ro.error().message.find("refused the write") != std::string::npos);
      auto unknown = Await(rig.client->Read("NO_SUCH_VAR"));
      REQUIRE_FALSE(unknown.ok());
      CHECK(unknown.error().code == ErrorCode::kNotFound);
      // The injected error reply uses the same variant.
      rig.server.faults().Set({FaultKind::kErrorReply, 0, 1});
      auto failed = Await(rig.client->Read("$POS_ACT.Y"));
      REQUIRE_FALSE(failed.ok());
      CHECK(failed.error().code == ErrorCode::kDevice);
      CHECK(Await(rig.client->Read("$POS_ACT.Y")).ok());
      CHECK(rig.client->channel().connection_count() == 1);  // nothing was taken for garbage
    }
  }
}

TEST_CASE("KUKAVARPROXY client reports malformed replies clearly and recovers") {
  struct Case {
    KvpReplyFault fault;
    ErrorCode code;
    const char* text;
  };
  const int timeout = 600;
  for (const Case& c : {Case{KvpReplyFault::kWrongId, ErrorCode::kParse, "message id"},
                        Case{KvpReplyFault::kBadLength, ErrorCode::kParse, "message length"},
                        Case{KvpReplyFault::kBadTail, ErrorCode::kParse, "reply tail 00 07 05"},
                        Case{KvpReplyFault::kTruncated, ErrorCode::kTimeout, "check"}}) {
    INFO(static_cast<int>(c.fault));
    Rig rig(timeout);
    REQUIRE(Await(rig.client->Read("$POS_ACT.X")).ok());
    rig.server.InjectReplyFault(c.fault, 1);
    qint64 ms = 0;
    auto r = AwaitTimed(rig.client->Read("$POS_ACT.X"), ms);
    REQUIRE_FALSE(r.ok());
    INFO(r.error().message);
    CHECK(r.error().code == c.code);
    CHECK(r.error().message.find(c.text) != std::string::npos);
    CHECK(r.error().message.find("KUKA controller") == 0);
    CHECK(ms <= timeout + kTimeoutSlackMs);
    // The connection that carried a malformed reply is not trusted: the next call reconnects.
    auto after = Await(rig.client->Read("$POS_ACT.Y"));
    REQUIRE(after.ok());
    CHECK(*after == "-694.390015");
    CHECK(rig.client->channel().connection_count() == 2);
  }
}

namespace {

// A raw TCP peer for framing tests: sends bytes as given and decodes replies in order.
struct RawPeer {
  QTcpSocket socket;
  std::string received;
  explicit RawPeer(uint16_t port) {
    socket.connectToHost(QHostAddress::LocalHost, port);
    REQUIRE(socket.waitForConnected(3000));
  }
  void Send(const std::string& bytes) {
    socket.write(bytes.data(), static_cast<qint64>(bytes.size()));
    socket.flush();
    // Let the server see these bytes on their own before anything else is sent.
    WaitUntil([] { return false; }, 40);
  }
  // Waits for the reply to request `id` (the next one in the stream).
  Result<KvpReply> Next(uint16_t id, KvpFunction fn) {
    Decoded<KvpReply> d;
    WaitUntil(
        [&] {
          const QByteArray b = socket.readAll();
          received.append(b.constData(), static_cast<size_t>(b.size()));
          d = DecodeKvpReply(received, id, fn);
          return d.complete();
        },
        3000);
    if (!d.complete()) return MakeError(ErrorCode::kTimeout, "no reply");
    received.erase(0, d.consumed);
    return *d.result;
  }
};

std::string Request(uint16_t id, const std::string& name, const std::string* value = nullptr) {
  auto r = EncodeKvpRequest(
      {id, value ? KvpFunction::kWrite : KvpFunction::kRead, name, value ? *value : std::string()});
  REQUIRE(r.ok());
  return *r;
}

}  // namespace

TEST_CASE("KUKAVARPROXY simulator answers requests joined in one segment in order") {
  Rig rig;
  RawPeer peer(rig.server.port());
  const std::string five = "5";
  peer.Send(Request(1, "$POS_ACT.X") + Request(2, "COUNTER", &five) + Request(3, "COUNTER") +
            Request(4, "PING") + Request(5, "NO_SUCH_VAR"));
  const auto x = peer.Next(1, KvpFunction::kRead);
  const auto w = peer.Next(2, KvpFunction::kWrite);
  const auto c = peer.Next(3, KvpFunction::kRead);
  const auto p = peer.Next(4, KvpFunction::kRead);
  const auto u = peer.Next(5, KvpFunction::kRead);
  REQUIRE(x.ok());
  REQUIRE(w.ok());
  REQUIRE(c.ok());
  REQUIRE(p.ok());
  REQUIRE(u.ok());
  CHECK(x->value == "284.994965");
  CHECK(w->value == "5");
  CHECK(c->value == "5");  // the write before it was applied first
  CHECK(p->value == "PONG");
  CHECK(u->value.empty());
  CHECK(u->ok());
  CHECK(rig.server.split_requests() == 0);
}

TEST_CASE("KUKAVARPROXY simulator reassembles a request split over several segments") {
  Rig rig;
  RawPeer peer(rig.server.port());
  const std::string req = Request(7, "$POS_ACT.Y");
  peer.Send(req.substr(0, 1));
  peer.Send(req.substr(1, 5));
  peer.Send(req.substr(6) + Request(8, "$POS_ACT.X").substr(0, 3));
  peer.Send(Request(8, "$POS_ACT.X").substr(3));
  const auto y = peer.Next(7, KvpFunction::kRead);
  const auto x = peer.Next(8, KvpFunction::kRead);
  REQUIRE(y.ok());
  REQUIRE(x.ok());
  CHECK(y->value == "-694.390015");
  CHECK(x->value == "284.994965");
  CHECK(rig.server.split_requests() >= 3);
  // Like the original proxy (fault option): a split request loses the client; joined requests
  // that arrive complete are still answered.
  KukaVarProxyServer::Options strict;
  strict.reassemble_split_requests = false;
  rig.server.SetOptions(strict);
  RawPeer joined(rig.server.port());
  joined.Send(Request(1, "PING") + Request(2, "PING"));
  CHECK(joined.Next(1, KvpFunction::kRead).ok());
  CHECK(joined.Next(2, KvpFunction::kRead).ok());
  RawPeer split(rig.server.port());
  split.Send(req.substr(0, 5));
  split.Send(req.substr(5));
  CHECK(WaitUntil([&] { return split.socket.state() == QAbstractSocket::UnconnectedState; }, 3000));
  CHECK_FALSE(split.Next(7, KvpFunction::kRead).ok());
  // drillcal's client sends each request in one write, so it works with that proxy too.
  REQUIRE(Await(rig.client->Read("$POS_ACT.X")).ok());
}

TEST_CASE("KUKAVARPROXY client does not notice the proxy dropping it while idle") {
  Rig rig;
  KukaVarProxyServer::Options o;
  o.idle_timeout_ms = 150;  // 30 s on a real proxy
  rig.server.SetOptions(o);
  REQUIRE(Await(rig.client->Read("$POS_ACT.X")).ok());
  for (int round = 0; round < 3; ++round) {
    // Idle past the timeout: the proxy closes the session, the next read and write still work.
    WaitUntil([] { return false; }, 300);
    CHECK(rig.server.open_sessions() == 0);
    auto r = Await(rig.client->Read("$POS_ACT.Y"));
    REQUIRE(r.ok());
    CHECK(*r == "-694.390015");
    REQUIRE(Await(rig.client->Write("COUNTER", std::to_string(round))).ok());
  }
  CHECK(rig.client->channel().connection_count() == 4);
  // With the keep-alive the connection stays open past the idle timeout.
  KvpClientOptions keep;
  keep.timeout_ms = 1000;
  keep.keepalive_ms = 50;
  KukaVarProxyClient kept(HostPort{"127.0.0.1", rig.server.port()}, keep);
  CHECK(kept.keepalives_sent() == 0);
  WaitUntil([] { return false; }, 200);
  CHECK(kept.keepalives_sent() == 0);  // no connection opened just to PING
  REQUIRE(Await(kept.Read("$POS_ACT.X")).ok());
  WaitUntil([] { return false; }, 600);
  CHECK(kept.keepalives_sent() >= 3);
  CHECK(kept.channel().IsConnected());
  REQUIRE(Await(kept.Read("$POS_ACT.X")).ok());
  CHECK(kept.channel().connection_count() == 1);
}
