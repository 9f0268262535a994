// The review reading the plant library (a real PostgreSQL 15 server in a temporary folder, as the
// core/plant tests): the library panel switched from the folder to the plant database lists
// every cell's published sessions with the filters, opens, compares and trends them; an
// unreachable server is a status line while the folder stays usable; the background publisher
// queues and publishes closed sessions and keeps them queued while the server is unreachable.

#include "core/geometry/pose.h"
#include "core/plant/pg_connection.h"
#include "core/plant/plant_library.h"
#include "core/plant/publisher.h"
#include "core/plant/session_document.h"
#include "core/session/session_reader.h"
#include "tests/core/plant/pg_test_server.h"
#include "tests/core/plant/plant_test_sessions.h"
#include "tests/ui/ui_test_app.h"
#include "ui/app_settings.h"
#include "ui/plant_publisher.h"
#include "ui/review/compare_view.h"
#include "ui/review/library_panel.h"
#include "ui/review/resolve_panel.h"
#include "ui/review/review_page.h"
#include "ui/review/session_detail_view.h"
#include "ui/review/trend_view.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <catch2/catch.hpp>

#include <filesystem>

namespace drillcal::ui {
namespace {

using plant::test::PgTestServer;
using plant::test::Server;

// Waits (processing events) until `done` holds; fails after a minute, which only a hang takes.
template <typename F>
void WaitUntil(F done, const char* what) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > 60000) FAIL(what);
    test::Pump(5);
  }
}

void Listed(LibraryPanel* lib) {
  WaitUntil([lib] { return !lib->isListing(); }, "the library did not finish listing");
}

void Publish(const std::string& uri, const std::string& file) {
  auto c = plant::PgConnection::Connect(uri);
  REQUIRE(c.ok());
  auto doc = plant::ReadSessionDocument(file);
  REQUIRE(doc.ok());
  REQUIRE(plant::PublishSession(**c, *doc, "cell-pc").ok());
}

// Writes DRILLCAL_SCREENSHOT_DIR/name.png when that variable is set (for looking at the screens).
void Screenshot(QWidget* w, const char* name) {
  const QString dir = qEnvironmentVariable("DRILLCAL_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  test::Pump(150);
  REQUIRE(w->grab().save(dir + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png")));
}

std::string CellOf(const QString& path) {
  auto r = session::SessionReader::Open(path.toStdString());
  REQUIRE(r.ok());
  return (*r)->Session().value().metadata.cell;
}

}  // namespace

TEST_CASE("the library switched to the plant database lists, opens, compares and trends") {
  test::App();
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  plant::test::TempFolder published, local, cache;
  plant::test::MakeSession(published.File("1.drillcal"), "Cell 3", "WING-1",
                           "2026-03-01T08:00:00.000Z");
  plant::test::MakeSession(published.File("2.drillcal"), "Cell 3", "WING-1",
                           "2026-03-02T08:00:00.000Z");
  plant::test::MakeSession(published.File("3.drillcal"), "Cell 7", "FLAP-2",
                           "2026-03-03T08:00:00.000Z");
  for (const char* f : {"1.drillcal", "2.drillcal", "3.drillcal"})
    Publish(s.Uri(db), published.File(f));
  plant::test::MakeSession(local.File("local.drillcal"), "Cell 9", "RIB-4",
                           "2026-03-04T08:00:00.000Z");
  const std::string role = db + "_rev";
  REQUIRE(s.Sql(db, "CREATE ROLE " + role + " LOGIN IN ROLE drillcal_reviewer").empty());

  ReviewPage page;
  page.resize(1600, 950);
  page.show();
  LibraryPanel* lib = page.library();
  page.setLibraryDirectory(QString::fromStdString(local.path()));
  Listed(lib);
  REQUIRE(lib->visiblePaths().size() == 1);

  page.setPlantDatabase(QString::fromStdString(s.Uri(db, role)),
                        QString::fromStdString(cache.path()));
  lib->setSource(LibrarySource::kPlantDatabase);
  Listed(lib);
  INFO(lib->statusText().toStdString());
  REQUIRE(lib->visiblePaths().size() == 3);
  CHECK(lib->statusText().startsWith(QStringLiteral("3 of 3 sessions in the plant database")));
  CHECK_FALSE(lib->statusText().contains(QString::fromStdString(role)));
  // The cell chooser offers every cell of the library.
  CHECK(lib->cellCombo()->findText(QStringLiteral("Cell 7")) >= 0);

  // A filter is the library's filter: two sessions of Cell 3.
  lib->cellCombo()->setCurrentText(QStringLiteral("cell 3"));
  Listed(lib);
  const QStringList cell3 = lib->visiblePaths();
  REQUIRE(cell3.size() == 2);
  for (const QString& p : cell3) CHECK(CellOf(p) == "Cell 3");
  Screenshot(&page, "review_plant_library");

  // Opened from the database: the note says so and that the images were not published.
  QString error;
  REQUIRE(page.openSession(cell3[0], &error));
  CHECK(page.plantNoteLabel()->isVisibleTo(&page));
  CHECK(page.plantNoteLabel()->text().contains(QStringLiteral("plant database")));
  CHECK(page.plantNoteLabel()->text().contains(QStringLiteral("not published")));
  Screenshot(&page, "review_plant_session");

  // A re-solve of the read-only copy says why it cannot be stored and where to re-solve; no
  // sign-in is asked and the copy keeps its content.
  ResolvePanel* resolve = page.detail()->resolvePanel();
  int asked = 0;
  resolve->setSignInHandler([&asked](const SignInRequest&) -> std::optional<SignInAnswer> {
    ++asked;
    return std::nullopt;
  });
  const std::string hash_before = plant::ReadSessionDocument(cell3[0].toStdString())->content_hash;
  CHECK_FALSE(resolve->resolveButton()->isEnabledTo(resolve));
  resolve->start();
  CHECK(asked == 0);
  CHECK_FALSE(resolve->busy());
  INFO(resolve->message().toStdString());
  CHECK(resolve->message().startsWith(
      QStringLiteral("This session was opened from the plant database (read-only copy)")));
  CHECK(
      resolve->message().contains(QStringLiteral("open the session file on the PC that made it")));
  CHECK(
      resolve->message().contains(QStringLiteral("cell-pc: ")));  // the publishing PC and its path
  CHECK(resolve->message().contains(QString::fromStdString(published.path())));
  CHECK(resolve->resolveButton()->toolTip() == resolve->message());
  CHECK(plant::ReadSessionDocument(cell3[0].toStdString())->content_hash == hash_before);
  // A folder's session stays re-solvable.
  REQUIRE(page.openSession(QString::fromStdString(local.File("local.drillcal")), &error));
  CHECK(resolve->readOnlyReason().isEmpty());
  CHECK(resolve->resolveButton()->isEnabledTo(resolve));
  REQUIRE(page.openSession(cell3[0], &error));

  // Compare and trend from the database's sessions: the trend's numbers are the library's.
  REQUIRE(page.compareSessions(cell3[1], cell3[0], &error));
  CHECK(page.compareView()->frameA().has_value());
  CHECK(page.compareView()->frameB().has_value());
  REQUIRE(page.showTrendOf(cell3[0]));
  const auto& frames = page.trendView()->frames();
  REQUIRE(frames.size() == 2);
  auto c = plant::PgConnection::Connect(s.Uri(db, role));
  REQUIRE(c.ok());
  auto trend = plant::LibraryTrend(**c, "Cell 3", "WING-1", BaseMethod::kLeastSquares);
  REQUIRE(trend.ok());
  REQUIRE(trend->size() == 2);
  for (size_t i = 0; i < 2; ++i) {
    const XyzAbc f = XyzAbcFromRigid(frames[i].summary.actual_from_nominal);
    CHECK(frames[i].uuid == (*trend)[i].session_uuid);
    CHECK(f.x == Approx((*trend)[i].frame.x).margin(1e-12));
    CHECK(f.b == Approx((*trend)[i].frame.b).margin(1e-12));
  }

  // Read-only: the review changed nothing in the library.
  CHECK(s.Query(db, "SELECT sum(revision) FROM drillcal.sessions") == "3");
  CHECK(s.Query(db, "SELECT count(*) FROM drillcal.results") == "3");

  // Back to the folder: its own session.
  lib->cellCombo()->setCurrentText(QString());
  lib->setSource(LibrarySource::kFolder);
  Listed(lib);
  REQUIRE(lib->visiblePaths().size() == 1);
  CHECK(CellOf(lib->visiblePaths().front()) == "Cell 9");
}

TEST_CASE("the plant database is listed a page at a time with Load more") {
  test::App();
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  plant::test::TempFolder published, cache;
  // Five sessions, newest last: Cell 3 on March 1, 3 and 5, Cell 7 on March 2 and 4.
  for (int day = 1; day <= 5; ++day) {
    const std::string file = published.File(std::to_string(day) + ".drillcal");
    plant::test::MakeSession(file, day % 2 ? "Cell 3" : "Cell 7", "WING-1",
                             "2026-03-0" + std::to_string(day) + "T08:00:00.000Z");
    Publish(s.Uri(db), file);
  }
  auto cached = [&] {  // session files fetched into the cache so far
    int n = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(cache.path()))
      n += e.path().extension() == ".drillcal";
    return n;
  };
  ReviewPage page;
  page.resize(1600, 950);
  page.show();
  LibraryPanel* lib = page.library();
  lib->setPageSize(2);
  page.setPlantDatabase(QString::fromStdString(s.Uri(db)), QString::fromStdString(cache.path()));
  lib->setSource(LibrarySource::kPlantDatabase);
  Listed(lib);
  INFO(lib->statusText().toStdString());
  // The newest two only, and only they were read out of the library.
  REQUIRE(lib->visiblePaths().size() == 2);
  CHECK(CellOf(lib->visiblePaths()[0]) == "Cell 3");  // March 5
  CHECK(CellOf(lib->visiblePaths()[1]) == "Cell 7");  // March 4
  CHECK(cached() == 2);
  CHECK(lib->matchedSessions() == 5);
  CHECK(lib->statusText().startsWith(QStringLiteral("2 of 5 sessions in the plant database")));
  CHECK(lib->statusText().endsWith(QStringLiteral("the newest 2 of the 5 that match are loaded")));
  CHECK(lib->loadMoreButton()->isVisibleTo(lib));
  CHECK(lib->loadMoreButton()->isEnabled());
  // The choosers offer every cell of the library, also one of no loaded session.
  CHECK(lib->cellCombo()->findText(QStringLiteral("Cell 7")) >= 0);
  CHECK(lib->cellCombo()->findText(QStringLiteral("Cell 3")) >= 0);
  Screenshot(&page, "review_plant_paged");

  QTest::mouseClick(lib->loadMoreButton(), Qt::LeftButton);
  Listed(lib);
  CHECK(lib->visiblePaths().size() == 4);
  CHECK(cached() == 4);
  CHECK(lib->loadMoreButton()->isVisibleTo(lib));
  QTest::mouseClick(lib->loadMoreButton(), Qt::LeftButton);
  Listed(lib);
  CHECK(lib->visiblePaths().size() == 5);
  CHECK(cached() == 5);
  CHECK_FALSE(lib->loadMoreButton()->isVisibleTo(lib));
  CHECK(lib->statusText().startsWith(QStringLiteral("5 of 5 sessions in the plant database")));
  CHECK_FALSE(lib->statusText().contains(QStringLiteral("that match")));
  // Compare and trend choose among the loaded sessions.
  CHECK(lib->allSessions().size() == 5);

  // A filter is applied by the server and starts again with its newest page.
  lib->cellCombo()->setCurrentText(QStringLiteral("cell 3"));
  Listed(lib);
  REQUIRE(lib->visiblePaths().size() == 2);
  for (const QString& p : lib->visiblePaths()) CHECK(CellOf(p) == "Cell 3");
  CHECK(lib->matchedSessions() == 3);
  CHECK(lib->statusText().startsWith(QStringLiteral("2 of 5 sessions in the plant database")));
  CHECK(lib->statusText().endsWith(QStringLiteral("the newest 2 of the 3 that match are loaded")));
  QTest::mouseClick(lib->loadMoreButton(), Qt::LeftButton);
  Listed(lib);
  CHECK(lib->visiblePaths().size() == 3);
  CHECK_FALSE(lib->loadMoreButton()->isVisibleTo(lib));
  // The folder has no pages.
  lib->setSource(LibrarySource::kFolder);
  Listed(lib);
  CHECK_FALSE(lib->loadMoreButton()->isVisibleTo(lib));
}

TEST_CASE("an unreachable plant database is a status line and the folder stays usable") {
  test::App();
  plant::test::TempFolder local, cache;
  plant::test::MakeSession(local.File("local.drillcal"), "Cell 9", "RIB-4",
                           "2026-03-04T08:00:00.000Z");
  ReviewPage page;
  page.show();
  LibraryPanel* lib = page.library();
  page.setLibraryDirectory(QString::fromStdString(local.path()));
  Listed(lib);
  const int port = plant::test::FreePort();
  page.setPlantDatabase(QStringLiteral("postgresql://rev:secret@127.0.0.1:%1/drillcal?"
                                       "connect_timeout=2")
                            .arg(port),
                        QString::fromStdString(cache.path()));
  lib->setSource(LibrarySource::kPlantDatabase);
  CHECK(lib->isListing());
  // The GUI thread keeps running while the worker waits for the server.
  int ticks = 0;
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, [&ticks] { ++ticks; });
  tick.start(1);
  Listed(lib);
  CHECK(ticks > 0);
  INFO(lib->statusText().toStdString());
  CHECK(lib->statusText().startsWith(QStringLiteral("plant database unreachable: ")));
  CHECK_FALSE(lib->statusText().contains(QStringLiteral("secret")));
  CHECK(lib->visiblePaths().isEmpty());
  Screenshot(&page, "review_plant_unreachable");

  // No URI set: says where to set it.
  page.setPlantDatabase(QString(), QString::fromStdString(cache.path()));
  Listed(lib);
  CHECK(lib->statusText().contains(QStringLiteral("Settings > Plant library")));

  lib->setSource(LibrarySource::kFolder);
  Listed(lib);
  REQUIRE(lib->visiblePaths().size() == 1);
  CHECK(lib->statusText().startsWith(QStringLiteral("1 of 1 session files")));
}

TEST_CASE("the background publisher publishes a closed session and keeps it queued while down") {
  test::App();
  PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  plant::test::TempFolder dir;
  plant::test::MakeSession(dir.File("a.drillcal"), "Cell 3", "WING-1", "2026-03-01T08:00:00.000Z");
  plant::test::MakeSession(dir.File("b.drillcal"), "Cell 3", "WING-1", "2026-03-02T08:00:00.000Z");
  PlantPublisher publisher;
  QSignalSpy spy(&publisher, &PlantPublisher::stateChanged);
  publisher.setDatabase(QString::fromStdString(s.Uri(db)), false);
  publisher.enqueueSession(QString::fromStdString(dir.File("a.drillcal")));
  WaitUntil([&] { return !publisher.isBusy(); }, "the publisher did not finish");
  INFO(publisher.lastRun().text.toStdString());
  CHECK(publisher.lastRun().ok);
  CHECK(publisher.lastRun().published == 1);
  CHECK(publisher.lastRun().remaining == 0);
  CHECK(s.Query(db, "SELECT count(*) FROM drillcal.sessions") == "1");
  CHECK(spy.count() >= 1);

  // The server unreachable: queued, said in the line, nothing lost.
  const int port = plant::test::FreePort();
  publisher.setDatabase(
      QStringLiteral("postgresql://pc:pw@127.0.0.1:%1/drillcal?connect_timeout=2").arg(port),
      false);
  WaitUntil([&] { return !publisher.isBusy(); }, "the publisher did not finish");
  publisher.enqueueSession(QString::fromStdString(dir.File("b.drillcal")));
  WaitUntil([&] { return !publisher.isBusy(); }, "the publisher did not finish");
  INFO(publisher.lastRun().text.toStdString());
  CHECK_FALSE(publisher.lastRun().ok);
  CHECK(publisher.lastRun().remaining == 1);
  CHECK(publisher.lastRun().text.contains(QStringLiteral("unreachable")));
  CHECK_FALSE(publisher.lastRun().text.contains(QStringLiteral("pw@")));
  CHECK(s.Query(db, "SELECT count(*) FROM drillcal.sessions") == "1");

  // The URI corrected: published at once although its back-off has not expired.
  publisher.setDatabase(QString::fromStdString(s.Uri(db)), false);
  WaitUntil([&] { return !publisher.isBusy(); }, "the publisher did not finish");
  CHECK(publisher.lastRun().ok);
  CHECK(publisher.lastRun().remaining == 0);
  CHECK(s.Query(db, "SELECT count(*) FROM drillcal.sessions") == "2");
}

TEST_CASE("the plant database URI is one setting, stored and refused with a password") {
  test::App();
  QTemporaryDir dir;
  QSettings store(dir.filePath(QStringLiteral("s.ini")), QSettings::IniFormat);
  AppSettings a;
  a.plant_database_uri = QStringLiteral("postgresql://cell3_pc@db.plant/drillcal");
  a.plant_publish_images = true;
  CHECK(a.Validate().isEmpty());
  SaveSettings(a, store);
  QStringList warnings;
  const AppSettings b = LoadSettings(store, &warnings);
  CHECK(warnings.isEmpty());
  CHECK(b.plant_database_uri == a.plant_database_uri);
  CHECK(b.plant_publish_images);
  CHECK(PlantUriProblem(QStringLiteral("postgresql://u:hunter2@db/drillcal")).contains("pgpass"));
  CHECK_FALSE(PlantUriProblem(QStringLiteral("postgresql://u:hunter2@db/drillcal"))
                  .contains(QStringLiteral("hunter2")));
  CHECK(PlantUriProblem(QStringLiteral("host=db password=x dbname=d")).contains("pgpass"));
  CHECK(PlantUriProblem(QStringLiteral("postgresql://db/x?nosuchoption=1"))
            .startsWith(QStringLiteral("Plant database URI: bad database URI")));
  CHECK(PlantUriProblem(QString()).isEmpty());
  // A stored URI with a password is dropped with a warning; the other settings stay.
  store.setValue(QStringLiteral("plant/database_uri"), QStringLiteral("postgresql://u:pw@db/x"));
  warnings.clear();
  const AppSettings c = LoadSettings(store, &warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings.front().contains(QStringLiteral("pgpass")));
  CHECK_FALSE(warnings.front().contains(QStringLiteral("pw@")));
  CHECK(c.plant_database_uri.isEmpty());
  CHECK(c.plant_publish_images);
}

}  // namespace drillcal::ui
