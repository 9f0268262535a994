#include "ui/wizard/export_page.h"

#include "core/common/format.h"
#include "ui/wizard/page_util.h"
#include "ui/wizard/worker_text.h"

#include "i18n/language.h"
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include <algorithm>

namespace drillcal::ui {

using robot_export::ExportFormat;

namespace {

// The controller's or the file's name as its maker writes it (not translated).
QString FormatLabel(ExportFormat f) {
  switch (f) {
    case ExportFormat::kKuka:
      return QStringLiteral("KUKA (KRL)");
    case ExportFormat::kAbb:
      return QStringLiteral("ABB (RAPID)");
    case ExportFormat::kFanuc:
      return QStringLiteral("FANUC (TP)");
    case ExportFormat::kJson:
      return QStringLiteral("JSON");
    case ExportFormat::kCsv:
      return QStringLiteral("CSV");
  }
  return QString::fromLatin1(robot_export::ExportFormatName(f));
}

QString MethodTitle(const workflow::ExportCandidate& c) {
  const QString method = c.ref.method == BaseMethod::kLeastSquares ? ExportPage::tr("least squares")
                         : c.ref.method == BaseMethod::kDirect     ? ExportPage::tr("direct")
                                                                   : ExportPage::tr("two-hole");
  return ExportPage::tr("run %1: %2 (%3)")
      .arg(c.ref.run)
      .arg(method, c.choice == workflow::BaseChoice::kTwoHole ? ExportPage::tr("two-hole")
                                                              : ExportPage::tr("three-hole"));
}

}  // namespace

ExportPage::ExportPage(QWidget* parent)
    : StepPage(WizardStep::kExport,
               tr("Choose the frame and the robot's format, then press Write to robot: the "
                  "corrected base is checked against the plausibility limits, you confirm the old "
                  "and the new value, it is written to BASE_DATA[n], read back and compared. Or "
                  "copy or save the text for the robot program."),
               tr("Write to robot"), parent) {
  auto* left = new QVBoxLayout;
  auto* pick = new QHBoxLayout;
  pick->addWidget(new QLabel(tr("Frame:"), this));
  frame_choice_ = new QComboBox(this);
  frame_choice_->setObjectName(QStringLiteral("ExportFrameChoice"));
  frame_choice_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  frame_choice_->setPlaceholderText(tr("no frame of this session yet"));
  pick->addWidget(frame_choice_, 1);
  write_zones_ = new QPushButton(tr("Write every zone..."), this);
  write_zones_->setObjectName(QStringLiteral("WriteEveryZone"));
  write_zones_->setToolTip(
      tr("Writes the newest frame of every compensation zone to its own BASE_DATA[n]: each zone's "
         "old and new value is confirmed, one sign-off names every zone and base, then each is "
         "written and read back."));
  write_zones_->hide();
  connect(write_zones_, &QPushButton::clicked, this, &ExportPage::zonesWriteRequested);
  pick->addWidget(write_zones_);
  left->addLayout(pick);
  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Format:"), this));
  format_ = new QComboBox(this);
  format_->setObjectName(QStringLiteral("ExportFormat"));
  for (ExportFormat f : {ExportFormat::kKuka, ExportFormat::kAbb, ExportFormat::kFanuc,
                         ExportFormat::kJson, ExportFormat::kCsv})
    format_->addItem(FormatLabel(f), static_cast<int>(f));
  row->addWidget(format_);
  copy_ = new QPushButton(tr("Copy"), this);
  copy_->setObjectName(QStringLiteral("CopyButton"));
  save_ = new QPushButton(tr("Save to file..."), this);
  save_->setObjectName(QStringLiteral("SaveButton"));
  row->addWidget(copy_);
  row->addWidget(save_);
  row->addStretch(1);
  left->addLayout(row);
  text_ = new QPlainTextEdit(this);
  text_->setObjectName(QStringLiteral("ExportText"));
  text_->setReadOnly(true);
  QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  mono.setPointSizeF(std::max(10.5, font().pointSizeF()));
  text_->setFont(mono);
  text_->setPlaceholderText(tr("Complete the base detection of this session (step 4) first."));
  left->addWidget(text_, 1);
  contentLayout()->addLayout(left, 3);
  // The frame's description and the outcome scroll when the window is small (1280x800).
  auto* right_box = new QWidget(this);
  auto* right = new QVBoxLayout(right_box);
  right->setContentsMargins(0, 0, 0, 0);
  auto* right_area = new QScrollArea(this);
  right_area->setObjectName(QStringLiteral("ExportDetails"));
  right_area->setWidget(right_box);
  right_area->setWidgetResizable(true);
  right_area->setFrameShape(QFrame::NoFrame);
  // It wraps to its width and scrolls down, never sideways (a cut line is a wrong reading).
  right_area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  frame_ = MakeSummaryLabel(this);
  frame_->setObjectName(QStringLiteral("ExportFrame"));
  frame_->setText(tr("<i>No frame of this session yet: run the base detection (step 4).</i>"));
  right->addWidget(frame_);
  outcome_ = MakeSummaryLabel(this);
  outcome_->setObjectName(QStringLiteral("ExportOutcome"));
  right->addWidget(outcome_);
  right->addStretch(1);
  // The end of the session (its file closed and whole, then its report made from it), beside the
  // step's buttons; its tooltip says what it does, or what is missing while it is disabled.
  finish_ = new QPushButton(tr("Finish session and write the &report (PDF)..."), this);
  finish_->setObjectName(QStringLiteral("FinishSession"));
  finish_->setMinimumHeight(44);
  finish_->setAutoDefault(false);
  connect(finish_, &QPushButton::clicked, this, &ExportPage::finishRequested);
  actionsLayout()->addWidget(finish_);
  setSessionComplete(false);
  // Not while a write or the finish itself is under way.
  connect(this, &StepPage::acceptabilityChanged, this,
          [this] { finish_->setEnabled(complete_ && !isBusy()); });
  contentLayout()->addWidget(right_area, 2);
  connect(format_, &QComboBox::currentIndexChanged, this, [this] { refreshText(); });
  connect(frame_choice_, &QComboBox::activated, this, [this](int i) {
    operator_chose_ = true;
    choose(i);
  });
  connect(copy_, &QPushButton::clicked, this, [this] {
    if (!chosen_) return;
    QApplication::clipboard()->setText(text_->toPlainText());
    setBusy(false, tr("Copied the %1 text of %2 to the clipboard.")
                       .arg(format_->currentText(), MethodTitle(*chosen_)));
  });
  connect(save_, &QPushButton::clicked, this, &ExportPage::saveToFile);
  connect(this, &StepPage::measureRequested, this, &ExportPage::writeRequested);
  choose(-1);
}

void ExportPage::setSessionComplete(bool complete) {
  complete_ = complete;
  finish_->setEnabled(complete && !isBusy());
  finish_->setToolTip(
      complete ? tr("The session is complete. Finishing it closes its file (nothing can be added "
                    "to it afterwards) and writes its report: every step, the frame exported, "
                    "the audit log and the file's SHA-256.")
               : tr("To finish the session and write its report, first save the frame to a file "
                    "or write it to the robot."));
}

ExportFormat ExportPage::format() const {
  return static_cast<ExportFormat>(format_->currentData().toInt());
}

void ExportPage::setFormat(ExportFormat f) {
  format_->setCurrentIndex(format_->findData(static_cast<int>(f)));
}

void ExportPage::setFrames(const QString& session_path,
                           const std::vector<workflow::ExportCandidate>& frames,
                           const std::optional<workflow::FrameRef>& preferred) {
  // The operator's own pick stays chosen while it is offered; otherwise the session's default
  // (after a re-solve: the newest run of the best verdict).
  if (session_path != session_path_) operator_chose_ = false;
  const std::optional<workflow::FrameRef> before =
      chosen_ && operator_chose_ && session_path == session_path_ ? std::optional(chosen_->ref)
                                                                  : std::nullopt;
  session_path_ = session_path;
  frames_.clear();
  for (const auto& f : frames)
    if (QString::fromStdString(f.session_path) == session_path) frames_.push_back(f);
  frame_choice_->clear();
  int pick = -1;
  for (int i = 0; i < static_cast<int>(frames_.size()); ++i) {
    const auto& f = frames_[i];
    frame_choice_->addItem(
        tr("%1, %2").arg(MethodTitle(f), VerdictText(f.acceptance.verdict).toUpper()));
    if (before && f.ref == *before) pick = i;
  }
  if (pick < 0 && preferred) {
    for (int i = 0; i < static_cast<int>(frames_.size()); ++i)
      if (frames_[i].ref == *preferred) pick = i;
  }
  if (pick < 0 && !frames_.empty()) pick = 0;
  choose(pick);
  const bool zoned =
      std::any_of(frames_.begin(), frames_.end(),
                  [](const workflow::ExportCandidate& f) { return !f.zone.empty(); });
  write_zones_->setVisible(zoned);
}

bool ExportPage::selectFrame(const workflow::FrameRef& ref) {
  for (int i = 0; i < static_cast<int>(frames_.size()); ++i) {
    if (frames_[i].ref == ref) {
      operator_chose_ = true;
      choose(i);
      return true;
    }
  }
  return false;
}

void ExportPage::choose(int index) {
  const bool other = !(chosen_ && index >= 0 && index < static_cast<int>(frames_.size()) &&
                       frames_[index].ref == chosen_->ref);
  if (index < 0 || index >= static_cast<int>(frames_.size())) {
    chosen_.reset();
  } else {
    chosen_ = frames_[index];
  }
  frame_choice_->setCurrentIndex(chosen_ ? index : -1);
  if (other) {  // another frame: the earlier outcome and gate override do not apply to it
    gate_override_.reset();
    outcome_->clear();
    setAcceptance(std::nullopt);
  }
  const bool have = chosen_.has_value();
  setActionAvailable(have, tr("No frame of this session to write yet."));
  copy_->setEnabled(have);
  save_->setEnabled(have);
  frame_choice_->setEnabled(!frames_.empty());
  if (!have) {
    frame_->setText(tr("<i>No frame of this session yet: run the base detection (step 4).</i>"));
    refreshText();
    return;
  }
  const auto& f = *chosen_;
  const auto r = request();
  const XyzAbc c = XyzAbcFromRigid(r->actual_from_nominal);
  const XyzAbc b = XyzAbcFromRigid(r->ExportedFrame());
  // Paragraphs, not a table: the panel is about 350 px wide at 1280x800 and a pose line needs
  // its width; the session's file name may break after '_' and '-'.
  frame_->setText(
      tr("<p><b>Frame to export:</b> %1<br>session %2, stored %3, result %4</p>"
         "<p><b>Verdict of this frame:</b> %5</p>"
         "<p><b>Correction C</b><br>X %6 &nbsp;Y %7 &nbsp;Z %8 mm<br>A %9 &nbsp;B %10 &nbsp;C %11 "
         "deg</p>")
          .arg(MethodTitle(f).toHtmlEscaped(),
               BreakableName(QFileInfo(QString::fromStdString(f.session_path)).fileName())
                   .toHtmlEscaped(),
               QString::fromStdString(f.stored_utc).toHtmlEscaped())
          .arg(f.result_id)
          .arg(VerdictHtml(f.acceptance))
          .arg(Num(c.x, 4), Num(c.y, 4), Num(c.z, 4), Num(c.a, 5), Num(c.b, 5), Num(c.c, 5)) +
      tr("<p><b>BASE_DATA[%1]</b> (corrected base = C * nominal base)<br>X %2 &nbsp;Y %3 "
         "&nbsp;Z %4 mm<br>A %5 &nbsp;B %6 &nbsp;C %7 deg</p>")
          .arg(r->base_index)
          .arg(Num(b.x, 4), Num(b.y, 4), Num(b.z, 4), Num(b.a, 5), Num(b.b, 5), Num(b.c, 5)));
  refreshText();
}

std::optional<robot_export::ExportRequest> ExportPage::request() const {
  if (!chosen_) return std::nullopt;
  robot_export::ExportRequest r;
  r.actual_from_nominal = chosen_->actual_from_nominal;
  r.nominal_base = chosen_->base_from_workpiece_nominal;
  r.base_index = chosen_->base_index;
  // In the robot program's text: English, as every export (docs/TRANSLATION.md).
  r.comment = QStringLiteral("drillcal session %1, %2")
                  .arg(QFileInfo(QString::fromStdString(chosen_->session_path)).fileName(),
                       QString::fromStdString(chosen_->Describe()))
                  .toStdString();
  return r;
}

void ExportPage::refreshText() {
  const auto r = request();
  if (!r) {
    text_->clear();
    return;
  }
  auto text = robot_export::WriteExport(format(), *r);
  text_->setPlainText(
      text ? QString::fromStdString(*text)
           : tr("Cannot export in this format: %1").arg(i18n::CoreText(text.error().message)));
}

QString ExportPage::exportText() const { return text_->toPlainText(); }

QString ExportPage::frameText() const {
  // As read: without the break opportunities of BreakableName.
  QString t = frame_->text();
  t.remove(QChar(0x200B));
  return t;
}

void ExportPage::saveToFile() {
  if (!chosen_) return;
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
  // A later success replaces an earlier failure on the message line.
  setBusy(false, tr("Saved to %1.").arg(path));
  outcome_->setText(tr("<p style='color:#2e7d32'><b>Saved</b> to %1 (%2).</p>")
                        .arg(path.toHtmlEscaped(), chosen_ ? MethodTitle(*chosen_) : QString()));
  // The export's verdict is the frame's, never a fresh green.
  if (chosen_) setAcceptance(chosen_->acceptance);
}

void ExportPage::showWriteReport(const RobotWriteReport& r) {
  setBusy(false);
  if (!r.ok) {
    QString why = r.message;
    const QString prefix = QStringLiteral("not written: ");
    if (why.startsWith(prefix, Qt::CaseInsensitive)) why = why.mid(prefix.size());
    outcome_->setText(
        tr("<p style='color:#c62828'><b>Not written:</b> %1</p>").arg(why.toHtmlEscaped()));
    if (r.cancelled) {  // the operator's choice: nothing changed, no verdict
      setAcceptance(std::nullopt);
      return;
    }
    Acceptance a = r.verdict;
    a.Raise(Verdict::kRed, r.message.toStdString());
    setAcceptance(a);
    return;
  }
  const XyzAbc& p = r.outcome.previous;
  const XyzAbc& w = r.outcome.written;
  const XyzAbc& b = r.outcome.read_back;
  outcome_->setText(
      tr("<p style='color:#2e7d32'><b>Written and verified.</b> %1</p>"
         "<table cellpadding='3'><tr><td>before</td><td>X %2 Y %3 Z %4 A %5 B %6 C %7</td></tr>")
          .arg(r.message.toHtmlEscaped())
          .arg(Num(p.x, 4), Num(p.y, 4), Num(p.z, 4), Num(p.a, 5), Num(p.b, 5), Num(p.c, 5)) +
      tr("<tr><td>sent</td><td>X %1 Y %2 Z %3 A %4 B %5 C %6</td></tr>"
         "<tr><td>read back</td><td>X %7 Y %8 Z %9 A %10 B %11 C %12</td></tr></table>%13")
          .arg(Num(w.x, 4), Num(w.y, 4), Num(w.z, 4), Num(w.a, 5), Num(w.b, 5), Num(w.c, 5))
          .arg(Num(b.x, 4), Num(b.y, 4), Num(b.z, 4), Num(b.a, 5), Num(b.b, 5), Num(b.c, 5))
          .arg(r.outcome.overridden ? tr("<p style='color:#6a1b9a'>The plausibility gate was "
                                         "overridden by an engineer (recorded).</p>")
                                    : QString()));
  setAcceptance(r.verdict);
  if (r.outcome.overridden && gate_override_)
    markOverridden(QString::fromStdString(gate_override_->engineer),
                   QString::fromStdString(gate_override_->reason));
}

void ExportPage::showZoneWriteReport(const ZoneWriteReport& r) {
  setBusy(false);
  QString html = r.ok
                     ? tr("<p style='color:#2e7d32'><b>Every zone written and verified.</b> %1</p>")
                           .arg(r.message.toHtmlEscaped())
                     : tr("<p style='color:#c62828'><b>Not every zone was written:</b> %1</p>")
                           .arg(r.message.toHtmlEscaped());
  // Every zone whose base was read before the write: before, sent and read back, one row each.
  const bool previewed =
      !r.zones.empty() && std::all_of(r.zones.begin(), r.zones.end(),
                                      [](const auto& z) { return !z.preview.target.empty(); });
  if (previewed) {
    html +=
        tr("<table cellpadding='1' cellspacing='0'><tr><th></th><th>X</th><th>Y</th>"
           "<th>Z mm</th><th>A</th><th>B</th><th>C deg</th></tr>");
    const auto row = [](const QString& label, const XyzAbc& v) {
      return QStringLiteral(
                 "<tr><td>%1</td><td align='right'>%2</td><td align='right'>%3</td>"
                 "<td align='right'>%4</td><td align='right'>%5</td><td align='right'>%6</td>"
                 "<td align='right'>%7</td></tr>")
          .arg(label, Num(v.x, 3), Num(v.y, 3), Num(v.z, 3), Num(v.a, 4), Num(v.b, 4), Num(v.c, 4));
    };
    for (const workflow::ZoneWriteLine& z : r.zones) {
      html += tr("<tr><td colspan='7'><b>Zone %1: BASE_DATA[%2]</b>%3</td></tr>")
                  .arg(QString::fromStdString(z.zone).toHtmlEscaped())
                  .arg(z.base_index)
                  .arg(z.written ? QString() : tr(" - <i>not written</i>"));
      html += row(tr("before"), z.preview.current) + row(tr("sent"), z.preview.replacement);
      if (z.written) html += row(tr("read back"), z.read_back);
    }
    html += QStringLiteral("</table>");
  }
  outcome_->setText(html);
  if (r.cancelled) {
    setAcceptance(std::nullopt);
    return;
  }
  // The export's verdict: the worst of the zones' frames (never a fresh green).
  Acceptance a;
  for (const workflow::ZoneWriteLine& z : r.zones)
    if (z.preview.verdict.verdict != Verdict::kGreen) {
      std::string why;
      for (const std::string& w : z.preview.verdict.reasons) why += (why.empty() ? "" : "; ") + w;
      a.Raise(z.preview.verdict.verdict,
              Format(worker_text::kZoneReason, z.zone.c_str(), why.c_str()));
    }
  if (!r.ok) a.Raise(Verdict::kRed, r.message.toStdString());
  setAcceptance(a);
}

QString ExportPage::outcomeText() const { return outcome_->text(); }

}  // namespace drillcal::ui
