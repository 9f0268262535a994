#include "ui/auth/login_dialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

namespace drillcal::ui {

LoginDialog::LoginDialog(const SignInRequest& request, QWidget* parent)
    : QDialog(parent), needs_reason_(request.needs_reason) {
  setObjectName(QStringLiteral("LoginDialog"));
  setWindowTitle(request.title.isEmpty() ? tr("Sign in") : request.title);
  auto* form = new QFormLayout(this);
  const auth::Role need = auth::RequiredRole(request.action);
  auto* text = new QLabel(
      request.text + QStringLiteral("<p>") +
          tr("Needs the sign-in of %1; it is recorded in the session's audit log with your name "
             "and role.")
              .arg(need == auth::Role::kOperator   ? tr("any user")
                   : need == auth::Role::kEngineer ? tr("an engineer or an administrator")
                                                   : tr("an administrator")),
      this);
  text->setWordWrap(true);
  text->setMinimumWidth(420);
  form->addRow(text);
  if (!request.refusal.isEmpty()) {
    auto* refusal = new QLabel(request.refusal, this);
    refusal->setObjectName(QStringLiteral("LoginRefusal"));
    refusal->setWordWrap(true);
    refusal->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold"));
    form->addRow(refusal);
  }
  name_ = new QLineEdit(this);
  name_->setObjectName(QStringLiteral("LoginName"));
  password_ = new QLineEdit(this);
  password_->setObjectName(QStringLiteral("LoginPassword"));
  password_->setEchoMode(QLineEdit::Password);
  form->addRow(tr("&Name:"), name_);
  form->addRow(tr("&Password:"), password_);
  if (needs_reason_) {
    reason_ = new QLineEdit(this);
    reason_->setObjectName(QStringLiteral("LoginReason"));
    form->addRow(tr("&Reason:"), reason_);
    connect(reason_, &QLineEdit::textChanged, this, &LoginDialog::updateOk);
  }
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  ok_->setText(tr("Sign"));
  connect(name_, &QLineEdit::textChanged, this, &LoginDialog::updateOk);
  connect(password_, &QLineEdit::textChanged, this, &LoginDialog::updateOk);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
  updateOk();
}

void LoginDialog::updateOk() {
  ok_->setEnabled(!name_->text().trimmed().isEmpty() && !password_->text().isEmpty() &&
                  (!needs_reason_ || !reason_->text().trimmed().isEmpty()));
}

SignInAnswer LoginDialog::answer() const {
  return {name_->text().trimmed(), password_->text(),
          reason_ != nullptr ? reason_->text().trimmed() : QString()};
}

std::optional<SignInAnswer> LoginDialog::Ask(QWidget* parent, const SignInRequest& request) {
  LoginDialog d(request, parent);
  if (d.exec() != QDialog::Accepted) return std::nullopt;
  return d.answer();
}

}  // namespace drillcal::ui
