// drillcal-cli robot / laser / camera against the simulators running in this test process.
#include "devices/sim/device_simulators.h"
#include "tests/devices/test_util.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

using namespace drillcal;
using namespace drillcal::devices;
using namespace drillcal::devices::sim;
using namespace drillcal::devices::test;

namespace {

struct Run {
  int code = -1;
  std::string out, err;
  qint64 ms = 0;
};

// Runs drillcal-cli while this process's event loop keeps serving the simulators.
Run Cli(const QStringList& args, const std::string& input = "") {
  App();
  QProcess p;
  p.setProgram(QString(DRILLCAL_BIN_DIR) + "/drillcal-cli");
  p.setArguments(args);
  QElapsedTimer t;
  t.start();
  p.start();
  REQUIRE(p.waitForStarted(10000));
  if (!input.empty()) p.write(input.data(), static_cast<qint64>(input.size()));
  p.closeWriteChannel();
  WaitUntil([&] { return p.state() == QProcess::NotRunning; }, 60000);
  Run r;
  r.ms = t.elapsed();
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput().toStdString();
  r.err = p.readAllStandardError().toStdString();
  return r;
}

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

QString Q(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

TEST_CASE("drillcal-cli robot get / set / move against the KUKAVARPROXY simulator") {
  App();
  DeviceSimulators sims;
  REQUIRE(sims.Start().ok());
  const QString kuka = Q(sims.kuka_endpoint().ToString());
  auto got = Cli({"robot", "get", "$POS_ACT", "--kuka", kuka});
  CHECK(got.code == 0);
  CHECK(got.out.rfind("{E6POS: X 1000.0", 0) == 0);
  auto set = Cli({"robot", "set", "BASE_DATA[2]", "{X 2700.0,Y -500.0,Z -656.0,A 0.0,B 0.0,C 0.0}",
                  "--kuka", kuka});
  CHECK(set.code == 0);
  CHECK(set.out == "{FRAME: X 2700.0, Y -500.0, Z -656.0, A 0.0, B 0.0, C 0.0}\n");
  auto unknown = Cli({"robot", "get", "NO_SUCH_VAR", "--kuka", kuka});
  CHECK(unknown.code == 3);
  CHECK(Lines(unknown.err) == 1);
  CHECK(unknown.err.rfind("drillcal-cli: KUKA controller 127.0.0.1:", 0) == 0);
  CHECK(unknown.err.find("check the name") != std::string::npos);
  auto bad = Cli({"robot", "get", "X", "--kuka", "not a host"});
  CHECK(bad.code == 2);

  // Motion: shown first, moves only after "yes".
  auto no = Cli({"robot", "move", "--kuka", kuka, "--to", "1010,0,1000,0,90,0"}, "no\n");
  CHECK(no.code == 1);
  CHECK(no.out.find("1: X 1010.00 Y 0.00 Z 1000.00") != std::string::npos);
  CHECK(sims.motion().completed_requests() == 0);
  auto yes = Cli(
      {"robot", "move", "--kuka", kuka, "--to", "1010,0,1000,0,90,0", "--velocity", "50"}, "yes\n");
  CHECK(yes.code == 0);
  CHECK(yes.out.find("reached X 1010.000") != std::string::npos);
  CHECK(sims.motion().completed_requests() == 1);
  CHECK(sims.motion().pose().x == 1010.0);
}

TEST_CASE("drillcal-cli robot never hangs longer than --timeout-ms") {
  App();
  DeviceSimulators sims;
  REQUIRE(sims.Start().ok());
  sims.kuka().faults().Set({FaultKind::kSilence, 0, -1});
  auto r = Cli({"robot", "get", "$POS_ACT", "--kuka", Q(sims.kuka_endpoint().ToString()),
                "--timeout-ms", "300"});
  CHECK(r.code == 3);
  CHECK(Lines(r.err) == 1);
  CHECK(r.err.find("no reply within 300 ms") != std::string::npos);
  CHECK(r.ms < 300 + 5000);  // process start-up included
}

TEST_CASE("drillcal-cli laser read against the DL-EN1 simulator") {
  App();
  DeviceSimulators sims;
  REQUIRE(sims.Start().ok());
  const QString keyence = Q(sims.laser_endpoint().ToString());
  auto ok = Cli({"laser", "read", "--keyence", keyence});
  CHECK(ok.code == 0);
  CHECK(ok.out == "123.456\n");
  sims.laser().SetReadingProvider([](int id) { return LaserReading::OutOfRange(true, id); });
  auto out = Cli({"laser", "read", "--keyence", keyence});
  CHECK(out.code == 3);
  CHECK(Lines(out.err) == 1);
  CHECK(out.err.find("out of range") != std::string::npos);
  sims.laser().faults().Set({FaultKind::kGarbage, 0, -1});
  auto garbage = Cli({"laser", "read", "--keyence", keyence});
  CHECK(garbage.code == 3);
  CHECK(garbage.err.find("Keyence DL-EN1") != std::string::npos);
  auto both = Cli({"laser", "read"});
  CHECK(both.code == 2);
}

TEST_CASE("drillcal-cli camera grab from the In-Sight simulator and an image folder") {
  App();
  DeviceSimulators sims;
  REQUIRE(sims.Start().ok());
  QTemporaryDir dir;
  const std::string png = dir.path().toStdString() + "/frame.png";
  auto r = Cli({"camera", "grab", "--camera", Q(sims.insight_uri()), "--out", Q(png)});
  CHECK(r.code == 0);
  const cv::Mat written = cv::imread(png, cv::IMREAD_UNCHANGED);
  REQUIRE_FALSE(written.empty());
  CHECK(cv::norm(written, InSightTestPattern(0), cv::NORM_INF) == 0);
  auto replay = Cli({"camera", "grab", "--camera", Q("folder://" + dir.path().toStdString()),
                     "--out", Q(png + ".copy.png")});
  CHECK(replay.code == 0);
  CHECK(cv::norm(cv::imread(png + ".copy.png", cv::IMREAD_UNCHANGED), written, cv::NORM_INF) == 0);
  auto info = Cli({"camera", "info", "--camera", Q(sims.insight_uri())});
  CHECK(info.code == 0);
  CHECK(info.out.find("640 x 480 Mono8") != std::string::npos);
  sims.insight().faults().Set({FaultKind::kSilence, 0, -1});
  auto silent = Cli({"camera", "grab", "--camera", Q(sims.insight_uri()), "--out", Q(png),
                     "--timeout-ms", "400"});
  CHECK(silent.code == 3);
  CHECK(Lines(silent.err) == 1);
  CHECK(silent.ms < 400 + 5000);
  auto bad = Cli({"camera", "grab", "--camera", "ftp://x", "--out", Q(png)});
  CHECK(bad.code == 2);
  auto unwritable =
      Cli({"camera", "grab", "--camera", Q(sims.insight_uri()), "--out", "/no/such/dir/x.png"});
  CHECK(unwritable.code != 0);
}
