#pragma once

#include "ui/auth/sign_in.h"

#include <QApplication>
#include <QImage>

namespace drillcal::ui::test {

// The process-wide QApplication of a UI test executable, created on first use (after
// PreInitializeOpenGl) so that Catch2's test listing at build time needs no display.
QApplication& App();

// Processes events for `ms` milliseconds (timers, queued signals, repaints).
void Pump(int ms);

// Saves `image` as DIR/name.png when DRILLCAL_UI_TEST_DUMP=DIR is set (for looking at test images).
void Dump(const QImage& image, const char* name);

// The test user store (docs/ROLES.md): made once per process in a temporary folder and set as the
// GUI's users file; it holds the users below.
QString TestUsersFile();
inline constexpr const char* kEngineer = "E. Engineer";  // engineer
inline constexpr const char* kEngineerPassword = "engineer-pw-1";
inline constexpr const char* kOperator = "O. Perator";  // operator
inline constexpr const char* kOperatorPassword = "operator-pw-1";
inline constexpr const char* kAdministrator = "A. Dmin";  // administrator
inline constexpr const char* kAdministratorPassword = "admin-pw-1";

// A sign-in handler that always answers `name`, `password` and `reason` (counting its questions
// in `asked` when given).
SignInHandler SignInAs(const QString& name, const QString& password,
                       const QString& reason = QStringLiteral("test reason"), int* asked = nullptr);
// Answers the first question with `name`, `password` and `reason` and cancels the next one,
// keeping the refusal that question showed in `*refusal` (empty when there was no second one).
SignInHandler SignInOnce(const QString& name, const QString& password, const QString& reason,
                         QString* refusal);
// The test engineer, with `reason`.
SignInHandler SignInAsEngineer(const QString& reason = QStringLiteral("test reason"));

}  // namespace drillcal::ui::test
