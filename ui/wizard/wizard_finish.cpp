// The end of a session from the export page: "Finish session and write the report (PDF)..."
// asks for the PDF, the controller finishes the session in the core (workflow::OpenSession::Finish)
// and the report is made from the closed file (docs/REPORT.md).
#include "ui/review/session_detail_view.h"
#include "ui/start_page.h"
#include "ui/wizard/export_page.h"
#include "ui/wizard/wizard.h"
#include "ui/wizard/workflow_controller.h"

#include "i18n/language.h"
#include "report/session_report.h"
#include <QApplication>

#include <utility>

namespace drillcal::ui {

void Wizard::finishSession() {
  const QString session = export_->sessionPath();
  if (session.isEmpty() || running_ || export_->isBusy()) return;
  const QString suggested = SessionDetailView::SuggestedReportPath(session);
  const QString pdf = report_chooser_ ? report_chooser_(suggested)
                                      : SessionDetailView::AskReportPath(&window_, suggested);
  if (pdf.isEmpty()) return;  // cancelled: the session stays open
  pending_report_ = pdf;
  export_->setBusy(true, tr("Finishing the session and closing its file..."));
  controller_->finishSession(session);
}

void Wizard::onSessionFinished(const QString& path, const QString& error) {
  const QString pdf = std::exchange(pending_report_, QString());
  if (!error.isEmpty()) {  // refused: the session is open as it was
    if (path == export_->sessionPath()) {
      export_->setBusy(false);
      export_->showError(tr("The session was not finished: %1").arg(error));
    }
    return;
  }
  // The session is closed: its steps are no longer reachable, the next one starts at Start.
  running_.reset();
  setSessionSteps(false);
  QString message = tr("Session %1 finished: its file is closed.").arg(path);
  QString written;
  if (!pdf.isEmpty()) {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    auto report = report::WriteSessionReport(path.toStdString(), pdf.toStdString());
    QApplication::restoreOverrideCursor();
    if (report) {
      written = pdf;
      message += QLatin1Char(' ') + tr("Report written to %1 (%2 pages; SHA-256 of the session "
                                       "file %3).")
                                        .arg(pdf)
                                        .arg(report->pages)
                                        .arg(QString::fromStdString(report->sha256));
    } else {
      message += QLatin1Char(' ') + tr("The report was not written: %1 Write it from the "
                                       "review (Report (PDF)...).")
                                        .arg(i18n::CoreText(report.error().message));
    }
  }
  window_.goToStep(WizardStep::kStart);
  if (StartPage* sp = window_.startPage())
    sp->setMessage(message, written.isEmpty() && !pdf.isEmpty());
  updateNext();
  emit sessionFinished(path, written);
}

}  // namespace drillcal::ui
