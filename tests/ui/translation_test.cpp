// The interface in other languages (docs/TRANSLATION.md): the whole virtual-cell session of
// `drillcal --screenshots` in the pseudo language, where every translated text is marked, must
// show no unmarked word; German must load; an unknown language is refused.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <catch2/catch.hpp>

namespace {

const QString kApp = QStringLiteral(DRILLCAL_BIN_DIR "/drillcal");

QProcessEnvironment Env(const QString& home) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("QT_SCALE_FACTOR", "1");
  env.insert("HOME", home);  // no settings of the machine's user
  env.insert("XDG_CONFIG_HOME", home + "/.config");
  return env;
}

}  // namespace

TEST_CASE("in the pseudo language every visible text of every screen is translated") {
  QTemporaryDir dir, home;
  REQUIRE(dir.isValid());
  REQUIRE(home.isValid());
  const QString report = QDir(dir.path()).filePath("untranslated.txt");
  QProcess p;
  p.setProcessEnvironment(Env(home.path()));
  p.start(kApp, {"--language", "pseudo", "--screenshots", dir.path(), "--size", "1280x800",
                 "--untranslated-report", report});
  REQUIRE(p.waitForFinished(300000));
  INFO(p.readAllStandardError().toStdString());
  REQUIRE(p.exitCode() == 0);
  QFile f(report);
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
  INFO(lines.size() << " untranslated text(s), the first:\n"
                    << lines.mid(0, 60).join('\n').toStdString());
  CHECK(lines.isEmpty());
}

TEST_CASE("drillcal --language de runs the whole sample session, an unknown language is refused") {
  QTemporaryDir dir, home;
  REQUIRE(dir.isValid());
  QProcess p;
  p.setProcessEnvironment(Env(home.path()));
  p.start(kApp, {"--language", "de", "--screenshots", dir.path(), "--size", "1280x800"});
  REQUIRE(p.waitForFinished(300000));
  INFO(p.readAllStandardError().toStdString());
  CHECK(p.exitCode() == 0);
  CHECK(QFile::exists(QDir(dir.path()).filePath("04_4_base.png")));

  QProcess q;
  q.setProcessEnvironment(Env(home.path()));
  q.start(kApp, {"--language", "xx", "--screenshots", dir.path()});
  REQUIRE(q.waitForFinished(60000));
  CHECK(q.exitCode() == 2);
  CHECK(QString::fromLocal8Bit(q.readAllStandardError()).contains("unknown language \"xx\""));
}
