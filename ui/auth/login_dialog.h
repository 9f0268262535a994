#pragma once

// The sign-in dialog: name, password (never shown), optionally a reason, and why the previous
// attempt was refused. It only asks; ui/auth/sign_in.h verifies through core/auth.

#include "ui/auth/sign_in.h"

#include <QDialog>

class QLabel;
class QLineEdit;
class QPushButton;

namespace drillcal::ui {

class LoginDialog : public QDialog {
  Q_OBJECT
 public:
  explicit LoginDialog(const SignInRequest& request, QWidget* parent = nullptr);

  // What was typed (the password stays in the dialog until it is destroyed).
  SignInAnswer answer() const;

  // Shows the dialog modally; nullopt when cancelled.
  static std::optional<SignInAnswer> Ask(QWidget* parent, const SignInRequest& request);

 private:
  void updateOk();

  bool needs_reason_ = false;
  QLineEdit* name_ = nullptr;
  QLineEdit* password_ = nullptr;
  QLineEdit* reason_ = nullptr;
  QPushButton* ok_ = nullptr;
};

}  // namespace drillcal::ui
