// The review's "Report (PDF)..." (ui/review/session_detail_view): disabled until a session is on
// screen, asks for the file name (the chooser is injected here; it suggests <session>_report.pdf
// beside the session), writes the report of the session on screen and says so; a cancelled
// choice writes nothing; a folder that cannot be written is said under the header.
#include "tests/ui/review_fixture.h"
#include "tests/ui/ui_test_app.h"
#include "ui/review/session_detail_view.h"

#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace drillcal::ui;

namespace {

std::string PdfText(const std::string& pdf) {
  const std::string txt = pdf + ".txt";
  const std::string exe = DRILLCAL_PDFTOTEXT;
  if (exe.empty() || exe.find("NOTFOUND") != std::string::npos)
    FAIL("pdftotext is missing: install poppler-utils (scripts/bootstrap.sh)");
  const std::string cmd = "'" + exe + "' -layout '" + pdf + "' '" + txt + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream f(txt);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("the review's Report (PDF) button writes the report of the session on screen") {
  test::App();
  const auto& fx = test::Fixture();
  REQUIRE_FALSE(fx.trend_sessions.isEmpty());
  SessionDetailView view;
  view.resize(1280, 800);
  view.show();
  CHECK_FALSE(view.reportButton()->isEnabled());
  QString error;
  REQUIRE(view.openSession(fx.trend_sessions.front(), &error));
  REQUIRE(view.reportButton()->isEnabled());
  QTemporaryDir dir;
  REQUIRE(dir.isValid());
  const QString pdf = dir.filePath("review report.pdf");
  QString suggested;
  int asked = 0;

  SECTION("a chosen file gets the report") {
    view.setReportFileChooser([&](const QString& s) {
      ++asked;
      suggested = s;
      return pdf;
    });
    view.reportButton()->click();
    // A picture of the view to look at (DRILLCAL_UI_TEST_DUMP=DIR, on a display: the view's
    // OpenGL parts are not drawn on the offscreen platform).
    if (qEnvironmentVariableIsSet("DRILLCAL_UI_TEST_DUMP")) {
      test::Pump(50);
      test::Dump(view.grab().toImage(), "review_report_button");
    }
    CHECK(asked == 1);
    CHECK(QFileInfo(suggested).fileName() ==
          QFileInfo(fx.trend_sessions.front()).completeBaseName() + "_report.pdf");
    CHECK(QFileInfo(suggested).absolutePath() ==
          QFileInfo(fx.trend_sessions.front()).absolutePath());
    REQUIRE(QFileInfo::exists(pdf));
    CHECK(view.reportStatus()->isVisible());
    CHECK(view.reportStatus()->text().contains("Report written"));
    const std::string text = PdfText(pdf.toStdString());
    CHECK(text.find("Cell 3 / KR500") != std::string::npos);
    CHECK(text.find("WING-L-0042") != std::string::npos);
    CHECK(text.find("Page 1 of") != std::string::npos);
  }
  SECTION("a cancelled choice writes nothing") {
    view.setReportFileChooser([&](const QString&) {
      ++asked;
      return QString();
    });
    view.reportButton()->click();
    CHECK(asked == 1);
    CHECK_FALSE(QFileInfo::exists(pdf));
    CHECK_FALSE(view.reportStatus()->isVisible());
  }
  SECTION("a folder that cannot be written is said, and no file is left") {
    const QString bad = "/nonexistent-drillcal-folder/report.pdf";
    view.setReportFileChooser([&](const QString&) { return bad; });
    view.reportButton()->click();
    CHECK(view.reportStatus()->text().contains("not written"));
    CHECK(view.reportStatus()->text().contains(bad));
    CHECK_FALSE(QFileInfo::exists(bad));
  }
}

TEST_CASE("the review's Report (PDF) button stays off for a damaged session") {
  test::App();
  const auto& fx = test::Fixture();
  SessionDetailView view;
  QString error;
  CHECK_FALSE(view.openSession(fx.truncated_file, &error));
  CHECK_FALSE(view.reportButton()->isEnabled());
  CHECK_FALSE(view.openSession(fx.garbage_file, &error));
  CHECK_FALSE(view.reportButton()->isEnabled());
}
