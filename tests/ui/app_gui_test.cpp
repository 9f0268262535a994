// Runs the built `drillcal` executable: the --screenshots command and the startup-time probe.
#include "tests/ui/ui_test_app.h"

#include <QDir>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <catch2/catch.hpp>

namespace {

const QString kApp = QStringLiteral(DRILLCAL_BIN_DIR "/drillcal");

QProcessEnvironment Env(const QString& scale) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("QT_SCALE_FACTOR", scale);
  return env;
}

TEST_CASE("drillcal --screenshots DIR writes a PNG of every screen and exits") {
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  QProcess p;
  p.setProcessEnvironment(Env("1"));
  p.start(kApp, {"--screenshots", dir.path(), "--size", "1280x800"});
  REQUIRE(p.waitForFinished(120000));
  INFO(p.readAllStandardError().toStdString());
  REQUIRE(p.exitCode() == 0);
  const QStringList listed =
      QString::fromLocal8Bit(p.readAllStandardOutput()).split('\n', Qt::SkipEmptyParts);
  const QStringList expected = {"00_start",           "01_1_position",
                                "02_2_direction",     "03_3_laser",
                                "04_4_base",          "05_5_export",
                                "06_review",          "00_start_with_resume",
                                "settings_devices",   "widget_scene_view",
                                "widget_camera_view", "widget_laser_fit",
                                "widget_frame_trend", "widget_scene_no_opengl",
                                "04_4_base_two_hole", "04_5_base_remeasured"};
  for (const QString& name : expected) {
    const QString path = QDir(dir.path()).filePath(name + ".png");
    INFO(path.toStdString());
    CHECK(listed.contains(path));
    const QImage img(path);
    REQUIRE_FALSE(img.isNull());
    if (!name.startsWith("widget") && !name.startsWith("settings")) {
      INFO(img.width() << "x" << img.height());
      CHECK(img.size() == QSize(1280, 800));
    }
  }
}

TEST_CASE("at QT_SCALE_FACTOR=2 the screenshots have twice the pixels") {
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  QProcess p;
  p.setProcessEnvironment(Env("2"));
  p.start(kApp, {"--screenshots", dir.path(), "--size", "1280x800"});
  REQUIRE(p.waitForFinished(120000));
  REQUIRE(p.exitCode() == 0);
  const QImage img(QDir(dir.path()).filePath("00_start.png"));
  CHECK(img.size() == QSize(2560, 1600));
}

TEST_CASE("a bad --screenshots request fails with a message and exit code") {
  QProcess p;
  p.start(kApp, {"--screenshots", "/proc/forbidden/dir"});
  REQUIRE(p.waitForFinished(60000));
  CHECK(p.exitCode() == 1);
  CHECK(QString::fromLocal8Bit(p.readAllStandardError()).contains("/proc/forbidden/dir"));
  QProcess q;
  q.start(kApp, {"--screenshots", "/tmp", "--size", "12x"});
  REQUIRE(q.waitForFinished(60000));
  CHECK(q.exitCode() == 2);
}

TEST_CASE("drillcal --startup-time reports when the start screen is first painted") {
  QProcess p;
  p.start(kApp, {"--startup-time", "--quit-after-startup"});
  REQUIRE(p.waitForFinished(60000));
  REQUIRE(p.exitCode() == 0);
  const QString out = QString::fromLocal8Bit(p.readAllStandardOutput());
  INFO(out.toStdString());
  const auto m =
      QRegularExpression("painted (\\d+) ms after process start \\((\\d+) ms after main\\)")
          .match(out);
  REQUIRE(m.hasMatch());
  CHECK(m.captured(1).toInt() >= m.captured(2).toInt());
}

}  // namespace

namespace {

TEST_CASE("without a display drillcal says how to run it instead of aborting") {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove("DISPLAY");
  env.remove("WAYLAND_DISPLAY");
  env.remove("QT_QPA_PLATFORM");
  p.setProcessEnvironment(env);
  p.start(kApp, {"--screenshots", "/tmp/unused"});
  REQUIRE(p.waitForFinished(60000));
  CHECK(p.exitStatus() == QProcess::NormalExit);
  CHECK(p.exitCode() == 1);
  CHECK(QString::fromLocal8Bit(p.readAllStandardError()).contains("xvfb-run"));
  QProcess v;
  v.setProcessEnvironment(env);
  v.start(kApp, {"--version"});
  REQUIRE(v.waitForFinished(60000));
  CHECK(v.exitCode() == 0);
  CHECK(QString::fromLocal8Bit(v.readAllStandardOutput()).startsWith("drillcal "));
}

}  // namespace
