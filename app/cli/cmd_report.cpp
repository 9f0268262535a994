// drillcal-cli report: the session report as a PDF, from the session file alone (docs/REPORT.md).
#include "app/cli/cli_io.h"
#include "app/cli/command.h"

#include "i18n/language.h"
#include "report/session_report.h"
#include <QByteArray>
#include <QGuiApplication>
#include <QString>
#include <QtGlobal>

#include <cstdio>
#include <memory>
#include <string>

namespace drillcal::cli {
namespace {

struct ReportArgs {
  std::string file, out;
  std::string language = "en";
};

// Qt's own notes (a missing XDG_RUNTIME_DIR under the offscreen platform) are not the command's
// output: only its warnings about real failures reach stderr.
void QtMessages(QtMsgType type, const QMessageLogContext&, const QString& message) {
  if (type == QtDebugMsg || type == QtInfoMsg) return;
  if (message.contains("XDG_RUNTIME_DIR")) return;
  std::fprintf(stderr, "drillcal-cli: Qt: %s\n", message.toLocal8Bit().constData());
}

int RunReport(const ReportArgs& a) {
  qInstallMessageHandler(&QtMessages);
  // Headless: fonts and the PDF writer need a QGuiApplication, not a display.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "drillcal-cli";
  static char* argv[] = {name, nullptr};
  std::unique_ptr<QGuiApplication> app;
  if (!QGuiApplication::instance()) app = std::make_unique<QGuiApplication>(argc, argv);
  // The report's language (docs/TRANSLATION.md); the session file itself is the same in every one.
  if (auto installed = i18n::SetLanguage(QString::fromStdString(a.language)); !installed) {
    PrintError("report: " + installed.error().message);
    return kExitBadInput;
  }
  auto written = report::WriteSessionReport(a.file, a.out);
  if (!written) {
    // A damaged, foreign or missing session (or a report file that cannot be written) is bad
    // input; no report file is left behind.
    PrintError("report: " + written.error().message);
    return kExitBadInput;
  }
  std::printf("wrote %s (%d pages; session SHA-256 %s)\n", written->path.c_str(), written->pages,
              written->sha256.c_str());
  return kExitOk;
}

void Setup(CLI::App& app, int& exit_code) {
  auto r = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "The session report as a PDF from the session file alone: cell, workpiece, operator, the "
      "calibration in use, every step with its verdict, numbers, uncertainties, residuals, "
      "images and plots, the exported frame and its read-back, the audit log, the file's SHA-256 "
      "(docs/REPORT.md)");
  cmd->add_option("SESSION", r->file, "session file (opened read-only)")->required();
  cmd->add_option("--out", r->out, "the PDF to write (replaced only when complete)")->required();
  cmd->add_option("--language", r->language,
                  "the report's language: en (default) or de (docs/TRANSLATION.md)");
  cmd->callback([r, &exit_code] { exit_code = RunReport(*r); });
}

const bool kRegistered = RegisterCommand(73, &Setup);

}  // namespace
}  // namespace drillcal::cli
