// The wizard publishing to the plant library, end to end: the real MainWindow, wizard and the
// app's wiring (app/gui/plant_wiring.*) on the virtual cell, against a real PostgreSQL 15 server
// (tests/core/plant/pg_test_server.*). A session is published when the next one starts, a head
// check when it is stored; while the server is stopped closed sessions stay queued with the
// status bar's line and are published once it is back; a session still open when the application
// goes is queued and published at the next start. At the end the library holds each session
// exactly once, with its file's content hash.

#include "app/gui/plant_wiring.h"
#include "core/plant/publish_queue.h"
#include "core/plant/session_document.h"
#include "tests/core/plant/pg_test_server.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/main_window.h"
#include "ui/plant_publisher.h"
#include "ui/start_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

namespace {

// Generous: only a hang takes this long (the back-off after a failed attempt is 30 s).
constexpr int kPublishTimeoutMs = 240000;

plant::test::PgTestServer& Server() {
  plant::test::PgTestServer& s = plant::test::PgTestServer::Shared();
  INFO(s.error());
  REQUIRE(s.ok());
  if (!s.running()) REQUIRE(s.Start().empty());
  return s;
}

std::string UuidOf(const QString& path) {
  auto doc = plant::ReadSessionDocument(path.toStdString());
  INFO(path.toStdString());
  REQUIRE(doc.ok());
  return doc->uuid;
}

// The application as the operator starts it: the window on the test settings with the sessions in
// `dir` and the plant database `uri`, its wizard, and the app's publishing wiring.
struct GuiApp {
  GuiApp(const QTemporaryDir& dir, const std::string& uri)
      : w([&](AppSettings& s) {
          s.session_directory = dir.path();
          s.plant_database_uri = QString::fromStdString(uri);
        }) {
    publisher()->setInterval(200);  // the queue's back-off still decides what is due
    QObject::connect(publisher(), &PlantPublisher::stateChanged,
                     [this](const QString& text) { lines.push_back(text); });
    new drillcal::gui::PlantPublishing(w.window, w.wizard);
    w.wizard.controller().setLiveView(false);
  }
  PlantPublisher* publisher() const { return w.window.plantPublisher(); }
  QString statusLine() const {
    return w.window.plantStateLabel() ? w.window.plantStateLabel()->text() : QString();
  }
  bool Said(const QString& what) const {
    for (const QString& l : lines)
      if (l.contains(what)) return true;
    return false;
  }
  WizardWindow w;
  std::vector<QString> lines;  // every status line the publisher gave
};

}  // namespace

TEST_CASE(
    "the wizard publishes each closed session and head check, queues them while the server is "
    "down and a session open at quit for the next start") {
  plant::test::PgTestServer& s = Server();
  const std::string db = s.NewDatabase();
  const std::string uri = s.Uri(db);
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  auto count = [&](const std::string& where) {
    return s.Query(db, "SELECT count(*) FROM drillcal.sessions WHERE " + where);
  };
  auto held = [&](const QString& path) {
    return count("uuid::text = '" + UuidOf(path) + "'") == "1";
  };

  auto app = std::make_unique<GuiApp>(dir, uri);
  REQUIRE(app->w.wizard.controller().setAutoConfirm(true));

  // Session 1 (steps 1-3, the calibration a head check needs) is published when session 2 starts,
  // not before.
  REQUIRE(
      StartSession(app->w.window, app->w.wizard, QStringLiteral("WP-1"), QStringLiteral("Anna")));
  const QString path1 = app->w.wizard.controller().sessionPath();
  REQUIRE(Calibrate(app->w.wizard));
  // Nothing was published yet (the first publish creates the schema).
  CHECK(s.Query(db, "SELECT to_regclass('drillcal.sessions') IS NULL") == "t");
  REQUIRE(
      StartSession(app->w.window, app->w.wizard, QStringLiteral("WP-2"), QStringLiteral("Ben")));
  const QString path2 = app->w.wizard.controller().sessionPath();
  REQUIRE(path2 != path1);
  REQUIRE(WaitUntil([&] { return held(path1); }, kPublishTimeoutMs));
  REQUIRE(WaitUntil([&] { return app->statusLine().contains(QStringLiteral("published")); },
                    kPublishTimeoutMs));
  INFO(app->statusLine().toStdString());
  CHECK(app->statusLine().startsWith(QStringLiteral("Plant library: 1 session published")));
  CHECK(count("true") == "1");

  // A head check from the start page is published once it is stored.
  app->w.window.goToStep(WizardStep::kStart);
  StartPage* start = app->w.window.startPage();
  REQUIRE(start != nullptr);
  start->headCheckButton()->click();
  REQUIRE(
      WaitUntil([&] { return start->message().contains(QStringLiteral("Stored in")); }, 120000));
  const QString check = start->message().section(QStringLiteral("Stored in "), 1).chopped(1);
  REQUIRE(QFileInfo::exists(check));
  REQUIRE(WaitUntil([&] { return held(check); }, kPublishTimeoutMs));
  CHECK(count("kind = 'head_check'") == "1");

  // The server stopped: sessions 2 and 3 close, stay queued, and the status bar says why.
  s.Stop();
  REQUIRE(
      StartSession(app->w.window, app->w.wizard, QStringLiteral("WP-3"), QStringLiteral("Cleo")));
  const QString path3 = app->w.wizard.controller().sessionPath();
  REQUIRE(WaitUntil([&] { return app->Said(QStringLiteral("unreachable")); }, kPublishTimeoutMs));
  REQUIRE(
      StartSession(app->w.window, app->w.wizard, QStringLiteral("WP-4"), QStringLiteral("Dan")));
  const QString path4 = app->w.wizard.controller().sessionPath();
  REQUIRE(WaitUntil([&] { return app->publisher()->lastRun().remaining == 2; }, kPublishTimeoutMs));
  {
    INFO(app->statusLine().toStdString());
    CHECK(app->statusLine().contains(QStringLiteral("unreachable")));
    CHECK(app->statusLine().contains(QStringLiteral("2 sessions queued")));
  }
  // The server back: both are published after their back-off, on the publisher's own ticks.
  REQUIRE(s.Start().empty());
  REQUIRE(WaitUntil([&] { return held(path2) && held(path3); }, kPublishTimeoutMs));
  REQUIRE(WaitUntil([&] { return app->publisher()->lastRun().remaining == 0; }, kPublishTimeoutMs));

  // The application goes with session 4 open: queued beside it, not published.
  const QString queue = QDir(dir.path()).filePath(QString::fromLatin1(plant::kQueueFileName));
  // (No tick may run while it goes: one could publish session 4 as soon as it is queued.)
  app->publisher()->setInterval(3600 * 1000);
  REQUIRE(WaitUntil([&] { return !app->publisher()->isBusy(); }, kPublishTimeoutMs));
  app.reset();
  {
    auto q = plant::PublishQueue::Open(queue.toStdString());
    REQUIRE(q.ok());
    auto pending = (*q)->Pending();
    REQUIRE(pending.ok());
    REQUIRE(pending->size() == 1);
    CHECK(QFileInfo(QString::fromStdString(pending->front().path)) == QFileInfo(path4));
  }
  CHECK_FALSE(held(path4));

  // The next start publishes it from the folder's queue.
  app = std::make_unique<GuiApp>(dir, uri);
  REQUIRE(WaitUntil([&] { return held(path4); }, kPublishTimeoutMs));
  REQUIRE(WaitUntil([&] { return app->publisher()->lastRun().remaining == 0; }, kPublishTimeoutMs));

  // Each session exactly once, with the content hash of its file as it is now.
  CHECK(count("true") == "5");
  for (const QString& p : {path1, path2, path3, path4, check}) {
    INFO(p.toStdString());
    auto doc = plant::ReadSessionDocument(p.toStdString());
    REQUIRE(doc.ok());
    CHECK(s.Query(db, "SELECT content_hash FROM drillcal.sessions WHERE uuid::text = '" +
                          doc->uuid + "'") == doc->content_hash);
  }
  CHECK(s.Query(db, "SELECT count(DISTINCT uuid) FROM drillcal.sessions") == "5");
}
