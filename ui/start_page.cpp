#include "ui/start_page.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

namespace drillcal::ui {

StartPage::StartPage(QWidget* parent) : QWidget(parent) {
  // A readable column: the form does not stretch over a whole 1920 px screen.
  auto* page = new QHBoxLayout(this);
  page->setContentsMargins(24, 16, 24, 16);
  auto* column = new QWidget(this);
  column->setMaximumWidth(1100);
  page->addWidget(column, 1);
  page->addStretch(0);
  auto* outer = new QVBoxLayout(column);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->setSpacing(18);
  column->setObjectName(QStringLiteral("StartColumn"));
  column->setStyleSheet(QStringLiteral(
      "#StartColumn QGroupBox { font-weight: bold; border: 1px solid #c0c4c8; border-radius: 5px;"
      "  margin-top: 1.3em; padding: 12px 10px 10px 10px; background: #fafafa; }"
      "#StartColumn QGroupBox::title { subcontrol-origin: margin; left: 12px; padding: 0 4px; }"
      "#StartColumn QGroupBox > QWidget { font-weight: normal; }"
      "#StartColumn QGroupBox#ResumeBox { border: 2px solid #ffb300; background: #fff8e1; }"
      "#StartColumn QPushButton#PrimaryButton { background: #1976d2; color: white; font-weight: "
      "bold;"
      "  border: 1px solid #0d5bb5; border-radius: 4px; padding: 6px 18px; }"
      "#StartColumn QPushButton#PrimaryButton:disabled { background: #b0bec5; border-color: "
      "#90a4ae; }"
      "#StartColumn QPushButton#PrimaryButton:focus { border: 2px solid #ffb300; }"));

  auto* intro =
      new QLabel(tr("Start a new base detection session, resume an interrupted one, or open a "
                    "saved session to review it."),
                 column);
  intro->setWordWrap(true);
  outer->addWidget(intro);

  auto* new_box = new QGroupBox(tr("New session"), column);
  auto* form = new QFormLayout(new_box);
  form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
  cell_ = new QComboBox(new_box);
  cell_->setEditable(true);
  cell_->setMinimumWidth(360);
  form->addRow(tr("&Cell:"), cell_);
  workpiece_ = new QLineEdit(new_box);
  workpiece_->setPlaceholderText(tr("part number or name of the workpiece"));
  form->addRow(tr("&Workpiece:"), workpiece_);
  operator_ = new QLineEdit(new_box);
  operator_->setPlaceholderText(tr("your name"));
  form->addRow(tr("&Operator:"), operator_);
  start_ = new QPushButton(tr("&Start new session"), new_box);
  start_->setDefault(true);
  start_->setObjectName(QStringLiteral("PrimaryButton"));
  start_->setMinimumHeight(40);
  start_hint_ = new QLabel(new_box);
  start_hint_->setStyleSheet(QStringLiteral("color: #666;"));
  auto* start_row = new QHBoxLayout;
  start_row->addWidget(start_);
  start_row->addWidget(start_hint_, 1);
  form->addRow(QString(), start_row);
  message_ = new QLabel(new_box);
  message_->setObjectName(QStringLiteral("StartMessage"));
  message_->setWordWrap(true);
  message_->hide();
  form->addRow(QString(), message_);
  outer->addWidget(new_box);

  resume_box_ = new QGroupBox(tr("Interrupted session"), column);
  auto* rl = new QHBoxLayout(resume_box_);
  resume_text_ = new QLabel(resume_box_);
  resume_text_->setWordWrap(true);
  resume_ = new QPushButton(tr("&Resume session"), resume_box_);
  resume_->setMinimumHeight(40);
  rl->addWidget(resume_text_, 1);
  rl->addWidget(resume_);
  resume_box_->setObjectName(QStringLiteral("ResumeBox"));
  outer->addWidget(resume_box_);
  resume_box_->hide();

  auto* review_box = new QGroupBox(tr("Review and shift check"), column);
  auto* vl = new QGridLayout(review_box);
  auto* review_text =
      new QLabel(tr("Look at a saved session: its steps, images and results, re-solve it, "
                    "or compare sessions."),
                 review_box);
  review_text->setWordWrap(true);
  auto* review = new QPushButton(tr("Open saved session for re&view..."), review_box);
  review->setMinimumHeight(40);
  vl->addWidget(review_text, 0, 0);
  vl->addWidget(review, 0, 1);
  // The shift check: the head against the chosen cell's calibration in use.
  auto* check_text = new QLabel(
      tr("Start of a shift: check the measuring head against the cell's calibration (plate "
         "and laser zero, about a minute); a drifted head blocks base detection."),
      review_box);
  check_text->setWordWrap(true);
  head_check_ = new QPushButton(tr("Run &head check..."), review_box);
  head_check_->setObjectName(QStringLiteral("HeadCheckButton"));
  head_check_->setMinimumHeight(40);
  vl->addWidget(check_text, 1, 0);
  vl->addWidget(head_check_, 1, 1);
  vl->setColumnStretch(0, 1);
  outer->addWidget(review_box);
  outer->addStretch(1);

  connect(workpiece_, &QLineEdit::textChanged, this, &StartPage::updateStartEnabled);
  connect(operator_, &QLineEdit::textChanged, this, &StartPage::updateStartEnabled);
  connect(cell_, &QComboBox::currentTextChanged, this, &StartPage::updateStartEnabled);
  connect(start_, &QPushButton::clicked, this, [this] {
    if (start_->isEnabled()) emit newSessionRequested(request());
  });
  connect(resume_, &QPushButton::clicked, this, [this] {
    if (!resume_id_.isEmpty()) emit resumeRequested(resume_id_);
  });
  connect(review, &QPushButton::clicked, this, &StartPage::reviewRequested);
  connect(head_check_, &QPushButton::clicked, this,
          [this] { emit headCheckRequested(cell_->currentText(), operator_->text().trimmed()); });
  setTabOrder(cell_, workpiece_);
  setTabOrder(workpiece_, operator_);
  setTabOrder(operator_, start_);
  setTabOrder(start_, resume_);
  setTabOrder(resume_, review);
  updateStartEnabled();
}

void StartPage::setCells(const QStringList& cells, const QString& current) {
  cell_->clear();
  cell_->addItems(cells);
  cell_->setCurrentText(current);
  updateStartEnabled();
}

void StartPage::setResumableSession(const std::optional<ResumableSession>& s) {
  resume_id_ = s ? s->id : QString();
  if (!s) {
    resume_box_->hide();
    return;
  }
  resume_text_->setText(tr("<b>%1</b><br>last change %2")
                            .arg(s->description.toHtmlEscaped(),
                                 s->last_change.isValid()
                                     ? QLocale().toString(s->last_change, QLocale::ShortFormat)
                                     : tr("unknown")));
  resume_box_->show();
}

bool StartPage::offersResume() const { return !resume_box_->isHidden(); }

void StartPage::setRequest(const NewSessionRequest& r) {
  cell_->setCurrentText(r.cell);
  workpiece_->setText(r.workpiece);
  operator_->setText(r.operator_name);
}

NewSessionRequest StartPage::request() const {
  return {cell_->currentText().trimmed(), workpiece_->text().trimmed(),
          operator_->text().trimmed()};
}

void StartPage::setMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #c62828; font-weight: bold;")
                                : QStringLiteral("color: #1565c0;"));
  message_->setVisible(!text.isEmpty());
}

QString StartPage::message() const { return message_->text(); }

void StartPage::updateStartEnabled() {
  const NewSessionRequest r = request();
  QStringList missing;
  if (r.cell.isEmpty()) missing << tr("cell");
  if (r.workpiece.isEmpty()) missing << tr("workpiece");
  if (r.operator_name.isEmpty()) missing << tr("operator");
  start_->setEnabled(missing.isEmpty());
  start_hint_->setText(
      missing.isEmpty() ? QString() : tr("Fill in: %1").arg(missing.join(QStringLiteral(", "))));
}

}  // namespace drillcal::ui
