#include "ui/wizard/export_page.h"

#include "ui/wizard/page_util.h"

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace drillcal::ui {

using robot_export::ExportFormat;

ExportPage::ExportPage(QWidget* parent)
    : StepPage(WizardStep::kExport,
               tr("Choose the robot's format and press Write to robot: the corrected base is "
                  "checked against the plausibility limits, written to BASE_DATA[n], read back and "
                  "compared. Or copy or save the text for the robot program."),
               tr("Write to robot"), parent) {
  auto* left = new QVBoxLayout;
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Format:"), this));
  format_ = new QComboBox(this);
  format_->setObjectName(QStringLiteral("ExportFormat"));
  for (ExportFormat f : {ExportFormat::kKuka, ExportFormat::kAbb, ExportFormat::kFanuc,
                         ExportFormat::kJson, ExportFormat::kCsv})
    format_->addItem(QString::fromLatin1(robot_export::ExportFormatName(f)), static_cast<int>(f));
  row->addWidget(format_);
  auto* copy = new QPushButton(tr("Copy"), this);
  copy->setObjectName(QStringLiteral("CopyButton"));
  auto* save = new QPushButton(tr("Save to file..."), this);
  save->setObjectName(QStringLiteral("SaveButton"));
  row->addWidget(copy);
  row->addWidget(save);
  row->addStretch(1);
  left->addLayout(row);
  text_ = new QPlainTextEdit(this);
  text_->setObjectName(QStringLiteral("ExportText"));
  text_->setReadOnly(true);
  QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  mono.setPointSizeF(std::max(10.5, font().pointSizeF()));
  text_->setFont(mono);
  text_->setPlaceholderText(tr("Complete the base detection (step 4) first."));
  left->addWidget(text_, 1);
  contentLayout()->addLayout(left, 3);
  auto* right = new QVBoxLayout;
  frame_ = MakeSummaryLabel(this);
  right->addWidget(frame_);
  outcome_ = MakeSummaryLabel(this);
  outcome_->setObjectName(QStringLiteral("ExportOutcome"));
  right->addWidget(outcome_);
  right->addStretch(1);
  contentLayout()->addLayout(right, 2);
  connect(format_, &QComboBox::currentIndexChanged, this, [this] { refreshText(); });
  connect(copy, &QPushButton::clicked, this,
          [this] { QApplication::clipboard()->setText(text_->toPlainText()); });
  connect(save, &QPushButton::clicked, this, &ExportPage::saveToFile);
  connect(this, &StepPage::measureRequested, this, &ExportPage::writeRequested);
  measureButton()->setEnabled(false);
}

ExportFormat ExportPage::format() const {
  return static_cast<ExportFormat>(format_->currentData().toInt());
}

void ExportPage::setFormat(ExportFormat f) {
  format_->setCurrentIndex(format_->findData(static_cast<int>(f)));
}

void ExportPage::setFrame(const BaseOutcome& o, BaseMethod method, const QString& comment) {
  auto it = o.result.frames.find(method);
  if (it == o.result.frames.end()) {
    request_.reset();
    frame_->setText(tr("<span style='color:#c62828'>No %1 frame to export.</span>")
                        .arg(QString::fromLatin1(BaseMethodName(method))));
    measureButton()->setEnabled(false);
    refreshText();
    return;
  }
  robot_export::ExportRequest r;
  r.actual_from_nominal = it->second.actual_from_nominal;
  r.nominal_base = o.base_from_workpiece_nominal;
  r.base_index = o.base_index;
  r.comment = comment.toStdString();
  request_ = r;
  const XyzAbc c = XyzAbcFromRigid(r.actual_from_nominal);
  const XyzAbc b = XyzAbcFromRigid(r.ExportedFrame());
  frame_->setText(
      tr("<p><b>Frame (%1)</b></p>"
         "<table cellpadding='3'><tr><td>Correction C</td><td>X %2 Y %3 Z %4 mm<br>A "
         "%5 B %6 C %7 deg</td></tr>"
         "<tr><td><b>BASE_DATA[%8]</b> (C * nominal base)</td><td>X %9 Y %10 Z %11 "
         "mm<br>A %12 B %13 C %14 deg</td></tr></table>")
          .arg(QString::fromLatin1(BaseMethodName(method)))
          .arg(Num(c.x, 4), Num(c.y, 4), Num(c.z, 4), Num(c.a, 5), Num(c.b, 5), Num(c.c, 5))
          .arg(r.base_index)
          .arg(Num(b.x, 4), Num(b.y, 4), Num(b.z, 4), Num(b.a, 5), Num(b.b, 5), Num(b.c, 5)));
  measureButton()->setEnabled(true);
  refreshText();
}

void ExportPage::clearFrame() {
  request_.reset();
  gate_override_.reset();
  frame_->clear();
  outcome_->clear();
  measureButton()->setEnabled(false);
  setAcceptance(std::nullopt);
  refreshText();
}

void ExportPage::refreshText() {
  if (!request_) {
    text_->clear();
    return;
  }
  auto text = robot_export::WriteExport(format(), *request_);
  text_->setPlainText(text ? QString::fromStdString(*text)
                           : tr("Cannot export in this format: %1")
                                 .arg(QString::fromStdString(text.error().message)));
}

QString ExportPage::exportText() const { return text_->toPlainText(); }

void ExportPage::saveToFile() {
  if (!request_) return;
  const QString fmt = QString::fromLatin1(robot_export::ExportFormatName(format()));
  const QString path = QFileDialog::getSaveFileName(this, tr("Save export"),
                                                    QStringLiteral("drillcal_base.%1").arg(fmt));
  if (path.isEmpty()) return;
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      f.write(text_->toPlainText().toUtf8()) < 0) {
    showError(tr("Could not write %1: %2").arg(path, f.errorString()));
    return;
  }
  f.close();
  showSaved(path);
  emit saved(path, fmt);
}

void ExportPage::showSaved(const QString& path) {
  outcome_->setText(
      tr("<p style='color:#2e7d32'><b>Saved</b> to %1.</p>").arg(path.toHtmlEscaped()));
  Acceptance a;
  setAcceptance(a);
}

void ExportPage::showWriteReport(const RobotWriteReport& r) {
  setBusy(false);
  if (!r.ok) {
    outcome_->setText(
        tr("<p style='color:#c62828'><b>Not written:</b> %1</p>").arg(r.message.toHtmlEscaped()));
    Acceptance a;
    a.Raise(Verdict::kRed, r.message.toStdString());
    setAcceptance(a);
    return;
  }
  const XyzAbc& w = r.outcome.written;
  const XyzAbc& b = r.outcome.read_back;
  outcome_->setText(
      tr("<p style='color:#2e7d32'><b>Written and verified.</b> %1</p>"
         "<table cellpadding='3'><tr><td>sent</td><td>X %2 Y %3 Z %4 A %5 B %6 C %7</td></tr>"
         "<tr><td>read back</td><td>X %8 Y %9 Z %10 A %11 B %12 C %13</td></tr></table>%14")
          .arg(r.message.toHtmlEscaped())
          .arg(Num(w.x, 4), Num(w.y, 4), Num(w.z, 4), Num(w.a, 5), Num(w.b, 5), Num(w.c, 5))
          .arg(Num(b.x, 4), Num(b.y, 4), Num(b.z, 4), Num(b.a, 5), Num(b.b, 5), Num(b.c, 5))
          .arg(r.outcome.overridden ? tr("<p style='color:#6a1b9a'>The plausibility gate was "
                                         "overridden by an engineer (recorded).</p>")
                                    : QString()));
  setAcceptance(Acceptance{});
}

QString ExportPage::outcomeText() const { return outcome_->text(); }

}  // namespace drillcal::ui
