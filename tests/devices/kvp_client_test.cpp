#include "devices/robot/kvp_client.h"

#include "devices/common/device_error.h"
#include "devices/sim/kvp_server.h"
#include "tests/devices/fault_matrix.h"
#include "tests/devices/test_util.h"

#include <QTcpServer>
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
