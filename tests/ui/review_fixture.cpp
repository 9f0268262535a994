#include "tests/ui/review_fixture.h"

#include "core/session/session_writer.h"
#include "core/sim/virtual_cell.h"
#include "core/workflow/session_recording.h"
#include "core/workflow/session_runner.h"
#include "core/workflow/sim_cell_io.h"
#include "core/workflow/simulation_report.h"
#include "tests/ui/ui_test_app.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QTemporaryDir>
#include <catch2/catch.hpp>

namespace drillcal::ui::test {
namespace {

using namespace drillcal::workflow;

struct Plan {
  const char* file;
  const char* created;
  const char* cell;
  const char* workpiece;
  const char* who;
  double dx_mm, da_deg;  // added to the default installation error
  bool complete;
};

const Plan kPlans[] = {
    {"s1_wing.drillcal", "2026-11-02T08:00:00.000Z", "Cell 3 / KR500", "WING-L-0042", "Anna Berg",
     0.0, 0.0, true},
    {"s2_wing.drillcal", "2026-11-16T09:30:00.000Z", "Cell 3 / KR500", "WING-L-0042", "Ben Cole",
     0.4, 0.02, true},
    {"s3_wing.drillcal", "2026-12-01T07:45:00.000Z", "Cell 3 / KR500", "WING-L-0042", "Anna Berg",
     0.9, 0.05, true},
    {"s4_flap.drillcal", "2026-12-08T14:00:00.000Z", "Cell 5 / KR360", "FLAP-R-0007", "Chris Dunn",
     0.0, 0.0, false},
};

void MakeSession(const QString& path, const Plan& plan, std::uint64_t seed) {
  sim::VirtualCellConfig vc = sim::VirtualCellConfig::Default();
  vc.installation_error.x += plan.dx_mm;
  vc.installation_error.a += plan.da_deg;
  vc.noise.seed = seed;
  sim::VirtualCell cell(vc);
  CellConfig cfg = CellConfigForVirtualCell(cell);
  cfg.cell_name = plan.cell;
  cfg.workpiece_name = plan.workpiece;
  session::SessionMetadata meta;
  meta.cell = cfg.cell_name;
  meta.workpiece = cfg.workpiece_name;
  meta.operator_name = plan.who;
  meta.created_utc = plan.created;
  // As `drillcal-cli simulate` records it: the procedure without the export step.
  meta.planned_steps = {session::Step::kPositionCalibration, session::Step::kDirectionCalibration,
                        session::Step::kLaserCalibration, session::Step::kLaserZeroing,
                        session::Step::kBaseDetection};
  meta.device_config = {{"cell_config", CellConfigToJson(cfg)}};
  auto w = session::SessionWriter::Create(path.toStdString(), meta);
  if (!w) FAIL(w.error().message);
  SimCellIo io(cell);
  CalibrationSession state((*w)->path(), cfg);
  SessionRunner runner(state, w->get(), plan.who);
  if (plan.complete) {
    auto run = runner.RunAll(io);
    if (!run) FAIL(run.error().message);
  } else {
    auto pos = runner.RunPosition(io);
    if (!pos) FAIL(pos.error().message);
    auto dir = runner.RunDirection(io);
    if (!dir) FAIL(dir.error().message);
  }
  auto closed = (*w)->Close();
  if (!closed.ok()) FAIL(closed.error().message);
}

void Build(const QString& dir) {
  std::uint64_t seed = 7001;
  for (const Plan& p : kPlans) MakeSession(dir + QLatin1Char('/') + p.file, p, seed++);
  QFile garbage(dir + QStringLiteral("/garbage.drillcal"));
  REQUIRE(garbage.open(QIODevice::WriteOnly));
  garbage.write("This is a shopping list, not a drillcal session.\n");
  garbage.close();
  const QString truncated = dir + QStringLiteral("/truncated.drillcal");
  REQUIRE(QFile::copy(dir + QLatin1Char('/') + kPlans[0].file, truncated));
  QFile t(truncated);
  REQUIRE(t.open(QIODevice::ReadWrite));
  REQUIRE(t.resize(3 * 4096));
  t.close();
}

}  // namespace

const ReviewFixture& Fixture() {
  App();  // the executable's path below needs the application object
  static const ReviewFixture fixture = [] {
    // One fixture per build of this executable (its size and time of linking), in its own build
    // tree: no other build shares or removes it.
    const QFileInfo exe(QCoreApplication::applicationFilePath());
    const QString key =
        QStringLiteral("fixture_%1_%2").arg(exe.size()).arg(exe.lastModified().toMSecsSinceEpoch());
    const QString root =
        QDir::cleanPath(exe.absolutePath() + QStringLiteral("/../review_test_data"));
    REQUIRE(QDir().mkpath(root));
    const QString dir = root + QLatin1Char('/') + key;
    QLockFile lock(dir + QStringLiteral(".lock"));
    lock.setStaleLockTime(180000);  // a build takes seconds; a crashed builder's lock expires
    REQUIRE(lock.tryLock(240000));
    if (!QFileInfo::exists(dir)) {
      // Fixtures of earlier builds of this executable are removed.
      for (const QFileInfo& old : QDir(root).entryInfoList({QStringLiteral("fixture_*")},
                                                           QDir::Dirs | QDir::NoDotAndDotDot)) {
        QDir(old.absoluteFilePath()).removeRecursively();
      }
      const QString building = dir + QStringLiteral(".building");
      QDir(building).removeRecursively();
      REQUIRE(QDir().mkpath(building));
      Build(building);
      REQUIRE(QDir().rename(building, dir));
    }
    lock.unlock();
    ReviewFixture f;
    f.dir = dir;
    for (int i = 0; i < 3; ++i) {
      f.trend_sessions << dir + QLatin1Char('/') + kPlans[i].file;
      f.created_utc << QString::fromLatin1(kPlans[i].created);
    }
    f.other_session = dir + QLatin1Char('/') + kPlans[3].file;
    f.garbage_file = dir + QStringLiteral("/garbage.drillcal");
    f.truncated_file = dir + QStringLiteral("/truncated.drillcal");
    return f;
  }();
  return fixture;
}

QString CopyToTemp(const QString& path) {
  static QTemporaryDir tmp;  // removed at exit
  REQUIRE(tmp.isValid());
  static int n = 0;
  const QString copy =
      tmp.path() + QStringLiteral("/copy%1_").arg(++n) + QFileInfo(path).fileName();
  REQUIRE(QFile::copy(path, copy));
  QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
  return copy;
}

}  // namespace drillcal::ui::test
