#include "ui/wizard/step_page.h"

#include "ui/wizard/setup_picture.h"
#include "ui/wizard/worker_text.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QVBoxLayout>

namespace drillcal::ui {
namespace {
// Below this page height the set-up picture is hidden (a 1280x800 window gives about 630 px).
constexpr int kFullPageHeight = 700;
}  // namespace

QColor VerdictColour(Verdict v) {
  switch (v) {
    case Verdict::kGreen:
      return QColor(46, 158, 68);
    case Verdict::kAmber:
      return QColor(230, 145, 0);
    case Verdict::kRed:
      return QColor(198, 40, 40);
  }
  return Qt::gray;
}

QString VerdictText(Verdict v) {
  switch (v) {
    case Verdict::kGreen:
      return StepPage::tr("green");
    case Verdict::kAmber:
      return StepPage::tr("amber");
    case Verdict::kRed:
      return StepPage::tr("red");
  }
  return QString::fromLatin1(VerdictName(v));
}

StepMark MarkOf(Verdict v) {
  switch (v) {
    case Verdict::kGreen:
      return StepMark::kGreen;
    case Verdict::kAmber:
      return StepMark::kAmber;
    case Verdict::kRed:
      return StepMark::kRed;
  }
  return StepMark::kNone;
}

QString VerdictHtml(const Acceptance& a) {
  QString html =
      QStringLiteral("<span style='color:%1; font-weight:bold; font-size:14pt'>%2</span>")
          .arg(VerdictColour(a.verdict).name(), VerdictText(a.verdict).toUpper());
  if (a.reasons.empty()) {
    html += StepPage::tr(" &nbsp;all checks within their limits");
  } else {
    html += QStringLiteral("<ul style='margin:0'>");
    for (const auto& r : a.reasons)
      html += QStringLiteral("<li>%1</li>").arg(WorkerText(r).toHtmlEscaped());
    html += QStringLiteral("</ul>");
  }
  return html;
}

StepPage::StepPage(WizardStep step, const QString& instruction, const QString& action,
                   QWidget* parent)
    : QWidget(parent), step_(step) {
  setObjectName(QStringLiteral("StepPage_%1").arg(WizardStepSlug(step)));
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  auto* top = new QHBoxLayout;
  auto* text = new QLabel(instruction, this);
  text->setWordWrap(true);
  text->setObjectName(QStringLiteral("Instruction"));
  QFont f = text->font();
  f.setPointSizeF(f.pointSizeF() * 1.1);
  text->setFont(f);
  top->addWidget(text, 1);
  picture_ = new SetupPicture(step, this);
  picture_->setFixedSize(280, 124);
  top->addWidget(picture_);
  outer->addLayout(top);

  content_ = new QHBoxLayout;
  content_->setSpacing(12);
  outer->addLayout(content_, 1);

  auto* actions = new QHBoxLayout;
  measure_ = new QPushButton(action, this);
  measure_->setObjectName(QStringLiteral("MeasureButton"));
  measure_->setMinimumSize(200, 44);
  QFont bf = measure_->font();
  bf.setBold(true);
  measure_->setFont(bf);
  measure_->setAutoDefault(false);
  cancel_ = new QPushButton(tr("Cancel step"), this);
  cancel_->setObjectName(QStringLiteral("CancelStepButton"));
  cancel_->setMinimumHeight(44);
  cancel_->setEnabled(false);
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("StepMessage"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  override_ = new QPushButton(tr("Accept anyway (engineer)"), this);
  override_->setObjectName(QStringLiteral("OverrideButton"));
  override_->setMinimumHeight(44);
  override_->setVisible(false);
  return_ = new QPushButton(tr("Return to start pose"), this);
  return_->setObjectName(QStringLiteral("ReturnButton"));
  return_->setMinimumHeight(44);
  return_->setVisible(false);
  actions->addWidget(measure_);
  actions->addWidget(cancel_);
  actions->addWidget(message_, 1);
  actions->addWidget(return_);
  actions->addWidget(override_);
  outer->addLayout(actions);
  actions_ = actions;
  away_ = new QLabel(this);
  away_->setObjectName(QStringLiteral("RobotAway"));
  away_->setWordWrap(true);
  away_->setStyleSheet(QStringLiteral("color: #8a5a00;"));
  away_->setVisible(false);
  outer->addWidget(away_);

  verdict_ = new QLabel(this);
  verdict_->setObjectName(QStringLiteral("Verdict"));
  verdict_->setWordWrap(true);
  verdict_->setTextFormat(Qt::RichText);
  outer->addWidget(verdict_);

  // Ctrl+M presses the page's button (keyboard operation; only while this page is shown).
  action_tip_ = tr("%1 (Ctrl+M)").arg(action);
  measure_->setToolTip(action_tip_);
  auto* shortcut = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_M), this);
  shortcut->setContext(Qt::WindowShortcut);  // hidden pages' shortcuts are inactive
  connect(shortcut, &QShortcut::activated, this, [this] {
    if (measure_->isEnabled() && measure_->isVisible()) measure_->click();
  });
  connect(measure_, &QPushButton::clicked, this, &StepPage::measureRequested);
  connect(cancel_, &QPushButton::clicked, this, &StepPage::cancelRequested);
  connect(override_, &QPushButton::clicked, this, &StepPage::overrideRequested);
  connect(return_, &QPushButton::clicked, this, &StepPage::returnRequested);
  refreshVerdict();
}

void StepPage::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  picture_->setVisible(height() >= kFullPageHeight);
}

void StepPage::setActionAvailable(bool available, const QString& why) {
  available_ = available;
  measure_->setEnabled(!busy_ && available_);
  measure_->setToolTip(available_ ? action_tip_ : why);
}

void StepPage::showRobotAway(const std::optional<QString>& where) {
  away_->setText(where.value_or(QString()));
  away_->setVisible(where.has_value());
  return_->setVisible(where.has_value());
}

void StepPage::setStale(const QString& reason) {
  if (stale_ == reason) return;
  stale_ = reason;
  refreshVerdict();
  emit acceptabilityChanged();
}

void StepPage::setBusy(bool busy, const QString& text) {
  busy_ = busy;
  measure_->setEnabled(!busy && available_);
  return_->setEnabled(!busy);
  cancel_->setEnabled(busy);
  message_->setStyleSheet(QString());
  message_->setText(text);
  emit acceptabilityChanged();
}

void StepPage::showNote(const QString& message) {
  message_->setStyleSheet(QStringLiteral("color: #8a5a00; font-weight: bold;"));
  message_->setText(message);
}

void StepPage::showError(const QString& message, bool cancelled) {
  busy_ = false;
  measure_->setEnabled(available_);
  return_->setEnabled(true);
  cancel_->setEnabled(false);
  message_->setStyleSheet(QStringLiteral("color: #c62828; font-weight: bold;"));
  message_->setText(cancelled ? tr("%1 Press \"%2\" to repeat the step.")
                                    .arg(message, measure_->text().remove(QLatin1Char('&')))
                              : message);
  emit acceptabilityChanged();
}

QString StepPage::message() const { return message_->text(); }

void StepPage::setAcceptance(const std::optional<Acceptance>& acceptance) {
  acceptance_ = acceptance;
  stale_.clear();
  overridden_ = false;
  override_text_.clear();
  refreshVerdict();
  emit acceptabilityChanged();
}

void StepPage::markOverridden(const QString& engineer, const QString& reason) {
  overridden_ = true;
  override_text_ = tr("Accepted by engineer %1: %2").arg(engineer, reason);
  refreshVerdict();
  emit acceptabilityChanged();
}

bool StepPage::acceptable() const {
  if (busy_ || !acceptance_ || !stale_.isEmpty()) return false;
  return acceptance_->verdict != Verdict::kRed || overridden_;
}

QString StepPage::blockReason() const {
  if (busy_) return tr("The step is running.");
  if (!acceptance_) return tr("Measure this step first (%1).").arg(measure_->text());
  if (!stale_.isEmpty()) return stale_;
  if (acceptance_->verdict == Verdict::kRed && !overridden_)
    return tr("The result is red: repeat the step, or an engineer accepts it anyway.");
  return {};
}

void StepPage::refreshVerdict() {
  if (!acceptance_) {
    verdict_->setText(tr("<span style='color:#666'>No result yet.</span>"));
    override_->setVisible(false);
    return;
  }
  QString html = tr("<b>Verdict:</b> ") + VerdictHtml(*acceptance_);
  if (!stale_.isEmpty())
    html =
        QStringLiteral("<p style='color:#8a5a00'><b>%1</b></p>").arg(stale_.toHtmlEscaped()) + html;
  if (overridden_)
    html += QStringLiteral("<p style='color:#6a1b9a'><b>%1</b></p>")
                .arg(override_text_.toHtmlEscaped());
  verdict_->setText(html);
  override_->setVisible(acceptance_->verdict != Verdict::kGreen && !overridden_);
}

}  // namespace drillcal::ui
