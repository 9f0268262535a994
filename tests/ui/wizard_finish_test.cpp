// "Finish session and write the report (PDF)..." on the export page, end to end on the virtual
// cell with the real MainWindow and wizard: disabled (and refused by the core when asked anyway)
// until the frame is saved or written; a cancelled file choice finishes nothing; finished, the
// session's file is closed and whole (no journal beside it, "session finished" audited once), the
// report's text (poppler's pdftotext) names the session's UUID and the SHA-256 of the file as it
// is on disk, the steps are no longer reachable and the next session starts normally. A report
// that cannot be written still finishes the session and says why on the start page.
#include "core/session/session_reader.h"
#include "tests/ui/ui_test_app.h"
#include "tests/ui/wizard_test_util.h"
#include "ui/start_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

using namespace drillcal;
using namespace drillcal::ui;
using namespace drillcal::ui::test;

namespace {

std::string PdfText(const QString& pdf) {
  const std::string exe = DRILLCAL_PDFTOTEXT;
  if (exe.empty() || exe.find("NOTFOUND") != std::string::npos)
    FAIL("pdftotext is missing: install poppler-utils (scripts/bootstrap.sh)");
  const std::string txt = pdf.toStdString() + ".txt";
  const std::string cmd = "'" + exe + "' '" + pdf.toStdString() + "' '" + txt + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream f(txt);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string Sha256Of(const QString& path) {
  QFile f(path);
  REQUIRE(f.open(QIODevice::ReadOnly));
  QCryptographicHash h(QCryptographicHash::Sha256);
  REQUIRE(h.addData(&f));
  return h.result().toHex().toStdString();
}

// What the controller answers to a finish asked directly (nullopt: no answer in time).
std::optional<QString> FinishThrough(WorkflowController& c, const QString& path) {
  std::optional<QString> error;
  auto conn = QObject::connect(&c, &WorkflowController::sessionFinished,
                               [&](const QString&, const QString& e) { error = e; });
  c.finishSession(path);
  WaitUntil([&] { return error.has_value(); }, 30000);
  QObject::disconnect(conn);
  return error;
}

QString StartMessage(MainWindow& window) {
  auto* label = window.startPage()->findChild<QLabel*>(QStringLiteral("StartMessage"));
  return label ? label->text() : QString();
}

}  // namespace

TEST_CASE_METHOD(WizardWindow,
                 "finishing a session closes its file and writes its report, then the next "
                 "session starts") {
  wizard.setWriteHandler([](const robot_export::WritePreview&) { return true; });
  REQUIRE(wizard.controller().setAutoConfirm(true));
  wizard.controller().setLiveView(false);
  std::vector<QString> asked;  // the suggested paths the chooser was given
  QString answer;
  wizard.setReportChooser([&](const QString& suggested) {
    asked.push_back(suggested);
    return answer;
  });
  QSignalSpy finished(&wizard, &Wizard::sessionFinished);

  REQUIRE(StartSession(window, wizard, QStringLiteral("WP-F1"), QStringLiteral("Anna")));
  const QString path1 = wizard.controller().sessionPath();
  REQUIRE(Calibrate(wizard));
  REQUIRE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  window.goToStep(WizardStep::kExport);
  ExportPage* ex = wizard.exportPage();
  REQUIRE(ex->hasFrame());
  // Before the frame is saved or written: the button is disabled and says what is missing ...
  CHECK_FALSE(ex->finishButton()->isEnabled());
  CHECK(ex->finishButton()->toolTip().contains("first save the frame"));
  // ... and a finish asked anyway is refused by the core, the session stays open.
  auto early = FinishThrough(wizard.controller(), path1);
  REQUIRE(early.has_value());
  INFO(early->toStdString());
  CHECK(early->contains("before its frame is saved"));
  CHECK(wizard.controller().sessionPath() == path1);
  CHECK(CountAudit(path1, "session finished") == 0);
  CHECK(asked.empty());

  // The frame written to the robot: the session is complete, the button enabled.
  REQUIRE(ClickAndWait(*ex));
  REQUIRE(WaitUntil([&] { return ex->finishButton()->isEnabled(); }, 10000));
  CHECK(ex->finishButton()->toolTip().contains("The session is complete"));

  // A cancelled file choice finishes nothing.
  answer.clear();
  QTest::mouseClick(ex->finishButton(), Qt::LeftButton);
  REQUIRE(asked.size() == 1);
  CHECK(asked[0] ==
        QFileInfo(path1).dir().filePath(QFileInfo(path1).completeBaseName() + "_report.pdf"));
  test::Pump(300);
  CHECK(finished.isEmpty());
  CHECK(wizard.controller().sessionPath() == path1);
  CHECK(window.currentStep() == WizardStep::kExport);
  CHECK(ex->finishButton()->isEnabled());

  // Finished with a report.
  const QString pdf1 = dir.filePath(QStringLiteral("first report.pdf"));
  answer = pdf1;
  QTest::mouseClick(ex->finishButton(), Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return finished.size() == 1; }, 60000));
  CHECK(finished[0][0].toString() == path1);
  CHECK(finished[0][1].toString() == pdf1);
  CHECK(window.currentStep() == WizardStep::kStart);
  CHECK(wizard.controller().sessionPath().isEmpty());
  const QString message = StartMessage(window);
  INFO(message.toStdString());
  CHECK(message.contains("finished"));
  CHECK(message.contains(pdf1));
  // The file alone holds the session: no journal, the finish audited once by its operator.
  CHECK_FALSE(QFileInfo::exists(path1 + "-wal"));
  CHECK_FALSE(QFileInfo::exists(path1 + "-journal"));
  CHECK(CountAudit(path1, "session finished") == 1);
  auto reader = session::SessionReader::Open(path1.toStdString());
  REQUIRE(reader.ok());
  auto resume = (*reader)->Resume();
  REQUIRE(resume.ok());
  CHECK(resume->complete);
  const std::string uuid = (*reader)->Session()->uuid;
  reader->reset();
  // The report: of this session, with the hash of the file as it is now (and stays).
  REQUIRE(QFileInfo::exists(pdf1));
  const std::string sha = Sha256Of(path1);
  CHECK(message.contains(QString::fromStdString(sha)));
  const std::string text = PdfText(pdf1);
  CHECK(text.find(uuid) != std::string::npos);
  CHECK(text.find(sha) != std::string::npos);
  CHECK(text.find("session finished") != std::string::npos);  // the audit log's last entry
  CHECK(text.find("WP-F1") != std::string::npos);
  // The steps of the finished session are no longer reachable; a finish asked again is refused.
  CHECK_FALSE(window.stepEnabled(WizardStep::kExport));
  CHECK_FALSE(window.stepEnabled(WizardStep::kPosition));
  auto again = FinishThrough(wizard.controller(), path1);
  REQUIRE(again.has_value());
  CHECK(again->contains("No session is open"));
  CHECK(Sha256Of(path1) == sha);

  // The next session starts as usual; its report cannot be written (no such folder): the session
  // is finished all the same and the start page says why.
  REQUIRE(StartSession(window, wizard, QStringLiteral("WP-F2"), QStringLiteral("Ben")));
  const QString path2 = wizard.controller().sessionPath();
  REQUIRE(path2 != path1);
  ex = wizard.exportPage();
  CHECK_FALSE(ex->finishButton()->isEnabled());
  REQUIRE(Calibrate(wizard));
  REQUIRE(MeasureBase(window, wizard, BaseChoice::kThreeHole));
  window.goToStep(WizardStep::kExport);
  REQUIRE(ClickAndWait(*ex));
  REQUIRE(WaitUntil([&] { return ex->finishButton()->isEnabled(); }, 10000));
  const QString pdf2 = dir.filePath(QStringLiteral("no such folder/second.pdf"));
  answer = pdf2;
  QTest::mouseClick(ex->finishButton(), Qt::LeftButton);
  REQUIRE(WaitUntil([&] { return finished.size() == 2; }, 60000));
  CHECK(finished[1][0].toString() == path2);
  CHECK(finished[1][1].toString().isEmpty());
  const QString message2 = StartMessage(window);
  INFO(message2.toStdString());
  CHECK(message2.contains("The report was not written"));
  CHECK(message2.contains("Report (PDF)"));
  CHECK_FALSE(QFileInfo::exists(pdf2));
  CHECK(CountAudit(path2, "session finished") == 1);
  CHECK_FALSE(QFileInfo::exists(path2 + "-wal"));
  CHECK(CountAudit(path1, "session finished") == 1);  // the first is untouched
  CHECK(Sha256Of(path1) == sha);
}
