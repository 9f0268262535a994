#include "devices/laser/keyence_laser.h"

#include "devices/common/line_reader.h"
#include "devices/sim/keyence_server.h"
#include "tests/devices/fault_matrix.h"
#include "tests/devices/test_util.h"

#include <QSocketNotifier>
#include <catch2/catch.hpp>
#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

using namespace drillcal;
using namespace drillcal::devices;
using namespace drillcal::devices::sim;
using namespace drillcal::devices::test;

namespace {

struct En1Rig {
  KeyenceServer server;
  std::unique_ptr<KeyenceDlEn1Laser> laser;
  explicit En1Rig(KeyenceServer::Options so = {}, KeyenceLaserOptions lo = {}) : server(so) {
    App();
    auto port = server.Listen();
    REQUIRE(port.ok());
    laser = std::make_unique<KeyenceDlEn1Laser>(HostPort{"127.0.0.1", *port}, lo);
  }
};

// The far side of a pseudo-terminal pair, answering DL-RS1A commands line by line.
class PtyPeer {
 public:
  explicit PtyPeer(std::function<std::string(const std::string&)> respond)
      : respond_(std::move(respond)) {
    char name[128] = {0};
    REQUIRE(openpty(&master_, &slave_, name, nullptr, nullptr) == 0);
    slave_name_ = name;
    fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
    notifier_ = std::make_unique<QSocketNotifier>(master_, QSocketNotifier::Read);
    QObject::connect(notifier_.get(), &QSocketNotifier::activated, [this] { OnReadable(); });
  }
  ~PtyPeer() {
    notifier_.reset();
    ::close(master_);
    ::close(slave_);
  }
  const std::string& slave_name() const { return slave_name_; }
  int commands() const { return commands_; }

 private:
  void OnReadable() {
    char buf[256];
    const ssize_t n = ::read(master_, buf, sizeof(buf));
    if (n <= 0) return;
    buffer_.append(buf, static_cast<size_t>(n));
    while (auto line = NextLine(buffer_, 0, true)) {
      const std::string text(line->text);
      buffer_.erase(0, line->end);
      if (text.empty()) continue;
      ++commands_;
      const std::string reply = respond_(text);
      if (!reply.empty()) (void)!::write(master_, reply.data(), reply.size());
    }
  }
  std::function<std::string(const std::string&)> respond_;
  int master_ = -1, slave_ = -1;
  std::string slave_name_;
  std::string buffer_;
  std::unique_ptr<QSocketNotifier> notifier_;
  int commands_ = 0;
};

}  // namespace

TEST_CASE("DL-EN1 laser reads the distance provided by the simulator") {
  En1Rig rig;
  auto r = Await(rig.laser->Read());
  REQUIRE(r.ok());
  CHECK(r->status == LaserStatus::kOk);
  CHECK(r->distance_mm == Approx(123.456).margin(1e-9));
  double truth = 201.5;
  rig.server.SetReadingProvider([&](int id) { return LaserReading::Ok(truth, id); });
  for (double d : {150.0, 201.234, 449.999}) {
    truth = d;
    auto v = Await(rig.laser->Read());
    REQUIRE(v.ok());
    CHECK(v->distance_mm == Approx(d).margin(5e-4));
  }
  CHECK(rig.server.measurements() == 4);
  CHECK(rig.laser->channel().connection_count() == 1);
}

TEST_CASE("DL-EN1 laser reports out-of-range and sensor errors as statuses, not distances") {
  En1Rig rig;
  rig.server.SetReadingProvider([](int id) { return LaserReading::OutOfRange(true, id); });
  auto over = Await(rig.laser->Read());
  REQUIRE(over.ok());
  CHECK(over->status == LaserStatus::kOutOfRange);
  CHECK(over->above_range);
  CHECK(std::isnan(over->distance_mm));
  rig.server.SetReadingProvider([](int id) { return LaserReading::OutOfRange(false, id); });
  auto under = Await(rig.laser->Read());
  CHECK(under->status == LaserStatus::kOutOfRange);
  CHECK_FALSE(under->above_range);
  rig.server.SetReadingProvider([](int id) { return LaserReading::Failure("x", id); });
  auto err = Await(rig.laser->Read());
  REQUIRE(err.ok());
  CHECK(err->status == LaserStatus::kError);
  CHECK(err->detail.find("+100000000") != std::string::npos);
  auto req = RequireDistance(*err, rig.laser->label());
  REQUIRE_FALSE(req.ok());
  CHECK(req.error().message.find("Keyence DL-EN1 127.0.0.1:") == 0);
  CHECK(req.error().message.find("sensor head") != std::string::npos);
}

TEST_CASE("DL-EN1 laser picks its amplifier ID and reports a missing one") {
  KeyenceServer::Options so;
  so.sensor_count = 2;
  KeyenceLaserOptions lo;
  lo.sensor_id = 2;
  En1Rig rig(so, lo);
  rig.server.SetReadingProvider(
      [](int id) { return LaserReading::Ok(id == 1 ? 100.0 : 222.222, id); });
  auto r = Await(rig.laser->Read());
  REQUIRE(r.ok());
  CHECK(r->distance_mm == Approx(222.222));
  CHECK(r->sensor_id == 2);
  lo.sensor_id = 3;
  En1Rig missing(so, lo);
  auto m = Await(missing.laser->Read());
  REQUIRE_FALSE(m.ok());
  CHECK(m.error().message.find("sensor ID 3") != std::string::npos);
}

TEST_CASE("DL-EN1 laser survives every injected fault within its timeout") {
  const int timeout = 1000;
  // A reading is two exchanges (FR, then M0): the faults hit the FR reply, then the M0 reply.
  for (int skip : {0, 1}) {
    const std::vector<FaultCase> cases = FaultMatrix({.skip = skip,
                                                      .short_delay_count = 2,
                                                      .long_delay_ms = 3000,
                                                      .in_time = {2, 3},
                                                      .too_slow = {1, 150}});
    for (const auto& c : cases) {
      SECTION(std::string(c.name) + (skip == 0 ? " (FR reply)" : " (M0 reply)")) {
        KeyenceLaserOptions lo;
        lo.timeout_ms = timeout;
        En1Rig rig({}, lo);
        REQUIRE(Await(rig.laser->Read()).ok());
        rig.server.faults().Set(c.plan);
        qint64 ms = 0;
        auto r = AwaitTimed(rig.laser->Read(), ms);
        INFO(c.name << ": " << (r.ok() ? "ok" : r.error().message));
        CheckFaultOutcome(c, r, ms, timeout, "Keyence DL-EN1");
        if (c.plan.kind == FaultKind::kErrorReply && !r.ok())
          CHECK(r.error().message.find("mode error (031)") != std::string::npos);
        if (c.ok && r.ok()) CHECK(r->distance_mm == Approx(123.456));
        auto after = Await(rig.laser->Read());
        REQUIRE(after.ok());
        CHECK(after->distance_mm == Approx(123.456));
      }
    }
  }
}

TEST_CASE("DL-EN1 laser reads the decimal position with FR before every reading") {
  En1Rig rig;
  rig.server.SetReadingProvider([](int id) { return LaserReading::Ok(123.456, id); });
  REQUIRE(Await(rig.laser->Read())->distance_mm == Approx(123.456).margin(1e-9));
  CHECK(rig.server.decimal_queries() == 1);
  // The technician changes the display resolution on the amplifier: the same surface is sent as
  // +000012346 (2 decimals), +000000123 (0) or +001234560 (4); the client still reads 123.456 mm,
  // whatever decimal places its options name.
  struct Case {
    int places;
    double mm;
  };
  for (const Case c : {Case{2, 123.46}, Case{0, 123.0}, Case{4, 123.456}, Case{1, 123.5}}) {
    INFO(c.places);
    rig.server.SetDecimalPlaces(c.places);
    auto r = Await(rig.laser->Read());
    REQUIRE(r.ok());
    REQUIRE(r->status == LaserStatus::kOk);
    CHECK(r->distance_mm == Approx(c.mm).margin(1e-9));
  }
  CHECK(rig.server.decimal_queries() == 5);
  CHECK(rig.server.measurements() == 5);
  CHECK(rig.laser->channel().connection_count() == 1);
}

TEST_CASE("DL-EN1 laser names every special value and never turns it into a distance") {
  struct Case {
    KeyenceValueKind kind;
    LaserStatus status;
    bool above;
    const char* field;
    const char* words;
  };
  const Case cases[] = {
      {KeyenceValueKind::kError, LaserStatus::kError, false, "+100000000", "alarm"},
      {KeyenceValueKind::kOverRange, LaserStatus::kOutOfRange, true, "+099999999", "too far"},
      {KeyenceValueKind::kUnderRange, LaserStatus::kOutOfRange, false, "-099999999", "too close"},
      {KeyenceValueKind::kInvalid, LaserStatus::kError, false, "-099999998", "warming up"},
  };
  En1Rig rig;
  for (const auto& c : cases) {
    INFO(c.field);
    rig.server.InjectSpecialValue(c.kind);
    for (int places : {3, 2}) {
      rig.server.SetDecimalPlaces(places);
      auto r = Await(rig.laser->Read());
      REQUIRE(r.ok());  // the unit answered: a status, not a communication error
      CHECK(r->status == c.status);
      CHECK(r->above_range == c.above);
      CHECK(std::isnan(r->distance_mm));
      CHECK(r->detail.find(c.field) != std::string::npos);
      CHECK(r->detail.find(c.words) != std::string::npos);
      auto mm = RequireDistance(*r, rig.laser->label());
      REQUIRE_FALSE(mm.ok());
      CHECK(mm.error().message.find("Keyence DL-EN1 127.0.0.1:") == 0);
      CHECK(mm.error().message.find(c.field) != std::string::npos);
    }
  }
  // The short set of the manual is special too.
  rig.server.InjectRawValue("+000099999");
  auto short_set = Await(rig.laser->Read());
  REQUIRE(short_set.ok());
  CHECK(short_set->status == LaserStatus::kOutOfRange);
  CHECK(short_set->above_range);
  // Cleared, the same connection reads distances again.
  rig.server.ClearInjections();
  rig.server.SetDecimalPlaces(3);
  auto back = Await(rig.laser->Read());
  REQUIRE(back.ok());
  CHECK(back->distance_mm == Approx(123.456));
  CHECK(rig.laser->channel().connection_count() == 1);
}

TEST_CASE("DL-EN1 laser reads its own amplifier while another reports a special value") {
  KeyenceServer::Options so;
  so.sensor_count = 2;
  En1Rig rig(so);
  rig.server.InjectSpecialValue(KeyenceValueKind::kError, 2);
  auto r = Await(rig.laser->Read());
  REQUIRE(r.ok());
  CHECK(r->status == LaserStatus::kOk);
  CHECK(r->distance_mm == Approx(123.456));
  KeyenceLaserOptions lo;
  lo.sensor_id = 2;
  En1Rig second(so, lo);
  second.server.InjectSpecialValue(KeyenceValueKind::kInvalid, 2);
  auto s = Await(second.laser->Read());
  REQUIRE(s.ok());
  CHECK(s->status == LaserStatus::kError);
  CHECK(s->sensor_id == 2);
  CHECK(s->detail.find("-099999998") != std::string::npos);
}

TEST_CASE("DL-EN1 laser reports ER replies by name, to FR and to M0") {
  struct Case {
    const char* command;
    int code;
    const char* words;
    const char* step;
  };
  const Case cases[] = {
      {"M0", 31, "mode error (031)", "reading the distance (M0)"},
      {"FR", 22, "parameter error (022)", "decimal position of sensor ID 1 (FR)"},
      {"FR", 255, "command format error (255)", "(FR)"},
      {"M0", 65, "ID number error (065)", "(M0)"},
      {"M0", 99, "error code 099", "(M0)"},
  };
  En1Rig rig;
  for (const auto& c : cases) {
    INFO(c.command << " " << c.code);
    rig.server.InjectErrorReply({c.command, c.code, 1});
    auto r = Await(rig.laser->Read());
    REQUIRE_FALSE(r.ok());
    INFO(r.error().message);
    CHECK(r.error().code == ErrorCode::kDevice);
    CHECK(r.error().message.find("Keyence DL-EN1 127.0.0.1:") == 0);
    CHECK(r.error().message.find(c.words) != std::string::npos);
    CHECK(r.error().message.find(c.step) != std::string::npos);
    auto after = Await(rig.laser->Read());
    REQUIRE(after.ok());
    CHECK(after->distance_mm == Approx(123.456));
  }
  // A missing amplifier: the unit refuses FR for ID 03 with 022.
  KeyenceLaserOptions lo;
  lo.sensor_id = 3;
  En1Rig missing({}, lo);
  auto m = Await(missing.laser->Read());
  REQUIRE_FALSE(m.ok());
  CHECK(m.error().message.find("parameter error (022)") != std::string::npos);
  CHECK(m.error().message.find("sensor ID") != std::string::npos);
}

TEST_CASE("DL-EN1 laser refuses garbage, truncated values and untrustworthy decimal positions") {
  struct Case {
    std::function<void(KeyenceServer&)> inject;
    const char* words;
  };
  const Case cases[] = {
      {[](KeyenceServer& s) { s.InjectRawValue("+0000123"); }, "truncated or corrupted"},
      {[](KeyenceServer& s) { s.InjectRawValue("+0000x2345"); }, "sign and 9 digits"},
      {[](KeyenceServer& s) { s.InjectRawValue("+100020000"); }, "beyond the range codes"},
      {[](KeyenceServer& s) { s.InjectDecimalField("7"); }, "7 decimal places"},
      {[](KeyenceServer& s) { s.InjectDecimalField("x"); }, "'x' is not a number"},
  };
  En1Rig rig;
  for (const auto& c : cases) {
    INFO(c.words);
    c.inject(rig.server);
    auto r = Await(rig.laser->Read());
    REQUIRE_FALSE(r.ok());
    INFO(r.error().message);
    CHECK(r.error().code == ErrorCode::kParse);
    CHECK(r.error().message.find("Keyence DL-EN1 127.0.0.1:") == 0);
    CHECK(r.error().message.find(c.words) != std::string::npos);
    rig.server.ClearInjections();
    auto after = Await(rig.laser->Read());  // reconnects after the malformed reply
    REQUIRE(after.ok());
    CHECK(after->distance_mm == Approx(123.456));
  }
}

TEST_CASE("DL-RS1A laser over a pseudo-terminal pair") {
  App();
  std::string answer = "M0,+201.25,-001.50\r\n";
  PtyPeer peer([&](const std::string& cmd) {
    return cmd == "M0" ? answer : std::string("ER,") + cmd + ",255\r\n";
  });
  KeyenceLaserOptions lo;
  lo.timeout_ms = 500;
  KeyenceDlRs1aLaser laser(SerialPortSettings{peer.slave_name(), 9600}, lo);
  CHECK(laser.label().find("on " + peer.slave_name() + " (9600 bit/s)") != std::string::npos);
  auto r = Await(laser.Read());
  REQUIRE(r.ok());
  CHECK(r->status == LaserStatus::kOk);
  CHECK(r->distance_mm == Approx(201.25).margin(1e-9));
  answer = "M0,+EEE.EE,-001.50\r\n";
  auto e = Await(laser.Read());
  REQUIRE(e.ok());
  CHECK(e->status == LaserStatus::kError);
  answer = "M0,+999.99\r\n";
  CHECK(Await(laser.Read())->status == LaserStatus::kOutOfRange);
  answer = "\x01\x02 noise\r\n";
  auto g = Await(laser.Read());
  REQUIRE_FALSE(g.ok());
  CHECK(g.error().code == ErrorCode::kParse);
  CHECK(g.error().message.find("baud rate") != std::string::npos);
  answer = "";  // the unit stays silent
  qint64 ms = 0;
  auto t = AwaitTimed(laser.Read(), ms);
  REQUIRE_FALSE(t.ok());
  CHECK(t.error().code == ErrorCode::kTimeout);
  CHECK(ms <= 500 + kTimeoutSlackMs);
  answer = "M0,+160.00\r\n";
  auto back = Await(laser.Read());
  REQUIRE(back.ok());
  CHECK(back->distance_mm == Approx(160.0));
  CHECK(peer.commands() == 6);
}

TEST_CASE("DL-RS1A laser names the port when it cannot be opened") {
  App();
  KeyenceDlRs1aLaser laser(SerialPortSettings{"/dev/does-not-exist-drillcal", 9600});
  auto r = Await(laser.Read());
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kDevice);
  CHECK(r.error().message.find("/dev/does-not-exist-drillcal") != std::string::npos);
  CHECK(r.error().message.find("dialout") != std::string::npos);
}
